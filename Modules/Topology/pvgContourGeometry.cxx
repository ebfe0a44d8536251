// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgContourGeometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pvg
{
double SignedArea(const Polygon2& polygon)
{
  double twice = 0.0;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i)
  {
    const Point2& p = polygon[i];
    const Point2& q = polygon[(i + 1) % n];
    twice += p[0] * q[1] - q[0] * p[1];
  }
  return 0.5 * twice;
}

Point2 AreaCentroid(const Polygon2& polygon)
{
  const std::size_t n = polygon.size();
  Point2 mean{ 0.0, 0.0 };
  for (const Point2& p : polygon)
  {
    mean[0] += p[0] / double(n);
    mean[1] += p[1] / double(n);
  }
  double twice = 0.0, cx = 0.0, cy = 0.0;
  for (std::size_t i = 0; i < n; ++i)
  {
    // Relative to the mean, for accuracy far from the origin.
    const double px = polygon[i][0] - mean[0], py = polygon[i][1] - mean[1];
    const double qx = polygon[(i + 1) % n][0] - mean[0], qy = polygon[(i + 1) % n][1] - mean[1];
    const double cross = px * qy - qx * py;
    twice += cross;
    cx += (px + qx) * cross;
    cy += (py + qy) * cross;
  }
  if (std::abs(twice) < 1e-300)
  {
    return mean;
  }
  return { mean[0] + cx / (3.0 * twice), mean[1] + cy / (3.0 * twice) };
}

bool ContainsPoint(const Polygon2& polygon, const Point2& point)
{
  bool inside = false;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++)
  {
    const Point2& a = polygon[i];
    const Point2& b = polygon[j];
    if ((a[1] > point[1]) != (b[1] > point[1]) &&
        point[0] < (b[0] - a[0]) * (point[1] - a[1]) / (b[1] - a[1]) + a[0])
    {
      inside = !inside;
    }
  }
  return inside;
}

ClosestPair ClosestVertices(const Polygon2& a, const Polygon2& b)
{
  ClosestPair best;
  double bestSquared = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    for (std::size_t j = 0; j < b.size(); ++j)
    {
      const double dx = a[i][0] - b[j][0], dy = a[i][1] - b[j][1];
      const double d = dx * dx + dy * dy;
      if (d < bestSquared)
      {
        bestSquared = d;
        best.First = int(i);
        best.Second = int(j);
      }
    }
  }
  best.Distance = std::sqrt(bestSquared);
  return best;
}

namespace
{
double Orient(const Point2& a, const Point2& b, const Point2& c)
{
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

bool OnSegment(const Point2& p, const Point2& q, const Point2& r)
{
  // r is collinear with pq: is it within the box of pq?
  return std::min(p[0], q[0]) <= r[0] && r[0] <= std::max(p[0], q[0]) &&
    std::min(p[1], q[1]) <= r[1] && r[1] <= std::max(p[1], q[1]);
}

int Sign(double v)
{
  return (v > 0.0) - (v < 0.0);
}

bool BoxesOverlap(const Point2& p, const Point2& q, const Point2& r, const Point2& s)
{
  return std::max(p[0], q[0]) >= std::min(r[0], s[0]) &&
    std::max(r[0], s[0]) >= std::min(p[0], q[0]) && std::max(p[1], q[1]) >= std::min(r[1], s[1]) &&
    std::max(r[1], s[1]) >= std::min(p[1], q[1]);
}
}

bool SegmentsIntersect(const Point2& p, const Point2& q, const Point2& r, const Point2& s)
{
  if (!BoxesOverlap(p, q, r, s))
  {
    return false;
  }
  const int d1 = Sign(Orient(r, s, p)), d2 = Sign(Orient(r, s, q));
  const int d3 = Sign(Orient(p, q, r)), d4 = Sign(Orient(p, q, s));
  if (d1 * d2 < 0 && d3 * d4 < 0)
  {
    return true;
  }
  return (d1 == 0 && OnSegment(r, s, p)) || (d2 == 0 && OnSegment(r, s, q)) ||
    (d3 == 0 && OnSegment(p, q, r)) || (d4 == 0 && OnSegment(p, q, s));
}

std::array<int, 2> FindSelfIntersection(const Polygon2& polygon)
{
  const int n = int(polygon.size());
  for (int i = 0; i < n; ++i)
  {
    const Point2& p = polygon[i];
    const Point2& q = polygon[(i + 1) % n];
    for (int j = i + 1; j < n; ++j)
    {
      const Point2& r = polygon[j];
      const Point2& s = polygon[(j + 1) % n];
      const bool neighbours = j == i + 1 || (i == 0 && j == n - 1);
      if (!neighbours)
      {
        if (SegmentsIntersect(p, q, r, s))
        {
          return { i, j };
        }
        continue;
      }
      // Neighbouring edges share one vertex; they must not fold back onto each other.
      const Point2& shared = j == i + 1 ? q : p;
      const Point2& a = j == i + 1 ? p : q;
      const Point2& b = j == i + 1 ? s : r;
      if (Orient(a, shared, b) == 0.0 &&
          (a[0] - shared[0]) * (b[0] - shared[0]) + (a[1] - shared[1]) * (b[1] - shared[1]) > 0.0)
      {
        return { i, j };
      }
    }
  }
  return { -1, -1 };
}

bool BoundariesIntersect(const Polygon2& a, const Polygon2& b)
{
  double boxA[4] = { a[0][0], a[0][0], a[0][1], a[0][1] },
         boxB[4] = { b[0][0], b[0][0], b[0][1], b[0][1] };
  for (const Point2& p : a)
  {
    boxA[0] = std::min(boxA[0], p[0]);
    boxA[1] = std::max(boxA[1], p[0]);
    boxA[2] = std::min(boxA[2], p[1]);
    boxA[3] = std::max(boxA[3], p[1]);
  }
  for (const Point2& p : b)
  {
    boxB[0] = std::min(boxB[0], p[0]);
    boxB[1] = std::max(boxB[1], p[0]);
    boxB[2] = std::min(boxB[2], p[1]);
    boxB[3] = std::max(boxB[3], p[1]);
  }
  if (boxA[1] < boxB[0] || boxB[1] < boxA[0] || boxA[3] < boxB[2] || boxB[3] < boxA[2])
  {
    return false;
  }
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    for (std::size_t j = 0; j < b.size(); ++j)
    {
      if (SegmentsIntersect(a[i], a[(i + 1) % a.size()], b[j], b[(j + 1) % b.size()]))
      {
        return true;
      }
    }
  }
  return false;
}

