// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgStrokeGeometry.h"

#include <algorithm>
#include <cmath>

namespace pvg
{
namespace
{
double Distance(const Point2& a, const Point2& b)
{
  return std::hypot(a[0] - b[0], a[1] - b[1]);
}

double Cross2(const Point2& o, const Point2& a, const Point2& b)
{
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

bool OnSegment(const Point2& p, const Point2& a, const Point2& b)
{
  return std::min(a[0], b[0]) <= p[0] && p[0] <= std::max(a[0], b[0]) &&
    std::min(a[1], b[1]) <= p[1] && p[1] <= std::max(a[1], b[1]);
}

int Sign(double v)
{
  return (v > 0.0) - (v < 0.0);
}

// Segments [a,b] and [c,d] cross or touch (collinear overlap included).
bool SegmentsMeet(const Point2& a, const Point2& b, const Point2& c, const Point2& d)
{
  const int d1 = Sign(Cross2(c, d, a));
  const int d2 = Sign(Cross2(c, d, b));
  const int d3 = Sign(Cross2(a, b, c));
  const int d4 = Sign(Cross2(a, b, d));
  if (d1 * d2 < 0 && d3 * d4 < 0)
  {
    return true;
  }
  return (d1 == 0 && OnSegment(a, c, d)) || (d2 == 0 && OnSegment(b, c, d)) ||
    (d3 == 0 && OnSegment(c, a, b)) || (d4 == 0 && OnSegment(d, a, b));
}

// The point at arc length s along the polyline (clamped to its ends).
Point2 PointAtLength(const Polyline2& points, const std::vector<double>& cumulative, double s)
{
  s = std::clamp(s, 0.0, cumulative.back());
  const auto it = std::upper_bound(cumulative.begin(), cumulative.end(), s);
  std::size_t i = static_cast<std::size_t>(std::distance(cumulative.begin(), it));
  if (i >= points.size())
  {
    return points.back();
  }
  if (i == 0)
  {
    return points.front();
  }
  const double segment = cumulative[i] - cumulative[i - 1];
  const double t = segment > 0.0 ? (s - cumulative[i - 1]) / segment : 0.0;
  return { points[i - 1][0] + t * (points[i][0] - points[i - 1][0]),
           points[i - 1][1] + t * (points[i][1] - points[i - 1][1]) };
}

std::vector<double> CumulativeLengths(const Polyline2& points)
{
  std::vector<double> cumulative(points.size(), 0.0);
  for (std::size_t i = 1; i < points.size(); ++i)
  {
    cumulative[i] = cumulative[i - 1] + Distance(points[i - 1], points[i]);
  }
  return cumulative;
}
}

bool Stroke::IsClosed() const
{
  return this->Closed.has_value() ? *this->Closed : EndsMeet(this->Points);
}

double PolylineLength(const Polyline2& points, bool closed)
{
  if (points.size() < 2)
  {
    return 0.0;
  }
  double length = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i)
  {
    length += Distance(points[i - 1], points[i]);
  }
  if (closed)
  {
    length += Distance(points.back(), points.front());
  }
  return length;
}

bool EndsMeet(const Polyline2& points, double tolerance)
{
  return points.size() >= 3 && Distance(points.front(), points.back()) <= tolerance;
}

Polyline2 ResampleEvenly(const Polyline2& input, double spacing, bool closed)
{
  if (input.empty() || !(spacing > 0.0))
  {
    return {};
  }
  Polyline2 points = input;
  if (closed && input.size() > 1)
  {
    points.push_back(input.front()); // walk the closing segment too
  }
  const std::vector<double> cumulative = CumulativeLengths(points);
  const double total = cumulative.back();
  if (total <= 0.0)
  {
    return { input.front() };
  }
  Polyline2 result;
  if (closed)
  {
    // Whole number of equal intervals around the loop, as close to `spacing` as possible.
    const auto count =
      std::max<std::size_t>(3, static_cast<std::size_t>(std::lround(total / spacing)));
    const double step = total / static_cast<double>(count);
    for (std::size_t k = 0; k < count; ++k)
    {
      result.push_back(PointAtLength(points, cumulative, step * static_cast<double>(k)));
    }
    return result;
  }
  for (double s = 0.0; s < total - 1e-9 * total; s += spacing)
  {
    result.push_back(PointAtLength(points, cumulative, s));
  }
  if (result.empty() || Distance(result.back(), points.back()) > 1e-9 * total)
  {
    result.push_back(points.back());
  }
  return result;
}

double SignedArea(const Polyline2& points)
{
  double twiceArea = 0.0;
  for (std::size_t i = 0, n = points.size(); i < n; ++i)
  {
    const Point2& a = points[i];
    const Point2& b = points[(i + 1) % n];
    twiceArea += a[0] * b[1] - b[0] * a[1];
  }
  return 0.5 * twiceArea;
}

bool IsClockwise(const Polyline2& points)
{
  return SignedArea(points) < 0.0;
}

bool SelfIntersects(const Polyline2& points, bool closed)
{
  // Drop consecutive duplicates: a zero-length segment would "touch" its neighbours.
  Polyline2 p;
  for (const Point2& q : points)
  {
    if (p.empty() || Distance(p.back(), q) > 0.0)
    {
      p.push_back(q);
    }
  }
  if (closed && p.size() > 1 && Distance(p.back(), p.front()) == 0.0)
  {
    p.pop_back();
  }
  const std::size_t n = p.size();
  if (n < 3)
  {
    return false;
  }
  const std::size_t segments = closed ? n : n - 1;
  for (std::size_t i = 0; i < segments; ++i)
  {
    for (std::size_t j = i + 1; j < segments; ++j)
    {
      const bool adjacent = (j == i + 1) || (closed && i == 0 && j == segments - 1);
      if (adjacent)
      {
        // Neighbours share a point; they intersect only if they fold back onto each other.
        const Point2& a = p[i];
        const Point2& b = p[(i + 1) % n];
        const Point2& c = p[(j + 1) % n];
        const Point2& shared = (j == i + 1) ? b : a;
        const Point2& other1 = (j == i + 1) ? a : b;
        const Point2& other2 = (j == i + 1) ? c : p[j];
        if (Sign(Cross2(shared, other1, other2)) == 0 &&
            ((other1[0] - shared[0]) * (other2[0] - shared[0]) +
             (other1[1] - shared[1]) * (other2[1] - shared[1])) > 0.0)
        {
          return true;
        }
        continue;
      }
      if (SegmentsMeet(p[i], p[(i + 1) % n], p[j], p[(j + 1) % n]))
      {
        return true;
      }
    }
  }
  return false;
}

EndCorner DetectEndCorner(const Polyline2& points, const EndCornerOptions& options)
{
  EndCorner best;
  if (points.size() < 3)
  {
    return best;
  }
  const std::vector<double> cumulative = CumulativeLengths(points);
  const double total = cumulative.back();
  const double local = options.LocalWindow, confirm = options.ConfirmWindow;
  const double first =
    std::max({ total - options.MaxTailPixels, total * (1.0 - options.MaxTailFraction), confirm });
  const double last = total - std::max(options.MinTailPixels, local);
  if (!(first <= last))
  {
    return best;
  }
  const double pi = 3.14159265358979323846;
  // The turn at arc length s between the chords [s - w, s] and [s, s + w] (the second cut at
  // the end), in degrees; -1 where a chord has no length.
  auto turnAt = [&](double s, double w) {
    const Point2 at = PointAtLength(points, cumulative, s);
    const Point2 before = PointAtLength(points, cumulative, s - w);
    const Point2 after = PointAtLength(points, cumulative, std::min(total, s + w));
    const double ax = at[0] - before[0], ay = at[1] - before[1];
    const double bx = after[0] - at[0], by = after[1] - at[1];
    const double na = std::hypot(ax, ay), nb = std::hypot(bx, by);
    if (na == 0.0 || nb == 0.0)
    {
      return -1.0;
    }
    return std::acos(std::clamp((ax * bx + ay * by) / (na * nb), -1.0, 1.0)) * 180.0 / pi;
  };
  // Every half pixel along the end stretch, so the result does not depend on how densely the
  // input was sampled, and the input's own vertices (a drawn corner sits on one).
  std::vector<double> candidates;
  const int steps = static_cast<int>(std::floor((last - first) / 0.5));
  for (int step = 0; step <= steps; ++step)
  {
    candidates.push_back(first + 0.5 * step);
  }
  for (double s : cumulative)
  {
    if (s >= first && s <= last)
    {
      candidates.push_back(s);
    }
  }
  std::sort(candidates.begin(), candidates.end());
  std::vector<double> localTurn(candidates.size());
  for (std::size_t c = 0; c < candidates.size(); ++c)
  {
    localTurn[c] = turnAt(candidates[c], local);
  }
  double bestS = 0.0;
  for (std::size_t c = 0; c < candidates.size(); ++c)
  {
    const double s = candidates[c];
    const double turn = turnAt(s, confirm);
    if (turn < options.MinTurnDegrees || turn <= best.TurnDegrees)
    {
      continue;
    }
    // Local: somewhere within LocalSlack pixels the stroke turns by more than a wobble can.
    bool sharp = false;
    for (std::size_t d = c;
         d < candidates.size() && candidates[d] <= s + options.LocalSlack && !sharp; ++d)
    {
      sharp = localTurn[d] > options.WobbleDegrees;
    }
    for (std::size_t d = c; d-- > 0 && candidates[d] >= s - options.LocalSlack && !sharp;)
    {
      sharp = localTurn[d] > options.WobbleDegrees;
    }
    if (!sharp)
    {
      continue;
    }
    best.Found = true;
    best.TurnDegrees = turn;
    bestS = s;
  }
  if (!best.Found)
  {
    return best;
  }
  const auto nearest =
    std::min_element(cumulative.begin(), cumulative.end(),
                     [&](double a, double b) { return std::abs(a - bestS) < std::abs(b - bestS); });
  best.Index = static_cast<std::size_t>(std::distance(cumulative.begin(), nearest));
  best.TailPixels = total - bestS;
  const Point2 at = PointAtLength(points, cumulative, bestS);
  const double tx = points.back()[0] - at[0], ty = points.back()[1] - at[1];
  const double nt = std::hypot(tx, ty);
  best.TailDirection = nt > 0.0 ? Point2{ tx / nt, ty / nt } : Point2{ 0.0, 0.0 };
  return best;
}
}
