// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgSketchExtrude.h"

#include "pvgError.h"
#include "pvgSketchProjection.h"
#include "pvgSketchRaster.h"

#include <cmath>
#include <limits>

namespace pvg
{
ContourFrame FrameContour(const SketchGrid& grid, const std::vector<Stroke>& contours,
                          const Camera& second, const std::string& what)
{
  if (contours.empty())
  {
    throw InputError(what + ": no contour");
  }
  ContourFrame frame;
  frame.Spacing = grid.Spacing();
  double largest = -1.0;
  for (std::size_t c = 0; c < contours.size(); ++c)
  {
    const Stroke& contour = contours[c];
    const std::string name =
      what + ": contour" + (contours.size() > 1 ? " " + std::to_string(c + 1) : "");
    if (contour.Points.size() < 3 || !contour.IsClosed())
    {
      throw InputError(name + " is not closed (its ends must be within 20 pixels)");
    }
    if (SelfIntersects(contour.Points, true))
    {
      throw InputError(name + " crosses itself");
    }
    frame.Contours.push_back(StrokeOnSurface(grid, contour, name));
    const double area = std::abs(SignedArea(contour.Points));
    if (area > largest)
    {
      largest = area;
      frame.Outer = c;
    }
  }
  const CameraFrame first(contours[frame.Outer].Camera);
  FitPlane(frame.Contours[frame.Outer], frame.Origin, frame.Normal);
  if (Dot(frame.Normal, first.ViewDirection()) > 0.0)
  {
    frame.Normal = Scale(frame.Normal, -1.0);
  }
  const CameraFrame view(second);
  frame.W = view.ViewDirection();
  const Vec3 t = Sub(frame.Normal, Scale(frame.W, Dot(frame.Normal, frame.W)));
  if (Norm(t) < 0.5)
  {
    throw InputError(
      what +
      ": the second view does not see the contour edge-on (turn the model about 90 degrees)");
  }
  frame.T = Normalized(t);
  frame.U = Normalized(Cross(frame.T, frame.W));
  frame.PixelSize = view.WorldPerPixel(view.Depth(frame.Origin));
  return frame;
}

Polyline2 StrokeInFrame(const ContourFrame& frame, const Stroke& stroke)
{
  const CameraFrame view(stroke.Camera);
  const double depth = view.Depth(frame.Origin);
  Polyline2 points;
  for (const Point2& p : stroke.Points)
  {
    const Vec3 d = Sub(view.PointAtDepth(p[0], p[1], depth), frame.Origin);
    points.push_back({ Dot(d, frame.U), Dot(d, frame.T) });
  }
  return points;
}

namespace
{
struct ContourEnds
{
  Point2 A, B;      ///< (u, t) of the projected contour's ends
  double Width = 0; ///< u extent
};

ContourEnds EndsOf(const ContourFrame& frame)
{
  ContourEnds ends;
  double lo = std::numeric_limits<double>::max(), hi = -lo;
  for (const Vec3& p : frame.Contours[frame.Outer])
  {
    const Vec3 d = Sub(p, frame.Origin);
    const double u = Dot(d, frame.U), t = Dot(d, frame.T);
    if (u < lo)
    {
      lo = u;
      ends.A = { u, t };
    }
    if (u > hi)
    {
      hi = u;
      ends.B = { u, t };
    }
  }
  ends.Width = hi - lo;
  return ends;
}

double Distance(const Point2& a, const Point2& b)
{
  return std::hypot(a[0] - b[0], a[1] - b[1]);
}
}

bool EndsNearContour(const ContourFrame& frame, const Stroke& silhouette, double tolerance)
{
  const ContourEnds ends = EndsOf(frame);
  const Polyline2 s = StrokeInFrame(frame, silhouette);
  if (s.size() < 2)
  {
    return false;
  }
  const double tol = std::max(tolerance * ends.Width, 20.0 * frame.PixelSize);
  const bool direct = Distance(s.front(), ends.A) < tol && Distance(s.back(), ends.B) < tol;
  const bool swapped = Distance(s.front(), ends.B) < tol && Distance(s.back(), ends.A) < tol;
  return direct || swapped;
}

namespace
{
// The u interval of a polygon on horizontal lines t = t0 + (b + 0.5) * bin.
struct Intervals
{
  double T0 = 0.0, Bin = 1.0;
  std::vector<double> Lo, Hi; ///< Lo > Hi: no interval
  double MaxWidth = 0.0;
  double MinU = std::numeric_limits<double>::max(), MaxU = -std::numeric_limits<double>::max();

