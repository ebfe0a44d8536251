// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgStrokeConstraints.h"
#include "pvgLargeBuffer.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <cmath>

namespace pvg
{
StrokeConstraints OffsetPath(const std::vector<Vec3>& path, bool closed, bool insideOnRight,
                             const Camera& camera, double offset)
{
  StrokeConstraints out;
  out.Path = path;
  out.InsideOnRight = insideOnRight;
  const int n = static_cast<int>(path.size());
  if (n < 2)
  {
    return out;
  }
  const CameraFrame frame(camera);
  for (int j = 0; j < n; ++j)
  {
    int previous = std::max(j - 1, 0), next = std::min(j + 1, n - 1);
    if (closed)
    {
      previous = (j + n - 1) % n;
      next = (j + 1) % n;
    }
    const Vec3 tangent = Sub(path[next], path[previous]);
    const Vec3 view =
      frame.IsParallel() ? frame.ViewDirection() : Normalized(Sub(path[j], frame.Eye()));
    Vec3 d = Cross(view, tangent); // right of the drawing direction on screen
    if (Norm(d) == 0.0)
    {
      continue; // the path runs along the view here: no side to tell
    }
    d = Scale(Normalized(d), offset);
    const Vec3 right = Add(path[j], d), left = Sub(path[j], d);
    out.Foreground.push_back(insideOnRight ? right : left);
    out.Background.push_back(insideOnRight ? left : right);
  }
  return out;
}

StrokeConstraints MakeStrokeConstraints(const SweepLattice& lattice, const DepthPath& path,
                                        const Stroke& stroke, double offset)
{
  std::vector<Vec3> points;
  points.reserve(path.Rows.size());
  for (int j = 0; j < static_cast<int>(path.Rows.size()); ++j)
  {
    points.push_back(lattice.Point(path.Rows[j], j));
  }
  const bool insideOnRight = !lattice.Closed || IsClockwise(lattice.DisplayPoints);
  return OffsetPath(points, lattice.Closed, insideOnRight, stroke.Camera, offset);
}

std::vector<std::uint8_t> SeedVolume(const ScalarGrid& grid, const StrokeConstraints& constraints)
{
  std::vector<std::uint8_t> seeds = LargeVector<std::uint8_t>(grid.Count(), NoSeed);
  auto mark = [&](const std::vector<Vec3>& points, std::uint8_t label) {
    for (const Vec3& p : points)
    {
      std::size_t index = 0, stride = 1;
      bool inside = true;
      for (int a = 0; a < 3 && inside; ++a)
      {
        const long i = std::lround((p[a] - grid.Origin[a]) / grid.Spacing[a]);
        inside = i >= 0 && i < grid.Dims[a];
        index += static_cast<std::size_t>(std::max(i, 0L)) * stride;
        stride *= static_cast<std::size_t>(grid.Dims[a]);
      }
      if (inside)
      {
        std::uint8_t& s = seeds[index];
        s = (s == NoSeed || s == label) ? label : std::uint8_t(3); // 3: claimed by both
      }
    }
  };
  mark(constraints.Foreground, ForegroundSeed);
  mark(constraints.Background, BackgroundSeed);
  for (std::uint8_t& s : seeds)
  {
    s = s == 3 ? std::uint8_t(NoSeed) : s;
  }
  return seeds;
}

namespace
{
// Even-odd scanline fill of a polygon into a w x h bitmap (pixel centres at +0.5).
std::vector<std::uint8_t> RasterisePolygon(const Polyline2& polygon, int w, int h)
{
  std::vector<std::uint8_t> bitmap(std::size_t(w) * h, 0);
  std::vector<double> crossings;
  const std::size_t n = polygon.size();
  for (int y = 0; y < h; ++y)
  {
    const double cy = y + 0.5;
    crossings.clear();
    for (std::size_t i = 0; i < n; ++i)
    {
      const Point2& a = polygon[i];
      const Point2& b = polygon[(i + 1) % n];
      if ((a[1] <= cy) != (b[1] <= cy))
      {
        crossings.push_back(a[0] + (cy - a[1]) / (b[1] - a[1]) * (b[0] - a[0]));
      }
    }
    std::sort(crossings.begin(), crossings.end());
    for (std::size_t k = 0; k + 1 < crossings.size(); k += 2)
    {
      const int x0 = std::max(0, static_cast<int>(std::ceil(crossings[k] - 0.5)));
      const int x1 = std::min(w - 1, static_cast<int>(std::floor(crossings[k + 1] - 0.5)));
      for (int x = x0; x <= x1; ++x)
      {
        bitmap[std::size_t(y) * w + x] = 1;
      }
    }
  }
  return bitmap;
}

// Square dilation by r pixels, separably (a running count along rows, then columns).
void Dilate(std::vector<std::uint8_t>& bitmap, int w, int h, int r)
{
  if (r <= 0)
  {
    return;
  }
  std::vector<std::uint8_t> tmp(bitmap.size(), 0);
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      if (bitmap[std::size_t(y) * w + x])
      {
        for (int t = std::max(0, x - r); t <= std::min(w - 1, x + r); ++t)
        {
          tmp[std::size_t(y) * w + t] = 1;
        }
      }
    }
  }
  std::fill(bitmap.begin(), bitmap.end(), 0);
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      if (tmp[std::size_t(y) * w + x])
      {
        for (int t = std::max(0, y - r); t <= std::min(h - 1, y + r); ++t)
        {
          bitmap[std::size_t(t) * w + x] = 1;
        }
      }
    }
  }
}
}

