// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgMaskMorphology.h
 * @brief Binary masks made solid: enclosed holes filled, thin gaps closed by a ball.
 *
 * The volume catcher returns the region a stroke encloses (issue 14): a person who traces the
 * outline of the brain expects the solid brain, not white matter riddled with the ventricles
 * and sulcal CSF that region merging left out. Operations on a grid-sized mask (x fastest):
 *  - FillEnclosedHoles: every background voxel not 6-connected to the grid's border becomes
 *    foreground (a 3D flood fill of the outside);
 *  - CloseByBall: the morphological closing (dilation, then erosion) by a Euclidean ball of a
 *    radius in world units, so cavities that open only through gaps narrower than about twice
 *    that radius close. Both Euclidean distance transforms are exact and separable
 *    (P. F. Felzenszwalb and D. P. Huttenlocher, "Distance Transforms of Sampled Functions",
 *    Theory of Computing 8, 2012: the lower envelope of parabolas, one pass per axis, with the
 *    grid's spacing as the parabolas' scale), each line of a pass in parallel (vtkSMPTools);
 *    the closing needs distances up to its radius only, so its passes are windowed (DilateByBall);
 *  - PeelDarkBoundary: the dark layer at the region's boundary, within a band, removed at
 *    Otsu's threshold of the band (precision: the CSF and skull caught along the view).
 */
#ifndef pvgMaskMorphology_h
#define pvgMaskMorphology_h

#include "PVGSegmentationModule.h"

#include <array>
#include <cstdint>
#include <vector>

namespace pvg
{
/**
 * The inclusive index box [lo, hi] of the mask's non-zero voxels (hi[0] < 0 when there is
 * none), each slice in parallel; with `normalise`, non-zero entries are set to 1 on the way.
 */
PVGSEGMENTATION_EXPORT void MaskBox(std::vector<std::uint8_t>& mask, const std::array<int, 3>& dims,
                                    bool normalise, std::array<int, 3>& lo, std::array<int, 3>& hi);

/// Fills the background components that do not touch the grid's border (6-connectivity).
/// Returns how many voxels were filled.
PVGSEGMENTATION_EXPORT std::size_t FillEnclosedHoles(std::vector<std::uint8_t>& mask,
                                                     const std::array<int, 3>& dims);

/**
 * Squared Euclidean distance (world units) from each voxel to the nearest voxel where `mask`
 * is non-zero (0 on them); voxels beyond the grid are not part of the mask. A grid without
 * foreground gives +infinity everywhere.
 */
PVGSEGMENTATION_EXPORT std::vector<float> SquaredDistanceToMask(
  const std::vector<std::uint8_t>& mask, const std::array<int, 3>& dims,
  const std::array<double, 3>& spacing);

/**
 * Working storage of DilateByBall (two squared distances per voxel, 16 bytes), kept between
 * dilations: a catch dilates three times, and fresh volume-sized memory costs the kernel's
 * zeroing of every page on first touch. Reuse changes no result.
 */
struct DilationWorkspace
{
  std::vector<double> A, B;
};

/**
 * The dilation of `mask` by a ball of `radius` world units: 1 where the Euclidean distance to
 * the mask is at most the radius (SquaredDistanceToMask <= radius^2, computed with windows of
 * the radius only, so its cost grows with the radius instead of with the lines' lengths).
 * `workspace` (optional) lends its storage.
 */
PVGSEGMENTATION_EXPORT std::vector<std::uint8_t> DilateByBall(
  const std::vector<std::uint8_t>& mask, const std::array<int, 3>& dims,
  const std::array<double, 3>& spacing, double radius, DilationWorkspace* workspace = nullptr);

/**
 * Peels the dark layer at a region's boundary (issue 14, the precision of the catcher): among
 * the region's voxels within `radius` world units of its outside (the band where the error
 * margin leaves the boundary uncertain), the two classes of grey level that Otsu's threshold
 * separates best (N. Otsu, IEEE SMC 9(1), 1979: the threshold maximising the between-class
 * variance of the band's histogram, the level where the band's edge is strongest) are told
 * apart, and the darker voxels that are 6-connected to the outside through darker voxels of
 * the band are removed. What the region encloses is never touched, so no hole is opened.
 * `levels` holds one grey level (0-255) per voxel. Returns the number of voxels removed;
 * `threshold`, when given, receives Otsu's level (voxels at or below it are the dark class).
 */
PVGSEGMENTATION_EXPORT std::size_t PeelDarkBoundary(std::vector<std::uint8_t>& mask,
                                                    const std::vector<std::uint8_t>& levels,
                                                    const std::array<int, 3>& dims,
                                                    const std::array<double, 3>& spacing,
                                                    double radius, int* threshold = nullptr,
                                                    DilationWorkspace* workspace = nullptr);

/**
 * The closing of `mask` by a ball of `radius` world units, united with `mask` (beyond the grid
 * counts as background, so the erosion alone would not keep voxels near the border). Returns
 * how many voxels were added. A radius below the smallest spacing changes nothing.
 */
PVGSEGMENTATION_EXPORT std::size_t CloseByBall(std::vector<std::uint8_t>& mask,
                                               const std::array<int, 3>& dims,
                                               const std::array<double, 3>& spacing, double radius,
                                               DilationWorkspace* workspace = nullptr);
}

#endif
