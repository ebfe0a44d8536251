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
// Signed lateral offset of a point from a polyline (right of the direction is positive), when
// its nearest point lies on the polyline and not beyond its ends.
bool Lateral(const Polyline2& path, const Point2& p, double& lateral)
{
  double best = std::numeric_limits<double>::max();
  bool found = false;
  const std::size_t n = path.size();
  for (std::size_t i = 0; i + 1 < n; ++i)
  {
    const Point2& a = path[i];
    const Point2& b = path[i + 1];
    const double dx = b[0] - a[0], dy = b[1] - a[1], len2 = dx * dx + dy * dy;
    if (len2 <= 0.0)
    {
      continue;
    }
    double s = ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2;
    if ((i == 0 && s < 0.0) || (i + 2 == n && s > 1.0))
    {
      // Beyond an open end: the caps are flat. A point nearer the end than any segment is out.
      const double cx = a[0] + std::clamp(s, 0.0, 1.0) * dx, cy = a[1] + std::clamp(s, 0.0, 1.0) * dy;
      const double d2 = (p[0] - cx) * (p[0] - cx) + (p[1] - cy) * (p[1] - cy);
      if (d2 < best)
      {
        best = d2;
        found = false;
      }
      continue;
    }
    s = std::clamp(s, 0.0, 1.0);
    const double cx = a[0] + s * dx, cy = a[1] + s * dy;
    const double d2 = (p[0] - cx) * (p[0] - cx) + (p[1] - cy) * (p[1] - cy);
    if (d2 < best)
    {
      best = d2;
      found = true;
      const double len = std::sqrt(len2);
      lateral = ((p[0] - cx) * dy - (p[1] - cy) * dx) / len;
    }
  }
  return found;
}
}

SweepResult ApplySweep(SketchGrid& grid, const std::vector<Stroke>& contours, const Stroke& pathStroke)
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
    throw InputError("sweep: the path's ends are at the ends of the projected contour (that is an extrusion)");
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
  Polyline2 path = ResampleEvenly(StrokeInFrame(frame, pathStroke), 1.0 * h, false);
  auto norm = [](const Point2& p) { return std::hypot(p[0], p[1]); };
  if (norm(path.back()) < norm(path.front()))
  {
    std::reverse(path.begin(), path.end());
  }
  if (norm(path.front()) > std::max(radius, 2.0 * h))
  {
    path.insert(path.begin(), { 0.0, 0.0 });
  }
  if (path.size() < 2)
  {
    throw InputError("sweep: the path has no length");
  }
  {
    const double dx = path[1][0] - path[0][0], dy = path[1][1] - path[0][1], len = std::hypot(dx, dy);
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

  // Lateral offset per (u, t) cell over the path's box grown by the section's radius.
  const double reach = radius + 3.0 * h;
  Field2 lateral = [&] {
    Mask2 around = MaskAround({ path }, h * 0.5, int(std::ceil(reach / (h * 0.5))));
    Field2 field;
    field.X0 = around.X0;
    field.Y0 = around.Y0;
    field.Cell = around.Cell;
    field.Resize(around.Width, around.Height, std::numeric_limits<float>::quiet_NaN());
    return field;
  }();
  vtkSMPTools::For(0, lateral.Height, [&](int first, int last) {
    for (int y = first; y < last; ++y)
    {
      for (int x = 0; x < lateral.Width; ++x)
      {
        double l = 0.0;
        const Point2 p{ lateral.X0 + (x + 0.5) * lateral.Cell, lateral.Y0 + (y + 0.5) * lateral.Cell };
        if (Lateral(path, p, l) && std::abs(l) <= reach)
        {
          lateral(x, y) = float(l);
        }
      }
    }
  });

  std::vector<Vec3> corners;
  for (double u : { lateral.X0, lateral.X0 + lateral.Width * lateral.Cell })
  {
    for (double t : { lateral.Y0, lateral.Y0 + lateral.Height * lateral.Cell })
    {
      for (double w : { wlo - 2.0 * h, whi + 2.0 * h })
      {
        corners.push_back(Add(frame.Origin, Add(Scale(frame.U, u), Add(Scale(frame.T, t), Scale(frame.W, w)))));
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
  result.Removed = grid.Modify(box, [&](int i, int j, int k, std::uint8_t old) -> std::uint8_t {
    return old != VoxelEmpty && inSection(outer, i, j, k) ? VoxelEmpty : old;
  }, true);
  result.Added = grid.Modify(box, [&](int i, int j, int k, std::uint8_t old) -> std::uint8_t {
    return old == VoxelEmpty && inSection(ring, i, j, k) ? VoxelActive : old;
  });
  return result;
}
}