namespace
{
// The zone of each voxel: its centre projected through the camera onto a w x h zone bitmap.
std::vector<std::uint8_t> ProjectZones(const ScalarGrid& grid, const CameraFrame& frame,
                                       const std::vector<std::uint8_t>& zone, int w, int h)
{
  std::vector<std::uint8_t> mask = LargeVector<std::uint8_t>(grid.Count(), OutsideZone);
  const std::size_t nx = grid.Dims[0], ny = grid.Dims[1];
  const Vec3& right = frame.Right();
  const Vec3& up = frame.Up();
  const Vec3& forward = frame.ViewDirection();
  // Camera coordinates are linear along a grid row: step them instead of projecting each voxel.
  const double stepRight = grid.Spacing[0] * right[0], stepUp = grid.Spacing[0] * up[0],
               stepDepth = grid.Spacing[0] * forward[0];
  vtkSMPTools::For(0, grid.Dims[2], [&](vtkIdType k0, vtkIdType k1) {
    for (vtkIdType k = k0; k < k1; ++k)
    {
      for (std::size_t j = 0; j < ny; ++j)
      {
        const Vec3 start = Sub({ grid.Origin[0], grid.Origin[1] + grid.Spacing[1] * j,
                                 grid.Origin[2] + grid.Spacing[2] * k },
                               frame.Eye());
        double r = Dot(start, right), u = Dot(start, up), z = Dot(start, forward);
        std::uint8_t* row = mask.data() + nx * (j + ny * k);
        for (std::size_t i = 0; i < nx; ++i, r += stepRight, u += stepUp, z += stepDepth)
        {
          if (z <= 0.0)
          {
            continue;
          }
          const auto d = frame.ProjectCameraCoordinates(r, u, z);
          if (d[0] >= 0.0 && d[1] >= 0.0 && d[0] < w && d[1] < h)
          {
            row[i] = zone[std::size_t(d[1]) * w + std::size_t(d[0])];
          }
        }
      }
    }
  });
  return mask;
}

// A quad's even-odd fill into a bitmap (OR).
void FillQuad(std::vector<std::uint8_t>& bitmap, int w, int h, const Polyline2& quad)
{
  const std::vector<std::uint8_t> filled = RasterisePolygon(quad, w, h);
  for (std::size_t p = 0; p < bitmap.size(); ++p)
  {
    bitmap[p] = bitmap[p] | filled[p];
  }
}
}

std::vector<std::uint8_t> InsideStrokeMask(const ScalarGrid& grid, const Stroke& stroke,
                                           double marginPixels, double ringPixels)
{
  const CameraFrame frame(stroke.Camera);
  const int w = stroke.Camera.WindowSize[0], h = stroke.Camera.WindowSize[1];
  const std::vector<std::uint8_t> inside = RasterisePolygon(stroke.Points, w, h);
  std::vector<std::uint8_t> margin = inside, ring = inside;
  Dilate(margin, w, h, static_cast<int>(std::ceil(marginPixels)));
  Dilate(ring, w, h, static_cast<int>(std::ceil(std::max(ringPixels, marginPixels))));
  std::vector<std::uint8_t> zone(inside.size());
  for (std::size_t p = 0; p < zone.size(); ++p)
  {
    zone[p] = inside[p] ? InsideZone : margin[p] ? MarginZone : ring[p] ? RingZone : OutsideZone;
  }
  return ProjectZones(grid, frame, zone, w, h);
}

