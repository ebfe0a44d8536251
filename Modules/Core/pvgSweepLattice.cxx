// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgSweepLattice.h"

#include "pvgError.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

namespace pvg
{
namespace
{
bool InsideBox(const Vec3& p, const double b[6])
{
  return p[0] > b[0] && p[0] < b[1] && p[1] > b[2] && p[1] < b[3] && p[2] > b[4] && p[2] < b[5];
}

// Slab test: does the ray (t >= 0) pass through the box?
bool RayHitsBox(const Ray& ray, const double b[6])
{
  double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a)
  {
    const double lo = b[2 * a], hi = b[2 * a + 1];
    if (std::abs(ray.Direction[a]) < 1e-300)
    {
      if (ray.Origin[a] < lo || ray.Origin[a] > hi)
      {
        return false;
      }
      continue;
    }
    double ta = (lo - ray.Origin[a]) / ray.Direction[a];
    double tb = (hi - ray.Origin[a]) / ray.Direction[a];
    if (ta > tb)
    {
      std::swap(ta, tb);
    }
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1)
    {
      return false;
    }
  }
  return true;
}
}

SweepLattice BuildSweepLattice(const Stroke& stroke, const double bounds[6],
                               const SweepOptions& options)
{
  if (stroke.Points.size() < 2)
  {
    throw InputError("the stroke has " + std::to_string(stroke.Points.size()) +
                     " point(s); at least 2 are needed");
  }
  // VTK marks empty bounds as min > max; a single slice (min == max on one axis) is fine.
  if (!(bounds[1] >= bounds[0] && bounds[3] >= bounds[2] && bounds[5] >= bounds[4]) ||
      (bounds[1] == bounds[0] && bounds[3] == bounds[2] && bounds[5] == bounds[4]))
  {
    throw InputError("the volume is empty (no bounds to sweep through)");
  }
  if (!(options.StepFraction > 0.0))
  {
    throw InputError("the lattice step fraction must be positive");
  }
  const CameraFrame frame(stroke.Camera);
  if (InsideBox(frame.Eye(), bounds))
  {
    throw InputError("the camera is inside the volume; move it out to draw a stroke");
  }

  SweepLattice lattice;
  lattice.Closed = stroke.IsClosed();

  // Bounding sphere, and the depth range the volume's corners occupy in front of the camera.
  const Vec3 center{ 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
                     0.5 * (bounds[4] + bounds[5]) };
  const double diameter =
    std::sqrt(std::pow(bounds[1] - bounds[0], 2) + std::pow(bounds[3] - bounds[2], 2) +
              std::pow(bounds[5] - bounds[4], 2));
  lattice.Step = options.StepFraction * diameter;
  double nearDepth = std::numeric_limits<double>::infinity();
  double farDepth = -nearDepth;
  for (int c = 0; c < 8; ++c)
  {
    const Vec3 corner{ bounds[c & 1], bounds[2 + ((c >> 1) & 1)], bounds[4 + ((c >> 2) & 1)] };
    const double d = frame.Depth(corner);
    nearDepth = std::min(nearDepth, d);
    farDepth = std::max(farDepth, d);
  }
  if (farDepth <= 0.0)
  {
    throw InputError("the volume lies behind the camera");
  }
  // Part of the box may lie behind the eye: what is behind cannot be seen, so start just in front.
  nearDepth = std::max(nearDepth, 1e-3 * lattice.Step);
  lattice.NearDepth = nearDepth;
  lattice.DepthSamples = static_cast<int>(std::ceil((farDepth - nearDepth) / lattice.Step)) + 1;

  // Along the stroke the interval is one lattice step at the depth of the volume's centre.
  const double centerDepth = std::max(frame.Depth(center), nearDepth);
  lattice.PixelsPerStep = lattice.Step / frame.WorldPerPixel(centerDepth);
  // Bound the lattice before building any of it: a stroke far off screen or a camera whose
  // pixel covers almost nothing of the volume would otherwise resample into billions of
  // points before the size guard below is reached.
  double strokeLength = 0.0;
  for (std::size_t k = 1; k < stroke.Points.size(); ++k)
  {
    strokeLength += std::hypot(stroke.Points[k][0] - stroke.Points[k - 1][0],
                               stroke.Points[k][1] - stroke.Points[k - 1][1]);
  }
  if (lattice.Closed && stroke.Points.size() > 1)
  {
    strokeLength += std::hypot(stroke.Points.back()[0] - stroke.Points.front()[0],
                               stroke.Points.back()[1] - stroke.Points.front()[1]);
  }
  const double estimate = (strokeLength / lattice.PixelsPerStep + 2.0) * lattice.DepthSamples;
  if (!(lattice.PixelsPerStep > 0.0) || !std::isfinite(estimate) ||
      estimate > static_cast<double>(options.MaximumPoints))
  {
    char about[32];
    std::snprintf(about, sizeof(about), "%.3g", estimate);
    throw InputError(std::string("the sweep lattice would need about ") + about +
                     " points, more than the limit of " + std::to_string(options.MaximumPoints) +
                     " (the stroke is too long for this camera and volume)");
  }
  lattice.DisplayPoints = ResampleEvenly(stroke.Points, lattice.PixelsPerStep, lattice.Closed);
  if (lattice.DisplayPoints.size() < 2)
  {
    throw InputError("the stroke is shorter than one lattice step (" +
                     std::to_string(lattice.PixelsPerStep) + " pixels)");
  }
  lattice.StrokeSamples = static_cast<int>(lattice.DisplayPoints.size());

  bool anyHit = false;
  for (const Point2& p : lattice.DisplayPoints)
  {
    anyHit = anyHit || RayHitsBox(frame.RayThrough(p[0], p[1]), bounds);
  }
  if (!anyHit)
  {
    throw InputError("the stroke misses the volume: none of its points lies over the volume");
  }

  const std::size_t count = static_cast<std::size_t>(lattice.DepthSamples) *
    static_cast<std::size_t>(lattice.StrokeSamples);
  if (count > options.MaximumPoints)
  {
    throw InputError("the sweep lattice would need " + std::to_string(count) +
                     " points, more than the limit of " + std::to_string(options.MaximumPoints));
  }
  lattice.Points.resize(count);
  lattice.Normals.resize(count);
  const int nx = lattice.DepthSamples;
  const int ny = lattice.StrokeSamples;
  for (int j = 0; j < ny; ++j)
  {
    const Point2& p = lattice.DisplayPoints[j];
    for (int i = 0; i < nx; ++i)
    {
      lattice.Points[lattice.Index(i, j)] = frame.PointAtDepth(p[0], p[1], lattice.DepthOf(i));
    }
  }

  // N = dL/dx x dL/dy: along depth crossed with along the stroke. With dL/dx the view ray and
  // dL/dy the stroke's tangent, this points to the right of the drawing direction on screen.
  // The direction is the same at every depth of a column (rays through one pixel are straight),
  // so it is computed once per column at the centre depth.
  auto columnPoint = [&](int j) {
    const Point2& q = lattice.DisplayPoints[j];
    return frame.PointAtDepth(q[0], q[1], centerDepth);
  };
  for (int j = 0; j < ny; ++j)
  {
    int previous = j - 1, next = j + 1;
    if (lattice.Closed)
    {
      previous = (j + ny - 1) % ny;
      next = (j + 1) % ny;
    }
    else
    {
      previous = std::max(previous, 0);
      next = std::min(next, ny - 1);
    }
    const Vec3 tangent = Sub(columnPoint(next), columnPoint(previous));
    const Point2& q = lattice.DisplayPoints[j];
    const Vec3 along = frame.RayThrough(q[0], q[1]).Direction;
    const Vec3 normal = Normalized(Cross(along, tangent));
    for (int i = 0; i < nx; ++i)
    {
      lattice.Normals[lattice.Index(i, j)] = normal;
    }
  }
  return lattice;
}
}
