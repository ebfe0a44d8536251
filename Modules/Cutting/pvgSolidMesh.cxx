// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Validation and conversion of solids for the cutting cores (CGAL, exact kernel).
#include "pvgSolidMesh.h"

#include "pvgCGALTypes.h"
#include "pvgError.h"

#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

namespace PMP = CGAL::Polygon_mesh_processing;

namespace pvg
{
namespace cgal
{
Mesh::Property_map<Face, int> PatchMap(Mesh& mesh)
{
  return mesh.add_property_map<Face, int>(PatchProperty, SurfacePatch).first;
}

namespace
{
std::uint64_t EdgeKey(std::uint32_t a, std::uint32_t b)
{
  return (static_cast<std::uint64_t>(a) << 32) | b;
}
}

Mesh BuildMesh(const IndexedMesh& input, const std::string& name, bool closed)
{
  const std::size_t numberOfPoints = input.Points.size();
  if (input.Triangles.empty())
  {
    throw InputError(name + ": the mesh has no triangles");
  }
  if (!input.Patches.empty() && input.Patches.size() != input.Triangles.size())
  {
    throw InputError(name + ": " + std::to_string(input.Patches.size()) + " patch labels for " +
                     std::to_string(input.Triangles.size()) + " triangles");
  }
  std::vector<char> used(numberOfPoints, 0);
  for (std::size_t t = 0; t < input.Triangles.size(); ++t)
  {
    for (int index : input.Triangles[t])
    {
      if (index < 0 || static_cast<std::size_t>(index) >= numberOfPoints)
      {
        throw InputError(name + ": triangle " + std::to_string(t) + " refers to point " +
                         std::to_string(index) + " of " + std::to_string(numberOfPoints));
      }
      used[index] = 1;
    }
  }

  // Merge points with identical coordinates (lossless), in a deterministic order.
  std::vector<int> order;
  order.reserve(numberOfPoints);
  for (std::size_t i = 0; i < numberOfPoints; ++i)
  {
    if (used[i])
    {
      const Vec3& p = input.Points[i];
      if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      {
        throw InputError(name + ": point " + std::to_string(i) + " is not finite");
      }
      order.push_back(static_cast<int>(i));
    }
  }
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return input.Points[a] < input.Points[b] || (input.Points[a] == input.Points[b] && a < b);
  });
  std::vector<std::uint32_t> merged(numberOfPoints, 0);
  std::vector<int> representative; // merged index -> input index
  for (std::size_t k = 0; k < order.size(); ++k)
  {
    if (k == 0 || input.Points[order[k]] != input.Points[order[k - 1]])
    {
      representative.push_back(order[k]);
    }
    merged[order[k]] = static_cast<std::uint32_t>(representative.size() - 1);
  }
  // Keep the input's point order among the merged points (stable output numbering).
  std::vector<std::uint32_t> rank(representative.size());
  {
    std::vector<std::uint32_t> byInput(representative.size());
    std::iota(byInput.begin(), byInput.end(), 0u);
    std::sort(byInput.begin(), byInput.end(), [&](std::uint32_t a, std::uint32_t b) {
      return representative[a] < representative[b];
    });
    for (std::uint32_t r = 0; r < byInput.size(); ++r)
    {
      rank[byInput[r]] = r;
    }
  }

  Mesh mesh;
  mesh.reserve(static_cast<Mesh::size_type>(representative.size()),
               static_cast<Mesh::size_type>(3 * input.Triangles.size() / 2 + 3),
               static_cast<Mesh::size_type>(input.Triangles.size()));
  std::vector<Vertex> vertices(representative.size());
  {
    std::vector<std::uint32_t> inputOrder(representative.size());
    for (std::uint32_t m = 0; m < representative.size(); ++m)
    {
      inputOrder[rank[m]] = m;
    }
    for (std::uint32_t m : inputOrder)
    {
      const Vec3& p = input.Points[representative[m]];
      vertices[m] = mesh.add_vertex(Point(p[0], p[1], p[2]));
    }
  }

