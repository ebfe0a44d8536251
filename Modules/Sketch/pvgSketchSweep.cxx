// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgSketchSweep.h"

#include "pvgError.h"
#include "pvgSketchExtrude.h"
#include "pvgSketchProjection.h"
#include "pvgSketchRaster.h"

#include <vtkSMPTools.h>

#include <cmath>
#include <limits>

namespace pvg
{
namespace
{
// The signed lateral offset (right of the direction positive) of every cell of `field` from
// the polyline, where the nearest point of the polyline lies on it (not beyond an open end)
// within `reach`; other cells stay NaN. Each segment visits only the cells within `reach` of
// its bounding box, rows in parallel, segments in order (ties go to the earlier segment), so
// the work follows the path's length and not its box (issue 9: a far point made it quadratic).
void LateralField(const Polyline2& path, double reach, Field2& field)
{
  const std::size_t n = path.size();
  std::vector<float> best(field.Values.size(), std::numeric_limits<float>::max());
  vtkSMPTools::For(0, field.Height, [&](int first, int last) {
    for (std::size_t i = 0; i + 1 < n; ++i)
    {
      const Point2& a = path[i];
      const Point2& b = path[i + 1];
      const double dx = b[0] - a[0], dy = b[1] - a[1], len2 = dx * dx + dy * dy;
      if (len2 <= 0.0)
      {
        continue;
      }
      const double len = std::sqrt(len2);
      const int y0 =
        std::max(first, int(std::floor((std::min(a[1], b[1]) - reach - field.Y0) / field.Cell)));
      const int y1 =
        std::min(last - 1, int(std::ceil((std::max(a[1], b[1]) + reach - field.Y0) / field.Cell)));
      const int x0 =
        std::max(0, int(std::floor((std::min(a[0], b[0]) - reach - field.X0) / field.Cell)));
      const int x1 = std::min(
        field.Width - 1, int(std::ceil((std::max(a[0], b[0]) + reach - field.X0) / field.Cell)));
      for (int y = y0; y <= y1; ++y)
      {
        const double py = field.Y0 + (y + 0.5) * field.Cell;
        for (int x = x0; x <= x1; ++x)
        {
          const double px = field.X0 + (x + 0.5) * field.Cell;
          const double s = ((px - a[0]) * dx + (py - a[1]) * dy) / len2;
          const double c = std::clamp(s, 0.0, 1.0);
          const double cx = a[0] + c * dx, cy = a[1] + c * dy;
          const float d2 = float((px - cx) * (px - cx) + (py - cy) * (py - cy));
          const std::size_t cell = std::size_t(y) * field.Width + x;
          if (!(d2 < best[cell]))
          {
            continue;
          }
          best[cell] = d2;
          // Beyond an open end the caps are flat: the cell is out unless a segment is nearer.
          const bool beyond = (i == 0 && s < 0.0) || (i + 2 == n && s > 1.0);
          const double l = ((px - cx) * dy - (py - cy) * dx) / len;
          field.Values[cell] =
            beyond || std::abs(l) > reach ? std::numeric_limits<float>::quiet_NaN() : float(l);
        }
      }
    }
  });
}

// The part of a path (in the contour frame, origin at the contour's centre) from its start to
// where it first leaves the disc of radius `limit`, cut there. Nothing beyond can reach a
// voxel when `limit` exceeds the cube's distance from the origin by the sweep's reach.
Polyline2 PathWithin(const Polyline2& path, double limit)
{
  Polyline2 kept;
  for (const Point2& p : path)
  {
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]))
    {
      throw InputError("sweep: the path has a point the second view cannot place");
    }
    if (std::hypot(p[0], p[1]) <= limit)
    {
      kept.push_back(p);
      continue;
    }
    if (!kept.empty())
    {
      // Where the segment from the last kept point crosses the circle.
      const Point2& a = kept.back();
      const double dx = p[0] - a[0], dy = p[1] - a[1];
      const double qa = dx * dx + dy * dy, qb = 2.0 * (a[0] * dx + a[1] * dy),
                   qc = a[0] * a[0] + a[1] * a[1] - limit * limit;
      const double t = (-qb + std::sqrt(std::max(0.0, qb * qb - 4.0 * qa * qc))) / (2.0 * qa);
      kept.push_back({ a[0] + t * dx, a[1] + t * dy });
    }
    break;
  }
  return kept;
}
}

