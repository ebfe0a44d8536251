// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgThinPlate.h
 * @brief Thin-plate (variational) interpolation of scattered values in 2D and 3D.
 *
 * Turk & O'Brien, "Shape transformation using variational implicit functions" (SIGGRAPH 1999),
 * equations (6)-(8): f(x) = sum_j w_j phi(|x - c_j|) + P(x), with P linear, solved from
 * [A P; P^T 0] [w; p] = [v; 0], A_ij = phi(|c_i - c_j|). The dissertation (section 4.4.2) uses
 * the 2D form, phi(r) = r^2 log r, for the reference control map of a layered texture and the
 * 3D form, phi(r) = r^3, for its depth field in the model. The system is solved by Eigen's
 * dense LU with partial pivoting (O(n^3): a few thousand constraints at most, see
 * pvg::FarthestPointSubset), in coordinates centred and scaled to unit size (both kernels are
 * scale invariant up to terms the side conditions cancel, so the interpolant is the same).
 * Points that coincide (within 1e-12 of the extent) are merged, the first value kept.
 */
#ifndef pvgThinPlate_h
#define pvgThinPlate_h

#include "PVGIllustrationModule.h"
#include "pvgCamera.h" // pvg::Vec3

#include <array>
#include <cstddef>
#include <vector>

namespace pvg
{
/// The most constraints a thin-plate system is solved for (a dense 4004^2 LU: about 1 s).
constexpr std::size_t MaximumThinPlateConstraints = 4000;

template<int D>
class PVGILLUSTRATION_EXPORT ThinPlate
{
public:
  using Point = std::array<double, D>;

  ThinPlate() = default;
  /**
   * Fits the interpolant. Throws pvg::InputError when there are fewer than D + 1 points,
   * more than MaximumThinPlateConstraints, non-finite values, or the points are degenerate
   * (all on a line in 2D, a plane in 3D): the linear term is then not determined.
   */
  ThinPlate(const std::vector<Point>& centres, const std::vector<double>& values);

  double Evaluate(const Point& x) const;
  std::size_t NumberOfCentres() const { return this->Centres.size(); }
  /// The largest |f(c_i) - v_i| over the constraints, measured after the solve.
  double ConstraintResidual() const { return this->Residual; }

  /// The kernel: r^2 log r (D = 2) or r^3 (D = 3).
  static double Kernel(double r);

private:
  std::vector<Point> Centres; // normalised
  std::vector<double> Weights;
  std::array<double, D + 1> Linear{};
  Point Centre{};
  double InverseScale = 1.0;
  double Residual = 0.0;
};

using ThinPlate2 = ThinPlate<2>;
using ThinPlate3 = ThinPlate<3>;

/**
 * Indices of at most `count` points spread evenly: farthest-point sampling from point 0 (each
 * next point the one farthest from those chosen, ties to the lower index), so deterministic.
 * All indices, in order, when there are no more than `count` points.
 */
PVGILLUSTRATION_EXPORT std::vector<std::size_t> FarthestPointSubset(const std::vector<Vec3>& points,
                                                                    std::size_t count);
}

#endif
