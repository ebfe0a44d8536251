// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgMeshSelfIntersection.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <iterator>
#include <vector>

namespace pvg
{
namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Face = boost::graph_traits<Mesh>::face_descriptor;

/// An output iterator that counts and stops being interesting after a limit.
struct CountingOutput
{
  using iterator_category = std::output_iterator_tag;
  using value_type = void;
  using difference_type = std::ptrdiff_t;
  using pointer = void;
  using reference = void;
  std::size_t* Count;
  std::vector<std::array<int, 2>>* Pairs;
  CountingOutput& operator*() { return *this; }
  CountingOutput& operator++() { return *this; }
  CountingOutput operator++(int) { return *this; }
  CountingOutput& operator=(const std::pair<Face, Face>& pair)
  {
    if (this->Pairs->size() < 64)
    {
      this->Pairs->push_back({ int(pair.first.idx()), int(pair.second.idx()) });
    }
    ++*this->Count;
    return *this;
  }
};

/// The triangles as a CGAL surface mesh; false when they are no manifold surface.
bool ToSurfaceMesh(const TriangleMesh& input, Mesh& mesh)
{
  std::vector<Mesh::Vertex_index> vertices;
  vertices.reserve(input.Points.size());
  for (const auto& p : input.Points)
  {
    vertices.push_back(mesh.add_vertex(Kernel::Point_3(p[0], p[1], p[2])));
  }
  for (const auto& t : input.Triangles)
  {
    if (mesh.add_face(vertices[t[0]], vertices[t[1]], vertices[t[2]]) == Mesh::null_face())
    {
      return false;
    }
  }
  return true;
}
}

bool DoesSelfIntersect(const TriangleMesh& input, bool* checked)
{
  Mesh mesh;
  const bool ok = ToSurfaceMesh(input, mesh);
  if (checked)
  {
    *checked = ok;
  }
  return ok && CGAL::Polygon_mesh_processing::does_self_intersect(mesh);
}

SelfIntersectionCheck CheckSelfIntersection(const TriangleMesh& input, std::size_t limit)
{
  SelfIntersectionCheck check;
  Mesh mesh;
  if (!ToSurfaceMesh(input, mesh))
  {
    return check; // not a manifold surface: not checked
  }
  check.Checked = true;
  std::size_t count = 0;
  CGAL::Polygon_mesh_processing::self_intersections(mesh, CountingOutput{ &count, &check.Pairs });
  check.IntersectingPairs = count < limit ? count : limit;
  return check;
}
}
