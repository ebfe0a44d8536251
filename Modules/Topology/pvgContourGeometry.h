// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgContourGeometry.h
 * @brief Planar polygon geometry for traced contours: area, centroid, containment, distances,
 * intersection tests and simplification.
 *
 * A contour is a closed polygon given by its vertices (the last vertex joins the first).
 */
#ifndef pvgContourGeometry_h
#define pvgContourGeometry_h

#include "PVGTopologyModule.h"

#include <array>
#include <vector>

namespace pvg
{
using Point2 = std::array<double, 2>;
using Polygon2 = std::vector<Point2>;

/// Signed area: positive when the vertices run counter-clockwise.
PVGTOPOLOGY_EXPORT double SignedArea(const Polygon2& polygon);
/// Centroid of the enclosed area (the vertex mean for a degenerate polygon).
PVGTOPOLOGY_EXPORT Point2 AreaCentroid(const Polygon2& polygon);
/// Even-odd point-in-polygon test.
PVGTOPOLOGY_EXPORT bool ContainsPoint(const Polygon2& polygon, const Point2& point);
/// Closest pair of vertices (one of each polygon): indices and distance.
struct ClosestPair
{
  int First = 0;
  int Second = 0;
  double Distance = 0.0;
};
PVGTOPOLOGY_EXPORT ClosestPair ClosestVertices(const Polygon2& a, const Polygon2& b);
/// Whether closed segments pq and rs share a point (touching counts).
PVGTOPOLOGY_EXPORT bool SegmentsIntersect(const Point2& p, const Point2& q, const Point2& r,
                                          const Point2& s);
/// Index of a pair of edges of `polygon` that cross or touch (not counting the shared vertex
/// of neighbouring edges), or {-1,-1} if the polygon is simple.
PVGTOPOLOGY_EXPORT std::array<int, 2> FindSelfIntersection(const Polygon2& polygon);
/// Whether the boundaries of two polygons cross or touch.
PVGTOPOLOGY_EXPORT bool BoundariesIntersect(const Polygon2& a, const Polygon2& b);
/// Douglas-Peucker simplification of a closed polygon with the given tolerance.
PVGTOPOLOGY_EXPORT Polygon2 SimplifyPolygon(const Polygon2& polygon, double tolerance);
/// Removes consecutive duplicate vertices (and a last vertex equal to the first).
PVGTOPOLOGY_EXPORT Polygon2 RemoveDuplicateVertices(const Polygon2& polygon);
}

#endif