  // Edge checks before CGAL sees the faces, so that the message can say what is wrong.
  std::vector<std::array<std::uint32_t, 3>> triangles(input.Triangles.size());
  std::unordered_map<std::uint64_t, std::uint32_t> directed;
  directed.reserve(3 * triangles.size());
  std::size_t degenerate = 0, firstDegenerate = 0;
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    const auto& tri = input.Triangles[t];
    triangles[t] = { merged[tri[0]], merged[tri[1]], merged[tri[2]] };
    const auto& m = triangles[t];
    const bool repeated = m[0] == m[1] || m[1] == m[2] || m[2] == m[0];
    if (repeated ||
        CGAL::collinear(mesh.point(vertices[m[0]]), mesh.point(vertices[m[1]]),
                        mesh.point(vertices[m[2]])))
    {
      if (degenerate++ == 0)
      {
        firstDegenerate = t;
      }
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      const std::uint64_t key = EdgeKey(m[k], m[(k + 1) % 3]);
      if (!directed.emplace(key, static_cast<std::uint32_t>(t)).second)
      {
        const bool third = directed.count(EdgeKey(m[(k + 1) % 3], m[k])) != 0;
        throw InputError(
          name +
          (third ? ": not manifold: an edge is shared by more than two triangles (triangle "
                 : ": triangles are not consistently oriented (triangle ") +
          std::to_string(t) + " and triangle " + std::to_string(directed[key]) + ")");
      }
    }
  }
  if (degenerate != 0)
  {
    throw InputError(name + ": " + std::to_string(degenerate) +
                     " degenerate (zero-area) triangle(s), the first is triangle " +
                     std::to_string(firstDegenerate));
  }
  if (closed)
  {
    std::size_t open = 0;
    for (const auto& entry : directed)
    {
      const std::uint32_t a = static_cast<std::uint32_t>(entry.first >> 32);
      const std::uint32_t b = static_cast<std::uint32_t>(entry.first & 0xffffffffu);
      open += directed.count(EdgeKey(b, a)) == 0 ? 1 : 0;
    }
    if (open != 0)
    {
      throw InputError(name + ": the mesh is not closed: " + std::to_string(open) +
                       " boundary edge(s) around holes (close them first, e.g. vtkPVGCloseHoles)");
    }
  }

  auto patches = PatchMap(mesh);
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    const auto& m = triangles[t];
    const Face f = mesh.add_face(vertices[m[0]], vertices[m[1]], vertices[m[2]]);
    if (f == Mesh::null_face())
    {
      throw InputError(name + ": not manifold: two fans of triangles meet at a vertex (triangle " +
                       std::to_string(t) + ")");
    }
    patches[f] = input.Patches.empty() ? SurfacePatch : input.Patches[t];
  }
  // Every vertex a single fan: the faces met walking around it are all its faces.
  std::vector<std::uint32_t> incident(representative.size(), 0);
  for (const auto& m : triangles)
  {
    ++incident[m[0]];
    ++incident[m[1]];
    ++incident[m[2]];
  }
  for (std::uint32_t m = 0; m < vertices.size(); ++m)
  {
    std::uint32_t fan = 0;
    for (Halfedge h : CGAL::halfedges_around_target(vertices[m], mesh))
    {
      fan += mesh.face(h) != Mesh::null_face() ? 1 : 0;
    }
    if (fan != incident[m])
    {
      throw InputError(name + ": not manifold: two fans of triangles meet at point " +
                       std::to_string(representative[m]));
    }
  }
  return mesh;
}

bool SelfIntersects(const Mesh& mesh)
{
  return PMP::does_self_intersect(mesh);
}
}

