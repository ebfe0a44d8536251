// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The minimum cut against a brute-force minimum over all 2^n partitions.
#include "pvgError.h"
#include "pvgGraphCut.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace
{
double CutValue(const std::vector<pvg::CutEdge>& edges, const std::vector<double>& source,
                const std::vector<double>& sink, unsigned mask)
{
  double value = 0.0;
  for (const pvg::CutEdge& e : edges)
  {
    if (((mask >> e.A) & 1u) != ((mask >> e.B) & 1u))
    {
      value += e.Capacity;
    }
  }
  for (std::size_t i = 0; i < source.size(); ++i)
  {
    // Source side: bit set. A sink-side node severs its source link and vice versa.
    value += ((mask >> i) & 1u) ? sink[i] : source[i];
  }
  return value;
}
}

TEST(GraphCut, EqualsBruteForceOnRandomGraphs)
{
  std::mt19937 random(7);
  std::uniform_real_distribution<double> capacity(0.0, 10.0);
  const double inf = std::numeric_limits<double>::infinity();
  for (int trial = 0; trial < 200; ++trial)
  {
    const std::size_t n = 2 + trial % 11; // 2 to 12 nodes
    std::vector<pvg::CutEdge> edges;
    for (std::size_t a = 0; a < n; ++a)
    {
      for (std::size_t b = a + 1; b < n; ++b)
      {
        if (random() % 3 == 0)
        {
          edges.push_back({ a, b, capacity(random) });
        }
      }
    }
    std::vector<double> source(n, 0.0), sink(n, 0.0);
    for (std::size_t i = 0; i < n; ++i)
    {
      const unsigned kind = random() % 6;
      if (kind == 0)
      {
        source[i] = inf; // tied, as the seam's outermost nodes are
      }
      else if (kind == 1)
      {
        sink[i] = inf;
      }
      else if (kind == 2)
      {
        source[i] = capacity(random);
      }
      else if (kind == 3)
      {
        sink[i] = capacity(random);
      }
    }
    double best = inf;
    for (unsigned mask = 0; mask < (1u << n); ++mask)
    {
      best = std::min(best, CutValue(edges, source, sink, mask));
    }
    const pvg::CutResult cut = pvg::MinimumCut(n, edges, source, sink);
    ASSERT_NEAR(cut.Value, best, 1e-9 * (1.0 + best)) << "trial " << trial;
    // The partition it returns achieves that value.
    unsigned mask = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
      mask |= cut.SourceSide[i] ? (1u << i) : 0u;
    }
    EXPECT_NEAR(CutValue(edges, source, sink, mask), best, 1e-9 * (1.0 + best));
  }
}

TEST(GraphCut, BothTerminalsTiedIsInfinite)
{
  const double inf = std::numeric_limits<double>::infinity();
  const pvg::CutResult cut =
    pvg::MinimumCut(2, { { 0, 1, 1.0 } }, { inf, 0.0 }, { 0.0, inf });
  EXPECT_DOUBLE_EQ(cut.Value, 1.0);
  const pvg::CutResult both = pvg::MinimumCut(1, {}, { inf }, { inf });
  EXPECT_TRUE(std::isinf(both.Value));
}

TEST(GraphCut, BadInput)
{
  EXPECT_THROW(pvg::MinimumCut(2, { { 0, 2, 1.0 } }, { 0, 0 }, { 0, 0 }), pvg::InputError);
  EXPECT_THROW(pvg::MinimumCut(2, { { 0, 1, -1.0 } }, { 0, 0 }, { 0, 0 }), pvg::InputError);
  EXPECT_THROW(pvg::MinimumCut(2, {}, { 0 }, { 0, 0 }), pvg::InputError);
  EXPECT_THROW(pvg::MinimumCut(1, {}, { std::nan("") }, { 0 }), pvg::InputError);
}
