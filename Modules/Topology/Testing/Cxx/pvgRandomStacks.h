// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Random contour stacks for tests: perturbed circles on a grid, some with holes and islands.
#ifndef pvgRandomStacks_h
#define pvgRandomStacks_h

#include "pvgContourStack.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace pvgtest
{
inline pvg::Polygon2 Blob(double cx, double cy, double r, int n, std::mt19937& random,
                          bool wobble = true)
{
  std::uniform_real_distribution<double> jitter(0.92, 1.08);
  pvg::Polygon2 p;
  for (int i = 0; i < n; ++i)
  {
    const double a = 2.0 * 3.141592653589793 * i / n;
    const double s = wobble ? r * jitter(random) : r;
    p.push_back({ cx + s * std::cos(a), cy + s * std::sin(a) });
  }
  return p;
}

inline pvg::ContourSlice RandomSlice(double z, std::mt19937& random, int maxBlobs)
{
  pvg::ContourSlice slice{ z, {} };
  std::uniform_int_distribution<int> count(0, maxBlobs), points(8, 30);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<int> cells{ 0, 1, 2, 3, 4, 5 };
  std::shuffle(cells.begin(), cells.end(), random);
  const int blobs = count(random);
  for (int b = 0; b < blobs; ++b)
  {
    const double cx = 40.0 * (cells[b] % 3), cy = 40.0 * (cells[b] / 3);
    const double r = 10.0 + 6.0 * unit(random);
    slice.Contours.push_back(Blob(cx, cy, r, points(random), random));
    if (unit(random) < 0.3)
    {
      slice.Contours.push_back(Blob(cx, cy, 0.45 * r, points(random), random));
      if (unit(random) < 0.4)
      {
        slice.Contours.push_back(Blob(cx, cy, 0.15 * r, points(random), random));
      }
    }
  }
  return slice;
}

inline pvg::ContourStack RandomStack(std::mt19937& random, int slices, int maxBlobs)
{
  pvg::ContourStack stack;
  for (int s = 0; s < slices; ++s)
  {
    stack.Slices.push_back(RandomSlice(10.0 * s, random, maxBlobs));
  }
  pvg::ValidateContourStack(stack, "random");
  return stack;
}
}

#endif
