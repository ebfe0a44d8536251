// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgThinPlate.h"

#include "pvgError.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace pvg
{
template<>
double ThinPlate<2>::Kernel(double r)
{
  return r > 0.0 ? r * r * std::log(r) : 0.0;
}

template<>
double ThinPlate<3>::Kernel(double r)
{
  return r * r * r;
}

namespace
{
template<int D>
double Distance(const std::array<double, D>& a, const std::array<double, D>& b)
{
  double s = 0.0;
  for (int k = 0; k < D; ++k)
  {
    s += (a[k] - b[k]) * (a[k] - b[k]);
  }
  return std::sqrt(s);
}
}

template<int D>
ThinPlate<D>::ThinPlate(const std::vector<Point>& centres, const std::vector<double>& values)
{
  if (centres.size() != values.size())
  {
    throw InputError("thin-plate interpolation: as many values as points are needed");
  }
  if (centres.size() > MaximumThinPlateConstraints)
  {
    throw InputError("thin-plate interpolation: " + std::to_string(centres.size()) +
                     " constraints, at most " + std::to_string(MaximumThinPlateConstraints) +
                     " (subsample them)");
  }
  Point lo, hi;
  lo.fill(std::numeric_limits<double>::infinity());
  hi.fill(-std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < centres.size(); ++i)
  {
    if (!std::isfinite(values[i]))
    {
      throw InputError("thin-plate interpolation: a constraint value is not finite");
    }
    for (int k = 0; k < D; ++k)
    {
      if (!std::isfinite(centres[i][k]))
      {
        throw InputError("thin-plate interpolation: a constraint point is not finite");
      }
      lo[k] = std::min(lo[k], centres[i][k]);
      hi[k] = std::max(hi[k], centres[i][k]);
    }
  }
  double extent = 0.0;
  for (int k = 0; k < D; ++k)
  {
    this->Centre[k] = centres.empty() ? 0.0 : 0.5 * (lo[k] + hi[k]);
    extent = std::max(extent, centres.empty() ? 0.0 : hi[k] - lo[k]);
  }
  this->InverseScale = extent > 0.0 ? 1.0 / extent : 1.0;
  // Normalise and merge coincident points (a singular system otherwise).
  std::vector<double> kept;
  for (std::size_t i = 0; i < centres.size(); ++i)
  {
    Point p;
    for (int k = 0; k < D; ++k)
    {
      p[k] = (centres[i][k] - this->Centre[k]) * this->InverseScale;
    }
    bool duplicate = false;
    for (const Point& q : this->Centres)
    {
      if (Distance<D>(p, q) < 1e-12)
      {
        duplicate = true;
        break;
      }
    }
    if (!duplicate)
    {
      this->Centres.push_back(p);
      kept.push_back(values[i]);
    }
  }
  const int n = static_cast<int>(this->Centres.size());
  if (n < D + 1)
  {
    throw InputError("thin-plate interpolation needs at least " + std::to_string(D + 1) +
                     " distinct points, not " + std::to_string(n));
  }
  // The linear term needs points spanning the space: the smallest eigenvalue of their
  // covariance (in normalised coordinates) must not vanish.
  {
    Eigen::Matrix<double, D, 1> mean = Eigen::Matrix<double, D, 1>::Zero();
    for (const Point& p : this->Centres)
    {
      mean += Eigen::Map<const Eigen::Matrix<double, D, 1>>(p.data());
    }
    mean /= n;
    Eigen::Matrix<double, D, D> covariance = Eigen::Matrix<double, D, D>::Zero();
    for (const Point& p : this->Centres)
    {
      const Eigen::Matrix<double, D, 1> d =
        Eigen::Map<const Eigen::Matrix<double, D, 1>>(p.data()) - mean;
      covariance += d * d.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, D, D>> eigen(covariance / n);
    if (!(eigen.eigenvalues()(0) > 1e-12 * std::max(1e-300, eigen.eigenvalues()(D - 1))))
    {
      throw InputError("thin-plate interpolation: the constraint points are degenerate (all on " +
                       std::string(D == 2 ? "a line" : "a plane") + ")");
    }
  }
  const int size = n + D + 1;
  Eigen::MatrixXd system = Eigen::MatrixXd::Zero(size, size);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(size);
  for (int i = 0; i < n; ++i)
  {
    for (int j = i + 1; j < n; ++j)
    {
      const double a = Kernel(Distance<D>(this->Centres[i], this->Centres[j]));
      system(i, j) = a;
      system(j, i) = a;
    }
    system(i, n) = 1.0;
    system(n, i) = 1.0;
    for (int k = 0; k < D; ++k)
    {
      system(i, n + 1 + k) = this->Centres[i][k];
      system(n + 1 + k, i) = this->Centres[i][k];
    }
    rhs(i) = kept[i];
  }
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(system);
  const Eigen::VectorXd solution = lu.solve(rhs);
  const double error = (system * solution - rhs).lpNorm<Eigen::Infinity>();
  double range = 0.0;
  for (double v : kept)
  {
    range = std::max(range, std::abs(v));
  }
  if (!solution.allFinite() || !(error <= 1e-8 * std::max(1.0, range)))
  {
    throw InputError("thin-plate interpolation: the constraint points are degenerate (all on " +
                     std::string(D == 2 ? "a line" : "a plane") + ")");
  }
  this->Weights.assign(solution.data(), solution.data() + n);
  for (int k = 0; k <= D; ++k)
  {
    this->Linear[k] = solution(n + k);
  }
  // Merged duplicates keep the first value: the residual is over the kept constraints.
  this->Residual = 0.0;
  for (int i = 0; i < n; ++i)
  {
    Point p;
    for (int k = 0; k < D; ++k)
    {
      p[k] = this->Centres[i][k] / this->InverseScale + this->Centre[k];
    }
    this->Residual = std::max(this->Residual, std::abs(this->Evaluate(p) - kept[i]));
  }
}

template<int D>
double ThinPlate<D>::Evaluate(const Point& x) const
{
  Point p;
  for (int k = 0; k < D; ++k)
  {
    p[k] = (x[k] - this->Centre[k]) * this->InverseScale;
  }
  double f = this->Linear[0];
  for (int k = 0; k < D; ++k)
  {
    f += this->Linear[k + 1] * p[k];
  }
  const std::size_t n = this->Centres.size();
  for (std::size_t i = 0; i < n; ++i)
  {
    f += this->Weights[i] * Kernel(Distance<D>(p, this->Centres[i]));
  }
  return f;
}

template class ThinPlate<2>;
template class ThinPlate<3>;

std::vector<std::size_t> FarthestPointSubset(const std::vector<Vec3>& points, std::size_t count)
{
  std::vector<std::size_t> chosen;
  if (points.size() <= count)
  {
    for (std::size_t i = 0; i < points.size(); ++i)
    {
      chosen.push_back(i);
    }
    return chosen;
  }
  if (count == 0)
  {
    return chosen;
  }
  std::vector<double> nearest(points.size(), std::numeric_limits<double>::infinity());
  std::size_t next = 0;
  while (chosen.size() < count)
  {
    chosen.push_back(next);
    const Vec3& c = points[next];
    std::size_t far = 0;
    double farDistance = -1.0;
    for (std::size_t i = 0; i < points.size(); ++i)
    {
      const Vec3 d = Sub(points[i], c);
      nearest[i] = std::min(nearest[i], Dot(d, d));
      if (nearest[i] > farDistance)
      {
        farDistance = nearest[i];
        far = i;
      }
    }
    next = far;
  }
  std::sort(chosen.begin(), chosen.end());
  return chosen;
}
}
