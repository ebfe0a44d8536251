// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The band of a solid near a cutting surface (see pvgMeshBand.h).
#include "pvgMeshBand.h"

#include <CGAL/box_intersection_d.h>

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
