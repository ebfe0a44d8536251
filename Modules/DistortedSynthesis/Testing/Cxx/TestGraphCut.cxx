// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The minimum cut against a brute-force minimum over all 2^n partitions, and against Boost's
// boykov_kolmogorov_max_flow (pvg::MinimumCutBoost) on seam-sized graphs.
#include "pvgError.h"
#include "pvgAlphaShape.h"
#include "pvgGraphCut.h"

#include <gtest/gtest.h>

#include <algorithm>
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
    const pvg::CutResult reference = pvg::MinimumCutBoost(n, edges, source, sink);
    ASSERT_NEAR(reference.Value, best, 1e-9 * (1.0 + best)) << "trial " << trial;
    // The partition it returns achieves that value.
    unsigned mask = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
      mask |= cut.SourceSide[i] ? (1u << i) : 0u;
    }
    EXPECT_NEAR(CutValue(edges, source, sink, mask), best, 1e-9 * (1.0 + best));
  }
}

namespace
{
// A seam graph like the benchmark's: the alpha-shape edges of a w x h pixel grid (each pixel's
// four neighbours and one diagonal), edge cost the sum of two node costs from random colour
// differences, the left column tied to the source and the right one to the sink.
struct SeamGraph
{
  std::size_t Nodes = 0;
  std::vector<pvg::CutEdge> Edges;
  std::vector<double> Source, Sink;
  std::vector<double> XY;
};

SeamGraph GridSeamGraph(int w, int h, std::uint32_t seed, bool softTerminals)
{
  std::vector<double> xy;
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      xy.push_back(x + 0.5);
      xy.push_back(y + 0.5);
    }
  }
  const pvg::AlphaShape shape(xy.data(), xy.size() / 2, 1.0);
  std::mt19937 random(seed);
  SeamGraph graph;
  graph.Nodes = xy.size() / 2;
  graph.XY = xy;
  std::vector<double> cost(graph.Nodes);
  for (double& c : cost)
  {
    const double d = static_cast<double>(random() % 64);
    c = 3.0 * d * d;
  }
  for (const auto& e : shape.Edges())
  {
    graph.Edges.push_back({ e.first, e.second, cost[e.first] + cost[e.second] });
  }
  const double inf = std::numeric_limits<double>::infinity();
  graph.Source.assign(graph.Nodes, 0.0);
  graph.Sink.assign(graph.Nodes, 0.0);
  for (int y = 0; y < h; ++y)
  {
    graph.Source[static_cast<std::size_t>(y) * w] = inf;
    graph.Sink[static_cast<std::size_t>(y) * w + w - 1] = inf;
  }
  if (softTerminals)
  {
    // Finite links to both terminals inside, as the refinement patches' graphs have.
    for (std::size_t i = 0; i < graph.Nodes; ++i)
    {
      if (random() % 7 == 0)
      {
        (random() % 2 ? graph.Source : graph.Sink)[i] += static_cast<double>(random() % 5000);
      }
    }
  }
  return graph;
}
}

// The benchmark's graph (100 x 200 nodes) and smaller ones: PVG's cut has Boost's value, and its
// partition achieves that value.
TEST(GraphCut, EqualsBoostOnSeamGraphs)
{
  for (int trial = 0; trial < 6; ++trial)
  {
    const bool benchmarkGraph = trial == 0;
    const auto seed = static_cast<std::uint32_t>(trial);
    const SeamGraph g = benchmarkGraph
      ? GridSeamGraph(100, 200, 3, false)
      : GridSeamGraph(20 + 7 * trial, 15 + 11 * trial, seed, trial % 2);
    const pvg::CutResult cut = pvg::MinimumCut(g.Nodes, g.Edges, g.Source, g.Sink);
    const pvg::CutResult reference = pvg::MinimumCutBoost(g.Nodes, g.Edges, g.Source, g.Sink);
    ASSERT_TRUE(std::isfinite(cut.Value));
    EXPECT_NEAR(cut.Value, reference.Value, 1e-9 * reference.Value) << "trial " << trial;
    bool dual = false;
    const pvg::CutResult planar =
      pvg::MinimumCutPlanar(g.Nodes, g.XY, g.Edges, g.Source, g.Sink, &dual);
    EXPECT_NEAR(planar.Value, reference.Value, 1e-9 * reference.Value) << "trial " << trial;
    // Infinite ties only: the dual path; finite terminal links: Boykov-Kolmogorov.
    EXPECT_EQ(dual, trial % 2 == 0) << "trial " << trial;
    double value = 0.0;
    for (const pvg::CutEdge& e : g.Edges)
    {
      value += cut.SourceSide[e.A] != cut.SourceSide[e.B] ? e.Capacity : 0.0;
    }
    for (std::size_t i = 0; i < g.Nodes; ++i)
    {
      value += cut.SourceSide[i] ? g.Sink[i] : g.Source[i];
    }
    EXPECT_NEAR(value, reference.Value, 1e-9 * reference.Value) << "trial " << trial;
  }
}

