// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgSketchProjection.h"

#include "pvgError.h"

#include <vtkMath.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pvg
{
VoxelBox PointsToVoxels(const SketchGrid& grid, const std::vector<Vec3>& points, int margin)
{
  Vec3 lo{ std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
           std::numeric_limits<double>::max() };
  Vec3 hi{ -lo[0], -lo[1], -lo[2] };
  for (const Vec3& p : points)
  {
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::min(lo[a], p[a]);
      hi[a] = std::max(hi[a], p[a]);
    }
  }
  if (points.empty())
  {
    return VoxelBox();
  }
  return grid.BoxOfWorld(lo, hi, margin);
}

VoxelBox ScreenBoxToVoxels(const SketchGrid& grid, const CameraFrame& frame, double x0, double y0,
                           double x1, double y1, double near, double far)
{
  near = std::max(near, 1e-6);
  if (far <= near)
  {
    return VoxelBox();
  }
  std::vector<Vec3> corners;
  for (double depth : { near, far })
  {
    for (double x : { x0, x1 })
    {
      for (double y : { y0, y1 })
      {
        corners.push_back(frame.PointAtDepth(x, y, depth));
      }
    }
  }
  return PointsToVoxels(grid, corners, 2);
}

namespace
{
// Entry and exit parameters of a ray in the cube [-1, 1]^3; false when it misses.
bool ClipToCube(const Ray& ray, double& t0, double& t1)
{
  t0 = 0.0;
  t1 = std::numeric_limits<double>::max();
  for (int a = 0; a < 3; ++a)
  {
    if (std::abs(ray.Direction[a]) < 1e-12)
    {
      if (ray.Origin[a] < -1.0 || ray.Origin[a] > 1.0)
      {
        return false;
      }
      continue;
    }
    double ta = (-1.0 - ray.Origin[a]) / ray.Direction[a],
           tb = (1.0 - ray.Origin[a]) / ray.Direction[a];
    if (ta > tb)
    {
      std::swap(ta, tb);
    }
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t0 <= t1;
}
}

std::optional<Vec3> PickSurface(const SketchGrid& grid, const CameraFrame& frame, double x,
                                double y)
{
  const Ray ray = frame.RayThrough(x, y);
  double t0, t1;
  if (!ClipToCube(ray, t0, t1))
  {
    return std::nullopt;
  }
  const double step = grid.Spacing() * 0.5;
  auto solid = [&](double t) {
    return grid.AtWorld(Add(ray.Origin, Scale(ray.Direction, t))) == VoxelActive;
  };
  for (double t = t0; t <= t1; t += step)
  {
    if (solid(t))
    {
      double a = std::max(t0, t - step), b = t;
      for (int it = 0; it < 8 && !solid(a); ++it)
      {
        const double m = 0.5 * (a + b);
        (solid(m) ? b : a) = m;
      }
      return Add(ray.Origin, Scale(ray.Direction, 0.5 * (a + b)));
    }
  }
  return std::nullopt;
}

std::vector<Vec3> StrokeOnSurface(const SketchGrid& grid, const Stroke& stroke,
                                  const std::string& what, double spacing)
{
  const CameraFrame frame(stroke.Camera);
  const Polyline2 points = ResampleEvenly(stroke.Points, spacing, stroke.IsClosed());
  std::vector<Vec3> hits;
  for (const Point2& p : points)
  {
    if (const auto hit = PickSurface(grid, frame, p[0], p[1]))
    {
      hits.push_back(*hit);
    }
  }
  if (points.empty() || hits.size() * 10 < points.size() * 9)
  {
    throw InputError(what + " is not on the model (" + std::to_string(points.size() - hits.size()) +
                     " of " + std::to_string(points.size()) + " points miss the surface)");
  }
  return hits;
}

namespace
{
// Extends an end of a polyline from `tip` along `direction` (unit) to the border of `rect`.
Point2 ToBorder(const Point2& tip, const Point2& direction, const double rect[4])
{
  double t = std::numeric_limits<double>::max();
  for (int a = 0; a < 2; ++a)
  {
    if (direction[a] > 1e-12)
    {
      t = std::min(t, (rect[2 * a + 1] - tip[a]) / direction[a]);
    }
    else if (direction[a] < -1e-12)
    {
      t = std::min(t, (rect[2 * a] - tip[a]) / direction[a]);
    }
  }
  t = std::max(0.0, t);
  return { tip[0] + t * direction[0], tip[1] + t * direction[1] };
}

// Position along the border of rect counter-clockwise from its bottom-left corner.
double BorderParameter(const Point2& p, const double rect[4])
{
  const double w = rect[1] - rect[0], h = rect[3] - rect[2];
  const double dx[4] = { std::abs(p[1] - rect[2]), std::abs(p[0] - rect[1]),
                         std::abs(p[1] - rect[3]), std::abs(p[0] - rect[0]) };
  const int side = int(std::min_element(dx, dx + 4) - dx);
  switch (side)
  {
    case 0:
      return std::clamp(p[0] - rect[0], 0.0, w);
    case 1:
      return w + std::clamp(p[1] - rect[2], 0.0, h);
    case 2:
      return w + h + std::clamp(rect[1] - p[0], 0.0, w);
    default:
      return 2 * w + h + std::clamp(rect[3] - p[1], 0.0, h);
  }
}

Point2 EndDirection(const Polyline2& points, bool atEnd)
{
  // Direction over the last ~15 pixels of the stroke, pointing outwards.
  const std::size_t n = points.size();
  const Point2& tip = atEnd ? points[n - 1] : points[0];
  Point2 back = tip;
  for (std::size_t s = 1; s < n; ++s)
  {
    back = atEnd ? points[n - 1 - s] : points[s];
    if (std::hypot(tip[0] - back[0], tip[1] - back[1]) >= 15.0)
    {
      break;
    }
  }
  const double len = std::hypot(tip[0] - back[0], tip[1] - back[1]);
  if (len < 1e-9)
  {
    return { 0.0, 0.0 };
  }
  return { (tip[0] - back[0]) / len, (tip[1] - back[1]) / len };
}

bool RayIntersection(const Point2& p, const Point2& d, const Point2& q, const Point2& e, double& s,
                     double& t)
{
  const double den = d[0] * e[1] - d[1] * e[0];
  if (std::abs(den) < 1e-12)
  {
    return false;
  }
  const double wx = q[0] - p[0], wy = q[1] - p[1];
  s = (wx * e[1] - wy * e[0]) / den;
  t = (wx * d[1] - wy * d[0]) / den;
  return s > 0.0 && t > 0.0;
}
}

Mask2 LeftOfStroke(const SketchGrid& grid, const Stroke& stroke)
{
  Polyline2 points;
  for (const Point2& p : stroke.Points)
  {
    if (points.empty() || std::hypot(p[0] - points.back()[0], p[1] - points.back()[1]) > 1e-9)
    {
      points.push_back(p);
    }
  }
  if (points.size() < 2 || PolylineLength(points, false) < 2.0)
  {
    throw InputError("the cutting stroke has no length");
  }
  const CameraFrame frame(stroke.Camera);
  const double width = stroke.Camera.WindowSize[0], height = stroke.Camera.WindowSize[1];
  // The mask covers the screen and the projection of the grid's cube (in front of the eye).
  double rect[4] = { 0.0, width, 0.0, height };
  for (int c = 0; c < 8; ++c)
  {
    const Vec3 corner{ c & 1 ? 1.0 : -1.0, c & 2 ? 1.0 : -1.0, c & 4 ? 1.0 : -1.0 };
    if (frame.Depth(corner) > 1e-6)
    {
      const auto p = frame.Project(corner);
      rect[0] = std::min(rect[0], p[0]);
      rect[1] = std::max(rect[1], p[0]);
      rect[2] = std::min(rect[2], p[1]);
      rect[3] = std::max(rect[3], p[1]);
    }
  }
  for (int a = 0; a < 4; ++a)
  {
    rect[a] =
      std::clamp(rect[a], -8.0 * (width + height), 9.0 * (width + height)) + (a % 2 ? 2.0 : -2.0);
  }
  const double screen[4] = { 0.0, width, 0.0, height };

  const Point2 dStart = EndDirection(points, false), dEnd = EndDirection(points, true);
  Polyline2 polygon;
  bool loop = false;
  double s = 0.0, t = 0.0;
  if (RayIntersection(points.front(), dStart, points.back(), dEnd, s, t))
  {
    const Point2 meet{ points.front()[0] + s * dStart[0], points.front()[1] + s * dStart[1] };
    loop =
      meet[0] >= screen[0] && meet[0] <= screen[1] && meet[1] >= screen[2] && meet[1] <= screen[3];
    if (loop)
    {
      polygon.push_back(meet);
      polygon.insert(polygon.end(), points.begin(), points.end());
    }
  }
  if (!loop)
  {
    const Point2 start = ToBorder(points.front(), dStart, rect),
                 end = ToBorder(points.back(), dEnd, rect);
    polygon.push_back(start);
    polygon.insert(polygon.end(), points.begin(), points.end());
    polygon.push_back(end);
    // Around the border counter-clockwise from the end back to the start: the left side.
    const double perimeter = 2.0 * ((rect[1] - rect[0]) + (rect[3] - rect[2]));
    const double from = BorderParameter(end, rect);
    double to = BorderParameter(start, rect);
    if (to <= from)
    {
      to += perimeter;
    }
    const double cornerAt[4] = { rect[1] - rect[0], (rect[1] - rect[0]) + (rect[3] - rect[2]),
                                 2 * (rect[1] - rect[0]) + (rect[3] - rect[2]), perimeter };
    const Point2 corners[4] = {
      { rect[1], rect[2] }, { rect[1], rect[3] }, { rect[0], rect[3] }, { rect[0], rect[2] }
    };
    for (int lap = 0; lap < 2; ++lap)
    {
      for (int c = 0; c < 4; ++c)
      {
        const double at = cornerAt[c] + lap * perimeter;
        if (at > from && at < to)
        {
          polygon.push_back(corners[c]);
        }
      }
    }
  }
  // Cells of about a pixel, coarser when the grid projects far beyond the screen.
  const double extent = std::max(rect[1] - rect[0], rect[3] - rect[2]);
  const double cell = std::max(1.0, extent / 4096.0);
  Mask2 mask;
  mask.X0 = rect[0];
  mask.Y0 = rect[2];
  mask.Cell = cell;
  mask.Resize(int(std::ceil((rect[1] - rect[0]) / cell)),
              int(std::ceil((rect[3] - rect[2]) / cell)), 0);
  FillEvenOdd(mask, { polygon });
  if (loop && SignedArea(polygon) < 0.0)
  {
    // A clockwise loop has its left side outside.
    for (std::uint8_t& v : mask.Values)
    {
      v = !v;
    }
  }
  return mask;
}

VoxelCameraMap::VoxelCameraMap(const SketchGrid& grid, const CameraFrame& frame)
{
  const Vec3 origin = Sub(grid.World(0, 0, 0), frame.Eye());
  this->Base = { Dot(origin, frame.Right()), Dot(origin, frame.Up()),
                 Dot(origin, frame.ViewDirection()) };
  for (int a = 0; a < 3; ++a)
  {
    Vec3 axis = { 0.0, 0.0, 0.0 };
    axis[a] = grid.Spacing();
    this->Step[a] = { Dot(axis, frame.Right()), Dot(axis, frame.Up()),
                      Dot(axis, frame.ViewDirection()) };
  }
}

bool ScreenBoundsOfBox(const CameraFrame& frame, const VoxelCameraMap& map, const int lo[3],
                       const int hi[3], double screen[4], double depth[2])
{
  screen[0] = screen[1] = depth[0] = 1e300;
  screen[2] = screen[3] = depth[1] = -1e300;
  for (int corner = 0; corner < 8; ++corner)
  {
    const Vec3 c = map.At(corner & 1 ? hi[0] : lo[0], corner & 2 ? hi[1] : lo[1],
                          corner & 4 ? hi[2] : lo[2]);
    if (!(c[2] > 0.0))
    {
      return false;
    }
    const auto p = frame.ProjectCameraCoordinates(c[0], c[1], c[2]);
    screen[0] = std::min(screen[0], p[0]);
    screen[1] = std::min(screen[1], p[1]);
    screen[2] = std::max(screen[2], p[0]);
    screen[3] = std::max(screen[3], p[1]);
    depth[0] = std::min(depth[0], c[2]);
    depth[1] = std::max(depth[1], c[2]);
  }
  return true;
}

std::size_t ApplyScreenRegion(SketchGrid& grid, const Camera& camera, const Mask2& region,
                              std::uint8_t from, std::uint8_t to, bool inside)
{
  const CameraFrame frame(camera);
  const std::uint8_t hit = inside ? 1 : 0;
  const VoxelCameraMap map(grid, frame);
  const auto change = [&](std::uint8_t old) -> bool {
    return !(old == VoxelEmpty || old == to || (from != 0 && old != from));
  };
  // A brick whose screen rectangle sees only `hit` cells of the region changes throughout, one
  // that sees none of them not at all (Lookup reads the cell holding a point; the rectangle is
  // widened by a cell for rounding, and cells beyond the raster read as 1 - hit).
  const auto classify = [&](const int* lo, const int* hi) -> BrickCover {
    double screen[4], depth[2];
    if (!ScreenBoundsOfBox(frame, map, lo, hi, screen, depth))
    {
      return BrickCover::Partial;
    }
    const double c = region.Cell;
    const int x0 = int(std::floor((screen[0] - region.X0) / c)) - 1,
              x1 = int(std::floor((screen[2] - region.X0) / c)) + 1,
              y0 = int(std::floor((screen[1] - region.Y0) / c)) - 1,
              y1 = int(std::floor((screen[3] - region.Y0) / c)) + 1;
    const bool beyond = x0 < 0 || y0 < 0 || x1 >= region.Width || y1 >= region.Height;
    bool anyHit = false, anyMiss = beyond;
    for (int y = std::max(0, y0); y <= std::min(region.Height - 1, y1) && !(anyHit && anyMiss); ++y)
    {
      const std::uint8_t* row = &region.Values[std::size_t(y) * region.Width];
      for (int x = std::max(0, x0); x <= std::min(region.Width - 1, x1); ++x)
      {
        if (row[x] == hit)
        {
          anyHit = true;
        }
        else
        {
          anyMiss = true;
        }
      }
    }
    return !anyHit ? BrickCover::Outside : !anyMiss ? BrickCover::Inside : BrickCover::Partial;
  };
  return grid.ModifyBricks(
    grid.All(), classify,
    [&](int i, int j, int k, std::uint8_t old) -> std::uint8_t {
      if (!change(old))
      {
        return old;
      }
      const Vec3 c = map.At(i, j, k);
      if (c[2] <= 0.0)
      {
        return old;
      }
      const auto screen = frame.ProjectCameraCoordinates(c[0], c[1], c[2]);
      return region.Lookup(screen[0], screen[1], 1 - hit) == hit ? to : old;
    },
    [&](std::uint8_t old) -> std::uint8_t { return change(old) ? to : old; }, true);
}

void FitPlane(const std::vector<Vec3>& points, Vec3& centroid, Vec3& normal)
{
  centroid = { 0.0, 0.0, 0.0 };
  for (const Vec3& p : points)
  {
    centroid = Add(centroid, p);
  }
  centroid = Scale(centroid, 1.0 / std::max<std::size_t>(1, points.size()));
  double c[3][3] = { { 0 } };
  for (const Vec3& p : points)
  {
    const Vec3 d = Sub(p, centroid);
    for (int a = 0; a < 3; ++a)
    {
      for (int b = 0; b < 3; ++b)
      {
        c[a][b] += d[a] * d[b];
      }
    }
  }
  double* rows[3] = { c[0], c[1], c[2] };
  double w[3], v0[3], v1[3], v2[3];
  double* vectors[3] = { v0, v1, v2 };
  vtkMath::Jacobi(rows, w, vectors);
  // Eigenvalues sorted decreasing; eigenvectors are the columns.
  normal = { vectors[0][2], vectors[1][2], vectors[2][2] };
}
}
