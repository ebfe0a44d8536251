// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgContourOverlap.h"

#include "pvgContourTree.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace pvg
{
namespace
{
using Spans = std::vector<std::pair<double, double>>;

/// The interior of `polygon` on the line y = `y`: sorted disjoint intervals (even-odd rule).
Spans RowSpans(const Polygon2& polygon, double y)
{
  std::vector<double> xs;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i)
  {
    const Point2& a = polygon[i];
    const Point2& b = polygon[(i + 1) % n];
    // Half-open in y so that a vertex on the line counts once.
    if ((a[1] <= y && b[1] > y) || (b[1] <= y && a[1] > y))
    {
      xs.push_back(a[0] + (y - a[1]) / (b[1] - a[1]) * (b[0] - a[0]));
    }
  }
  std::sort(xs.begin(), xs.end());
  Spans spans;
  for (std::size_t i = 0; i + 1 < xs.size(); i += 2)
  {
    spans.emplace_back(xs[i], xs[i + 1]);
  }
  return spans;
}

double IntersectionLength(const Spans& a, const Spans& b)
{
  double length = 0.0;
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size())
  {
    const double lo = std::max(a[i].first, b[j].first);
    const double hi = std::min(a[i].second, b[j].second);
    if (hi > lo)
    {
      length += hi - lo;
    }
    if (a[i].second < b[j].second)
    {
      ++i;
    }
    else
    {
      ++j;
    }
  }
  return length;
}

void YRange(const Polygon2& polygon, double& lo, double& hi)
{
  lo = std::numeric_limits<double>::infinity();
  hi = -lo;
  for (const Point2& p : polygon)
  {
    lo = std::min(lo, p[1]);
    hi = std::max(hi, p[1]);
  }
}
}

SliceOverlap ComputeOverlap(const std::vector<Polygon2>& lower, const std::vector<Polygon2>& upper,
                            int rows)
{
  SliceOverlap result;
  for (const Polygon2& c : lower)
  {
    result.LowerAreas.push_back(std::abs(SignedArea(c)));
  }
  for (const Polygon2& c : upper)
  {
    result.UpperAreas.push_back(std::abs(SignedArea(c)));
  }
  result.Overlap.assign(lower.size(), std::vector<double>(upper.size(), 0.0));
  const ContourTree lowerTree = ContourTree::FromContours(lower),
                    upperTree = ContourTree::FromContours(upper);
  for (std::size_t i = 0; i < lower.size(); ++i)
  {
    result.LowerSigns.push_back(lowerTree.Depth(int(i)) % 2 == 1 ? 1 : -1);
  }
  for (std::size_t j = 0; j < upper.size(); ++j)
  {
    result.UpperSigns.push_back(upperTree.Depth(int(j)) % 2 == 1 ? 1 : -1);
  }
  if (lower.empty() || upper.empty())
  {
    return result;
  }
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  std::vector<std::array<double, 2>> lowerY(lower.size()), upperY(upper.size());
  for (std::size_t i = 0; i < lower.size(); ++i)
  {
    YRange(lower[i], lowerY[i][0], lowerY[i][1]);
    lo = std::min(lo, lowerY[i][0]);
    hi = std::max(hi, lowerY[i][1]);
  }
  for (std::size_t j = 0; j < upper.size(); ++j)
  {
    YRange(upper[j], upperY[j][0], upperY[j][1]);
    lo = std::min(lo, upperY[j][0]);
    hi = std::max(hi, upperY[j][1]);
  }
  rows = std::max(rows, 16);
  const double step = (hi - lo) / double(rows);
  if (!(step > 0.0))
  {
    return result;
  }
  std::vector<Spans> lowerSpans(lower.size()), upperSpans(upper.size());
  for (int r = 0; r < rows; ++r)
  {
    const double y = lo + (double(r) + 0.5) * step;
    for (std::size_t i = 0; i < lower.size(); ++i)
    {
      lowerSpans[i] = (y >= lowerY[i][0] && y <= lowerY[i][1]) ? RowSpans(lower[i], y) : Spans();
    }
    for (std::size_t j = 0; j < upper.size(); ++j)
    {
      upperSpans[j] = (y >= upperY[j][0] && y <= upperY[j][1]) ? RowSpans(upper[j], y) : Spans();
    }
    for (std::size_t i = 0; i < lower.size(); ++i)
    {
      if (lowerSpans[i].empty())
      {
        continue;
      }
      for (std::size_t j = 0; j < upper.size(); ++j)
      {
        if (!upperSpans[j].empty())
        {
          result.Overlap[i][j] += IntersectionLength(lowerSpans[i], upperSpans[j]) * step;
        }
      }
    }
  }
  return result;
}
}
