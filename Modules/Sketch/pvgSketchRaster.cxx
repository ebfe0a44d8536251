// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgSketchRaster.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <limits>

namespace pvg
{
Mask2 MaskAround(const std::vector<Polyline2>& polygons, double cell, int margin)
{
  double lo[2] = { std::numeric_limits<double>::max(), std::numeric_limits<double>::max() };
  double hi[2] = { -lo[0], -lo[1] };
  for (const Polyline2& polygon : polygons)
  {
    for (const Point2& p : polygon)
    {
      for (int a = 0; a < 2; ++a)
      {
        lo[a] = std::min(lo[a], p[a]);
        hi[a] = std::max(hi[a], p[a]);
      }
    }
  }
  Mask2 mask;
  mask.Cell = cell;
  if (lo[0] > hi[0])
  {
    return mask;
  }
  mask.X0 = lo[0] - margin * cell;
  mask.Y0 = lo[1] - margin * cell;
  mask.Resize(int(std::ceil((hi[0] - lo[0]) / cell)) + 2 * margin + 1,
              int(std::ceil((hi[1] - lo[1]) / cell)) + 2 * margin + 1, 0);
  return mask;
}

void FillEvenOdd(Mask2& mask, const std::vector<Polyline2>& polygons)
{
  std::vector<double> crossings;
  for (int y = 0; y < mask.Height; ++y)
  {
    const double py = mask.Y0 + (y + 0.5) * mask.Cell;
    crossings.clear();
    for (const Polyline2& polygon : polygons)
    {
      const std::size_t n = polygon.size();
      for (std::size_t i = 0; i < n && n >= 3; ++i)
      {
        const Point2& a = polygon[i];
        const Point2& b = polygon[(i + 1) % n];
        if ((a[1] <= py) != (b[1] <= py))
        {
          crossings.push_back(a[0] + (py - a[1]) / (b[1] - a[1]) * (b[0] - a[0]));
        }
      }
    }
    std::sort(crossings.begin(), crossings.end());
    for (std::size_t c = 0; c + 1 < crossings.size(); c += 2)
    {
      // Cells whose centre lies in [crossings[c], crossings[c + 1]).
      const int x0 = std::max(0, int(std::ceil((crossings[c] - mask.X0) / mask.Cell - 0.5)));
      const int x1 = std::min(mask.Width - 1,
                              int(std::ceil((crossings[c + 1] - mask.X0) / mask.Cell - 0.5)) - 1);
      for (int x = x0; x <= x1; ++x)
      {
        mask(x, y) = 1;
      }
    }
  }
}

bool InsidePolygon(const Polyline2& polygon, const Point2& p)
{
  bool inside = false;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++)
  {
    const Point2& a = polygon[i];
    const Point2& b = polygon[j];
    if ((a[1] > p[1]) != (b[1] > p[1]) &&
        p[0] < (b[0] - a[0]) * (p[1] - a[1]) / (b[1] - a[1]) + a[0])
    {
      inside = !inside;
    }
  }
  return inside;
}

void DistanceTransform1D(float* f, int n, std::ptrdiff_t stride, std::vector<float>& scratch,
                         std::vector<int>& v, std::vector<float>& z)
{
  const float inf = std::numeric_limits<float>::infinity();
  scratch.resize(n);
  v.resize(n);
  z.resize(std::size_t(n) + 1);
  for (int q = 0; q < n; ++q)
  {
    scratch[q] = f[q * stride];
  }
  int k = -1;
  for (int q = 0; q < n; ++q)
  {
    if (scratch[q] == inf)
    {
      continue;
    }
    float s = -inf;
    while (k >= 0)
    {
      const int p = v[k];
      s = ((scratch[q] + float(q) * q) - (scratch[p] + float(p) * p)) / (2.0f * (q - p));
      if (s <= z[k])
      {
        --k;
      }
      else
      {
        break;
      }
    }
    ++k;
    v[k] = q;
    z[k] = k == 0 ? -inf : s;
    z[k + 1] = inf;
  }
  if (k < 0)
  {
    return; // no seed on this line: all stay infinite
  }
  int j = 0;
  for (int q = 0; q < n; ++q)
  {
    while (z[j + 1] < float(q))
    {
      ++j;
    }
    const float d = float(q - v[j]);
    f[q * stride] = d * d + scratch[v[j]];
  }
}

void DistanceTransform2D(Field2& f)
{
  const int w = f.Width, h = f.Height;
  vtkSMPTools::For(0, h, [&](int first, int last) {
    std::vector<float> scratch, z;
    std::vector<int> v;
    for (int y = first; y < last; ++y)
    {
      DistanceTransform1D(&f.Values[std::size_t(y) * w], w, 1, scratch, v, z);
    }
  });
  vtkSMPTools::For(0, w, [&](int first, int last) {
    std::vector<float> scratch, z;
    std::vector<int> v;
    for (int x = first; x < last; ++x)
    {
      DistanceTransform1D(&f.Values[x], h, w, scratch, v, z);
    }
  });
}

Field2 InsideDistance(const Mask2& mask)
{
  Field2 d;
  d.X0 = mask.X0;
  d.Y0 = mask.Y0;
  d.Cell = mask.Cell;
  d.Resize(mask.Width, mask.Height, 0.0f);
  const float inf = std::numeric_limits<float>::infinity();
  for (std::size_t i = 0; i < d.Values.size(); ++i)
  {
    d.Values[i] = mask.Values[i] ? inf : 0.0f;
  }
  DistanceTransform2D(d);
  for (std::size_t i = 0; i < d.Values.size(); ++i)
  {
    d.Values[i] = mask.Values[i] ? std::max(0.0f, std::sqrt(d.Values[i]) - 0.5f) : 0.0f;
  }
  return d;
}

Mask2 DistanceRidges(const Field2& distance, double minimum)
{
  Mask2 ridges;
  ridges.X0 = distance.X0;
  ridges.Y0 = distance.Y0;
  ridges.Cell = distance.Cell;
  ridges.Resize(distance.Width, distance.Height, 0);
  // A cell is on a ridge when no neighbour climbs away from it as fast as the distance can
  // (slope 1 towards the inside): its ball is then not inside a neighbour's ball. The 0.85
  // leaves room for the 8 directions (a slope seen at up to 22.5 degrees is >= 0.92).
  const int dx[8] = { 1, -1, 0, 0, 1, 1, -1, -1 }, dy[8] = { 0, 0, 1, -1, 1, -1, 1, -1 };
  const float step[8] = {
    1, 1, 1, 1, float(M_SQRT2), float(M_SQRT2), float(M_SQRT2), float(M_SQRT2)
  };
  for (int y = 1; y + 1 < distance.Height; ++y)
  {
    for (int x = 1; x + 1 < distance.Width; ++x)
    {
      const float d = distance(x, y);
      if (d < minimum)
      {
        continue;
      }
      float climb = -1.0f;
      for (int a = 0; a < 8; ++a)
      {
        climb = std::max(climb, (distance(x + dx[a], y + dy[a]) - d) / step[a]);
      }
      ridges(x, y) = climb < 0.85f ? 1 : 0;
    }
  }
  return ridges;
}
}
