// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgDepthPath.h"

#include <algorithm>
#include <limits>
#include <numeric>

namespace pvg
{
namespace
{
constexpr double Unreachable = -std::numeric_limits<double>::infinity();

// Forward pass from a given set of start scores; fills back pointers and returns the last
// column's scores. `start` holds column 0's scores (Unreachable where a path may not start).
std::vector<double> ForwardPass(const std::vector<float>& scores, int rows, int columns, int c,
                                std::vector<double> start, std::vector<int>& back)
{
  back.assign(static_cast<std::size_t>(rows) * columns, -1);
  std::vector<double> previous = std::move(start), current(rows);
  for (int y = 1; y < columns; ++y)
  {
    const float* s = scores.data() + static_cast<std::size_t>(rows) * y;
    int* b = back.data() + static_cast<std::size_t>(rows) * y;
    for (int x = 0; x < rows; ++x)
    {
      double best = Unreachable;
      int from = -1;
      for (int x0 = std::max(0, x - c), x1 = std::min(rows - 1, x + c); x0 <= x1; ++x0)
      {
        if (previous[x0] > best)
        {
          best = previous[x0];
          from = x0;
        }
      }
      current[x] = from < 0 ? Unreachable : best + s[x];
      b[x] = from;
    }
    std::swap(previous, current);
  }
  return previous;
}

DepthPath Trace(const std::vector<int>& back, int rows, int columns, int end, double score)
{
  DepthPath path;
  path.Score = score;
  path.Rows.resize(columns);
  int x = end;
  for (int y = columns - 1; y >= 0; --y)
  {
    path.Rows[y] = x;
    if (y > 0)
    {
      x = back[static_cast<std::size_t>(rows) * y + x];
    }
  }
  return path;
}

DepthPath OpenPath(const std::vector<float>& scores, int rows, int columns, int c)
{
  std::vector<double> start(scores.begin(), scores.begin() + rows);
  std::vector<int> back;
  const std::vector<double> last = ForwardPass(scores, rows, columns, c, start, back);
  const int end = static_cast<int>(std::max_element(last.begin(), last.end()) - last.begin());
  return Trace(back, rows, columns, end, last[end]);
}

// For every start row s: the best open path that starts at s (one backward pass).
std::vector<double> BestFromEachStart(const std::vector<float>& scores, int rows, int columns,
                                      int c)
{
  std::vector<double> next(scores.end() - rows, scores.end()), current(rows);
  for (int y = columns - 2; y >= 0; --y)
  {
    const float* s = scores.data() + static_cast<std::size_t>(rows) * y;
    for (int x = 0; x < rows; ++x)
    {
      double best = Unreachable;
      for (int x0 = std::max(0, x - c), x1 = std::min(rows - 1, x + c); x0 <= x1; ++x0)
      {
        best = std::max(best, next[x0]);
      }
      current[x] = best + s[x];
    }
    std::swap(next, current);
  }
  return next;
}

DepthPath ClosedPath(const std::vector<float>& scores, int rows, int columns, int c)
{
  // The open optimum bounds the closed one; if it closes, it is the answer.
  DepthPath open = OpenPath(scores, rows, columns, c);
  if (std::abs(open.Rows.front() - open.Rows.back()) <= c)
  {
    return open;
  }
  const std::vector<double> bound = BestFromEachStart(scores, rows, columns, c);
  std::vector<int> order(rows);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return bound[a] > bound[b]; });

  DepthPath best;
  best.Score = Unreachable;
  std::vector<int> back;
  for (int s : order)
  {
    if (bound[s] <= best.Score)
    {
      break; // no remaining start can beat the best closed path found
    }
    std::vector<double> start(rows, Unreachable);
    start[s] = scores[s];
    const std::vector<double> last = ForwardPass(scores, rows, columns, c, start, back);
    int end = -1;
    for (int x = std::max(0, s - c), x1 = std::min(rows - 1, s + c); x <= x1; ++x)
    {
      if (end < 0 || last[x] > last[end])
      {
        end = x;
      }
    }
    if (end >= 0 && last[end] > best.Score)
    {
      best = Trace(back, rows, columns, end, last[end]);
    }
  }
  return best;
}

void Enumerate(const std::vector<float>& scores, int rows, int columns, int c, bool closed,
               std::vector<int>& current, double sum, DepthPath& best)
{
  const int y = static_cast<int>(current.size());
  if (y == columns)
  {
    if ((!closed || std::abs(current.front() - current.back()) <= c) && sum > best.Score)
    {
      best.Score = sum;
      best.Rows = current;
    }
    return;
  }
  int lo = 0, hi = rows - 1;
  if (y > 0)
  {
    lo = std::max(0, current.back() - c);
    hi = std::min(rows - 1, current.back() + c);
  }
  for (int x = lo; x <= hi; ++x)
  {
    current.push_back(x);
    Enumerate(scores, rows, columns, c, closed, current,
              sum + scores[static_cast<std::size_t>(rows) * y + x], best);
    current.pop_back();
  }
}
}

DepthPath OptimalDepthPath(const std::vector<float>& scores, int rows, int columns, int continuity,
                           bool closed)
{
  if (rows <= 0 || columns <= 0 ||
      scores.size() < static_cast<std::size_t>(rows) * static_cast<std::size_t>(columns))
  {
    return {};
  }
  const int c = std::max(0, continuity);
  return closed ? ClosedPath(scores, rows, columns, c) : OpenPath(scores, rows, columns, c);
}

DepthPath BruteForceDepthPath(const std::vector<float>& scores, int rows, int columns,
                              int continuity, bool closed)
{
  DepthPath best;
  best.Score = Unreachable;
  if (rows <= 0 || columns <= 0)
  {
    return {};
  }
  std::vector<int> current;
  Enumerate(scores, rows, columns, std::max(0, continuity), closed, current, 0.0, best);
  return best;
}
}
