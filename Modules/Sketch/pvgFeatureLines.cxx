// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgFeatureLines.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace pvg
{
namespace
{
Point3 Sub(const Point3& a, const Point3& b)
{
  return { { a[0] - b[0], a[1] - b[1], a[2] - b[2] } };
}
Point3 Cross(const Point3& a, const Point3& b)
{
  return { { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] } };
}
double Dot(const Point3& a, const Point3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/// Normals of ABC and BAD; false when either triangle is degenerate.
bool CreaseAngleCosine(const std::vector<Point3>& p, const MeshEdge& e, double& cosine)
{
  const Point3& a = p[e.A];
  const Point3& b = p[e.B];
  const Point3 n1 = Cross(Sub(b, a), Sub(p[e.C], a));
  const Point3 n2 = Cross(Sub(a, b), Sub(p[e.D], b));
  const double l = std::sqrt(Dot(n1, n1) * Dot(n2, n2));
  if (l <= 0.0)
  {
    return false;
  }
  cosine = Dot(n1, n2) / l;
  return true;
}
}

std::vector<MeshEdge> BuildMeshEdges(const std::vector<std::array<std::int64_t, 3>>& triangles)
{
  std::vector<MeshEdge> edges;
  edges.reserve(triangles.size() * 3 / 2 + 8);
  std::unordered_map<std::uint64_t, std::size_t> index;
  index.reserve(triangles.size() * 2);
  for (const auto& t : triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      std::int64_t a = t[k], b = t[(k + 1) % 3];
      const std::int64_t c = t[(k + 2) % 3];
      if (a == b || a == c || b == c)
      {
        continue; // degenerate triangle
      }
      if (a > b)
      {
        std::swap(a, b);
      }
      const std::uint64_t key = (std::uint64_t(a) << 32) ^ std::uint64_t(b);
      auto found = index.find(key);
      if (found == index.end() || edges[found->second].A != a || edges[found->second].B != b)
      {
        index.emplace(key, edges.size());
        MeshEdge e;
        e.A = a;
        e.B = b;
        e.C = c;
        edges.push_back(e);
      }
      else
      {
        MeshEdge& e = edges[found->second];
        if (e.D < 0)
        {
          e.D = c;
        }
        else
        {
          e.NonManifold = true;
        }
      }
    }
  }
  return edges;
}

std::vector<unsigned char> CreaseEdges(const std::vector<Point3>& points,
                                       const std::vector<MeshEdge>& edges,
                                       double featureAngleDegrees)
{
  const double limit = std::cos(featureAngleDegrees * 3.14159265358979323846 / 180.0);
  std::vector<unsigned char> flags(edges.size(), 0);
  for (std::size_t i = 0; i < edges.size(); ++i)
  {
    const MeshEdge& e = edges[i];
    double cosine = 1.0;
    if (e.D >= 0 && !e.NonManifold && CreaseAngleCosine(points, e, cosine) && cosine < limit)
    {
      flags[i] = FeatureCrease;
    }
  }
  return flags;
}

std::vector<unsigned char> ClassifyEdges(const std::vector<Point3>& points,
                                         const std::vector<MeshEdge>& edges,
                                         const FeatureView& view, double featureAngleDegrees)
{
  std::vector<unsigned char> flags = CreaseEdges(points, edges, featureAngleDegrees);
  for (std::size_t i = 0; i < edges.size(); ++i)
  {
    const MeshEdge& e = edges[i];
    if (e.D < 0 || e.NonManifold)
    {
      flags[i] |= FeatureBoundary;
      continue;
    }
    const Point3& a = points[e.A];
    const Point3& b = points[e.B];
    // The plane through the eye and AB (or through AB along the projection direction).
    const Point3 n =
      view.Parallel ? Cross(Sub(b, a), view.Direction) : Cross(Sub(a, view.Eye), Sub(b, view.Eye));
    const double sc = Dot(n, Sub(points[e.C], a));
    const double sd = Dot(n, Sub(points[e.D], a));
    if (sc * sd > 0.0)
    {
      flags[i] |= FeatureSilhouette;
    }
  }
  return flags;
}

