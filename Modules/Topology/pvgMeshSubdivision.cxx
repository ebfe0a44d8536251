// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgMeshSubdivision.h"

#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <unordered_set>

namespace pvg
{
namespace
{
const double Pi = 3.141592653589793;

std::uint64_t EdgeKey(int a, int b)
{
  const std::uint32_t lo = std::uint32_t(a < b ? a : b), hi = std::uint32_t(a < b ? b : a);
  return (std::uint64_t(hi) << 32) | lo;
}

struct EdgeInfo
{
  int A = -1, B = -1;
  int Opposite[2] = { -1, -1 };
  int Faces = 0;
  int NewVertex = -1;
  bool Kept = false;
};

using Point = std::array<double, 3>;

/// The edges of a mesh with their opposite vertices, and each vertex's neighbours.
struct Topology
{
  std::unordered_map<std::uint64_t, EdgeInfo> Edges;
  std::vector<std::vector<int>> Neighbours;

  Topology(const TriangleMesh& mesh, const MeshEdges& kept)
  {
    this->Edges.reserve(mesh.Triangles.size() * 2);
    this->Neighbours.resize(mesh.Points.size());
    for (const auto& t : mesh.Triangles)
    {
      for (int k = 0; k < 3; ++k)
      {
        const int a = t[k], b = t[(k + 1) % 3], c = t[(k + 2) % 3];
        EdgeInfo& e = this->Edges[EdgeKey(a, b)];
        if (e.Faces == 0)
        {
          e.A = a;
          e.B = b;
          this->Neighbours[a].push_back(b);
          this->Neighbours[b].push_back(a);
        }
        if (e.Faces < 2)
        {
          e.Opposite[e.Faces] = c;
        }
        ++e.Faces;
      }
    }
    for (const auto& k : kept)
    {
      auto it = this->Edges.find(EdgeKey(k[0], k[1]));
      if (it != this->Edges.end())
      {
        it->second.Kept = true;
      }
    }
  }

  /// The vertex across edge (a, b) from c, or -1.
  int Across(int a, int b, int c) const
  {
    auto it = this->Edges.find(EdgeKey(a, b));
    if (it == this->Edges.end() || it->second.Faces != 2)
    {
      return -1;
    }
    return it->second.Opposite[0] == c ? it->second.Opposite[1] : it->second.Opposite[0];
  }
};

/// Splits every triangle into four with the edges' new vertices; kept edges pass to halves.
TriangleMesh Split(const TriangleMesh& mesh, Topology& topology, std::vector<Point> points,
                   const MeshEdges& kept, MeshEdges& keptOut)
{
  TriangleMesh out;
  out.Points = std::move(points);
  out.Triangles.reserve(mesh.Triangles.size() * 4);
  for (const auto& t : mesh.Triangles)
  {
    const int ab = topology.Edges[EdgeKey(t[0], t[1])].NewVertex;
    const int bc = topology.Edges[EdgeKey(t[1], t[2])].NewVertex;
    const int ca = topology.Edges[EdgeKey(t[2], t[0])].NewVertex;
    out.Triangles.push_back({ t[0], ab, ca });
    out.Triangles.push_back({ ab, t[1], bc });
    out.Triangles.push_back({ ca, bc, t[2] });
    out.Triangles.push_back({ ab, bc, ca });
  }
  keptOut.clear();
  for (const auto& k : kept)
  {
    auto it = topology.Edges.find(EdgeKey(k[0], k[1]));
    if (it != topology.Edges.end())
    {
      keptOut.push_back({ k[0], it->second.NewVertex });
      keptOut.push_back({ it->second.NewVertex, k[1] });
    }
  }
  return out;
}

Point Midpoint(const Point& a, const Point& b)
{
  return { 0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2]) };
}

TriangleMesh LoopOnce(const TriangleMesh& mesh, const MeshEdges& creases, MeshEdges& creasesOut)
{
  Topology topology(mesh, creases);
  const std::size_t nv = mesh.Points.size();
  std::vector<Point> points(nv);
  for (std::size_t v = 0; v < nv; ++v)
  {
    const Point& p = mesh.Points[v];
    const std::vector<int>& ring = topology.Neighbours[v];
    std::vector<int> sharp; // neighbours over crease or boundary edges
    for (int u : ring)
    {
      const EdgeInfo& e = topology.Edges[EdgeKey(int(v), u)];
      if (e.Kept || e.Faces != 2)
      {
        sharp.push_back(u);
      }
    }
    const int n = int(ring.size());
    if (n == 0 || sharp.size() > 2 || sharp.size() == 1)
    {
      points[v] = p; // a corner stays
    }
    else if (sharp.size() == 2)
    {
      const Point& a = mesh.Points[sharp[0]];
      const Point& b = mesh.Points[sharp[1]];
      for (int k = 0; k < 3; ++k)
      {
        points[v][k] = 0.75 * p[k] + 0.125 * (a[k] + b[k]);
      }
    }
    else
    {
      const double c = 0.375 + 0.25 * std::cos(2.0 * Pi / double(n));
      const double beta = (0.625 - c * c) / double(n);
      Point sum = { 0.0, 0.0, 0.0 };
      for (int u : ring)
      {
        for (int k = 0; k < 3; ++k)
        {
          sum[k] += mesh.Points[u][k];
        }
      }
      for (int k = 0; k < 3; ++k)
      {
        points[v][k] = (1.0 - double(n) * beta) * p[k] + beta * sum[k];
      }
    }
  }
  for (auto& entry : topology.Edges)
  {
    EdgeInfo& e = entry.second;
    const Point& a = mesh.Points[e.A];
    const Point& b = mesh.Points[e.B];
    Point q = Midpoint(a, b);
    if (e.Faces == 2 && !e.Kept)
    {
      const Point& c = mesh.Points[e.Opposite[0]];
      const Point& d = mesh.Points[e.Opposite[1]];
      for (int k = 0; k < 3; ++k)
      {
        q[k] = 0.375 * (a[k] + b[k]) + 0.125 * (c[k] + d[k]);
      }
    }
    e.NewVertex = int(points.size());
    points.push_back(q);
  }
  return Split(mesh, topology, std::move(points), creases, creasesOut);
}

