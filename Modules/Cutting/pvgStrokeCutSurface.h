// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgStrokeCutSurface.h
 * @brief The cutting surface of a freeform stroke: the stroke swept along the view.
 *
 * Owada, "Practical Volume Graphics", section 4.3 (a volumetric illustration is cut by a stroke
 * "swept along the view direction") and section 7.2 (the freeform stroke cut, after Teddy): the
 * stroke, drawn in display pixels over a camera, is swept along the viewing rays (parallel rays
 * for an orthographic camera, rays from the eye for a perspective one) from in front of the
 * model's bounding box to behind it. An open stroke's ends are extended along their end
 * directions past the box's projection, so that the surface cuts the model through; a closed
 * stroke makes a tube that cuts out what it surrounds.
 *
 * The surface's triangles face the right-hand side of the drawing direction on screen (display
 * y up): pieces on the left of the stroke come out of pvg::CutSolids with Side -1.
 */
#ifndef pvgStrokeCutSurface_h
#define pvgStrokeCutSurface_h

#include "PVGCuttingModule.h"
#include "pvgSolidMesh.h"
#include "pvgStrokeGeometry.h"

namespace pvg
{
struct StrokeSurfaceOptions
{
  /// Resample the stroke every this many display pixels (0 keeps its points as drawn).
  double Spacing = 4.0;
  /// How far the surface reaches past the box, in front and behind, as a fraction of the box's
  /// diagonal.
  double Margin = 0.1;
};

/**
 * The swept surface of `stroke` through the box `bounds` (xmin, xmax, ymin, ymax, zmin, zmax),
 * as a triangle strip along the stroke: two points per stroke point, at the near and far depth.
 * Throws pvg::InputError when the stroke has fewer than 2 distinct points, its camera is
 * invalid, it crosses itself (also once its ends are extended), or the box is empty.
 */
PVGCUTTING_EXPORT IndexedMesh
SweptStrokeSurface(const Stroke& stroke, const double bounds[6],
                   const StrokeSurfaceOptions& options = StrokeSurfaceOptions());
}

#endif