SweepResult ApplySweep(SketchGrid& grid, const std::vector<Stroke>& contours,
                       const Stroke& pathStroke)
{
  if (pathStroke.Points.size() < 2 || pathStroke.Closed.value_or(false))
  {
    throw InputError("sweep: the path must be an open stroke");
  }
  if (PolylineLength(pathStroke.Points, false) < 10.0)
  {
    throw InputError("sweep: the path is shorter than 10 pixels");
  }
  const ContourFrame frame = FrameContour(grid, contours, pathStroke.Camera, "sweep");
  if (contours.size() == 1 && EndsNearContour(frame, pathStroke))
  {
    throw InputError(
      "sweep: the path's ends are at the ends of the projected contour (that is an extrusion)");
  }
  const double h = grid.Spacing();

  // Cross-sections in (u, w), with the contours' depth along t.
  std::vector<Polyline2> sections;
  double radius = 0.0, wlo = std::numeric_limits<double>::max(), whi = -wlo, tlo = wlo, thi = -wlo;
  for (const auto& contour : frame.Contours)
  {
    Polyline2 section;
    for (const Vec3& p : contour)
    {
      const Vec3 d = Sub(p, frame.Origin);
      section.push_back({ Dot(d, frame.U), Dot(d, frame.W) });
      radius = std::max(radius, std::abs(section.back()[0]));
      wlo = std::min(wlo, section.back()[1]);
      whi = std::max(whi, section.back()[1]);
      tlo = std::min(tlo, Dot(d, frame.T));
      thi = std::max(thi, Dot(d, frame.T));
    }
    sections.push_back(std::move(section));
  }
  Mask2 outer = MaskAround(sections, h * 0.25, 2);
  Mask2 ring = outer;
  FillEvenOdd(outer, { sections[frame.Outer] });
  FillEvenOdd(ring, sections);

  // The path in (u, t), starting at the contour's centre and extended back into the model.
  auto norm = [](const Point2& p) { return std::hypot(p[0], p[1]); };
  Polyline2 drawn = StrokeInFrame(frame, pathStroke);
  if (norm(drawn.back()) < norm(drawn.front()))
  {
    std::reverse(drawn.begin(), drawn.end());
  }
  // Bound the work by the cube: keep the path up to where it leaves the disc that holds every
  // voxel the sweep can reach (the cube's farthest corner from the centre plus the reach).
  const double reach = radius + 3.0 * h;
  double cubeRadius = 0.0;
  std::vector<Vec3> cube;
  for (int c = 0; c < 8; ++c)
  {
    cube.push_back({ c & 1 ? 1.0 : -1.0, c & 2 ? 1.0 : -1.0, c & 4 ? 1.0 : -1.0 });
    cubeRadius = std::max(cubeRadius, Norm(Sub(cube.back(), frame.Origin)));
  }
  drawn = PathWithin(drawn, cubeRadius + reach + 2.0 * h);
  if (drawn.size() < 2)
  {
    throw InputError("sweep: the path starts outside the modelling cube [-1, 1]^3");
  }
  Polyline2 path = ResampleEvenly(drawn, 1.0 * h, false);
  if (norm(path.front()) > std::max(radius, 2.0 * h))
  {
    path.insert(path.begin(), { 0.0, 0.0 });
  }
  if (path.size() < 2)
  {
    throw InputError("sweep: the path has no length");
  }
  {
    const double dx = path[1][0] - path[0][0], dy = path[1][1] - path[0][1],
                 len = std::hypot(dx, dy);
    double back = (thi - tlo) + 3.0 * h;
    const Vec3 backward = Normalized(Add(Scale(frame.U, -dx), Scale(frame.T, -dy)));
    if (Dot(backward, frame.T) > 0.0)
    {
      // A path into the model: extend back through the cap the contour encloses.
      double cap = 0.0;
      while (cap < 2.0 && grid.AtWorld(Add(frame.Origin, Scale(backward, cap))) != VoxelEmpty)
      {
        cap += 0.5 * h;
      }
      back = std::max(back, cap + 3.0 * h);
    }
    if (len > 0.0)
    {
      path.insert(path.begin(), { path[0][0] - dx / len * back, path[0][1] - dy / len * back });
    }
  }

  // Lateral offset per (u, t) cell over the path's box grown by the section's radius, within
  // the cube's extent in (u, t).
  Field2 lateral;
  {
    const Mask2 around = MaskAround({ path }, h * 0.5, int(std::ceil(reach / (h * 0.5))));
    double lo[2] = { around.X0, around.Y0 };
    double hi[2] = { around.X0 + around.Width * around.Cell,
                     around.Y0 + around.Height * around.Cell };
    double clo[2] = { std::numeric_limits<double>::max(), std::numeric_limits<double>::max() };
    double chi[2] = { -clo[0], -clo[1] };
    for (const Vec3& c : cube)
    {
      const Vec3 d = Sub(c, frame.Origin);
      const double ut[2] = { Dot(d, frame.U), Dot(d, frame.T) };
      for (int a = 0; a < 2; ++a)
      {
        clo[a] = std::min(clo[a], ut[a] - 2.0 * h);
        chi[a] = std::max(chi[a], ut[a] + 2.0 * h);
      }
    }
    for (int a = 0; a < 2; ++a)
    {
      lo[a] = std::max(lo[a], clo[a]);
      hi[a] = std::max(lo[a], std::min(hi[a], chi[a]));
    }
    lateral.Cell = around.Cell;
    lateral.X0 = lo[0];
    lateral.Y0 = lo[1];
    lateral.Resize(int(std::ceil((hi[0] - lo[0]) / lateral.Cell)) + 1,
                   int(std::ceil((hi[1] - lo[1]) / lateral.Cell)) + 1,
                   std::numeric_limits<float>::quiet_NaN());
  }
  LateralField(path, reach, lateral);

  std::vector<Vec3> corners;
  for (double u : { lateral.X0, lateral.X0 + lateral.Width * lateral.Cell })
  {
    for (double t : { lateral.Y0, lateral.Y0 + lateral.Height * lateral.Cell })
    {
      for (double w : { wlo - 2.0 * h, whi + 2.0 * h })
      {
        corners.push_back(
          Add(frame.Origin, Add(Scale(frame.U, u), Add(Scale(frame.T, t), Scale(frame.W, w)))));
      }
    }
  }
  const VoxelBox box = PointsToVoxels(grid, corners, 2);
  auto inSection = [&](const Mask2& section, int i, int j, int k) {
    const Vec3 d = Sub(grid.World(i, j, k), frame.Origin);
    const double u = Dot(d, frame.U), t = Dot(d, frame.T);
    const float nearest = lateral.Lookup(u, t, std::numeric_limits<float>::quiet_NaN());
    if (std::isnan(nearest))
    {
      return false;
    }
    // Interpolate where the neighbourhood is defined, for a smooth sweep.
    const double l = lateral.Interpolate(u, t, nearest);
    return section.Lookup(std::isnan(l) ? nearest : l, Dot(d, frame.W), 0) != 0;
  };
  SweepResult result;
  result.Removed = grid.Modify(
    box,
    [&](int i, int j, int k, std::uint8_t old) -> std::uint8_t {
      return old != VoxelEmpty && inSection(outer, i, j, k) ? VoxelEmpty : old;
    },
    true);
  result.Added = grid.Modify(box, [&](int i, int j, int k, std::uint8_t old) -> std::uint8_t {
    return old == VoxelEmpty && inSection(ring, i, j, k) ? VoxelActive : old;
  });
  return result;
}
}
