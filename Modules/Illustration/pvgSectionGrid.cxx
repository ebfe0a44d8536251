// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgSectionGrid.h"

#include "pvgError.h"
#include "pvgPointInMesh.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pvg
{
namespace
{
// The triangles of one mesh binned by their display bounding boxes over the box of the
// section rows' display points, so that each row's ray is tested against few triangles.
class DisplayBins
{
public:
  DisplayBins(const IndexedMesh& mesh, const CameraFrame& frame, const double lo[2],
              const double hi[2])
  {
    for (int k = 0; k < 2; ++k)
    {
      this->Lo[k] = lo[k];
      // At least a display pixel per bin: a straight stroke has no extent across itself.
      this->Step[k] = std::max((hi[k] - lo[k]) / Bins, 1.0);
    }
    this->Cells.resize(Bins * Bins);
    std::vector<std::array<double, 2>> projected(mesh.Points.size());
    for (std::size_t i = 0; i < mesh.Points.size(); ++i)
    {
      projected[i] = frame.Project(mesh.Points[i]);
    }
    for (std::size_t t = 0; t < mesh.Triangles.size(); ++t)
    {
      double a[2] = { std::numeric_limits<double>::infinity(),
                      std::numeric_limits<double>::infinity() };
      double b[2] = { -a[0], -a[1] };
      for (int v : mesh.Triangles[t])
      {
        for (int k = 0; k < 2; ++k)
        {
          a[k] = std::min(a[k], projected[v][k]);
          b[k] = std::max(b[k], projected[v][k]);
        }
      }
      int c0[2], c1[2];
      bool outside = false;
      for (int k = 0; k < 2; ++k)
      {
        // Padded by a millionth of a pixel: rounding in the projection must not drop a triangle
        // the exact ray test would count.
        const double f0 = std::floor((a[k] - 1e-6 - this->Lo[k]) / this->Step[k]);
        const double f1 = std::floor((b[k] + 1e-6 - this->Lo[k]) / this->Step[k]);
        outside = outside || !(f1 >= 0.0) || !(f0 < Bins);
        c0[k] = static_cast<int>(std::clamp(f0, 0.0, Bins - 1.0));
        c1[k] = static_cast<int>(std::clamp(f1, 0.0, Bins - 1.0));
      }
      if (outside)
      {
        continue;
      }
      for (int y = c0[1]; y <= c1[1]; ++y)
      {
        for (int x = c0[0]; x <= c1[0]; ++x)
        {
          this->Cells[y * Bins + x].push_back(static_cast<int>(t));
        }
      }
    }
  }

  const std::vector<int>& At(const Point2& p) const
  {
    const int x = static_cast<int>(
      std::clamp(std::floor((p[0] - this->Lo[0]) / this->Step[0]), 0.0, Bins - 1.0));
    const int y = static_cast<int>(
      std::clamp(std::floor((p[1] - this->Lo[1]) / this->Step[1]), 0.0, Bins - 1.0));
    return this->Cells[y * Bins + x];
  }

private:
  static constexpr int Bins = 64;
  double Lo[2], Step[2];
  std::vector<std::vector<int>> Cells;
};
}

SectionGrid::SectionGrid(const IllustrationModel& model, const Stroke& stroke,
                         const SectionOptions& options)
  : Frame(stroke.Camera)
{
  if (!(options.PixelSize > 0.0 && options.PixelSize <= 0.5))
  {
    throw InputError("the section's pixel size must lie in (0, 0.5] of the model's size");
  }
  if (model.Regions.empty())
  {
    throw InputError("the model has no regions");
  }
  const bool closed = stroke.IsClosed();
  this->Path = ResampleEvenly(stroke.Points, options.StrokeSpacing, false);
  if (closed && !this->Path.empty())
  {
    this->Path.push_back(this->Path.front());
  }
  this->Arc.assign(1, 0.0);
  for (std::size_t i = 1; i < this->Path.size(); ++i)
  {
    const double dx = this->Path[i][0] - this->Path[i - 1][0];
    const double dy = this->Path[i][1] - this->Path[i - 1][1];
    this->Arc.push_back(this->Arc.back() + std::sqrt(dx * dx + dy * dy));
  }
  if (this->Path.size() < 2 || this->Arc.back() <= 0.0)
  {
    throw InputError("the stroke needs at least two distinct points");
  }
  const auto b = model.Bounds();
  this->Size = std::max({ b[1] - b[0], b[3] - b[2], b[5] - b[4] });
  this->Pixel = this->Size * options.PixelSize;
  double nearest = std::numeric_limits<double>::infinity(), farthest = -nearest;
  for (int corner = 0; corner < 8; ++corner)
  {
    const Vec3 p{ b[corner & 1], b[2 + ((corner >> 1) & 1)], b[4 + ((corner >> 2) & 1)] };
    const double d = this->Frame.Depth(p);
    nearest = std::min(nearest, d);
    farthest = std::max(farthest, d);
  }
  if (!this->Frame.IsParallel() && nearest <= 0.0)
  {
    throw InputError("the model lies (partly) behind the stroke's camera");
  }
  this->Near = nearest;
  const Vec3 centre{ 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  const double worldPerDisplay = this->Frame.WorldPerPixel(this->Frame.Depth(centre));
  this->DisplayPerPixel = this->Pixel / worldPerDisplay;
  const double columns = std::ceil((farthest - nearest) / this->Pixel);
  const double rows = std::ceil(this->Arc.back() / this->DisplayPerPixel);
  if (columns > options.MaximumSide || rows > options.MaximumSide)
  {
    throw InputError("the section would be " + std::to_string(static_cast<long long>(columns)) +
                     "x" + std::to_string(static_cast<long long>(rows)) + " pixels (at most " +
                     std::to_string(options.MaximumSide) +
                     " each way): a shorter stroke or a larger pixel");
  }
  this->Columns = std::max(1, static_cast<int>(columns));
  this->Rows = std::max(1, static_cast<int>(rows));

  // Each row is one ray; its crossings with each region's mesh give that region's inside.
  std::vector<Point2> queries(this->Rows);
  double lo[2] = { std::numeric_limits<double>::infinity(),
                   std::numeric_limits<double>::infinity() };
  double hi[2] = { -lo[0], -lo[1] };
  for (int j = 0; j < this->Rows; ++j)
  {
    queries[j] = this->StrokeAt((j + 0.5) * this->DisplayPerPixel);
    for (int k = 0; k < 2; ++k)
    {
      lo[k] = std::min(lo[k], queries[j][k]);
      hi[k] = std::max(hi[k], queries[j][k]);
    }
  }
  std::vector<DisplayBins> bins;
  for (const IllustrationRegion& region : model.Regions)
  {
    bins.emplace_back(region.Surface, this->Frame, lo, hi);
  }
  this->Region.assign(static_cast<std::size_t>(this->Columns) * this->Rows, -1);
  const int regions = static_cast<int>(model.Regions.size());
  vtkSMPTools::For(0, this->Rows, [&](int j0, int j1) {
    std::vector<double> depths;
    for (int j = j0; j < j1; ++j)
    {
      const Ray ray = this->Frame.RayThrough(queries[j][0], queries[j][1]);
      const double originDepth = this->Frame.Depth(ray.Origin);
      const double along = Dot(ray.Direction, this->Frame.ViewDirection());
      int* row = this->Region.data() + static_cast<std::size_t>(j) * this->Columns;
      std::vector<int> depthOf(this->Columns, -1);
      for (int r = 0; r < regions; ++r)
      {
        const std::vector<double> hits =
          RayCrossings(model.Regions[r].Surface, ray.Origin, ray.Direction, bins[r].At(queries[j]));
        // Crossing depths; a pixel is inside when an odd number lie nearer than it.
        std::size_t next = 0;
        bool inside = false;
        for (int i = 0; i < this->Columns; ++i)
        {
          const double d = this->Near + (i + 0.5) * this->Pixel;
          while (next < hits.size() && originDepth + hits[next] * along < d)
          {
            inside = !inside;
            ++next;
          }
          if (inside && model.Regions[r].Depth > depthOf[i])
          {
            depthOf[i] = model.Regions[r].Depth;
            row[i] = r;
          }
        }
      }
    }
  });
}

Point2 SectionGrid::StrokeAt(double arc) const
{
  const auto it = std::upper_bound(this->Arc.begin(), this->Arc.end(), arc);
  std::size_t i = static_cast<std::size_t>(it - this->Arc.begin());
  i = std::clamp<std::size_t>(i, 1, this->Arc.size() - 1);
  const double span = this->Arc[i] - this->Arc[i - 1];
  const double t = span > 0.0 ? (arc - this->Arc[i - 1]) / span : 0.0;
  return { this->Path[i - 1][0] + t * (this->Path[i][0] - this->Path[i - 1][0]),
           this->Path[i - 1][1] + t * (this->Path[i][1] - this->Path[i - 1][1]) };
}

Vec3 SectionGrid::PointAt(double x, double y) const
{
  const Point2 p = this->StrokeAt(y * this->DisplayPerPixel);
  return this->Frame.PointAtDepth(p[0], p[1], this->Near + x * this->Pixel);
}

std::array<double, 2> SectionGrid::ParameterOf(const Vec3& point) const
{
  const double x = (this->Frame.Depth(point) - this->Near) / this->Pixel;
  const auto q = this->Frame.Project(point);
  double best = std::numeric_limits<double>::infinity(), arc = 0.0;
  for (std::size_t i = 1; i < this->Path.size(); ++i)
  {
    const Point2& a = this->Path[i - 1];
    const Point2& b = this->Path[i];
    const double dx = b[0] - a[0], dy = b[1] - a[1];
    const double len2 = dx * dx + dy * dy;
    const double t =
      len2 > 0.0 ? std::clamp(((q[0] - a[0]) * dx + (q[1] - a[1]) * dy) / len2, 0.0, 1.0) : 0.0;
    const double ex = a[0] + t * dx - q[0], ey = a[1] + t * dy - q[1];
    const double d = ex * ex + ey * ey;
    if (d < best)
    {
      best = d;
      arc = this->Arc[i - 1] + t * (this->Arc[i] - this->Arc[i - 1]);
    }
  }
  return { x, arc / this->DisplayPerPixel };
}

std::vector<std::size_t> SectionGrid::RegionPixels(std::size_t regions) const
{
  std::vector<std::size_t> count(regions, 0);
  for (int r : this->Region)
  {
    if (r >= 0 && static_cast<std::size_t>(r) < regions)
    {
      ++count[r];
    }
  }
  return count;
}
}
