// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgPatchDistortion.h"

#include "pvgError.h"

#include <cmath>
#include <queue>
#include <string>

namespace pvg
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

double Wrap(double a)
{
  return a - 2.0 * Pi * std::floor((a + Pi) / (2.0 * Pi));
}

struct Neighbour
{
  double X, Y;    // distorted position of the visited neighbour
  double LX, LY;  // undistorted edge vector, neighbour to point
  double Length;  // its length
  double Heading; // its angle
};

// The appendix's local estimate at x: scale (mean length ratio) and turn (mean angle
// difference, taken around `reference` so that wrapping does not bias it).
void Estimate(const std::vector<Neighbour>& ns, double x, double y, double reference, double& s,
              double& theta)
{
  double ratio = 0.0, turn = 0.0;
  for (const Neighbour& n : ns)
  {
    const double dx = x - n.X, dy = y - n.Y;
    ratio += std::hypot(dx, dy) / n.Length;
    turn += Wrap(std::atan2(dy, dx) - n.Heading - reference);
  }
  s = ratio / ns.size();
  theta = reference + turn / ns.size();
}

double Energy(const std::vector<Neighbour>& ns, const DistortionField& field, double gamma,
              double x, double y)
{
  const double target = field.Scale(x, y), angle = field.Angle(x, y);
  double s, theta;
  Estimate(ns, x, y, angle, s, theta);
  const double ds = (s - target) / target, da = theta - angle;
  return ds * ds + gamma * da * da;
}
}

PatchGeometry::PatchGeometry(int size)
  : Size(size)
{
  if (size < 2 || size > 512)
  {
    throw InputError("the patch size must be from 2 to 512 pixels (got " + std::to_string(size) +
                     ")");
  }
  const double half = 0.5 * size;
  for (int j = 0; j < size; ++j)
  {
    for (int i = 0; i < size; ++i)
    {
      this->Local.push_back(i + 0.5 - half);
      this->Local.push_back(j + 0.5 - half);
    }
  }
  const AlphaShape shape(this->Local.data(), this->Local.size() / 2, 1.0);
  this->Graph = NeighbourGraph(this->Local.size() / 2, shape.Edges());
  const int c = size / 2;
  this->Seed = static_cast<std::size_t>(c) * size + c;
}

DistortedPatch DistortPatch(const PatchGeometry& patch, const DistortionField& field,
                            double centreX, double centreY, const PatchDistortionOptions& options)
{
  const std::size_t n = patch.Local.size() / 2;
  DistortedPatch out;
  out.Positions.assign(2 * n, 0.0);
  out.Scale.assign(n, 0.0);
  out.Angle.assign(n, 0.0);
  std::vector<unsigned char> visited(n, 0);
  const double* local = patch.Local.data();
  const std::size_t seed = patch.Seed;
  auto distance = [&](std::size_t i) {
    return std::hypot(local[2 * i] - local[2 * seed], local[2 * i + 1] - local[2 * seed + 1]);
  };
  // The seed: the field's distortion at the centre.
  out.Positions[2 * seed] = centreX;
  out.Positions[2 * seed + 1] = centreY;
  out.Scale[seed] = field.Scale(centreX, centreY);
  out.Angle[seed] = field.Angle(centreX, centreY);
  visited[seed] = 1;
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  auto pushNeighbours = [&](std::size_t i) {
    for (std::size_t k = patch.Graph.Offsets[i]; k < patch.Graph.Offsets[i + 1]; ++k)
    {
      const std::size_t j = patch.Graph.Targets[k];
      if (!visited[j])
      {
        queue.emplace(distance(j), j);
      }
    }
  };
  pushNeighbours(seed);
  std::vector<Neighbour> ns;
  double energySum = 0.0;
  std::size_t placed = 0;
  while (!queue.empty())
  {
    const std::size_t p = queue.top().second;
    queue.pop();
    if (visited[p])
    {
      continue;
    }
    // PredictPosition: from the visited neighbours' applied distortions.
    ns.clear();
    double px = 0.0, py = 0.0;
    for (std::size_t k = patch.Graph.Offsets[p]; k < patch.Graph.Offsets[p + 1]; ++k)
    {
      const std::size_t q = patch.Graph.Targets[k];
      if (!visited[q])
      {
        continue;
      }
      const double lx = local[2 * p] - local[2 * q], ly = local[2 * p + 1] - local[2 * q + 1];
      const double c = std::cos(out.Angle[q]) * out.Scale[q];
      const double s = std::sin(out.Angle[q]) * out.Scale[q];
      px += out.Positions[2 * q] + c * lx - s * ly;
      py += out.Positions[2 * q + 1] + s * lx + c * ly;
      ns.push_back({ out.Positions[2 * q], out.Positions[2 * q + 1], lx, ly, std::hypot(lx, ly),
                     std::atan2(ly, lx) });
    }
    px /= ns.size();
    py /= ns.size();
    // LocalOptimization: steepest descent on E.
    double e = Energy(ns, field, options.Gamma, px, py);
    for (int iteration = 0; iteration < options.Iterations && e > 1e-12; ++iteration)
    {
      const double h = 0.01 * field.Scale(px, py);
      const double gx = (Energy(ns, field, options.Gamma, px + h, py) - e) / h;
      const double gy = (Energy(ns, field, options.Gamma, px, py + h) - e) / h;
      const double g2 = gx * gx + gy * gy;
      if (!(g2 > 0.0))
      {
        break;
      }
      // A quarter of the Polyak step, at most a tenth of the local pixel spacing: the
      // optimisation refines the prediction (full steps overfit each point to its few visited
      // neighbours and the errors compound; see the header).
      const double h2 = std::sqrt(g2);
      double step = 0.25 * std::min(e / g2, 0.1 * field.Scale(px, py) / h2);
      bool improved = false;
      for (int halving = 0; halving <= 4; ++halving, step *= 0.5)
      {
        const double nx = px - step * gx, ny = py - step * gy;
        const double ne = Energy(ns, field, options.Gamma, nx, ny);
        if (ne < e)
        {
          px = nx;
          py = ny;
          e = ne;
          improved = true;
          break;
        }
      }
      if (!improved)
      {
        break;
      }
    }
    out.Positions[2 * p] = px;
    out.Positions[2 * p + 1] = py;
    // The distortion applied here, from which its neighbours are predicted: the field's at the
    // final position (the estimate from 1 to 3 edges compounds its noise from point to point;
    // measured in Documentation/distorted-synthesis.md).
    out.Scale[p] = field.Scale(px, py);
    out.Angle[p] = field.Angle(px, py);
    visited[p] = 1;
    energySum += e;
    ++placed;
    pushNeighbours(p);
  }
  out.MeanEnergy = placed ? energySum / placed : 0.0;
  return out;
}
}