/// The ring of v in cyclic order (closed manifold), starting at `first`; empty if not a disk.
std::vector<int> OrderedRing(const TriangleMesh& mesh, const std::vector<std::vector<int>>& faces,
                             int v, int first)
{
  std::unordered_map<int, int> next;
  for (int f : faces[v])
  {
    const auto& t = mesh.Triangles[f];
    for (int k = 0; k < 3; ++k)
    {
      if (t[k] == v)
      {
        next[t[(k + 1) % 3]] = t[(k + 2) % 3];
      }
    }
  }
  std::vector<int> ring;
  int u = first;
  for (std::size_t guard = 0; guard <= next.size(); ++guard)
  {
    ring.push_back(u);
    auto it = next.find(u);
    if (it == next.end())
    {
      return {};
    }
    u = it->second;
    if (u == first)
    {
      return ring.size() == next.size() ? ring : std::vector<int>();
    }
  }
  return {};
}

bool ExtraordinaryPoint(const TriangleMesh& mesh, const std::vector<std::vector<int>>& faces, int v,
                        int other, Point& out)
{
  const std::vector<int> ring = OrderedRing(mesh, faces, v, other);
  const int K = int(ring.size());
  if (K < 3)
  {
    return false;
  }
  std::vector<double> s(std::size_t(K), 0.0);
  if (K == 3)
  {
    s = { 5.0 / 12.0, -1.0 / 12.0, -1.0 / 12.0 };
  }
  else if (K == 4)
  {
    s = { 3.0 / 8.0, 0.0, -1.0 / 8.0, 0.0 };
  }
  else
  {
    for (int j = 0; j < K; ++j)
    {
      s[std::size_t(j)] =
        (0.25 + std::cos(2.0 * Pi * j / K) + 0.5 * std::cos(4.0 * Pi * j / K)) / K;
    }
  }
  const Point& p = mesh.Points[v];
  for (int k = 0; k < 3; ++k)
  {
    out[k] = 0.75 * p[k];
  }
  for (int j = 0; j < K; ++j)
  {
    const Point& r = mesh.Points[ring[std::size_t(j)]];
    for (int k = 0; k < 3; ++k)
    {
      out[k] += s[std::size_t(j)] * r[k];
    }
  }
  return true;
}

TriangleMesh ButterflyOnce(const TriangleMesh& mesh, const MeshEdges& kept, MeshEdges& keptOut)
{
  Topology topology(mesh, kept);
  std::vector<std::vector<int>> faces(mesh.Points.size());
  for (std::size_t f = 0; f < mesh.Triangles.size(); ++f)
  {
    for (int v : mesh.Triangles[f])
    {
      faces[v].push_back(int(f));
    }
  }
  std::vector<Point> points = mesh.Points;
  for (auto& entry : topology.Edges)
  {
    EdgeInfo& e = entry.second;
    const Point& a = mesh.Points[e.A];
    const Point& b = mesh.Points[e.B];
    Point q = Midpoint(a, b);
    if (e.Faces == 2 && !e.Kept)
    {
      const int va = int(topology.Neighbours[e.A].size()),
                vb = int(topology.Neighbours[e.B].size());
      if (va == 6 && vb == 6)
      {
        const int c = e.Opposite[0], d = e.Opposite[1];
        const int wing[4] = { topology.Across(e.A, c, e.B), topology.Across(e.B, c, e.A),
                              topology.Across(e.A, d, e.B), topology.Across(e.B, d, e.A) };
        bool complete = true;
        for (int w : wing)
        {
          complete = complete && w >= 0;
        }
        if (complete)
        {
          for (int k = 0; k < 3; ++k)
          {
            q[k] = 0.5 * (a[k] + b[k]) + 0.125 * (mesh.Points[c][k] + mesh.Points[d][k]);
            for (int w : wing)
            {
              q[k] -= 0.0625 * mesh.Points[w][k];
            }
          }
        }
      }
      else
      {
        Point qa, qb;
        const bool ha = va != 6 && ExtraordinaryPoint(mesh, faces, e.A, e.B, qa);
        const bool hb = vb != 6 && ExtraordinaryPoint(mesh, faces, e.B, e.A, qb);
        if (ha && hb)
        {
          q = Midpoint(qa, qb);
        }
        else if (ha)
        {
          q = qa;
        }
        else if (hb)
        {
          q = qb;
        }
      }
    }
    e.NewVertex = int(points.size());
    points.push_back(q);
  }
  return Split(mesh, topology, std::move(points), kept, keptOut);
}
}

TriangleMesh LoopSubdivide(const TriangleMesh& mesh, int levels, const MeshEdges& creases)
{
  TriangleMesh current = mesh;
  MeshEdges edges = creases, next;
  for (int level = 0; level < levels; ++level)
  {
    current = LoopOnce(current, edges, next);
    edges.swap(next);
  }
  return current;
}

TriangleMesh ButterflySubdivide(const TriangleMesh& mesh, int levels, const MeshEdges& kept)
{
  TriangleMesh current = mesh;
  MeshEdges edges = kept, next;
  for (int level = 0; level < levels; ++level)
  {
    current = ButterflyOnce(current, edges, next);
    edges.swap(next);
  }
  return current;
}
}
