// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgDistortionMeasure.h
 * @brief How well a synthesized ISI follows its distortion field, measured from the source
 *        positions alone (the acceptance measure of distorted synthesis).
 *
 * At each output point, the alpha-shape edges to points whose source pixels are its 8-neighbours
 * in the exemplar (same patch: a seam rarely joins two source neighbours) give pairs (source
 * vector e, output vector o); the least-squares linear map A with A e = o is reduced to its
 * nearest similarity s R(theta) (s = |(a11 + a22, a21 - a12)| / 2). The point agrees with the
 * field when |s / S - 1| <= the scale tolerance and |theta - Theta| <= the angle tolerance.
 * Points weigh by the output area they cover (s^2); points outside the output rectangle or with
 * fewer than 2 independent source edges are left out.
 */
#ifndef pvgDistortionMeasure_h
#define pvgDistortionMeasure_h

#include "PVGDistortedSynthesisModule.h"
#include "pvgDistortionField.h"
#include "pvgISI.h"

#include <cstddef>

namespace pvg
{
struct PVGDISTORTEDSYNTHESIS_EXPORT DistortionAgreement
{
  double Fraction = 0.0;         ///< of the measured area that agrees
  double MedianScaleError = 0.0; ///< median |s / S - 1|
  double MedianAngleError = 0.0; ///< median |theta - Theta|, degrees
  std::size_t Measured = 0;      ///< points measured
};

PVGDISTORTEDSYNTHESIS_EXPORT DistortionAgreement MeasureDistortion(
  const ISI& isi, double alpha, const DistortionField& field, int width, int height,
  double scaleTolerance = 0.10, double angleToleranceDegrees = 10.0);
}

#endif
