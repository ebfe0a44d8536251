// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgSketchCut.h
 * @brief Cut, deactivate and reactivate (dissertation, sections 3.3.3 and 3.4).
 *
 * A cut is a stroke across the model. Its ends are extended until they meet or leave the
 * screen, and every voxel that projects into the region to the left of the stroke is removed
 * (Active and Deactivated alike). The same stroke ending in a sharp corner deactivates
 * instead: the short segment after the corner points to the side whose Active voxels become
 * Deactivated, hidden from picking so that operations work on the exposed inside, until
 * Reactivate turns them Active again.
 */
#ifndef pvgSketchCut_h
#define pvgSketchCut_h

#include "PVGSketchModule.h"
#include "pvgSketchGrid.h"
#include "pvgStrokeGeometry.h"

namespace pvg
{
/// Removes the voxels left of the stroke. Throws pvg::InputError on a closed or pointless
/// stroke. Returns the number of removed voxels (0 when the stroke misses the model).
PVGSKETCH_EXPORT std::size_t ApplyCut(SketchGrid& grid, const Stroke& stroke);

/// The stroke's body (before its end corner) and whether the tail points to the body's left.
struct DeactivateGesture
{
  Stroke Body;
  bool LeftSide = true;
};

/// Reads the deactivate gesture; throws pvg::InputError when the stroke has no end corner.
PVGSKETCH_EXPORT DeactivateGesture ReadDeactivateGesture(const Stroke& stroke);

/// Deactivates the Active voxels on the side the stroke's tail points to. Returns the count.
PVGSKETCH_EXPORT std::size_t ApplyDeactivate(SketchGrid& grid, const Stroke& stroke);

/// Turns every Deactivated voxel Active. Returns the count.
PVGSKETCH_EXPORT std::size_t ApplyReactivate(SketchGrid& grid);

/**
 * The camera that shows a cut face head-on (section 3.3.5): the stroke's camera turned by 90
 * degrees about the cut plane's in-screen line, so that one looks at the remaining side.
 */
PVGSKETCH_EXPORT Camera CameraFacingCut(const Stroke& stroke);
}

#endif
