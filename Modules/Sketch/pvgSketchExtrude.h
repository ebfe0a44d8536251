// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgSketchExtrude.h
 * @brief Extrusion and loop extrusion (dissertation, sections 3.3.2, 3.3.3 and 3.4).
 *
 * A closed contour is drawn on the visible surface; the view turns so that the contour is seen
 * edge-on, and a silhouette is drawn from one end of the projected contour to the other. Drawn
 * outside the model it adds a protrusion, drawn into the model it digs a hole. A silhouette
 * that loops around the projected contour is a loop extrusion: a dig in both directions,
 * which also removes Deactivated voxels, so that a loop on a cut face leaves a closed cavity
 * once the deactivated part returns.
 *
 * The volume: in the frame of the contour (origin at its centroid, t along its normal as seen
 * in the silhouette view, u across it on screen, w along the silhouette view's direction), the
 * silhouette's width at height t scales the contour's cross-section about its centre.
 *
 * Depth control (beyond the paper, which notes in section 3.6 that digs pierce the far wall):
 * unless Pierce is set, a dig is compressed along t to stop WallVoxels before the model's far
 * surface, measured from the contour's centre along the dig.
 */
#ifndef pvgSketchExtrude_h
#define pvgSketchExtrude_h

#include "PVGSketchModule.h"
#include "pvgSketchGrid.h"
#include "pvgStrokeGeometry.h"

#include <vector>

namespace pvg
{
struct ExtrudeOptions
{
  bool Pierce = false;        ///< let a dig go through the far wall (the paper's behaviour)
  double WallVoxels = 4;      ///< wall a dig leaves when it does not pierce
  double EndTolerance = 0.35; ///< silhouette ends within this fraction of the contour's width
};

/// What the extrusion did, for reports and the GUI.
struct ExtrudeResult
{
  enum Kind
  {
    Add,
    Dig,
    Loop
  };
  Kind Type = Add;
  std::size_t Changed = 0;
  double DepthScale = 1.0; ///< < 1 when depth control shortened a dig
};

/// The frame of a contour on the surface seen from a second camera (section 3.3.5).
struct ContourFrame
{
  Vec3 Origin; ///< centroid of the contour's surface points
  Vec3 Normal; ///< best-fit plane normal, towards the contour's camera
  Vec3 T;      ///< Normal projected on the second view's screen plane (unit)
  Vec3 U;      ///< across the contour on the second view's screen (unit)
  Vec3 W;      ///< the second view's direction
  std::vector<std::vector<Vec3>> Contours; ///< each contour on the surface
  std::size_t Outer = 0;                   ///< the outermost contour (largest on the first screen)
  double Spacing = 0.0;                    ///< the grid's voxel spacing
  double PixelSize = 0.0; ///< world size of a pixel of the second view at the contour
};

/// Lifts a contour onto the active surface and sets up its frame for a second camera. Throws
/// pvg::InputError when the contour is not on the model or the second view does not see it
/// roughly edge-on.
PVGSKETCH_EXPORT ContourFrame FrameContour(const SketchGrid& grid,
                                           const std::vector<Stroke>& contours,
                                           const Camera& second, const std::string& what);

/// A stroke of the second view in the contour frame's (u, t) coordinates.
PVGSKETCH_EXPORT Polyline2 StrokeInFrame(const ContourFrame& frame, const Stroke& stroke);

/// Whether the silhouette's ends lie near the ends of the projected contour (an extrusion,
/// not a sweep path).
PVGSKETCH_EXPORT bool EndsNearContour(const ContourFrame& frame, const Stroke& silhouette,
                                      double tolerance = 0.35);

/// Extrudes (adds, digs or loop-digs) as one pass of the current operation. Throws
/// pvg::InputError on bad strokes (the grid unchanged).
PVGSKETCH_EXPORT ExtrudeResult ApplyExtrude(SketchGrid& grid, const Stroke& contour,
                                            const Stroke& silhouette,
                                            const ExtrudeOptions& options = ExtrudeOptions());
}

#endif