namespace
{
double DistanceToSegment(const Point2& p, const Point2& a, const Point2& b)
{
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double length2 = dx * dx + dy * dy;
  double t = length2 > 0.0 ? ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / length2 : 0.0;
  t = std::max(0.0, std::min(1.0, t));
  const double ex = a[0] + t * dx - p[0], ey = a[1] + t * dy - p[1];
  return std::sqrt(ex * ex + ey * ey);
}

void Simplify(const Polygon2& points, int first, int last, double tolerance,
              std::vector<bool>& keep)
{
  if (last <= first + 1)
  {
    return;
  }
  double worst = -1.0;
  int index = first;
  for (int i = first + 1; i < last; ++i)
  {
    const double d = DistanceToSegment(points[i], points[first], points[last % points.size()]);
    if (d > worst)
    {
      worst = d;
      index = i;
    }
  }
  if (worst > tolerance)
  {
    keep[index] = true;
    Simplify(points, first, index, tolerance, keep);
    Simplify(points, index, last, tolerance, keep);
  }
}
}

Polygon2 SimplifyPolygon(const Polygon2& polygon, double tolerance)
{
  const int n = int(polygon.size());
  if (n <= 4 || tolerance <= 0.0)
  {
    return polygon;
  }
  // Split the closed polygon at vertex 0 and the vertex farthest from it.
  int far = 0;
  double farthest = -1.0;
  for (int i = 1; i < n; ++i)
  {
    const double dx = polygon[i][0] - polygon[0][0], dy = polygon[i][1] - polygon[0][1];
    if (dx * dx + dy * dy > farthest)
    {
      farthest = dx * dx + dy * dy;
      far = i;
    }
  }
  std::vector<bool> keep(n, false);
  keep[0] = keep[far] = true;
  Simplify(polygon, 0, far, tolerance, keep);
  Simplify(polygon, far, n, tolerance, keep);
  Polygon2 result;
  for (int i = 0; i < n; ++i)
  {
    if (keep[i])
    {
      result.push_back(polygon[i]);
    }
  }
  // Keep at least a triangle.
  if (result.size() < 3)
  {
    return polygon;
  }
  return result;
}

Polygon2 RemoveDuplicateVertices(const Polygon2& polygon)
{
  Polygon2 result;
  for (const Point2& p : polygon)
  {
    if (result.empty() || p != result.back())
    {
      result.push_back(p);
    }
  }
  while (result.size() > 1 && result.front() == result.back())
  {
    result.pop_back();
  }
  return result;
}
}
