// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgSketchScript.h
 * @brief Sketch scripts: a JSON list of operations with their strokes, replayed on a model.
 *
 * {"size": 256, "operations": [
 *   {"op": "create", "strokes": [STROKE, ...]},
 *   {"op": "extrude", "contour": STROKE, "silhouette": STROKE, "pierce": false, "wall_voxels": 4},
 *   {"op": "sweep", "contours": [STROKE, ...], "path": STROKE},
 *   {"op": "cut", "stroke": STROKE}, {"op": "deactivate", "stroke": STROKE},
 *   {"op": "reactivate"}, {"op": "undo"}, {"op": "redo"}, {"op": "new"}]}
 * STROKE is PVG's stroke JSON, each with its own camera (Documentation/formats.md). An extrude
 * whose silhouette is closed around the contour is a loop extrusion. "size" defaults to 256.
 */
#ifndef pvgSketchScript_h
#define pvgSketchScript_h

#include "PVGSketchModule.h"
#include "pvgSketchModel.h"
#include "pvgStrokeGeometry.h"

#include <string>
#include <vector>

namespace pvg
{
struct SketchOperation
{
  std::string Op; ///< create, extrude, sweep, cut, deactivate, reactivate, undo, redo, new
  std::vector<Stroke> Strokes; ///< create: contours; sweep: contours
  Stroke First;                ///< extrude: contour; cut/deactivate: stroke; sweep: path
  Stroke Second;               ///< extrude: silhouette
  bool Pierce = false;
  double WallVoxels = 4.0;
};

struct SketchScript
{
  int Size = 256;
  std::vector<SketchOperation> Operations;
};

/// Parses a script; throws pvg::InputError naming `source` and the operation's field.
PVGSKETCH_EXPORT SketchScript ParseSketchScript(const std::string& text, const std::string& source);
PVGSKETCH_EXPORT SketchScript ReadSketchScript(const std::string& path);
PVGSKETCH_EXPORT std::string FormatSketchScript(const SketchScript& script);

/// What one replayed operation did.
struct SketchOutcome
{
  std::size_t Changed = 0;
  std::string Detail;    ///< e.g. "add", "dig", "loop", "removed 123, added 456"
  ExtrudeResult Extrude; ///< for "extrude"
  SweepResult Sweep;     ///< for "sweep"
};

/**
 * Runs one operation on a model; throws pvg::InputError (model unchanged) on bad input.
 * The one path to the model's operations: the CLI's script replay, the studio and the
 * filters (vtkPVGSketchCreate, vtkPVGSketchCut, vtkPVGSketchExtrude, vtkPVGSketchSweep) all
 * come through here, so they validate and report alike.
 */
PVGSKETCH_EXPORT SketchOutcome RunSketchOperation(SketchModel& model,
                                                  const SketchOperation& operation);
}

#endif
