// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgAlphaShape.h
 * @brief The alpha shape of a 2D point set (Edelsbrunner, Kirkpatrick & Seidel 1983), as the
 *        dissertation's appendix A.2.3 uses it: the region of an ISI, its overlap with another,
 *        its neighbour graph and its rendering.
 *
 * Alpha is a radius (appendix A.2.3: "a radius of a region of effect"); the shape is that of
 * CGAL's `Alpha_shape_2` in REGULARIZED mode at squared radius alpha^2: the triangles of CGAL's
 * Delaunay triangulation whose circumradius is at most alpha, and the edges and vertices of
 * those triangles. For one fixed alpha each face is classified once by its circumradius, which
 * is what Alpha_shape_2 does for every alpha at once (its interval maps cost 1.3 s of CPU for
 * 10^5 points here); ReferenceAlphaShapeTriangles runs Alpha_shape_2 itself, and the tests
 * check that both give the same triangles. Points farther than 2 alpha from all others are not part of it.
 * The shape is a closed set: a point on an edge or vertex of an interior triangle is inside.
 * Duplicate points are inserted once (one index stands for them; the others appear in no
 * edge or triangle). CGAL stays inside pvgAlphaShape.cxx.
 */
#ifndef pvgAlphaShape_h
#define pvgAlphaShape_h

#include "PVGDistortedSynthesisModule.h"

#include <cstddef>
#include <memory>
#include <utility>
#include <vector>

namespace pvg
{
class PVGDISTORTEDSYNTHESIS_EXPORT AlphaShape
{
public:
  /// The alpha shape of `count` points (x, y interleaved in `xy`) at radius `alpha` (> 0).
  /// Throws pvg::InputError for a non-positive or non-finite alpha or a non-finite point.
  AlphaShape(const double* xy, std::size_t count, double alpha);
  ~AlphaShape();
  AlphaShape(const AlphaShape&) = delete;
  AlphaShape& operator=(const AlphaShape&) = delete;

  double Alpha() const;
  std::size_t PointCount() const;
  /// Whether (x, y) lies in the shape (closed). Not thread-safe (it walks from the last answer).
  bool Contains(double x, double y) const;
  /// Index of the input point nearest to (x, y) (Delaunay walk), or PointCount() when empty.
  std::size_t Nearest(double x, double y) const;
  /// The shape's edges (interior and boundary ones) as point index pairs, smaller index first,
  /// sorted: the neighbour graph of appendix A.2.5.
  std::vector<std::pair<std::size_t, std::size_t>> Edges() const;
  /// The boundary edges (one interior triangle on one side only), as index pairs.
  std::vector<std::pair<std::size_t, std::size_t>> BoundaryEdges() const;
  /// Per input point: 1 when it is a vertex of a boundary edge (the outermost points).
  std::vector<unsigned char> BoundaryPoints() const;
  /// Per input point: 1 when it is a vertex of the shape.
  std::vector<unsigned char> ShapePoints() const;
  /// The interior triangles as point index triples (counter-clockwise in x-right, y-up terms).
  std::vector<std::size_t> Triangles() const;

private:
  struct Internals;
  std::unique_ptr<Internals> Data;
};

/// The interior triangles of CGAL's Alpha_shape_2 (REGULARIZED, alpha^2) itself: the reference
/// AlphaShape is tested against. Throws as AlphaShape does.
PVGDISTORTEDSYNTHESIS_EXPORT std::vector<std::size_t> ReferenceAlphaShapeTriangles(
  const double* xy, std::size_t count, double alpha);

/// Neighbour lists (compressed rows: neighbours of i are Targets[Offsets[i] .. Offsets[i+1]))
/// of a graph given by its edges, both directions.
struct PVGDISTORTEDSYNTHESIS_EXPORT NeighbourGraph
{
  std::vector<std::size_t> Offsets;
  std::vector<std::size_t> Targets;
  NeighbourGraph() = default;
  NeighbourGraph(std::size_t nodes, const std::vector<std::pair<std::size_t, std::size_t>>& edges);
};
}

#endif