std::vector<std::vector<std::int64_t>> ChainEdges(const std::vector<MeshEdge>& edges,
                                                  const std::vector<bool>& selected)
{
  // Adjacency of the selected edges by point.
  std::unordered_map<std::int64_t, std::vector<std::size_t>> around;
  for (std::size_t i = 0; i < edges.size(); ++i)
  {
    if (selected[i])
    {
      around[edges[i].A].push_back(i);
      around[edges[i].B].push_back(i);
    }
  }
  std::vector<bool> used(edges.size(), false);
  std::vector<std::vector<std::int64_t>> chains;
  auto walk = [&](std::size_t first, std::int64_t start) {
    std::vector<std::int64_t> chain{ start };
    std::size_t edge = first;
    std::int64_t at = start;
    while (true)
    {
      used[edge] = true;
      at = edges[edge].A == at ? edges[edge].B : edges[edge].A;
      chain.push_back(at);
      const auto& next = around[at];
      if (next.size() != 2)
      {
        break; // an end or a junction
      }
      const std::size_t other = next[0] == edge ? next[1] : next[0];
      if (used[other])
      {
        break; // closed the loop
      }
      edge = other;
    }
    chains.push_back(std::move(chain));
  };
  // Open chains first, from points that are not interior (ends and junctions).
  for (const auto& [point, incident] : around)
  {
    if (incident.size() == 2)
    {
      continue;
    }
    for (std::size_t e : incident)
    {
      if (!used[e])
      {
        walk(e, point);
      }
    }
  }
  // What is left are closed loops.
  for (std::size_t i = 0; i < edges.size(); ++i)
  {
    if (selected[i] && !used[i])
    {
      walk(i, edges[i].A);
    }
  }
  return chains;
}

std::vector<std::vector<Point3>> SplitIntoDashes(const std::vector<Point3>& world,
                                                 const std::vector<Point2>& display, double dash,
                                                 double gap, double phase)
{
  std::vector<std::vector<Point3>> dashes;
  const std::size_t n = std::min(world.size(), display.size());
  if (n < 2)
  {
    return dashes;
  }
  dash = std::max(dash, 1e-6);
  gap = std::max(gap, 0.0);
  const double period = dash + gap;
  double s = std::fmod(std::max(phase, 0.0), period); // position in the pattern
  bool on = s < dash;
  std::vector<Point3> current;
  if (on)
  {
    current.push_back(world[0]);
  }
  for (std::size_t i = 0; i + 1 < n; ++i)
  {
    const double dx = display[i + 1][0] - display[i][0];
    const double dy = display[i + 1][1] - display[i][1];
    const double length = std::sqrt(dx * dx + dy * dy);
    double t = 0.0; // arc length consumed along this segment
    while (true)
    {
      const double toSwitch = on ? dash - s : period - s;
      if (t + toSwitch >= length)
      {
        s += length - t;
        break;
      }
      t += toSwitch;
      const double u = length > 0.0 ? t / length : 1.0;
      const Point3 q{ { world[i][0] + u * (world[i + 1][0] - world[i][0]),
                        world[i][1] + u * (world[i + 1][1] - world[i][1]),
                        world[i][2] + u * (world[i + 1][2] - world[i][2]) } };
      if (on)
      {
        current.push_back(q);
        dashes.push_back(std::move(current));
        current.clear();
        s = dash;
      }
      else
      {
        current.push_back(q);
        s = 0.0;
      }
      on = !on;
    }
    if (on)
    {
      current.push_back(world[i + 1]);
    }
  }
  if (on && current.size() >= 2)
  {
    dashes.push_back(std::move(current));
  }
  if (dashes.empty())
  {
    // Shorter than a dash but starting in a gap: draw it whole so that nothing vanishes.
    dashes.emplace_back(world.begin(), world.begin() + std::ptrdiff_t(n));
  }
  return dashes;
}
}
