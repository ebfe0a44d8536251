// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The section curve under the moving knife (see pvgKnifePreview.h).
#include "pvgKnifePreview.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pvg
{
KnifePreview::KnifePreview(const IndexedMesh& model, const KnifeFrame& frame)
  : Model(model)
  , Frame(frame)
{
  this->Local.reserve(model.Points.size());
  for (const Vec3& p : model.Points)
  {
    this->Local.push_back(frame.ToLocal(p));
  }
}

std::vector<std::array<Vec3, 2>> KnifePreview::Section(const Polyline2& path) const
{
  std::vector<std::array<Vec3, 2>> segments;
  if (path.size() < 2)
  {
    return segments;
  }
  // A grid of about 64 x 64 cells over the path's extent; each cell lists the path segments
  // whose boxes reach it.
  double lo[2] = { path[0][0], path[0][1] }, hi[2] = { lo[0], lo[1] };
  for (const Point2& p : path)
  {
    for (int k = 0; k < 2; ++k)
    {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  }
  const double cell = std::max({ hi[0] - lo[0], hi[1] - lo[1], 1e-12 }) / 64.0;
  const int nx = static_cast<int>((hi[0] - lo[0]) / cell) + 1;
  const int ny = static_cast<int>((hi[1] - lo[1]) / cell) + 1;
  std::vector<std::vector<int>> grid(std::size_t(nx) * ny);
  auto clampX = [&](double v) {
    return std::clamp(static_cast<int>((v - lo[0]) / cell), 0, nx - 1);
  };
  auto clampY = [&](double v) {
    return std::clamp(static_cast<int>((v - lo[1]) / cell), 0, ny - 1);
  };
  for (std::size_t s = 0; s + 1 < path.size(); ++s)
  {
    const int x0 = clampX(std::min(path[s][0], path[s + 1][0]));
    const int x1 = clampX(std::max(path[s][0], path[s + 1][0]));
    const int y0 = clampY(std::min(path[s][1], path[s + 1][1]));
    const int y1 = clampY(std::max(path[s][1], path[s + 1][1]));
    for (int j = y0; j <= y1; ++j)
    {
      for (int i = x0; i <= x1; ++i)
      {
        grid[std::size_t(j) * nx + i].push_back(static_cast<int>(s));
      }
    }
  }
  std::vector<int> stamp(path.size(), -1);
  for (std::size_t t = 0; t < this->Model.Triangles.size(); ++t)
  {
    const auto& tri = this->Model.Triangles[t];
    const Vec3& a = this->Local[tri[0]];
    const Vec3& b = this->Local[tri[1]];
    const Vec3& c = this->Local[tri[2]];
    const double tlo[2] = { std::min({ a[1], b[1], c[1] }), std::min({ a[2], b[2], c[2] }) };
    const double thi[2] = { std::max({ a[1], b[1], c[1] }), std::max({ a[2], b[2], c[2] }) };
    if (thi[0] < lo[0] || tlo[0] > hi[0] || thi[1] < lo[1] || tlo[1] > hi[1])
    {
      continue;
    }
    // The triangle's projection, counter-clockwise, and the plane to lift points back onto.
    double area = (b[1] - a[1]) * (c[2] - a[2]) - (c[1] - a[1]) * (b[2] - a[2]);
    if (std::abs(area) < 1e-300)
    {
      continue; // seen edge-on along x: the blade slides along it
    }
    const Vec3* v[3] = { &a, &b, &c };
    if (area < 0)
    {
      std::swap(v[1], v[2]);
      area = -area;
    }
    auto lift = [&](const Point2& p) {
      // Barycentric weights of p in the projection give the point of the triangle on the
      // line along x through p.
      const double w1 =
        ((*v[2])[1] - p[0]) * ((*v[0])[2] - p[1]) - ((*v[0])[1] - p[0]) * ((*v[2])[2] - p[1]);
      const double w2 =
        ((*v[0])[1] - p[0]) * ((*v[1])[2] - p[1]) - ((*v[1])[1] - p[0]) * ((*v[0])[2] - p[1]);
      const double b1 = w1 / area, b2 = w2 / area, b0 = 1.0 - b1 - b2;
      const double x = b0 * (*v[0])[0] + b1 * (*v[1])[0] + b2 * (*v[2])[0];
      return this->Frame.ToWorld(x, p[0], p[1]);
    };
    for (int j = clampY(tlo[1]); j <= clampY(thi[1]); ++j)
    {
      for (int i = clampX(tlo[0]); i <= clampX(thi[0]); ++i)
      {
        for (int s : grid[std::size_t(j) * nx + i])
        {
          if (stamp[s] == static_cast<int>(t))
          {
            continue;
          }
          stamp[s] = static_cast<int>(t);
          // Clip the segment against the three edges' half-planes (Cyrus–Beck).
          const Point2& p = path[s];
          const Point2 d{ path[s + 1][0] - p[0], path[s + 1][1] - p[1] };
          double t0 = 0.0, t1 = 1.0;
          for (int e = 0; e < 3 && t0 <= t1; ++e)
          {
            const Vec3& u = *v[e];
            const Vec3& w = *v[(e + 1) % 3];
            // Inside: left of the edge u -> w (counter-clockwise).
            const double ex = w[1] - u[1], ey = w[2] - u[2];
            const double f0 = ex * (p[1] - u[2]) - ey * (p[0] - u[1]);
            const double fd = ex * d[1] - ey * d[0];
            if (fd == 0.0)
            {
              if (f0 < 0.0)
              {
                t0 = 2.0; // parallel and outside
              }
              continue;
            }
            const double tc = -f0 / fd;
            if (fd > 0.0)
            {
              t0 = std::max(t0, tc);
            }
            else
            {
              t1 = std::min(t1, tc);
            }
          }
          if (t0 < t1)
          {
            segments.push_back({ lift({ p[0] + t0 * d[0], p[1] + t0 * d[1] }),
                                 lift({ p[0] + t1 * d[0], p[1] + t1 * d[1] }) });
          }
        }
      }
    }
  }
  return segments;
}
}