// Small planar graphs (Delaunay edges of random points, some dropped) with a run of hull nodes
// tied to the source and another to the sink: the dual shortest path against brute force.
TEST(GraphCut, PlanarDualEqualsBruteForce)
{
  std::mt19937 random(11);
  std::uniform_real_distribution<double> coordinate(0.0, 10.0), capacity(0.0, 10.0);
  const double inf = std::numeric_limits<double>::infinity();
  int dualUsed = 0;
  for (int trial = 0; trial < 200; ++trial)
  {
    const std::size_t n = 4 + trial % 9; // 4 to 12 nodes
    std::vector<double> xy;
    for (std::size_t i = 0; i < 2 * n; ++i)
    {
      xy.push_back(coordinate(random));
    }
    const pvg::AlphaShape shape(xy.data(), n, 1e3); // alpha above every circumradius: Delaunay
    std::vector<pvg::CutEdge> edges;
    for (const auto& e : shape.Edges())
    {
      if (random() % 5 != 0)
      {
        edges.push_back({ e.first, e.second, capacity(random) });
      }
    }
    // Hull nodes in angular order around the centroid; a run for each terminal.
    double cx = 0.0, cy = 0.0;
    for (std::size_t i = 0; i < n; ++i)
    {
      cx += xy[2 * i] / n;
      cy += xy[2 * i + 1] / n;
    }
    const std::vector<unsigned char> boundary = shape.BoundaryPoints();
    std::vector<std::size_t> hull;
    for (std::size_t i = 0; i < n; ++i)
    {
      if (boundary[i])
      {
        hull.push_back(i);
      }
    }
    std::sort(hull.begin(), hull.end(), [&](std::size_t a, std::size_t b) {
      return std::atan2(xy[2 * a + 1] - cy, xy[2 * a] - cx) <
        std::atan2(xy[2 * b + 1] - cy, xy[2 * b] - cx);
    });
    std::vector<double> source(n, 0.0), sink(n, 0.0);
    const std::size_t h = hull.size();
    const std::size_t s0 = random() % h, sn = 1 + random() % std::max<std::size_t>(1, h / 2);
    for (std::size_t k = 0; k < sn; ++k)
    {
      source[hull[(s0 + k) % h]] = inf;
    }
    const std::size_t t0 = s0 + sn + random() % 2;
    for (std::size_t k = t0; k < s0 + h; ++k)
    {
      if (random() % 3 != 0)
      {
        sink[hull[k % h]] = inf;
      }
    }
    double best = inf;
    for (unsigned mask = 0; mask < (1u << n); ++mask)
    {
      best = std::min(best, CutValue(edges, source, sink, mask));
    }
    bool dual = false;
    const pvg::CutResult cut = pvg::MinimumCutPlanar(n, xy, edges, source, sink, &dual);
    dualUsed += dual ? 1 : 0;
    ASSERT_NEAR(cut.Value, best, 1e-9 * (1.0 + best)) << "trial " << trial << " dual " << dual;
    unsigned mask = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
      mask |= cut.SourceSide[i] ? (1u << i) : 0u;
    }
    EXPECT_NEAR(CutValue(edges, source, sink, mask), best, 1e-9 * (1.0 + best))
      << "trial " << trial;
  }
  // Most of these graphs qualify for the dual (the rest, e.g. a dropped hull edge exposing an
  // inner node between two runs, fall back to Boykov-Kolmogorov).
  EXPECT_GT(dualUsed, 100);
}

TEST(GraphCut, BothTerminalsTiedIsInfinite)
{
  const double inf = std::numeric_limits<double>::infinity();
  const pvg::CutResult cut =
    pvg::MinimumCut(2, { { 0, 1, 1.0 } }, { inf, 0.0 }, { 0.0, inf });
  EXPECT_DOUBLE_EQ(cut.Value, 1.0);
  const pvg::CutResult both = pvg::MinimumCut(1, {}, { inf }, { inf });
  EXPECT_TRUE(std::isinf(both.Value));
  // A path of infinite edges between the two terminals.
  const pvg::CutResult path =
    pvg::MinimumCut(3, { { 0, 1, inf }, { 1, 2, inf } }, { inf, 0.0, 0.0 }, { 0.0, 0.0, inf });
  EXPECT_TRUE(std::isinf(path.Value));
}

TEST(GraphCut, BadInput)
{
  EXPECT_THROW(pvg::MinimumCut(2, { { 0, 2, 1.0 } }, { 0, 0 }, { 0, 0 }), pvg::InputError);
  EXPECT_THROW(pvg::MinimumCut(2, { { 0, 1, -1.0 } }, { 0, 0 }, { 0, 0 }), pvg::InputError);
  EXPECT_THROW(pvg::MinimumCut(2, {}, { 0 }, { 0, 0 }), pvg::InputError);
  EXPECT_THROW(pvg::MinimumCut(1, {}, { std::nan("") }, { 0 }), pvg::InputError);
  EXPECT_THROW(pvg::MinimumCut(2, { { 0, 1, std::nan("") } }, { 0, 0 }, { 0, 0 }), pvg::InputError);
  EXPECT_THROW(pvg::MinimumCutBoost(2, { { 0, 2, 1.0 } }, { 0, 0 }, { 0, 0 }), pvg::InputError);
}
