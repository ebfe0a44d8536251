// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The swept surface of a cutting stroke (see pvgStrokeCutSurface.h).
#include "pvgStrokeCutSurface.h"

#include "pvgError.h"

#include <algorithm>
#include <cmath>

namespace pvg
{
namespace
{
double Distance(const Point2& a, const Point2& b)
{
  return std::hypot(a[0] - b[0], a[1] - b[1]);
}

/// Unit direction in which the stroke leaves its end: from the point `reach` pixels back.
Point2 EndDirection(const Polyline2& points, bool atStart, double reach)
{
  const std::size_t n = points.size();
  const Point2& end = atStart ? points.front() : points.back();
  Point2 from = atStart ? points[1] : points[n - 2];
  for (std::size_t k = 1; k < n; ++k)
  {
    from = atStart ? points[k] : points[n - 1 - k];
    if (Distance(from, end) >= reach)
    {
      break;
    }
  }
  const double length = Distance(from, end);
  return { (end[0] - from[0]) / length, (end[1] - from[1]) / length };
}
}

IndexedMesh SweptStrokeSurface(const Stroke& stroke, const double bounds[6],
                               const StrokeSurfaceOptions& options)
{
  if (!(bounds[1] >= bounds[0] && bounds[3] >= bounds[2] && bounds[5] >= bounds[4]))
  {
    throw InputError("cut: the model's bounding box is empty");
  }
  const CameraFrame frame(stroke.Camera);
  const bool closed = stroke.IsClosed();

  Polyline2 points;
  for (const Point2& p : stroke.Points)
  {
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]))
    {
      throw InputError("stroke: a point is not finite");
    }
    if (points.empty() || Distance(points.back(), p) > 1e-9)
    {
      points.push_back(p);
    }
  }
  if (closed && points.size() > 1 && Distance(points.front(), points.back()) <= 1e-9)
  {
    points.pop_back();
  }
  if (points.size() < (closed ? 3u : 2u))
  {
    throw InputError("stroke: a cut needs at least " + std::to_string(closed ? 3 : 2) +
                     " distinct points");
  }
  if (options.Spacing > 0)
  {
    points = ResampleEvenly(points, options.Spacing, closed);
    if (points.size() < (closed ? 3u : 2u))
    {
      throw InputError("stroke: too short to cut with");
    }
  }
  if (SelfIntersects(points, closed))
  {
    throw InputError("stroke: it crosses itself; a cutting stroke must not");
  }

  // Depth range and screen extent of the box.
  double nearDepth = 0, farDepth = 0;
  double lo[2] = { 0, 0 }, hi[2] = { 0, 0 };
  for (const Point2& p : points)
  {
    for (int k = 0; k < 2; ++k)
    {
      lo[k] = (&p == &points.front()) ? p[k] : std::min(lo[k], p[k]);
      hi[k] = (&p == &points.front()) ? p[k] : std::max(hi[k], p[k]);
    }
  }
  const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
                                    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
                                    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  for (int c = 0; c < 8; ++c)
  {
    const Vec3 corner{ bounds[c & 1], bounds[2 + ((c >> 1) & 1)], bounds[4 + ((c >> 2) & 1)] };
    const double depth = frame.Depth(corner);
    nearDepth = c == 0 ? depth : std::min(nearDepth, depth);
    farDepth = c == 0 ? depth : std::max(farDepth, depth);
    if (frame.IsParallel() || depth > 0)
    {
      const auto d = frame.Project(corner);
      for (int k = 0; k < 2; ++k)
      {
        lo[k] = std::min(lo[k], d[k]);
        hi[k] = std::max(hi[k], d[k]);
      }
    }
  }
  const double margin = std::max(options.Margin, 0.0) * std::max(diagonal, 1e-12);
  nearDepth -= margin;
  farDepth += margin;
  if (!frame.IsParallel())
  {
    if (farDepth <= 0)
    {
      throw InputError("stroke: the model lies behind the camera");
    }
    nearDepth = std::max(nearDepth, 1e-3 * std::max(diagonal, 1e-12));
  }

  if (!closed)
  {
    // Extend both ends well past everything on screen, so the surface cuts through.
    const double extent = 2.0 * std::hypot(hi[0] - lo[0], hi[1] - lo[1]) + 100.0;
    const double reach = std::max(options.Spacing, 1.0) * 3.0;
    const Point2 startDirection = EndDirection(points, true, reach);
    const Point2 endDirection = EndDirection(points, false, reach);
    points.insert(points.begin(),
                  { points.front()[0] + extent * startDirection[0],
                    points.front()[1] + extent * startDirection[1] });
    points.push_back(
      { points.back()[0] + extent * endDirection[0], points.back()[1] + extent * endDirection[1] });
    if (SelfIntersects(points, false))
    {
      throw InputError("stroke: its ends, extended past the model, cross the stroke");
    }
  }

  IndexedMesh surface;
  const int n = static_cast<int>(points.size());
  surface.Points.reserve(2 * n);
  for (const Point2& p : points)
  {
    surface.Points.push_back(frame.PointAtDepth(p[0], p[1], nearDepth));
    surface.Points.push_back(frame.PointAtDepth(p[0], p[1], farDepth));
  }
  const int segments = closed ? n : n - 1;
  surface.Triangles.reserve(2 * segments);
  for (int j = 0; j < segments; ++j)
  {
    const int k = (j + 1) % n;
    // Near j, far k, near k, and near j, far j, far k: normals to the right of the stroke.
    surface.Triangles.push_back({ 2 * j, 2 * k + 1, 2 * k });
    surface.Triangles.push_back({ 2 * j, 2 * j + 1, 2 * k + 1 });
  }
  surface.Patches.assign(surface.Triangles.size(), CapPatch);
  return surface;
}
}
