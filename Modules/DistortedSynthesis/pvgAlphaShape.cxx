// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The alpha shape on CGAL's Delaunay triangulation, and CGAL's Alpha_shape_2 as its reference.
// The one file that includes CGAL in this module.
#include "pvgAlphaShape.h"

#include "pvgError.h"

#include <CGAL/Alpha_shape_2.h>
#include <CGAL/Alpha_shape_face_base_2.h>
#include <CGAL/Alpha_shape_vertex_base_2.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pvg
{
namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexInfoBase = CGAL::Triangulation_vertex_base_with_info_2<std::size_t, Kernel>;
using VertexBase = CGAL::Alpha_shape_vertex_base_2<Kernel, VertexInfoBase>;
using FaceBase = CGAL::Alpha_shape_face_base_2<Kernel>;
using DataStructure = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
using Delaunay = CGAL::Delaunay_triangulation_2<Kernel, DataStructure>;
using Shape = CGAL::Alpha_shape_2<Delaunay>;
using Point = Kernel::Point_2;

std::vector<std::pair<Point, std::size_t>> Checked(const double* xy, std::size_t count, double alpha)
{
  if (!(alpha > 0.0) || !std::isfinite(alpha))
  {
    throw InputError("the alpha radius must be a positive number");
  }
  std::vector<std::pair<Point, std::size_t>> points;
  points.reserve(count);
  for (std::size_t i = 0; i < count; ++i)
  {
    if (!std::isfinite(xy[2 * i]) || !std::isfinite(xy[2 * i + 1]))
    {
      throw InputError("point " + std::to_string(i) + " of the alpha shape is not finite");
    }
    points.emplace_back(Point(xy[2 * i], xy[2 * i + 1]), i);
  }
  return points;
}
}

// The shape on CGAL's Delaunay triangulation: for one fixed alpha, Alpha_shape_2 in REGULARIZED
// mode keeps exactly the finite faces whose squared circumradius (their alpha value) is at most
// alpha^2, and the edges and vertices of those; classifying each face once by
// CGAL::squared_radius gives the same shape without the interval maps over every alpha that
// Alpha_shape_2 builds (1.3 s of CPU for 10^5 points here, against the 0.5 s budget).
// ReferenceAlphaShapeTriangles keeps Alpha_shape_2 itself, against which the tests check this.
struct AlphaShape::Internals
{
  double Alpha = 0.0;
  std::size_t Count = 0;
  Delaunay Triangulation;
  mutable Delaunay::Face_handle Hint;

  bool Interior(const Delaunay::Face_handle& face) const
  {
    return !this->Triangulation.is_infinite(face) && face->get_alpha() != 0.0;
  }
};

AlphaShape::AlphaShape(const double* xy, std::size_t count, double alpha)
  : Data(std::make_unique<Internals>())
{
  std::vector<std::pair<Point, std::size_t>> points = Checked(xy, count, alpha);
  // Spatially sorted insertion; of duplicates, the one inserted first keeps the vertex.
  Delaunay& triangulation = this->Data->Triangulation;
  triangulation.insert(points.begin(), points.end());
  this->Data->Alpha = alpha;
  this->Data->Count = count;
  // The face base's alpha slot marks interior faces (1) and the others (0).
  const double limit = alpha * alpha;
  for (auto f = triangulation.finite_faces_begin(); f != triangulation.finite_faces_end(); ++f)
  {
    const double r2 =
      CGAL::squared_radius(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point());
    f->set_alpha(r2 <= limit ? 1.0 : 0.0);
  }
  for (auto f = triangulation.all_faces_begin(); f != triangulation.all_faces_end(); ++f)
  {
    if (triangulation.is_infinite(f))
    {
      f->set_alpha(0.0);
    }
  }
}

std::vector<std::size_t> ReferenceAlphaShapeTriangles(const double* xy, std::size_t count,
                                                      double alpha)
{
  std::vector<std::pair<Point, std::size_t>> points = Checked(xy, count, alpha);
  Delaunay triangulation;
  triangulation.insert(points.begin(), points.end());
  const Shape shape(triangulation, alpha * alpha, Shape::REGULARIZED);
  std::vector<std::size_t> triangles;
  for (auto f = shape.finite_faces_begin(); f != shape.finite_faces_end(); ++f)
  {
    if (shape.classify(f) == Shape::INTERIOR)
    {
      triangles.push_back(f->vertex(0)->info());
      triangles.push_back(f->vertex(1)->info());
      triangles.push_back(f->vertex(2)->info());
    }
  }
  return triangles;
}

AlphaShape::~AlphaShape() = default;

double AlphaShape::Alpha() const
{
  return this->Data->Alpha;
}

