// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgContourTiling.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pvg
{
int TriangleMesh::AddPoint(double x, double y, double z)
{
  this->Points.push_back({ x, y, z });
  return int(this->Points.size()) - 1;
}

void TileSteps(TriangleMesh& mesh, const VertexLoop& lower, const VertexLoop& upper,
               const std::vector<bool>& steps)
{
  const std::size_t m = lower.size(), n = upper.size();
  std::size_t i = 0, j = 0;
  for (bool advanceLower : steps)
  {
    if (advanceLower)
    {
      mesh.Triangles.push_back({ lower[i % m], lower[(i + 1) % m], upper[j % n] });
      ++i;
    }
    else
    {
      mesh.Triangles.push_back({ upper[(j + 1) % n], upper[j % n], lower[i % m] });
      ++j;
    }
  }
}

namespace
{
double TriangleArea(const std::array<double, 3>& a, const std::array<double, 3>& b,
                    const std::array<double, 3>& c)
{
  const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  const double w[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                        u[0] * v[1] - u[1] * v[0] };
  return 0.5 * std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
}

/// Minimum-area path from (0, 0) to (m, n) for the upper loop started at `offset`. Paths of
/// two runs (all of one loop's steps together) would make two fans pinched at one rung, so the
/// path starts with a lower step and must hold at least two runs of upper steps; states: 0 no
/// upper step yet, 1 in the first upper run, 2 a lower step after it, 3 a second upper run.
double BestPath(const TriangleMesh& mesh, const VertexLoop& lower, const VertexLoop& upper,
                std::size_t offset, std::vector<bool>* steps)
{
  const std::size_t m = lower.size(), n = upper.size();
  auto L = [&](std::size_t i) { return mesh.Points[lower[i % m]]; };
  auto U = [&](std::size_t j) { return mesh.Points[upper[(j + offset) % n]]; };
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> cost(4 * (m + 1) * (n + 1), inf);
  std::vector<signed char> from(4 * (m + 1) * (n + 1), -1);
  auto at = [&](std::size_t i, std::size_t j, int s) {
    return (i * (n + 1) + j) * 4 + std::size_t(s);
  };
  cost[at(0, 0, 0)] = 0.0;
  for (std::size_t i = 0; i <= m; ++i)
  {
    for (std::size_t j = 0; j <= n; ++j)
    {
      // The two triangles leaving (i, j), computed once for the four states (only where a
      // state is reachable); this is where the ranking spends most of its time.
      double lowerArea = -1.0, upperArea = -1.0;
      for (int s = 0; s < 4; ++s)
      {
        const double c0 = cost[at(i, j, s)];
        if (c0 == inf)
        {
          continue;
        }
        if (lowerArea < 0.0)
        {
          lowerArea = i < m ? TriangleArea(L(i), L(i + 1), U(j)) : 0.0;
          upperArea = j < n ? TriangleArea(L(i), U(j), U(j + 1)) : 0.0;
        }
        if (i < m)
        {
          const int t = s == 1 ? 2 : s;
          const double c = c0 + lowerArea;
          if (c < cost[at(i + 1, j, t)])
          {
            cost[at(i + 1, j, t)] = c;
            from[at(i + 1, j, t)] = static_cast<signed char>(s);
          }
        }
        if (j < n && !(i == 0 && j == 0))
        {
          const int t = s == 0 ? 1 : s == 2 ? 3 : s;
          const double c = c0 + upperArea;
          if (c < cost[at(i, j + 1, t)])
          {
            cost[at(i, j + 1, t)] = c;
            from[at(i, j + 1, t)] = static_cast<signed char>(4 + s);
          }
        }
      }
    }
  }
  if (steps && cost[at(m, n, 3)] < inf)
  {
    steps->clear();
    std::size_t i = m, j = n;
    int s = 3;
    while (i > 0 || j > 0)
    {
      const int f = from[at(i, j, s)];
      const bool lowerStep = f < 4;
      steps->push_back(lowerStep);
      s = f % 4;
      if (lowerStep)
      {
        --i;
      }
      else
      {
        --j;
      }
    }
    std::reverse(steps->begin(), steps->end());
  }
  return cost[at(m, n, 3)];
}
}

void TileMinimumArea(TriangleMesh& mesh, const VertexLoop& lower, const VertexLoop& upper,
                     double maxWork)
{
  const std::size_t m = lower.size(), n = upper.size();
  std::vector<std::size_t> starts;
  if (double(m) * double(n) * double(n) <= maxWork)
  {
    for (std::size_t j = 0; j < n; ++j)
    {
      starts.push_back(j);
    }
  }
  else
  {
    // The starts nearest lower[0] in the plane.
    std::vector<std::pair<double, std::size_t>> nearest;
    const auto& p = mesh.Points[lower[0]];
    for (std::size_t j = 0; j < n; ++j)
    {
      const auto& q = mesh.Points[upper[j]];
      nearest.push_back({ std::hypot(p[0] - q[0], p[1] - q[1]), j });
    }
    std::sort(nearest.begin(), nearest.end());
    for (std::size_t k = 0; k < std::min<std::size_t>(8, n); ++k)
    {
      starts.push_back(nearest[k].second);
    }
  }
  double best = std::numeric_limits<double>::infinity();
  std::size_t bestStart = 0;
  for (std::size_t start : starts)
  {
    const double c = BestPath(mesh, lower, upper, start, nullptr);
    if (c < best)
    {
      best = c;
      bestStart = start;
    }
  }
  std::vector<bool> steps;
  if (best == std::numeric_limits<double>::infinity())
  {
    // No admissible start among those tried: steps in proportion to the loop lengths.
    bestStart = starts.empty() ? 0 : starts.front();
    for (std::size_t i = 0, j = 0; i < m || j < n;)
    {
      const bool lowerStep =
        j == n || (i < m && double(i + 1) / double(m) <= double(j + 1) / double(n));
      steps.push_back(lowerStep);
      (lowerStep ? i : j) += 1;
    }
  }
  else
  {
    BestPath(mesh, lower, upper, bestStart, &steps);
  }
  VertexLoop rotated(upper.begin() + long(bestStart), upper.end());
  rotated.insert(rotated.end(), upper.begin(), upper.begin() + long(bestStart));
  TileSteps(mesh, lower, rotated, steps);
}

void TileAligned(TriangleMesh& mesh, const VertexLoop& lower, const VertexLoop& upper)
{
  std::vector<bool> steps;
  for (std::size_t i = 0; i < lower.size(); ++i)
  {
    steps.push_back(true);
    steps.push_back(false);
  }
  TileSteps(mesh, lower, upper, steps);
}

void TileInserted(TriangleMesh& mesh, const VertexLoop& lower, const VertexLoop& upper, int after,
                  bool copyIsUpper)
{
  std::vector<bool> steps;
  const int n = int(copyIsUpper ? lower.size() : upper.size());
  for (int i = 0; i < n; ++i)
  {
    steps.push_back(copyIsUpper);
    steps.push_back(!copyIsUpper);
    if (i == after)
    {
      steps.push_back(!copyIsUpper);
    }
  }
  TileSteps(mesh, lower, upper, steps);
}

void TileCone(TriangleMesh& mesh, const VertexLoop& loop, int apex, bool apexAbove)
{
  const std::size_t n = loop.size();
  for (std::size_t i = 0; i < n; ++i)
  {
    if (apexAbove)
    {
      mesh.Triangles.push_back({ loop[i], loop[(i + 1) % n], apex });
    }
    else
    {
      mesh.Triangles.push_back({ loop[(i + 1) % n], loop[i], apex });
    }
  }
}

namespace
{
double Cross(const std::array<double, 3>& o, const std::array<double, 3>& a,
             const std::array<double, 3>& b)
{
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

double LoopArea(const TriangleMesh& mesh, const VertexLoop& loop)
{
  double area = 0.0;
  for (std::size_t i = 0; i < loop.size(); ++i)
  {
    const auto& p = mesh.Points[loop[i]];
    const auto& q = mesh.Points[loop[(i + 1) % loop.size()]];
    area += p[0] * q[1] - q[0] * p[1];
  }
  return 0.5 * area;
}

double SegmentDistance(const std::array<double, 3>& p, const std::array<double, 3>& a,
                       const std::array<double, 3>& b)
{
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double length2 = dx * dx + dy * dy;
  double t = length2 > 0.0 ? ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / length2 : 0.0;
  t = std::max(0.0, std::min(1.0, t));
  return std::hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy);
}

/// Ear clipping (triangles in the loop's orientation); false when no ear is found.
bool EarClip(const TriangleMesh& mesh, const VertexLoop& loop, double sign,
             std::vector<std::array<int, 3>>& out)
{
  std::vector<int> remaining(loop.begin(), loop.end());
  auto P = [&](int v) -> const std::array<double, 3>& { return mesh.Points[v]; };
  std::size_t i = 0, failures = 0;
  while (remaining.size() > 3)
  {
    const std::size_t n = remaining.size();
    const int a = remaining[(i + n - 1) % n], b = remaining[i % n], c = remaining[(i + 1) % n];
    bool ear = sign * Cross(P(a), P(b), P(c)) > 0.0;
    for (std::size_t k = 0; ear && k < n; ++k)
    {
      const int v = remaining[k];
      if (v == a || v == b || v == c)
      {
        continue;
      }
      // Only reflex vertices can lie in an ear; test containment (boundary included).
      const int pv = remaining[(k + n - 1) % n], nv = remaining[(k + 1) % n];
      if (sign * Cross(P(pv), P(v), P(nv)) > 0.0)
      {
        continue;
      }
      const double d1 = sign * Cross(P(a), P(b), P(v)), d2 = sign * Cross(P(b), P(c), P(v)),
                   d3 = sign * Cross(P(c), P(a), P(v));
      ear = !(d1 >= 0.0 && d2 >= 0.0 && d3 >= 0.0);
    }
    if (ear)
    {
      out.push_back({ a, b, c });
      remaining.erase(remaining.begin() + long(i % n));
      failures = 0;
      i = i % remaining.size();
    }
    else
    {
      i = (i + 1) % n;
      if (++failures > n)
      {
        return false;
      }
    }
  }
  out.push_back({ remaining[0], remaining[1], remaining[2] });
  return true;
}
}

bool TileCap(TriangleMesh& mesh, const VertexLoop& loop, const std::array<double, 3>& apex,
             bool apexAbove)
{
  const std::size_t n = loop.size();
  const double sign = LoopArea(mesh, loop) >= 0.0 ? 1.0 : -1.0;
  bool star = true;
  for (std::size_t i = 0; i < n && star; ++i)
  {
    star = sign * Cross(apex, mesh.Points[loop[i]], mesh.Points[loop[(i + 1) % n]]) > 0.0;
  }
  std::vector<std::array<int, 3>> triangles;
  if (star || !EarClip(mesh, loop, sign, triangles))
  {
    TileCone(mesh, loop, mesh.AddPoint(apex[0], apex[1], apex[2]), apexAbove);
    return true;
  }
  const double z0 = mesh.Points[loop[0]][2];
  // Centroids and their distances from the outline; heights grow with the distance.
  std::vector<std::array<double, 3>> centres;
  std::vector<double> distance;
  double most = 0.0;
  for (const auto& t : triangles)
  {
    std::array<double, 3> g = { 0.0, 0.0, z0 };
    for (int v : t)
    {
      g[0] += mesh.Points[v][0] / 3.0;
      g[1] += mesh.Points[v][1] / 3.0;
    }
    double d = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n; ++i)
    {
      d = std::min(d, SegmentDistance(g, mesh.Points[loop[i]], mesh.Points[loop[(i + 1) % n]]));
    }
    centres.push_back(g);
    distance.push_back(d);
    most = std::max(most, d);
  }
  for (std::size_t k = 0; k < triangles.size(); ++k)
  {
    const double h = most > 0.0 ? std::sqrt(distance[k] / most) : 1.0;
    const int g = mesh.AddPoint(centres[k][0], centres[k][1], z0 + h * (apex[2] - z0));
    const auto& t = triangles[k];
    for (int e = 0; e < 3; ++e)
    {
      const int a = t[e], b = t[(e + 1) % 3];
      if (apexAbove)
      {
        mesh.Triangles.push_back({ a, b, g });
      }
      else
      {
        mesh.Triangles.push_back({ b, a, g });
      }
    }
  }
  return false;
}
}
