// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgDistortionMeasure.h"

#include "pvgAlphaShape.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

namespace pvg
{
DistortionAgreement MeasureDistortion(const ISI& isi, double alpha, const DistortionField& field,
                                      int width, int height, double scaleTolerance,
                                      double angleToleranceDegrees)
{
  constexpr double Pi = 3.14159265358979323846;
  DistortionAgreement agreement;
  const AlphaShape shape(isi.Points.data(), isi.Size(), alpha);
  const NeighbourGraph graph(isi.Size(), shape.Edges());
  std::vector<double> scaleErrors, angleErrors;
  double area = 0.0, agreeing = 0.0;
  for (std::size_t i = 0; i < isi.Size(); ++i)
  {
    const double x = isi.Points[2 * i], y = isi.Points[2 * i + 1];
    if (x < 0 || y < 0 || x > width || y > height)
    {
      continue;
    }
    // Normal equations of A e = o: M = sum o e^T, N = sum e e^T, A = M N^-1.
    double m11 = 0, m12 = 0, m21 = 0, m22 = 0, n11 = 0, n12 = 0, n22 = 0;
    for (std::size_t k = graph.Offsets[i]; k < graph.Offsets[i + 1]; ++k)
    {
      const std::size_t j = graph.Targets[k];
      const int du = isi.Source[2 * j] - isi.Source[2 * i];
      const int dv = isi.Source[2 * j + 1] - isi.Source[2 * i + 1];
      if ((du == 0 && dv == 0) || std::abs(du) > 1 || std::abs(dv) > 1)
      {
        continue;
      }
      const double ox = isi.Points[2 * j] - x, oy = isi.Points[2 * j + 1] - y;
      m11 += ox * du;
      m12 += ox * dv;
      m21 += oy * du;
      m22 += oy * dv;
      n11 += du * du;
      n12 += du * dv;
      n22 += dv * dv;
    }
    const double det = n11 * n22 - n12 * n12;
    if (det < 0.5)
    {
      continue;
    }
    const double i11 = n22 / det, i12 = -n12 / det, i22 = n11 / det;
    const double a11 = m11 * i11 + m12 * i12, a12 = m11 * i12 + m12 * i22;
    const double a21 = m21 * i11 + m22 * i12, a22 = m21 * i12 + m22 * i22;
    const double c = 0.5 * (a11 + a22), s = 0.5 * (a21 - a12);
    const double scale = std::hypot(c, s), angle = std::atan2(s, c);
    const double target = field.Scale(x, y);
    double turn = angle - field.Angle(x, y);
    turn -= 2.0 * Pi * std::floor((turn + Pi) / (2.0 * Pi));
    const double scaleError = std::abs(scale / target - 1.0);
    const double angleError = std::abs(turn) * 180.0 / Pi;
    scaleErrors.push_back(scaleError);
    angleErrors.push_back(angleError);
    const double weight = scale * scale;
    area += weight;
    if (scaleError <= scaleTolerance && angleError <= angleToleranceDegrees)
    {
      agreeing += weight;
    }
  }
  agreement.Measured = scaleErrors.size();
  if (agreement.Measured == 0)
  {
    return agreement;
  }
  agreement.Fraction = agreeing / area;
  auto median = [](std::vector<double>& v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  agreement.MedianScaleError = median(scaleErrors);
  agreement.MedianAngleError = median(angleErrors);
  return agreement;
}
}
