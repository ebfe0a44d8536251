// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgIllustrationScript.h
 * @brief A recording of what a designer did in the studio's Illustration workflow, replayable.
 *
 * Owada, "Practical Volume Graphics", chapter 4: browsing (cut with a stroke, see the section,
 * close) and modeling (select a region on a section, choose its texture type, give it a
 * reference image, a rectangle, the layered bounds on the image and on the model, flow arrows)
 * are a short list of actions. The studio records them; `pvg-studio --illustration-script
 * FILE.json` replays them through the same code as the mouse and the panel.
 *
 * ```
 * {"format": "pvg-illustration-script", "version": 1,
 *  "actions": [
 *   {"op": "cut", "stroke": {STROKE JSON with its camera}},
 *   {"op": "select", "region": "yolk"},
 *   {"op": "type", "region": "yolk", "type": "isotropic"},
 *   {"op": "image", "region": "yolk", "image": "gimp:Wood/wood2.pat"},
 *   {"op": "rect", "region": "yolk", "rect": [x0, y0, x1, y1]},
 *   {"op": "image_bound", "region": "yolk", "bound": "upper", "points": [[x, y], ...]},
 *   {"op": "bound_surface", "region": "yolk", "bound": "lower", "surface": "yolk"},
 *   {"op": "bound_polyline", "region": "yolk", "bound": "lower", "points": [[x, y, z], ...]},
 *   {"op": "arrow", "region": "meat", "at": [x, y, z], "direction": [dx, dy, dz]},
 *   {"op": "close"},
 *   {"op": "save", "path": "out.json"}]}
 * ```
 * Image paths are as in the model file (relative to the model's folder, gimp:, data:); a save
 * path relative to the current folder. Parsing throws pvg::InputError with one line naming
 * the source and the action ("s.json: action 3 (rect): field 'rect' must be ...").
 */
#ifndef pvgIllustrationScript_h
#define pvgIllustrationScript_h

#include "PVGIllustrationModule.h"
#include "pvgIllustrationModel.h"

#include <array>
#include <string>
#include <vector>

namespace pvg
{
struct PVGILLUSTRATION_EXPORT IllustrationAction
{
  /// cut, close, select, type, image, rect, image_bound, bound_surface, bound_polyline,
  /// arrow, save
  std::string Op;
  Stroke Cut;                   ///< cut
  std::string Region;           ///< every modeling action
  std::string Type;             ///< type: isotropic, layered, oriented
  std::string Image;            ///< image
  std::array<int, 4> Rect{};    ///< rect
  std::string Bound;            ///< image_bound, bound_surface, bound_polyline: upper or lower
  Polyline2 ImagePoints;        ///< image_bound (image pixels, origin top-left)
  std::string Surface;          ///< bound_surface: the region whose mesh is the bound
  std::vector<Vec3> Polyline;   ///< bound_polyline (model coordinates)
  FlowArrow Arrow;              ///< arrow
  std::string Path;             ///< save
};

struct PVGILLUSTRATION_EXPORT IllustrationScript
{
  std::vector<IllustrationAction> Actions;
};

/// The ops a script may hold, in the order of the documentation.
PVGILLUSTRATION_EXPORT const std::vector<std::string>& IllustrationScriptOps();

PVGILLUSTRATION_EXPORT IllustrationScript ParseIllustrationScript(const std::string& text,
                                                                  const std::string& source);
PVGILLUSTRATION_EXPORT IllustrationScript ReadIllustrationScript(const std::string& path);
/// The script's JSON text; ParseIllustrationScript reads it back to the same actions.
PVGILLUSTRATION_EXPORT std::string FormatIllustrationScript(const IllustrationScript& script);
}

#endif