  bool At(double t, double& lo, double& hi) const
  {
    const long b = std::lround(std::floor((t - this->T0) / this->Bin));
    if (b < 0 || b >= long(this->Lo.size()) || this->Lo[b] > this->Hi[b])
    {
      return false;
    }
    lo = this->Lo[b];
    hi = this->Hi[b];
    return true;
  }
};

Intervals Slice(const Polyline2& polygon, double bin)
{
  Intervals intervals;
  double tmin = std::numeric_limits<double>::max(), tmax = -tmin;
  for (const Point2& p : polygon)
  {
    tmin = std::min(tmin, p[1]);
    tmax = std::max(tmax, p[1]);
  }
  intervals.T0 = tmin;
  intervals.Bin = bin;
  const std::size_t count = std::size_t(std::ceil((tmax - tmin) / bin)) + 1;
  intervals.Lo.assign(count, 1.0);
  intervals.Hi.assign(count, -1.0);
  const std::size_t n = polygon.size();
  for (std::size_t b = 0; b < count; ++b)
  {
    const double t = tmin + (b + 0.5) * bin;
    double lo = std::numeric_limits<double>::max(), hi = -lo;
    for (std::size_t i = 0; i < n; ++i)
    {
      const Point2& p = polygon[i];
      const Point2& q = polygon[(i + 1) % n];
      if ((p[1] <= t) != (q[1] <= t))
      {
        const double u = p[0] + (t - p[1]) / (q[1] - p[1]) * (q[0] - p[0]);
        lo = std::min(lo, u);
        hi = std::max(hi, u);
      }
    }
    if (lo < hi)
    {
      intervals.Lo[b] = lo;
      intervals.Hi[b] = hi;
      intervals.MaxWidth = std::max(intervals.MaxWidth, hi - lo);
      intervals.MinU = std::min(intervals.MinU, lo);
      intervals.MaxU = std::max(intervals.MaxU, hi);
    }
  }
  return intervals;
}

// Distance from `start` along `direction` through solid voxels to the first empty one after
// them (the far surface); the cube's border when the model goes on to it.
double FarSurface(const SketchGrid& grid, const Vec3& start, const Vec3& direction)
{
  const double step = grid.Spacing() * 0.5;
  bool inside = false;
  double s = 0.0;
  for (; s < 4.0; s += step)
  {
    const Vec3 p = Add(start, Scale(direction, s));
    if (std::abs(p[0]) > 1.0 || std::abs(p[1]) > 1.0 || std::abs(p[2]) > 1.0)
    {
      break;
    }
    const bool solid = grid.AtWorld(p) != VoxelEmpty;
    if (solid)
    {
      inside = true;
    }
    else if (inside)
    {
      return s;
    }
  }
  return s;
}
}

ExtrudeResult ApplyExtrude(SketchGrid& grid, const Stroke& contour, const Stroke& silhouette,
                           const ExtrudeOptions& options)
{
  if (silhouette.Points.size() < 2)
  {
    throw InputError("extrude: the silhouette has fewer than 2 points");
  }
  const bool loop = silhouette.IsClosed();
  if (loop && SelfIntersects(silhouette.Points, true))
  {
    throw InputError("extrude: the loop crosses itself");
  }
  const ContourFrame frame = FrameContour(grid, { contour }, silhouette.Camera, "extrude");
  const double h = grid.Spacing();
  Polyline2 shape = StrokeInFrame(frame, silhouette);

  ExtrudeResult result;
  const ContourEnds ends = EndsOf(frame);
  if (ends.Width < 2.0 * h)
  {
    throw InputError("extrude: the contour is too small (under two voxels across)");
  }
  double cu = 0.5 * (ends.A[0] + ends.B[0]);
  if (loop)
  {
    if (!InsidePolygon(shape, { cu, 0.0 }))
    {
      throw InputError("extrude: the loop does not surround the projected contour");
    }
    result.Type = ExtrudeResult::Loop;
  }
  else
  {
    if (!EndsNearContour(frame, silhouette, options.EndTolerance))
    {
      throw InputError(
        "extrude: the silhouette's ends are not near the ends of the projected contour "
        "(a path away from the contour is a sweep)");
    }
    double extreme = 0.0;
    for (const Point2& p : shape)
    {
      if (std::abs(p[1]) > std::abs(extreme))
      {
        extreme = p[1];
      }
    }
    result.Type = extreme >= 0.0 ? ExtrudeResult::Add : ExtrudeResult::Dig;
  }

  // Depth control: a dig stops WallVoxels short of the far surface unless it may pierce.
  if (result.Type == ExtrudeResult::Dig && !options.Pierce)
  {
    double deepest = 0.0;
    for (const Point2& p : shape)
    {
      deepest = std::min(deepest, p[1]);
    }
    const double far = FarSurface(grid, frame.Origin, Scale(frame.T, -1.0));
    const double allowed = far - options.WallVoxels * h;
    if (allowed < h)
    {
      throw InputError("extrude: the model is too thin here to dig without piercing its far wall");
    }
    if (-deepest > allowed)
    {
      result.DepthScale = allowed / -deepest;
      for (Point2& p : shape)
      {
        if (p[1] < 0.0)
        {
          p[1] *= result.DepthScale;
        }
      }
    }
  }

  // The contour's cross-section in (u, w), and the silhouette's width per height t.
  Polyline2 section;
  double wlo = std::numeric_limits<double>::max(), whi = -wlo, tlo = wlo, thi = -wlo;
  for (const Vec3& p : frame.Contours[0])
  {
    const Vec3 d = Sub(p, frame.Origin);
    section.push_back({ Dot(d, frame.U), Dot(d, frame.W) });
    wlo = std::min(wlo, section.back()[1]);
    whi = std::max(whi, section.back()[1]);
    tlo = std::min(tlo, Dot(d, frame.T));
    thi = std::max(thi, Dot(d, frame.T));
  }
  Mask2 sectionMask = MaskAround({ section }, h * 0.25, 2);
  FillEvenOdd(sectionMask, { section });
  const double wc = 0.5 * (wlo + whi), halfWidth = 0.5 * ends.Width;
  const Intervals slices = Slice(shape, h * 0.5);
  if (slices.MaxWidth <= 0.0)
  {
    throw InputError("extrude: the silhouette encloses no area");
  }
  // Heights beyond the silhouette's base (between the curved surface and the contour's
  // plane) take the base's interval, so that a protrusion meets the surface.
  double baseLo = 0.0, baseHi = 0.0, baseT = 0.0, extendLo = slices.T0,
         extendHi = slices.T0 + slices.Bin * slices.Lo.size();
  bool base = false;
  if (result.Type != ExtrudeResult::Loop)
  {
    const long count = long(slices.Lo.size());
    for (long s = 0; s < count && !base; ++s)
    {
      const long b = result.Type == ExtrudeResult::Add ? s : count - 1 - s;
      if (slices.Lo[b] < slices.Hi[b])
      {
        base = true;
        baseLo = slices.Lo[b];
        baseHi = slices.Hi[b];
        baseT = slices.T0 + (b + 0.5) * slices.Bin;
      }
    }
    if (result.Type == ExtrudeResult::Add)
    {
      extendLo = std::min(extendLo, tlo - 2.0 * h);
    }
    else
    {
      // A dig opens through the cap the contour encloses (the surface bulges above the
      // contour's plane): measure it along the normal from the centre.
      double cap = 0.0;
      while (cap < 2.0 && grid.AtWorld(Add(frame.Origin, Scale(frame.T, cap))) != VoxelEmpty)
      {
        cap += 0.5 * h;
      }
      extendHi = std::max(extendHi, std::max(thi, cap) + 2.0 * h);
    }
  }
  const double maxScale = slices.MaxWidth / (2.0 * halfWidth);
  const double wHalf = 0.5 * (whi - wlo) * maxScale + 2.0 * h;
  std::vector<Vec3> corners;
  for (double u : { std::min(slices.MinU, baseLo), std::max(slices.MaxU, baseHi) })
  {
    for (double t : { extendLo, extendHi })
    {
      for (double w : { wc - wHalf, wc + wHalf })
      {
        corners.push_back(
          Add(frame.Origin, Add(Scale(frame.U, u), Add(Scale(frame.T, t), Scale(frame.W, w)))));
      }
    }
  }
  const VoxelBox box = PointsToVoxels(grid, corners, 2);
  const bool add = result.Type == ExtrudeResult::Add;
  const ExtrudeResult::Kind kind = result.Type;
  auto inside = [&](const Vec3& p) {
    const Vec3 d = Sub(p, frame.Origin);
    const double t = Dot(d, frame.T);
    if (t < extendLo || t > extendHi)
    {
      return false;
    }
    double lo, hi;
    if (!slices.At(t, lo, hi))
    {
      if (!base || (kind == ExtrudeResult::Add ? t > baseT : t < baseT))
      {
        return false;
      }
      lo = baseLo;
      hi = baseHi;
    }
    const double scale = (hi - lo) / (2.0 * halfWidth);
    if (scale <= 1e-9)
    {
      return false;
    }
    const double u = cu + (Dot(d, frame.U) - 0.5 * (lo + hi)) / scale;
    const double w = wc + (Dot(d, frame.W) - wc) / scale;
    return sectionMask.Lookup(u, w, 0) != 0;
  };
  result.Changed = grid.Modify(
    box,
    [&](int i, int j, int k, std::uint8_t old) -> std::uint8_t {
      if (add ? old != VoxelEmpty : old == VoxelEmpty)
      {
        return old;
      }
      if (!inside(grid.World(i, j, k)))
      {
        return old;
      }
      return add ? VoxelActive : VoxelEmpty;
    },
    !add);
  return result;
}
}