std::size_t AlphaShape::PointCount() const
{
  return this->Data->Count;
}

bool AlphaShape::Contains(double x, double y) const
{
  const Delaunay& shape = this->Data->Triangulation;
  if (shape.dimension() < 2)
  {
    return false;
  }
  Delaunay::Locate_type type;
  int li = 0;
  const Delaunay::Face_handle face = shape.locate(Point(x, y), type, li, this->Data->Hint);
  if (face != Delaunay::Face_handle())
  {
    this->Data->Hint = face;
  }
  switch (type)
  {
    case Delaunay::FACE:
      return this->Data->Interior(face);
    case Delaunay::EDGE:
      return this->Data->Interior(face) || this->Data->Interior(face->neighbor(li));
    case Delaunay::VERTEX:
    {
      auto around = shape.incident_faces(face->vertex(li));
      const auto start = around;
      do
      {
        if (this->Data->Interior(around))
        {
          return true;
        }
      } while (++around != start);
      return false;
    }
    default:
      return false;
  }
}

std::size_t AlphaShape::Nearest(double x, double y) const
{
  const Delaunay& shape = this->Data->Triangulation;
  if (shape.number_of_vertices() == 0)
  {
    return this->Data->Count;
  }
  const auto vertex = shape.nearest_vertex(Point(x, y), this->Data->Hint);
  return vertex->info();
}

std::vector<std::pair<std::size_t, std::size_t>> AlphaShape::Edges() const
{
  const Delaunay& shape = this->Data->Triangulation;
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  for (auto e = shape.finite_edges_begin(); e != shape.finite_edges_end(); ++e)
  {
    const Delaunay::Face_handle f = e->first;
    if (this->Data->Interior(f) || this->Data->Interior(f->neighbor(e->second)))
    {
      std::size_t a = f->vertex(Delaunay::cw(e->second))->info();
      std::size_t b = f->vertex(Delaunay::ccw(e->second))->info();
      edges.emplace_back(std::min(a, b), std::max(a, b));
    }
  }
  std::sort(edges.begin(), edges.end());
  return edges;
}

std::vector<std::pair<std::size_t, std::size_t>> AlphaShape::BoundaryEdges() const
{
  const Delaunay& shape = this->Data->Triangulation;
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  for (auto e = shape.finite_edges_begin(); e != shape.finite_edges_end(); ++e)
  {
    const Delaunay::Face_handle f = e->first;
    if (this->Data->Interior(f) != this->Data->Interior(f->neighbor(e->second)))
    {
      std::size_t a = f->vertex(Delaunay::cw(e->second))->info();
      std::size_t b = f->vertex(Delaunay::ccw(e->second))->info();
      edges.emplace_back(std::min(a, b), std::max(a, b));
    }
  }
  std::sort(edges.begin(), edges.end());
  return edges;
}

std::vector<unsigned char> AlphaShape::BoundaryPoints() const
{
  std::vector<unsigned char> boundary(this->Data->Count, 0);
  for (const auto& edge : this->BoundaryEdges())
  {
    boundary[edge.first] = boundary[edge.second] = 1;
  }
  return boundary;
}

std::vector<unsigned char> AlphaShape::ShapePoints() const
{
  std::vector<unsigned char> inside(this->Data->Count, 0);
  for (const std::size_t i : this->Triangles())
  {
    inside[i] = 1;
  }
  return inside;
}

std::vector<std::size_t> AlphaShape::Triangles() const
{
  const Delaunay& shape = this->Data->Triangulation;
  std::vector<std::size_t> triangles;
  for (auto f = shape.finite_faces_begin(); f != shape.finite_faces_end(); ++f)
  {
    if (this->Data->Interior(f))
    {
      triangles.push_back(f->vertex(0)->info());
      triangles.push_back(f->vertex(1)->info());
      triangles.push_back(f->vertex(2)->info());
    }
  }
  return triangles;
}

NeighbourGraph::NeighbourGraph(std::size_t nodes,
                               const std::vector<std::pair<std::size_t, std::size_t>>& edges)
{
  this->Offsets.assign(nodes + 1, 0);
  for (const auto& e : edges)
  {
    ++this->Offsets[e.first + 1];
    ++this->Offsets[e.second + 1];
  }
  for (std::size_t i = 0; i < nodes; ++i)
  {
    this->Offsets[i + 1] += this->Offsets[i];
  }
  this->Targets.resize(this->Offsets[nodes]);
  std::vector<std::size_t> fill(this->Offsets.begin(), this->Offsets.end() - 1);
  for (const auto& e : edges)
  {
    this->Targets[fill[e.first]++] = e.second;
    this->Targets[fill[e.second]++] = e.first;
  }
}
}
