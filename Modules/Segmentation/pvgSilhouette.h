// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgSilhouette.h
 * @brief Silhouette coefficients on a sweep lattice: S_ij = |N_ij . G_ij|.
 *
 * Owada, "Practical Volume Graphics", section 6.3.1, step 4. G is the unit gradient of the
 * volume blurred by a Gaussian whose radius R (data units) matches the stroke's error margin
 * of 5 screen pixels at the volume's centre; N is the sweep surface's unit normal. A lattice
 * point where the blurred gradient is negligible (below GradientFloor times the largest
 * gradient magnitude on the lattice) has no direction to speak of and gets S = 0, so that the
 * noise of flat regions does not steer the path.
 */
#ifndef pvgSilhouette_h
#define pvgSilhouette_h

#include "PVGSegmentationModule.h"
#include "pvgCamera.h"
#include "pvgSweepLattice.h"

#include <array>
#include <vector>

namespace pvg
{
/// A scalar volume on a regular grid (x fastest), as plain arrays.
struct ScalarGrid
{
  const float* Values = nullptr;
  std::array<int, 3> Dims{ 0, 0, 0 };
  std::array<double, 3> Spacing{ 1, 1, 1 };
  std::array<double, 3> Origin{ 0, 0, 0 };

  std::size_t Count() const { return std::size_t(this->Dims[0]) * this->Dims[1] * this->Dims[2]; }
  void Bounds(double bounds[6]) const;
};

/**
 * The Gaussian-blurred volume over a region of interest, with its gradient anywhere inside.
 * The blur is separable (three 1D passes, kernel truncated at 3 sigma, edges replicated). When
 * sigma spans 1.5 voxels or more on every axis, it runs on a 2x2x2 box-averaged copy of the
 * region: the result is smooth at that scale anyway, and it costs an eighth.
 */
class PVGSEGMENTATION_EXPORT BlurredVolume
{
public:
  /// `sigma` in world units; `roi` as voxel index ranges (i0, i1, j0, j1, k0, k1), clamped.
  BlurredVolume(const ScalarGrid& grid, double sigma, const std::array<int, 6>& roi);

  /// Gradient of the blurred volume at a world point (central differences, trilinear);
  /// zero outside the region of interest.
  Vec3 Gradient(const Vec3& world) const;
  double Value(const Vec3& world) const;

private:
  double Sample(double i, double j, double k) const; // continuous index into the ROI
  std::vector<float> Blurred;
  std::array<int, 3> Dims{ 0, 0, 0 };   ///< of the ROI
  std::array<int, 3> Offset{ 0, 0, 0 }; ///< ROI start in the full grid
  std::array<double, 3> Spacing{ 1, 1, 1 };
  std::array<double, 3> Origin{ 0, 0, 0 };
};

/// Voxel index ranges that hold the lattice's points plus `margin` world units.
PVGSEGMENTATION_EXPORT std::array<int, 6> LatticeRegionOfInterest(const SweepLattice& lattice,
                                                                  const ScalarGrid& grid,
                                                                  double margin);

struct SilhouetteOptions
{
  double GradientFloor = 0.05; ///< relative to the largest gradient magnitude on the lattice
  /// S = |N . G^| (|G| / max |G|)^GradientWeighting: 0 is the dissertation's unit gradient;
  /// larger values let strong boundaries win over faint ones along a ray.
  double GradientWeighting = 0.0;
};

/// S_ij for every lattice point, stored like the lattice (i + X_max * j).
PVGSEGMENTATION_EXPORT std::vector<float> SilhouetteCoefficients(
  const SweepLattice& lattice, const BlurredVolume& blurred,
  const SilhouetteOptions& options = SilhouetteOptions());

/// The blur radius R (world units) for an error margin in pixels: margin x world size of a
/// pixel at the depth of the lattice's centre (the dissertation's footnote 2).
PVGSEGMENTATION_EXPORT double BlurRadiusForMargin(const SweepLattice& lattice, double marginPixels);
}

#endif
