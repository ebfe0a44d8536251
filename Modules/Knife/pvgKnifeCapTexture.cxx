// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgKnifeCapTexture.h"

#include "pvgError.h"
#include "pvgMeshCut.h"

#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <unordered_set>

namespace pvg
{
namespace
{
std::uint64_t EdgeKey(int a, int b)
{
  if (a > b)
  {
    std::swap(a, b);
  }
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
    static_cast<std::uint32_t>(b);
}

/// A mixing hash for edge keys (std::hash of an integer is the integer: the keys' high words
/// of consecutive vertices made long bucket chains).
struct EdgeHash
{
  std::size_t operator()(std::uint64_t key) const
  {
    key ^= key >> 33;
    key *= 0xff51afd7ed558ccdULL;
    key ^= key >> 33;
    key *= 0xc4ceb9fe1a85ec53ULL;
    key ^= key >> 33;
    return static_cast<std::size_t>(key);
  }
};

double Length(const Vec3& a, const Vec3& b)
{
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

bool IsCap(const IndexedMesh& mesh, std::size_t t)
{
  return !mesh.Patches.empty() && mesh.Patches[t] == CapPatch;
}

Vec3 Minus(const Vec3& a, const Vec3& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}

Vec3 CrossProduct(const Vec3& a, const Vec3& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}

double DotProduct(const Vec3& a, const Vec3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/// The angle at `apex` of the triangle (apex, p, q).
double AngleAt(const Vec3& apex, const Vec3& p, const Vec3& q)
{
  const Vec3 u = Minus(p, apex), v = Minus(q, apex);
  return std::atan2(std::sqrt(DotProduct(CrossProduct(u, v), CrossProduct(u, v))),
                    DotProduct(u, v));
}

/**
 * Delaunay edge flips between cap triangles that lie in one plane (to 1e-10 of the edge's
 * length: the geometry and the volume do not change): an edge whose two opposite angles sum
 * to more than pi is replaced by the other diagonal of its (convex) quadrilateral, unless that
 * diagonal is an edge already. The exact cut's caps are fans of slivers; bisection alone keeps
 * their small angles, the flips let refinement make well-shaped triangles.
 */
void FlipCapsToDelaunay(IndexedMesh& mesh, int sweeps)
{
  // Every edge between two cap vertices, to refuse a flip onto an existing one (a flip's new
  // edge joins two cap vertices; kept up to date).
  std::vector<int> caps;
  std::vector<char> capVertex(mesh.Points.size(), 0);
  for (std::size_t t = 0; t < mesh.Triangles.size(); ++t)
  {
    if (IsCap(mesh, t))
    {
      caps.push_back(static_cast<int>(t));
      for (int v : mesh.Triangles[t])
      {
        capVertex[v] = 1;
      }
    }
  }
  std::unordered_set<std::uint64_t, EdgeHash> edges;
  for (const auto& tri : mesh.Triangles)
  {
    for (int e = 0; e < 3; ++e)
    {
      if (capVertex[tri[e]] && capVertex[tri[(e + 1) % 3]])
      {
        edges.insert(EdgeKey(tri[e], tri[(e + 1) % 3]));
      }
    }
  }
  for (int sweep = 0; sweep < sweeps; ++sweep)
  {
    std::unordered_map<std::uint64_t, std::array<int, 2>, EdgeHash> faces; // cap edge -> its triangles
    faces.reserve(caps.size() * 2);
    for (int t : caps)
    {
      for (int e = 0; e < 3; ++e)
      {
        auto& entry = faces.try_emplace(EdgeKey(mesh.Triangles[t][e],
                                                mesh.Triangles[t][(e + 1) % 3]),
                                        std::array<int, 2>{ -1, -1 })
                        .first->second;
        entry[entry[0] < 0 ? 0 : 1] = t;
      }
    }
    std::vector<char> touched(mesh.Triangles.size(), 0);
    std::size_t flips = 0;
    for (const auto& [key, pair] : faces)
    {
      const int t1 = pair[0], t2 = pair[1];
      if (t1 < 0 || t2 < 0 || touched[t1] || touched[t2])
      {
        continue;
      }
      const int a = static_cast<int>(key >> 32), b = static_cast<int>(key & 0xffffffffu);
      // t1 = (x, y, c) with (x, y) the edge in t1's order; t2 holds (y, x, d).
      const auto& f1 = mesh.Triangles[t1];
      int e1 = 0;
      while (!((f1[e1] == a && f1[(e1 + 1) % 3] == b) || (f1[e1] == b && f1[(e1 + 1) % 3] == a)))
      {
        ++e1;
      }
      const int x = f1[e1], y = f1[(e1 + 1) % 3], c = f1[(e1 + 2) % 3];
      const auto& f2 = mesh.Triangles[t2];
      int d = -1;
      for (int k = 0; k < 3; ++k)
      {
        if (f2[k] != x && f2[k] != y)
        {
          d = f2[k];
        }
      }
      if (d < 0 || d == c || edges.count(EdgeKey(c, d)) > 0)
      {
        continue;
      }
      const Vec3 &px = mesh.Points[x], &py = mesh.Points[y], &pc = mesh.Points[c],
                 &pd = mesh.Points[d];
      if (AngleAt(pc, px, py) + AngleAt(pd, px, py) <= 3.14159265358979323846 + 1e-12)
      {
        continue; // Delaunay already
      }
      // Coplanar: d on the plane of (x, y, c).
      const Vec3 n = CrossProduct(Minus(py, px), Minus(pc, px));
      const double nn = std::sqrt(DotProduct(n, n));
      const double edge = Length(px, py);
      if (nn == 0.0 || std::abs(DotProduct(n, Minus(pd, px))) / nn > 1e-10 * edge)
      {
        continue;
      }
      // Convex: the new triangles keep the normal's sense.
      const Vec3 n1 = CrossProduct(Minus(pd, px), Minus(pc, px));  // (x, d, c)
      const Vec3 n2 = CrossProduct(Minus(py, pd), Minus(pc, pd));  // (d, y, c)
      if (DotProduct(n1, n) <= 0.0 || DotProduct(n2, n) <= 0.0)
      {
        continue;
      }
      mesh.Triangles[t1] = { x, d, c };
      mesh.Triangles[t2] = { d, y, c };
      edges.erase(key);
      edges.insert(EdgeKey(c, d));
      touched[t1] = touched[t2] = 1;
      ++flips;
    }
    if (flips == 0)
    {
      return;
    }
  }
}
}

int RefineCaps(IndexedMesh& mesh, double edgeLength, std::size_t maximumTriangles,
               std::vector<int>* origin)
{
  if (!(edgeLength > 0.0) || !std::isfinite(edgeLength))
  {
    throw InputError("knife: the caps' sampling length must be positive (got " +
                     std::to_string(edgeLength) + ")");
  }
  if (origin)
  {
    origin->resize(mesh.Triangles.size());
    for (std::size_t t = 0; t < origin->size(); ++t)
    {
      (*origin)[t] = static_cast<int>(t);
    }
  }
  if (mesh.Patches.empty())
  {
    return 0; // no caps
  }
  int passes = 0;
  for (;; ++passes)
  {
    // The cut's fans made Delaunay first; later passes keep it up with one sweep (each sweep
    // is a hash map of the cap's edges: most of the cost).
    FlipCapsToDelaunay(mesh, passes == 0 ? 50 : 1);
    // Mark cap edges longer than the sampling length; a midpoint is shared by the two
    // triangles across it, so the refined mesh stays conforming (closed and manifold).
    std::unordered_map<std::uint64_t, int, EdgeHash> midpoint;
    for (std::size_t t = 0; t < mesh.Triangles.size(); ++t)
    {
      if (!IsCap(mesh, t))
      {
        continue;
      }
      // Longest-edge bisection (Rivara): only the longest edge of a triangle is marked, so a
      // sliver (the exact cut's caps are fans of them) is cut across and the triangles tend to
      // good shapes, about area / length^2 of them; bisecting every long edge would keep each
      // sliver's shape and make (length / sampling)^2 slivers of each.
      const auto& tri = mesh.Triangles[t];
      int longest = -1;
      double longestLength = edgeLength;
      for (int e = 0; e < 3; ++e)
      {
        const double l = Length(mesh.Points[tri[e]], mesh.Points[tri[(e + 1) % 3]]);
        if (l > longestLength)
        {
          longestLength = l;
          longest = e;
        }
      }
      if (longest >= 0)
      {
        midpoint.emplace(EdgeKey(tri[longest], tri[(longest + 1) % 3]), -1);
      }
    }
    // Conforming closure (Rivara): a cap triangle with a marked edge has its longest edge
    // marked too, so that it is first bisected across its longest side (a work list over
    // the cap triangles beside each newly marked edge).
    std::unordered_map<std::uint64_t, std::array<int, 2>, EdgeHash> capFaces;
    std::vector<int> work;
    for (std::size_t t = 0; t < mesh.Triangles.size(); ++t)
    {
      if (!IsCap(mesh, t))
      {
        continue;
      }
      for (int e = 0; e < 3; ++e)
      {
        const std::uint64_t key = EdgeKey(mesh.Triangles[t][e], mesh.Triangles[t][(e + 1) % 3]);
        auto& entry = capFaces.try_emplace(key, std::array<int, 2>{ -1, -1 }).first->second;
        entry[entry[0] < 0 ? 0 : 1] = static_cast<int>(t);
        if (midpoint.count(key))
        {
          work.push_back(static_cast<int>(t));
        }
      }
    }
    while (!work.empty())
    {
      const auto& tri = mesh.Triangles[work.back()];
      work.pop_back();
      int longest = 0;
      double longestLength = -1.0;
      for (int e = 0; e < 3; ++e)
      {
        const double l = Length(mesh.Points[tri[e]], mesh.Points[tri[(e + 1) % 3]]);
        if (l > longestLength)
        {
          longestLength = l;
          longest = e;
        }
      }
      const std::uint64_t key = EdgeKey(tri[longest], tri[(longest + 1) % 3]);
      if (midpoint.emplace(key, -1).second)
      {
        for (int neighbour : capFaces[key])
        {
          if (neighbour >= 0)
          {
            work.push_back(neighbour);
          }
        }
      }
    }
    if (midpoint.empty())
    {
      return passes;
    }
    std::vector<char> endpoint(mesh.Points.size(), 0); // of a marked edge
    for (auto& [key, index] : midpoint)
    {
      const int a = static_cast<int>(key >> 32), b = static_cast<int>(key & 0xffffffffu);
      endpoint[a] = endpoint[b] = 1;
      const Vec3& p = mesh.Points[a];
      const Vec3& q = mesh.Points[b];
      index = static_cast<int>(mesh.Points.size());
      mesh.Points.push_back({ 0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1]), 0.5 * (p[2] + q[2]) });
    }
    std::vector<std::array<int, 3>> triangles;
    std::vector<int> patches, parents;
    triangles.reserve(mesh.Triangles.size() * 2);
    patches.reserve(mesh.Triangles.size() * 2);
    for (std::size_t t = 0; t < mesh.Triangles.size(); ++t)
    {
      const int label = mesh.Patches[t];
      const int parent = origin ? (*origin)[t] : -1;
      const auto& tri = mesh.Triangles[t];
      if (endpoint[tri[0]] + endpoint[tri[1]] + endpoint[tri[2]] < 2)
      {
        // No marked edge (both ends of one would be endpoints): kept as it is, no lookups.
        triangles.push_back(tri);
        patches.push_back(label);
        if (origin)
        {
          parents.push_back(parent);
        }
        continue;
      }
      // Bisect by the longest marked edge, then each half by its own marked edge (the
      // triangle's other marked edges; the halves and the new median are never marked), the
      // winding kept.
      std::vector<std::array<int, 3>> stack{ mesh.Triangles[t] };
      while (!stack.empty())
      {
        const std::array<int, 3> v = stack.back();
        stack.pop_back();
        int split = -1, m = -1;
        double splitLength = -1.0;
        for (int e = 0; e < 3; ++e)
        {
          const auto found = midpoint.find(EdgeKey(v[e], v[(e + 1) % 3]));
          if (found == midpoint.end())
          {
            continue;
          }
          const double l = Length(mesh.Points[v[e]], mesh.Points[v[(e + 1) % 3]]);
          if (l > splitLength)
          {
            splitLength = l;
            split = e;
            m = found->second;
          }
        }
        if (split < 0)
        {
          triangles.push_back(v);
          patches.push_back(label);
          if (origin)
          {
            parents.push_back(parent);
          }
          continue;
        }
        const int a = v[split], b = v[(split + 1) % 3], c = v[(split + 2) % 3];
        stack.push_back({ a, m, c });
        stack.push_back({ m, b, c });
      }
    }
    if (triangles.size() > maximumTriangles)
    {
      throw InputError("knife: texturing the caps at a sampling length of " +
                       std::to_string(edgeLength) + " would make more than " +
                       std::to_string(maximumTriangles) + " triangles (give a longer one)");
    }
    mesh.Triangles.swap(triangles);
    mesh.Patches.swap(patches);
    if (origin)
    {
      origin->swap(parents);
    }
  }
}

std::size_t TextureCaps(IndexedMesh& mesh, const CapColourFunction& colour,
                        const KnifeCapTextureOptions& options,
                        std::vector<std::array<float, 3>>& pointColours,
                        std::vector<std::array<float, 3>>& cellColours)
{
  RefineCaps(mesh, options.EdgeLength, options.MaximumTriangles);
  const std::array<float, 3> surface{ static_cast<float>(options.SurfaceColour[0]),
                                      static_cast<float>(options.SurfaceColour[1]),
                                      static_cast<float>(options.SurfaceColour[2]) };
  std::vector<char> onCap(mesh.Points.size(), 0);
  for (std::size_t t = 0; t < mesh.Triangles.size(); ++t)
  {
    if (IsCap(mesh, t))
    {
      for (int v : mesh.Triangles[t])
      {
        onCap[v] = 1;
      }
    }
  }
  pointColours.assign(mesh.Points.size(), surface);
  std::size_t coloured = 0;
  for (std::size_t p = 0; p < mesh.Points.size(); ++p)
  {
    if (onCap[p])
    {
      const Colour3 c = colour(mesh.Points[p]);
      pointColours[p] = { static_cast<float>(c[0]), static_cast<float>(c[1]),
                          static_cast<float>(c[2]) };
      ++coloured;
    }
  }
  cellColours.assign(mesh.Triangles.size(), surface);
  for (std::size_t t = 0; t < mesh.Triangles.size(); ++t)
  {
    if (IsCap(mesh, t))
    {
      std::array<float, 3> mean{ 0, 0, 0 };
      for (int v : mesh.Triangles[t])
      {
        for (int k = 0; k < 3; ++k)
        {
          mean[k] += pointColours[v][k] / 3.0f;
        }
      }
      cellColours[t] = mean;
    }
  }
  return coloured;
}

std::size_t TextureKnifeCaps(KnifeOutcome& outcome, const CapColourFunction& colour,
                             const KnifeCapTextureOptions& options)
{
  std::size_t coloured = 0;
  for (KnifePiece& piece : outcome.Pieces)
  {
    coloured += TextureCaps(piece.Mesh, colour, options, piece.PointColours, piece.CellColours);
  }
  return coloured;
}
}
