// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgSketchCreate.h
 * @brief Create: inflate the region between nested contours (dissertation, section 3.4).
 *
 * The drawn region (even-odd over the closed contours, so that nested contours leave holes)
 * is rasterised on the screen. Its inside distance field's ridges are the approximate medial
 * axis; each ridge pixel is the centre of a ball whose radius is its distance. The union of
 * the balls is filled with a distance transform seeded at the centres with the radii as
 * offsets, D(p) = min_c |p - c|^2 - r_c^2 (Felzenszwalb's lower envelope of parabolas). All
 * centres lie on the plane through the focal point facing the camera, so the union of balls
 * is exactly the set of points within sqrt(-D(p)) of that plane over screen point p: the 3D
 * transform reduces to the 2D one, lifted. A voxel becomes Active when it projects to p and
 * lies within that half-thickness of the plane.
 */
#ifndef pvgSketchCreate_h
#define pvgSketchCreate_h

#include "PVGSketchModule.h"
#include "pvgSketchGrid.h"
#include "pvgSketchRaster.h"
#include "pvgStrokeGeometry.h"

#include <vector>

namespace pvg
{
/// The inflated shape of contours in screen space: half-thickness (pixels) per pixel.
struct InflatedRegion
{
  Mask2 Region;  ///< the drawn region (window pixels)
  Mask2 Axis;    ///< medial-axis pixels (ball centres)
  Field2 Height; ///< half-thickness in pixels, 0 outside the union of balls
  double MaxHeight = 0.0;
};

/// Rasterises and inflates contours drawn in one window. Throws pvg::InputError on an open
/// or self-crossing contour, or a region of no area.
PVGSKETCH_EXPORT InflatedRegion InflateContours(const std::vector<Stroke>& contours);

/**
 * Create: adds the inflated contours to the grid as Active voxels (Deactivated ones stay),
 * as one pass of the current operation. The contours share the first one's camera. Throws
 * pvg::InputError (the grid unchanged) when the contours are bad or the shape misses the grid.
 * Returns the number of voxels added.
 */
PVGSKETCH_EXPORT std::size_t ApplyCreate(SketchGrid& grid, const std::vector<Stroke>& contours);
}

#endif