std::vector<std::uint8_t> OutsideBandMask(const ScalarGrid& grid, const Stroke& stroke,
                                          double marginPixels, double widthPixels)
{
  const CameraFrame frame(stroke.Camera);
  const int w = stroke.Camera.WindowSize[0], h = stroke.Camera.WindowSize[1];
  std::vector<std::uint8_t> band(std::size_t(w) * h, 0), right(band.size(), 0);
  const Polyline2 points = ResampleEvenly(stroke.Points, 2.0, false);
  for (std::size_t i = 0; i + 1 < points.size(); ++i)
  {
    const Point2& a = points[i];
    const Point2& b = points[i + 1];
    const double tx = b[0] - a[0], ty = b[1] - a[1], length = std::hypot(tx, ty);
    if (length == 0.0)
    {
      continue;
    }
    // Left of the drawing direction (display y up): the outside of an open stroke.
    const double nx = -ty / length, ny = tx / length;
    const double m = marginPixels, f = marginPixels + widthPixels;
    FillQuad(band, w, h,
             { { a[0] + nx * m, a[1] + ny * m },
               { b[0] + nx * m, b[1] + ny * m },
               { b[0] + nx * f, b[1] + ny * f },
               { a[0] + nx * f, a[1] + ny * f } });
    FillQuad(right, w, h,
             { { a[0], a[1] },
               { b[0], b[1] },
               { b[0] - nx * f, b[1] - ny * f },
               { a[0] - nx * f, a[1] - ny * f } });
  }
  // Where a bent stroke's left band reaches the right-hand side of another of its parts, the
  // inside wins: only pixels left of the stroke and right of none of it are background.
  std::vector<std::uint8_t> zone(band.size());
  for (std::size_t p = 0; p < band.size(); ++p)
  {
    zone[p] = band[p] && !right[p] ? RingZone : OutsideZone;
  }
  return ProjectZones(grid, frame, zone, w, h);
}
}

namespace pvg
{
std::size_t BoundZonesAlongView(const ScalarGrid& grid, const Camera& camera,
                                const std::vector<Vec3>& path, double factor,
                                std::vector<std::uint8_t>& zones)
{
  if (!(factor > 0.0) || path.size() < 3 || zones.size() != grid.Count())
  {
    return 0;
  }
  const CameraFrame frame(camera);
  const Vec3& right = frame.Right();
  const Vec3& up = frame.Up();
  const Vec3& forward = frame.ViewDirection();
  double lo[3] = { 1e300, 1e300, 1e300 }, hi[3] = { -1e300, -1e300, -1e300 };
  for (const Vec3& p : path)
  {
    const Vec3 q = Sub(p, frame.Eye());
    const double c[3] = { Dot(q, right), Dot(q, up), Dot(q, forward) };
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::min(lo[a], c[a]);
      hi[a] = std::max(hi[a], c[a]);
    }
  }
  const double reach = factor * 0.5 * std::min(hi[0] - lo[0], hi[1] - lo[1]);
  const double nearest = lo[2] - reach, farthest = hi[2] + reach;
  const std::size_t nx = grid.Dims[0], ny = grid.Dims[1];
  const double stepDepth = grid.Spacing[0] * forward[0];
  std::vector<std::size_t> changed(static_cast<std::size_t>(grid.Dims[2]), 0);
  vtkSMPTools::For(0, grid.Dims[2], [&](vtkIdType k0, vtkIdType k1) {
    for (vtkIdType k = k0; k < k1; ++k)
    {
      for (std::size_t j = 0; j < ny; ++j)
      {
        const Vec3 start = Sub({ grid.Origin[0], grid.Origin[1] + grid.Spacing[1] * j,
                                 grid.Origin[2] + grid.Spacing[2] * k },
                               frame.Eye());
        double z = Dot(start, forward);
        std::uint8_t* row = zones.data() + nx * (j + ny * k);
        for (std::size_t i = 0; i < nx; ++i, z += stepDepth)
        {
          if ((row[i] == InsideZone || row[i] == MarginZone) && (z < nearest || z > farthest))
          {
            row[i] = RingZone;
            ++changed[k];
          }
        }
      }
    }
  });
  std::size_t total = 0;
  for (const std::size_t n : changed)
  {
    total += n;
  }
  return total;
}
}
