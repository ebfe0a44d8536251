// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgPatchDistortion.h
 * @brief Point-by-point distortion of a patch into a distortion field (dissertation, appendix
 *        A.2.2, DistortPatch).
 *
 * The patch is a size x size block of exemplar pixels; its neighbour graph is the alpha shape
 * of the undistorted pixel centres (alpha 1: a unit grid's triangles have circumradius 0.71).
 * The seed (the point nearest the patch centre) goes to the placement centre with the field's
 * distortion there. Then, in priority-queue order of distance from the seed in the undistorted
 * patch, each point is
 * - predicted from its visited neighbours q: the mean of pos(q) + s_q R(theta_q) (p0 - q0),
 *   (s_q, theta_q) the distortion applied at q, p0 and q0 undistorted positions;
 * - moved by `Iterations` steepest-descent steps on E(x) = ((s(x) - S(x)) / S(x))^2 +
 *   gamma (theta(x) - Theta(x))^2, where s(x) is the mean ratio of the lengths of its edges to
 *   visited neighbours (distorted over undistorted), theta(x) the mean turn of those edges, and
 *   S, Theta the field at x. The scaling error is relative (the appendix's squared difference
 *   divided by S^2) so that gamma does not depend on the scale: gamma = 1 weighs a 10 % scale
 *   error like a 0.1 rad (5.7 degree) turn. The gradient is estimated by differences of
 *   S/100; each step is a quarter of the Polyak step E / |grad E|^2 (E's minimum is 0 where
 *   the field can be met), at most S/10 long, halved until E decreases (at most 4 halvings);
 * - given the field's distortion at its final position, from which its neighbours are predicted.
 *
 * Two choices differ from a literal reading of the appendix, both measured on a patch of 24 x 24
 * in a field whose scale runs 1 to 1.8 and angle -0.2 to 0.4 rad over 40 px (the share of
 * points within 10 % and 10 degrees, PatchDistortion.FollowsAVaryingField): the applied
 * distortion is the field's, not the estimate from the point's 1 to 3 edges (with the estimate
 * 0.78 after 1 step, falling to 0.59 after 6: each point's noise is passed on); and steps are
 * damped to a quarter (full steps: 0.95 after 1 step, 0.61 after 6; a quarter: 0.94 after 4,
 * 0.93 after 6, so the appendix's 3 to 6 steps are safe).
 */
#ifndef pvgPatchDistortion_h
#define pvgPatchDistortion_h

#include "PVGDistortedSynthesisModule.h"
#include "pvgAlphaShape.h"
#include "pvgDistortionField.h"

#include <cstddef>
#include <vector>

namespace pvg
{
/// The undistorted patch: points (pixel centres relative to the patch centre) and neighbours.
struct PVGDISTORTEDSYNTHESIS_EXPORT PatchGeometry
{
  int Size = 0;
  std::vector<double> Local; ///< x, y per point, row by row (point j * Size + i is pixel (i, j))
  NeighbourGraph Graph;
  std::size_t Seed = 0;
  /// The size x size patch (throws pvg::InputError for a size under 2 or above 512).
  explicit PatchGeometry(int size);
};

struct PVGDISTORTEDSYNTHESIS_EXPORT PatchDistortionOptions
{
  double Gamma = 1.0;  ///< weight of the rotation error (radians^-2 against relative scale)
  int Iterations = 4;  ///< steepest-descent steps per point (the appendix: 3 to 6)
};

struct PVGDISTORTEDSYNTHESIS_EXPORT DistortedPatch
{
  std::vector<double> Positions; ///< x, y per patch point in the output
  std::vector<double> Scale;     ///< the distortion applied at each point
  std::vector<double> Angle;
  double MeanEnergy = 0.0;       ///< mean E at the points' final positions (seed excluded)
};

/// Distorts `patch` into `field` with its seed at (centreX, centreY).
PVGDISTORTEDSYNTHESIS_EXPORT DistortedPatch DistortPatch(const PatchGeometry& patch,
                                                        const DistortionField& field,
                                                        double centreX, double centreY,
                                                        const PatchDistortionOptions& options);
}

#endif
