// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgTriangleScan.h
 * @brief Internal to PVG::DistortedSynthesis (not installed): the pixel centres inside 2D
 *        triangles, with their barycentric weights, for rasterising and covering ISIs.
 */
#ifndef pvgTriangleScan_h
#define pvgTriangleScan_h

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace pvg
{
/**
 * Calls visit(x, y, a, b, c, wa, wb, wc) for every pixel centre (x + 0.5, y + 0.5) of a
 * width x height grid inside a triangle (closed, to 1e-9) of `triangles` (index triples into
 * `points`, x y pairs); degenerate triangles are skipped. A pixel inside two triangles is
 * visited twice.
 */
template<typename Visit>
void ScanTriangles(const double* points, const std::vector<std::size_t>& triangles, int width,
                   int height, Visit&& visit)
{
  for (std::size_t t = 0; t + 2 < triangles.size(); t += 3)
  {
    const std::size_t a = triangles[t], b = triangles[t + 1], c = triangles[t + 2];
    const double ax = points[2 * a], ay = points[2 * a + 1];
    const double bx = points[2 * b], by = points[2 * b + 1];
    const double cx = points[2 * c], cy = points[2 * c + 1];
    const double area = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
    if (area == 0.0)
    {
      continue;
    }
    const int x0 = std::max(0, static_cast<int>(std::ceil(std::min({ ax, bx, cx }) - 0.5)));
    const int x1 =
      std::min(width - 1, static_cast<int>(std::floor(std::max({ ax, bx, cx }) - 0.5)));
    const int y0 = std::max(0, static_cast<int>(std::ceil(std::min({ ay, by, cy }) - 0.5)));
    const int y1 =
      std::min(height - 1, static_cast<int>(std::floor(std::max({ ay, by, cy }) - 0.5)));
    for (int y = y0; y <= y1; ++y)
    {
      for (int x = x0; x <= x1; ++x)
      {
        const double px = x + 0.5, py = y + 0.5;
        const double wa = ((bx - px) * (cy - py) - (by - py) * (cx - px)) / area;
        const double wb = ((cx - px) * (ay - py) - (cy - py) * (ax - px)) / area;
        const double wc = 1.0 - wa - wb;
        if (wa >= -1e-9 && wb >= -1e-9 && wc >= -1e-9)
        {
          visit(x, y, a, b, c, wa, wb, wc);
        }
      }
    }
  }
}
}

#endif