SolidMesh::SolidMesh()
  : Data(new Impl)
{
}
SolidMesh::SolidMesh(std::unique_ptr<Impl> impl)
  : Data(std::move(impl))
{
}
SolidMesh::~SolidMesh() = default;
SolidMesh::SolidMesh(const SolidMesh& other)
  : Data(new Impl(*other.Data))
{
}
SolidMesh& SolidMesh::operator=(const SolidMesh& other)
{
  if (this != &other)
  {
    this->Data.reset(new Impl(*other.Data));
  }
  return *this;
}
SolidMesh::SolidMesh(SolidMesh&& other) noexcept = default;
SolidMesh& SolidMesh::operator=(SolidMesh&& other) noexcept = default;

SolidMesh::Impl& SolidMesh::Internal()
{
  return *this->Data;
}
const SolidMesh::Impl& SolidMesh::Internal() const
{
  return *this->Data;
}

SolidMesh SolidMesh::FromIndexedMesh(const IndexedMesh& mesh, const std::string& name,
                                     const SolidOptions& options)
{
  std::unique_ptr<Impl> impl(new Impl);
  impl->Name = name;
  impl->Mesh = cgal::BuildMesh(mesh, name, /*closed=*/true);
  if (options.CheckSelfIntersection && cgal::SelfIntersects(impl->Mesh))
  {
    throw InputError(name + ": the mesh intersects itself");
  }
  SolidMesh solid(std::move(impl));
  const double volume = solid.Volume();
  const std::array<double, 6> b = solid.Bounds();
  const double boxVolume = (b[1] - b[0]) * (b[3] - b[2]) * (b[5] - b[4]);
  if (!(std::abs(volume) > 1e-12 * boxVolume))
  {
    throw InputError(name + ": the mesh encloses no volume");
  }
  if (volume < 0)
  {
    PMP::reverse_face_orientations(solid.Internal().Mesh); // oriented inwards: turn it outwards
  }
  return solid;
}

IndexedMesh SolidMesh::ToIndexedMesh() const
{
  const cgal::Mesh& mesh = this->Data->Mesh;
  IndexedMesh out;
  out.Points.reserve(mesh.number_of_vertices());
  std::vector<int> index(mesh.num_vertices(), -1);
  for (cgal::Vertex v : mesh.vertices())
  {
    const cgal::Point& p = mesh.point(v);
    index[v] = static_cast<int>(out.Points.size());
    out.Points.push_back(
      { CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()) });
  }
  auto patches = mesh.property_map<cgal::Face, int>(cgal::PatchProperty);
  out.Triangles.reserve(mesh.number_of_faces());
  out.Patches.reserve(mesh.number_of_faces());
  for (cgal::Face f : mesh.faces())
  {
    std::array<int, 3> tri{};
    int k = 0;
    for (cgal::Vertex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
    {
      tri[k++] = index[v];
    }
    out.Triangles.push_back(tri);
    out.Patches.push_back(patches.second ? patches.first[f] : SurfacePatch);
  }
  return out;
}

const std::string& SolidMesh::Name() const
{
  return this->Data->Name;
}
std::size_t SolidMesh::NumberOfVertices() const
{
  return this->Data->Mesh.number_of_vertices();
}
std::size_t SolidMesh::NumberOfTriangles() const
{
  return this->Data->Mesh.number_of_faces();
}
std::size_t SolidMesh::NumberOfCapTriangles() const
{
  auto patches = this->Data->Mesh.property_map<cgal::Face, int>(cgal::PatchProperty);
  if (!patches.second)
  {
    return 0;
  }
  std::size_t caps = 0;
  for (cgal::Face f : this->Data->Mesh.faces())
  {
    caps += patches.first[f] == CapPatch ? 1 : 0;
  }
  return caps;
}

