// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgSketchSweep.h
 * @brief Sweep one or more contours along a path (dissertation, sections 3.3.4 and 3.4).
 *
 * Contours drawn on the surface are swept along an open path drawn in a second view (whose
 * ends are not at the ends of the projected contour; those make an extrusion). The sweep is
 * two CSG passes: the sweep of the outermost contour is subtracted from the model (Active and
 * Deactivated voxels), then the regions between the contours (even-odd) are swept and added,
 * so that two nested contours give a tube whose inside is not filled with the old model.
 *
 * The path lies in the plane through the contour's centre facing the second view; it starts at
 * the contour (the centre is prepended when the stroke starts elsewhere) and is extended back
 * into the model by the contour's own depth, so that the sweep meets the curved surface. The
 * cross-section keeps perpendicular to the path (it turns with the path in that plane); a voxel
 * is located on the sweep by its nearest point on the path, found on a 2D table.
 */
#ifndef pvgSketchSweep_h
#define pvgSketchSweep_h

#include "PVGSketchModule.h"
#include "pvgSketchGrid.h"
#include "pvgStrokeGeometry.h"

#include <vector>

namespace pvg
{
struct SweepResult
{
  std::size_t Removed = 0; ///< voxels the outermost contour's sweep subtracted
  std::size_t Added = 0;   ///< voxels the regions between contours added
};

/// Sweeps as two passes of the current operation. Throws pvg::InputError on bad strokes.
PVGSKETCH_EXPORT SweepResult ApplySweep(SketchGrid& grid, const std::vector<Stroke>& contours,
                                        const Stroke& path);
}

#endif
