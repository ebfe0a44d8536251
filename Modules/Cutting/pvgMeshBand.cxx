// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The band of a solid near a cutting surface (see pvgMeshBand.h).
#include "pvgMeshBand.h"

#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace pvg
{
namespace cgal
{
namespace
{
CGAL::Bbox_3 FaceBox(const Mesh& mesh, Face f)
{
  CGAL::Bbox_3 box;
  for (Vertex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
  {
    box += mesh.point(v).bbox();
  }
  return box;
}
}

/// The band: the solid's triangles whose boxes meet the box of a triangle of the surface. Only
/// they can be split by corefinement; the rest of the solid is carried over as it is.
std::vector<char> BandFaces(const Mesh& solid, const Mesh& surface)
{
  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::size_t>;
  const std::size_t offset = solid.num_faces();
  CGAL::Bbox_3 surfaceBox;
  std::vector<Box> surfaceBoxes;
  for (Face g : surface.faces())
  {
    const CGAL::Bbox_3 box = FaceBox(surface, g);
    surfaceBox += box;
    surfaceBoxes.emplace_back(box, offset + static_cast<std::size_t>(g));
  }
  std::vector<Box> solidBoxes;
  for (Face f : solid.faces())
  {
    const CGAL::Bbox_3 box = FaceBox(solid, f);
    if (CGAL::do_overlap(box, surfaceBox))
    {
      solidBoxes.emplace_back(box, static_cast<std::size_t>(f));
    }
  }
  std::vector<char> band(offset, 0);
  CGAL::box_intersection_d(
    solidBoxes.begin(), solidBoxes.end(), surfaceBoxes.begin(), surfaceBoxes.end(),
    [&](const Box& a, const Box& b) { band[a.info() < offset ? a.info() : b.info()] = 1; });
  return band;
}

namespace
{
using D3 = std::array<double, 3>;

/// The point's double approximation, read from its interval approximation (p.x() of a
/// lazy-exact point makes a lazy number).
D3 Approx(const Point& p)
{
  const auto& a = p.approx();
  return { CGAL::to_double(a.x()), CGAL::to_double(a.y()), CGAL::to_double(a.z()) };
}

/// A triangle in doubles with its plane n.x = d; `Tol` bounds the rounding of the distances.
struct Flat
{
  D3 P[3];
  D3 N;
  double D = 0.0;
  double Tol = 0.0;
};

Flat MakeFlat(const D3& a, const D3& b, const D3& c, double scale)
{
  Flat t{ { a, b, c }, {}, 0.0, 0.0 };
  const D3 u{ b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const D3 v{ c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  t.N = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0] };
  t.D = t.N[0] * a[0] + t.N[1] * a[1] + t.N[2] * a[2];
  const double n = std::abs(t.N[0]) + std::abs(t.N[1]) + std::abs(t.N[2]);
  // Points are within 1 ulp of their exact values and the products round at 1e-16 relative:
  // 1e-9 of the scene's scale is a bound with a margin of millions, and still far below any
  // triangle's size (a pair that close is simply kept in the band).
  t.Tol = 1e-9 * n * scale;
  return t;
}

/// True when every vertex of `t` lies strictly on one side of the plane of `p`.
bool OneSide(const Flat& p, const Flat& t)
{
  int above = 0, below = 0;
  for (const D3& q : t.P)
  {
    const double s = p.N[0] * q[0] + p.N[1] * q[1] + p.N[2] * q[2] - p.D;
    above += s > p.Tol ? 1 : 0;
    below += s < -p.Tol ? 1 : 0;
  }
  return above == 3 || below == 3;
}

Flat FaceFlat(const Mesh& mesh, Face f, const std::vector<D3>& points, double scale)
{
  const Halfedge h = mesh.halfedge(f);
  return MakeFlat(points[mesh.source(h)], points[mesh.target(h)],
                  points[mesh.target(mesh.next(h))], scale);
}

/// Number of band/not-band changes around v (0 or 2: one fan or none; more: several fans).
int FanChanges(const Mesh& mesh, Vertex v, const std::vector<char>& band)
{
  int changes = 0;
  for (Halfedge h : CGAL::halfedges_around_target(v, mesh))
  {
    const Face a = mesh.face(h);
    const Face b = mesh.face(mesh.opposite(mesh.next(h)));
    const bool inA = a != Mesh::null_face() && band[a];
    const bool inB = b != Mesh::null_face() && band[b];
    changes += inA != inB ? 1 : 0;
  }
  return changes;
}
}

std::vector<char> TightBandFaces(const Mesh& solid, const Mesh& surface)
{
  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::size_t>;
  const std::size_t offset = solid.num_faces();
  std::vector<D3> solidPoints(solid.num_vertices()), surfacePoints(surface.num_vertices());
  double scale = 0.0;
  for (Vertex v : solid.vertices())
  {
    solidPoints[v] = Approx(solid.point(v));
    for (double x : solidPoints[v])
    {
      scale = std::max(scale, std::abs(x));
    }
  }
  for (Vertex v : surface.vertices())
  {
    surfacePoints[v] = Approx(surface.point(v));
    for (double x : surfacePoints[v])
    {
      scale = std::max(scale, std::abs(x));
    }
  }
  CGAL::Bbox_3 surfaceBox;
  std::vector<Flat> surfaceFlats(surface.num_faces());
  for (Face g : surface.faces())
  {
    surfaceBox += FaceBox(surface, g);
    surfaceFlats[g] = FaceFlat(surface, g, surfacePoints, scale);
  }
  std::vector<Box> nearBoxes; // the solid's faces whose boxes meet the surface's
  std::vector<double> edges;
  for (Face f : solid.faces())
  {
    const CGAL::Bbox_3 box = FaceBox(solid, f);
    if (CGAL::do_overlap(box, surfaceBox))
    {
      nearBoxes.emplace_back(box, static_cast<std::size_t>(f));
      edges.push_back(std::max({ box.xmax() - box.xmin(), box.ymax() - box.ymin(),
                                 box.zmax() - box.zmin() }));
    }
  }
  // Each cutting triangle is covered by the boxes of its pieces after midpoint subdivision
  // down to a few of the solid's triangles in size: a long oblique triangle's one box would
  // take in a large part of the solid (every face in it is then tested against its plane),
  // the small boxes only the faces near the triangle. The pieces' boxes are widened by the
  // tolerance so that, rounded, they still cover the triangle; every pair they give is tested
  // against the whole cutting triangle, so the band does not depend on the subdivision.
  double piece = 0.0;
  if (!edges.empty())
  {
    std::nth_element(edges.begin(), edges.begin() + edges.size() / 2, edges.end());
    const double diagonal = std::sqrt(std::pow(surfaceBox.xmax() - surfaceBox.xmin(), 2) +
                                      std::pow(surfaceBox.ymax() - surfaceBox.ymin(), 2) +
                                      std::pow(surfaceBox.zmax() - surfaceBox.zmin(), 2));
    piece = std::max(4.0 * edges[edges.size() / 2], diagonal / 64.0);
  }
  const double widen = 1e-9 * std::max(scale, 1e-300);
  std::vector<Box> surfaceBoxes;
  struct Part
  {
    D3 A, B, C;
  };
  std::vector<Part> stack;
  for (Face g : surface.faces())
  {
    const Flat& flat = surfaceFlats[g];
    std::size_t made = 0; // boxes made for g: at most about 1024
    stack.push_back({ flat.P[0], flat.P[1], flat.P[2] });
    while (!stack.empty())
    {
      const Part t = stack.back();
      stack.pop_back();
      double lo[3], hi[3], size = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        lo[k] = std::min({ t.A[k], t.B[k], t.C[k] });
        hi[k] = std::max({ t.A[k], t.B[k], t.C[k] });
        size = std::max(size, hi[k] - lo[k]);
      }
      if (size > piece && stack.size() + made < 1024)
      {
        // Longest-edge bisection: slivers (the swept path's triangles) split along their
        // length only.
        auto length2 = [](const D3& p, const D3& q) {
          return (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
            (p[2] - q[2]) * (p[2] - q[2]);
        };
        const double ab = length2(t.A, t.B), bc = length2(t.B, t.C), ca = length2(t.C, t.A);
        const D3& p = ab >= bc && ab >= ca ? t.A : (bc >= ca ? t.B : t.C);
        const D3& q = ab >= bc && ab >= ca ? t.B : (bc >= ca ? t.C : t.A);
        const D3& r = ab >= bc && ab >= ca ? t.C : (bc >= ca ? t.A : t.B);
        const D3 m{ 0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1]), 0.5 * (p[2] + q[2]) };
        stack.push_back({ p, m, r });
        stack.push_back({ m, q, r });
        continue;
      }
      ++made;
      surfaceBoxes.emplace_back(CGAL::Bbox_3(lo[0] - widen, lo[1] - widen, lo[2] - widen,
                                             hi[0] + widen, hi[1] + widen, hi[2] + widen),
                                offset + static_cast<std::size_t>(g));
    }
  }
  // A grid of cells over the surface's box, marked where a piece's box lies: a solid face
  // whose box is in no marked cell meets no piece's box (two closed boxes that meet share a
  // point, and that point's cell is marked by both), so only the faces near the surface go on
  // to the box intersection.
  const double lo[3] = { surfaceBox.xmin(), surfaceBox.ymin(), surfaceBox.zmin() };
  const double hi[3] = { surfaceBox.xmax(), surfaceBox.ymax(), surfaceBox.zmax() };
  int cells[3];
  double cell[3];
  for (int k = 0; k < 3; ++k)
  {
    cells[k] = std::max(1, std::min(64, static_cast<int>((hi[k] - lo[k]) / std::max(piece, 1e-300))));
    cell[k] = std::max((hi[k] - lo[k]) / cells[k], 1e-300);
  }
  auto index = [&](int k, double x) {
    return std::max(0, std::min(cells[k] - 1, static_cast<int>(std::floor((x - lo[k]) / cell[k]))));
  };
  std::vector<char> marked(static_cast<std::size_t>(cells[0]) * cells[1] * cells[2], 0);
  auto visit = [&](const Box& box, bool mark) {
    const int i0 = index(0, box.min_coord(0)), i1 = index(0, box.max_coord(0));
    const int j0 = index(1, box.min_coord(1)), j1 = index(1, box.max_coord(1));
    const int k0 = index(2, box.min_coord(2)), k1 = index(2, box.max_coord(2));
    for (int k = k0; k <= k1; ++k)
    {
      for (int j = j0; j <= j1; ++j)
      {
        for (int i = i0; i <= i1; ++i)
        {
          char& c = marked[(static_cast<std::size_t>(k) * cells[1] + j) * cells[0] + i];
          if (mark)
          {
            c = 1;
          }
          else if (c)
          {
            return true;
          }
        }
      }
    }
    return false;
  };
  for (const Box& box : surfaceBoxes)
  {
    visit(box, true);
  }
  std::vector<Box> solidBoxes;
  for (const Box& box : nearBoxes)
  {
    if (visit(box, false))
    {
      solidBoxes.push_back(box);
    }
  }

  std::vector<char> band(offset, 0);
  CGAL::box_intersection_d(
    solidBoxes.begin(), solidBoxes.end(), surfaceBoxes.begin(), surfaceBoxes.end(),
    [&](const Box& a, const Box& b) {
      const std::size_t fi = a.info() < offset ? a.info() : b.info();
      const std::size_t gi = (a.info() < offset ? b.info() : a.info()) - offset;
      if (band[fi])
      {
        return;
      }
      const Flat& g = surfaceFlats[gi];
      const Flat f = FaceFlat(solid, Face(static_cast<Mesh::size_type>(fi)), solidPoints, scale);
      if (!OneSide(g, f) && !OneSide(f, g))
      {
        band[fi] = 1;
      }
    });
  // One fan per vertex: where the band's faces around a vertex form several, take its star.
  std::vector<Vertex> work;
  for (Face f : solid.faces())
  {
    if (band[f])
    {
      for (Vertex v : CGAL::vertices_around_face(solid.halfedge(f), solid))
      {
        work.push_back(v);
      }
    }
  }
  while (!work.empty())
  {
    const Vertex v = work.back();
    work.pop_back();
    if (FanChanges(solid, v, band) <= 2)
    {
      continue;
    }
    for (Halfedge h : CGAL::halfedges_around_target(v, solid))
    {
      const Face f = solid.face(h);
      if (f != Mesh::null_face() && !band[f])
      {
        band[f] = 1;
        for (Vertex u : CGAL::vertices_around_face(solid.halfedge(f), solid))
        {
          work.push_back(u);
        }
      }
    }
  }
  return band;
}

/**
 * Copies the band's triangles into `band` (patch labels included); `bandToFull` maps its
 * vertices to the solid's. Returns false when they do not form a surface whose every vertex is
 * a single fan (the band then cannot be corefined alone).
 */
bool ExtractBand(const Mesh& full, const std::vector<char>& inBand, Mesh& band,
                 std::vector<std::uint32_t>& bandToFull)
{
  std::vector<Vertex> fullToBand(full.num_vertices(), Mesh::null_vertex());
  const auto fullPatches = full.property_map<Face, int>(cgal::PatchProperty);
  auto patches = cgal::PatchMap(band);
  std::vector<std::uint32_t> incident;
  for (Face f : full.faces())
  {
    if (!inBand[f])
    {
      continue;
    }
    Vertex v[3];
    int k = 0;
    for (Vertex u : CGAL::vertices_around_face(full.halfedge(f), full))
    {
      if (fullToBand[u] == Mesh::null_vertex())
      {
        fullToBand[u] = band.add_vertex(full.point(u));
        bandToFull.push_back(static_cast<std::uint32_t>(u));
        incident.push_back(0);
      }
      v[k++] = fullToBand[u];
      ++incident[fullToBand[u]];
    }
    const Face g = band.add_face(v[0], v[1], v[2]);
    if (g == Mesh::null_face())
    {
      return false;
    }
    patches[g] = fullPatches.second ? fullPatches.first[f] : SurfacePatch;
  }
  for (Vertex v : band.vertices())
  {
    std::uint32_t fan = 0;
    for (Halfedge h : CGAL::halfedges_around_target(v, band))
    {
      fan += band.face(h) != Mesh::null_face() ? 1 : 0;
    }
    if (fan != incident[v])
    {
      return false;
    }
  }
  return true;
}

/// Parts of the solid outside the band, connected across edges; returns their number.
std::size_t LabelRest(const Mesh& full, const std::vector<char>& inBand, std::vector<int>& label)
{
  label.assign(full.num_faces(), -1);
  std::vector<Face> stack;
  int next = 0;
  for (Face seed : full.faces())
  {
    if (inBand[seed] || label[seed] >= 0)
    {
      continue;
    }
    label[seed] = next;
    stack.push_back(seed);
    while (!stack.empty())
    {
      const Face f = stack.back();
      stack.pop_back();
      for (Halfedge h : CGAL::halfedges_around_face(full.halfedge(f), full))
      {
        const Face g = full.face(full.opposite(h));
        if (g != Mesh::null_face() && !inBand[g] && label[g] < 0)
        {
          label[g] = next;
          stack.push_back(g);
        }
      }
    }
    ++next;
  }
  return static_cast<std::size_t>(next);
}
}
}