double SolidMesh::Volume() const
{
  // Divergence theorem about the centroid, in doubles (the exact sum would build a lazy
  // expression of every triangle; rounding here is far below the 1e-6 the tests ask).
  const cgal::Mesh& mesh = this->Data->Mesh;
  if (mesh.is_empty())
  {
    return 0.0;
  }
  std::vector<Vec3> points(mesh.num_vertices());
  Vec3 c{ 0, 0, 0 };
  for (cgal::Vertex v : mesh.vertices())
  {
    const cgal::Point& p = mesh.point(v);
    points[v] = { CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()) };
    c = Add(c, points[v]);
  }
  c = Scale(c, 1.0 / mesh.number_of_vertices());
  double six = 0.0;
  for (cgal::Face f : mesh.faces())
  {
    const cgal::Halfedge h = mesh.halfedge(f);
    const Vec3 a = Sub(points[mesh.source(h)], c);
    const Vec3 b = Sub(points[mesh.target(h)], c);
    const Vec3 d = Sub(points[mesh.target(mesh.next(h))], c);
    six += Dot(a, Cross(b, d));
  }
  return six / 6.0;
}

std::array<double, 6> SolidMesh::Bounds() const
{
  std::array<double, 6> bounds{ 1, -1, 1, -1, 1, -1 };
  bool first = true;
  for (cgal::Vertex v : this->Data->Mesh.vertices())
  {
    const CGAL::Bbox_3 box = this->Data->Mesh.point(v).bbox();
    const double lo[3] = { box.xmin(), box.ymin(), box.zmin() };
    const double hi[3] = { box.xmax(), box.ymax(), box.zmax() };
    for (int k = 0; k < 3; ++k)
    {
      bounds[2 * k] = first ? lo[k] : std::min(bounds[2 * k], lo[k]);
      bounds[2 * k + 1] = first ? hi[k] : std::max(bounds[2 * k + 1], hi[k]);
    }
    first = false;
  }
  return bounds;
}

bool SolidMesh::IsClosedManifold() const
{
  const cgal::Mesh& mesh = this->Data->Mesh;
  if (mesh.is_empty() || !CGAL::is_closed(mesh) || !CGAL::is_triangle_mesh(mesh))
  {
    return false;
  }
  std::vector<std::size_t> incident(mesh.num_vertices(), 0);
  for (cgal::Face f : mesh.faces())
  {
    for (cgal::Vertex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
    {
      ++incident[v];
    }
  }
  for (cgal::Vertex v : mesh.vertices())
  {
    if (CGAL::degree(v, mesh) != incident[v])
    {
      return false;
    }
  }
  return true;
}

bool SolidMesh::SelfIntersects() const
{
  return cgal::SelfIntersects(this->Data->Mesh);
}

IndexedMesh CloseHoles(const IndexedMesh& input, const std::string& name, std::size_t* holesClosed)
{
  std::unique_ptr<SolidMesh::Impl> impl(new SolidMesh::Impl);
  impl->Name = name;
  impl->Mesh = cgal::BuildMesh(input, name, /*closed=*/false);
  cgal::Mesh& mesh = impl->Mesh;
  std::vector<cgal::Halfedge> borders;
  std::vector<char> seen(mesh.num_halfedges(), 0);
  for (cgal::Halfedge h : mesh.halfedges())
  {
    if (!mesh.is_border(h) || seen[h])
    {
      continue;
    }
    borders.push_back(h);
    for (cgal::Halfedge g : CGAL::halfedges_around_face(h, mesh))
    {
      seen[g] = 1;
    }
  }
  auto patches = cgal::PatchMap(mesh);
  std::size_t closed = 0;
  for (cgal::Halfedge h : borders)
  {
    std::vector<cgal::Face> added;
    PMP::triangulate_hole(mesh, h, std::back_inserter(added));
    for (cgal::Face f : added)
    {
      patches[f] = SurfacePatch;
    }
    closed += added.empty() ? 0 : 1;
  }
  if (closed != borders.size())
  {
    throw InputError(name + ": " + std::to_string(borders.size() - closed) + " of " +
                     std::to_string(borders.size()) + " holes could not be filled");
  }
  if (holesClosed)
  {
    *holesClosed = closed;
  }
  return SolidMesh(std::move(impl)).ToIndexedMesh();
}
}
