// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgMeshTopology.h"

#include <vtkCellArray.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <utility>

namespace pvg
{
namespace
{
struct UnionFind
{
  std::vector<vtkIdType> Parent;
  explicit UnionFind(std::size_t n)
    : Parent(n)
  {
    std::iota(this->Parent.begin(), this->Parent.end(), vtkIdType(0));
  }
  vtkIdType Find(vtkIdType a)
  {
    while (this->Parent[a] != a)
    {
      a = this->Parent[a] = this->Parent[this->Parent[a]];
    }
    return a;
  }
  void Join(vtkIdType a, vtkIdType b) { this->Parent[this->Find(a)] = this->Find(b); }
};
}

MeshTopology MeasureTopology(vtkPolyData* mesh)
{
  MeshTopology topology;
  if (!mesh || mesh->GetNumberOfPoints() == 0)
  {
    return topology;
  }
  const vtkIdType points = mesh->GetNumberOfPoints();
  std::vector<std::pair<vtkIdType, vtkIdType>> edges;
  std::vector<std::array<vtkIdType, 3>> triangles;
  vtkCellArray* polys = mesh->GetPolys();
  vtkIdType count;
  const vtkIdType* ids;
  for (polys->InitTraversal(); polys->GetNextCell(count, ids);)
  {
    if (count != 3)
    {
      continue;
    }
    triangles.push_back({ ids[0], ids[1], ids[2] });
    for (int e = 0; e < 3; ++e)
    {
      vtkIdType a = ids[e], b = ids[(e + 1) % 3];
      edges.emplace_back(std::min(a, b), std::max(a, b));
    }
  }
  topology.Triangles = triangles.size();
  std::sort(edges.begin(), edges.end());
  std::vector<std::uint8_t> used(std::size_t(points), 0);
  UnionFind components(std::size_t(points) + 0);
  for (const auto& t : triangles)
  {
    used[t[0]] = used[t[1]] = used[t[2]] = 1;
    components.Join(t[0], t[1]);
    components.Join(t[1], t[2]);
  }
  for (std::size_t i = 0; i < edges.size();)
  {
    std::size_t j = i;
    while (j < edges.size() && edges[j] == edges[i])
    {
      ++j;
    }
    ++topology.Edges;
    topology.BoundaryEdges += (j - i) == 1;
    topology.NonManifoldEdges += (j - i) > 2;
    i = j;
  }
  topology.Vertices = std::size_t(std::count(used.begin(), used.end(), 1));
  topology.Euler =
    (long long)topology.Vertices - (long long)topology.Edges + (long long)topology.Triangles;
  topology.Closed =
    topology.Triangles > 0 && topology.BoundaryEdges == 0 && topology.NonManifoldEdges == 0;

  // Per component: V - E + F, counting each edge once (at its first point's root).
  std::vector<long long> euler(std::size_t(points), 0);
  std::vector<std::uint8_t> root(std::size_t(points), 0);
  for (vtkIdType p = 0; p < points; ++p)
  {
    if (used[p])
    {
      const vtkIdType r = components.Find(p);
      root[r] = 1;
      euler[r] += 1;
    }
  }
  for (std::size_t i = 0; i < edges.size(); ++i)
  {
    if (i == 0 || edges[i] != edges[i - 1])
    {
      euler[components.Find(edges[i].first)] -= 1;
    }
  }
  for (const auto& t : triangles)
  {
    euler[components.Find(t[0])] += 1;
  }
  std::vector<std::pair<std::size_t, long long>> sized;
  std::vector<std::size_t> size(std::size_t(points), 0);
  for (const auto& t : triangles)
  {
    size[components.Find(t[0])] += 1;
  }
  for (vtkIdType p = 0; p < points; ++p)
  {
    if (root[p])
    {
      sized.emplace_back(size[p], euler[p]);
    }
  }
  std::sort(sized.begin(), sized.end(),
            [](const auto& a, const auto& b) { return a.first > b.first; });
  for (const auto& s : sized)
  {
    topology.ComponentEuler.push_back(s.second);
  }
  topology.Components = sized.size();
  return topology;
}
}
