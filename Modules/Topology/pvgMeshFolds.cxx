// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgMeshFolds.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

namespace pvg
{
MeshFolds CountFolds(const TriangleMesh& mesh, double angleDegrees,
                     const std::function<bool(int, int)>& skip)
{
  MeshFolds folds;
  // Unit normals; a triangle whose cross product is tiny against its longest edge squared is
  // degenerate (its normal is noise).
  std::vector<std::array<double, 3>> normals(mesh.Triangles.size());
  std::vector<bool> valid(mesh.Triangles.size(), false);
  for (std::size_t t = 0; t < mesh.Triangles.size(); ++t)
  {
    const auto& a = mesh.Points[mesh.Triangles[t][0]];
    const auto& b = mesh.Points[mesh.Triangles[t][1]];
    const auto& c = mesh.Points[mesh.Triangles[t][2]];
    const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    const double n[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                          u[0] * v[1] - u[1] * v[0] };
    const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    double longest = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      const auto& p = mesh.Points[mesh.Triangles[t][k]];
      const auto& q = mesh.Points[mesh.Triangles[t][(k + 1) % 3]];
      longest = std::max(longest, (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                                    (p[2] - q[2]) * (p[2] - q[2]));
    }
    if (!(length > 1e-9 * longest) || longest == 0.0)
    {
      ++folds.Degenerate;
      continue;
    }
    valid[t] = true;
    normals[t] = { n[0] / length, n[1] / length, n[2] / length };
  }
  std::map<std::pair<int, int>, std::vector<std::size_t>> edges;
  for (std::size_t t = 0; t < mesh.Triangles.size(); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int p = mesh.Triangles[t][k], q = mesh.Triangles[t][(k + 1) % 3];
      edges[{ std::min(p, q), std::max(p, q) }].push_back(t);
    }
  }
  const double threshold = std::cos(angleDegrees * 3.141592653589793 / 180.0);
  for (const auto& entry : edges)
  {
    if (entry.second.size() != 2 || !valid[entry.second[0]] || !valid[entry.second[1]] ||
        (skip && skip(entry.first.first, entry.first.second)))
    {
      continue;
    }
    ++folds.Edges;
    const auto& n = normals[entry.second[0]];
    const auto& m = normals[entry.second[1]];
    const double dot = std::max(-1.0, std::min(1.0, n[0] * m[0] + n[1] * m[1] + n[2] * m[2]));
    folds.LargestAngle = std::max(folds.LargestAngle, std::acos(dot) * 180.0 / 3.141592653589793);
    if (dot < threshold)
    {
      ++folds.Folded;
      if (folds.FoldedEdges.size() < 64)
      {
        folds.FoldedEdges.push_back({ entry.first.first, entry.first.second });
      }
    }
  }
  return folds;
}
}
