// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Constrained Statistical Region Merging (Nock & Nielsen 2004): behaviour and properties.
#include "pvgError.h"
#include "pvgRegionMerging.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

namespace
{
// Two blocks of different intensity with noise: left half ~60, right half ~180.
std::vector<std::uint8_t> TwoBlocks(const std::array<int, 3>& d, std::mt19937& random, double noise)
{
  std::normal_distribution<double> gauss(0.0, noise);
  std::vector<std::uint8_t> v(std::size_t(d[0]) * d[1] * d[2]);
  for (int z = 0; z < d[2]; ++z)
    for (int y = 0; y < d[1]; ++y)
      for (int x = 0; x < d[0]; ++x)
      {
        const double base = x < d[0] / 2 ? 60.0 : 180.0;
        v[x + d[0] * (y + std::size_t(d[1]) * z)] =
          static_cast<std::uint8_t>(std::clamp(base + gauss(random), 0.0, 255.0));
      }
  return v;
}

std::size_t Index(const std::array<int, 3>& d, int x, int y, int z)
{
  return x + d[0] * (y + std::size_t(d[1]) * z);
}
}

TEST(RegionMerging, PairsAreSortedByDifferenceAndCoverTheSixNeighbourhood)
{
  std::mt19937 random(1);
  const std::array<int, 3> d{ 7, 5, 4 };
  const pvg::RegionMergingGraph graph(TwoBlocks(d, random, 20.0), d);
  EXPECT_EQ(graph.PairCount(), std::size_t((6 * 5 * 4) + (7 * 4 * 4) + (7 * 5 * 3)));
  int previous = -1;
  for (const std::uint32_t pair : graph.SortedPairs())
  {
    const int diff = std::abs(int(graph.Intensities()[pair / 3]) -
                              int(graph.Intensities()[graph.Neighbour(pair)]));
    ASSERT_GE(diff, previous);
    previous = diff;
  }
}

TEST(RegionMerging, SeedsSelectTheirBlock)
{
  std::mt19937 random(2);
  const std::array<int, 3> d{ 20, 12, 10 };
  const pvg::RegionMergingGraph graph(TwoBlocks(d, random, 8.0), d);
  std::vector<std::uint8_t> seeds(graph.VoxelCount(), pvg::NoSeed);
  seeds[Index(d, 3, 6, 5)] = pvg::ForegroundSeed;
  seeds[Index(d, 16, 6, 5)] = pvg::BackgroundSeed;
  pvg::RegionMergingOptions options;
  options.Q = 32;
  const auto result = pvg::MergeRegions(graph, seeds, options);
  std::size_t wrong = 0;
  for (int z = 0; z < d[2]; ++z)
    for (int y = 0; y < d[1]; ++y)
      for (int x = 0; x < d[0]; ++x)
      {
        wrong += result.Foreground[Index(d, x, y, z)] != (x < d[0] / 2);
      }
  EXPECT_EQ(wrong, 0u);
  EXPECT_GE(result.Regions, 2u);
}

TEST(RegionMerging, NeverMergesAcrossConstraints)
{
  // Property test: on random volumes with random seeds and a Q small enough to merge nearly
  // everything, no foreground seed ever ends up with a background seed, and every
  // foreground seed's voxel is in the result.
  std::mt19937 random(3);
  for (int trial = 0; trial < 40; ++trial)
  {
    std::uniform_int_distribution<int> size(2, 9);
    const std::array<int, 3> d{ size(random), size(random), size(random) };
    std::uniform_int_distribution<int> level(0, 255);
    std::vector<std::uint8_t> values(std::size_t(d[0]) * d[1] * d[2]);
    for (auto& v : values)
    {
      v = static_cast<std::uint8_t>(trial % 2 ? level(random) : level(random) / 16);
    }
    const pvg::RegionMergingGraph graph(values, d);
    std::vector<std::uint8_t> seeds(values.size(), pvg::NoSeed);
    std::uniform_int_distribution<std::size_t> voxel(0, values.size() - 1);
    for (int k = 0; k < 4; ++k)
    {
      seeds[voxel(random)] = pvg::ForegroundSeed;
      seeds[voxel(random)] = pvg::BackgroundSeed;
    }
    pvg::RegionMergingOptions options;
    options.Q = trial % 3 ? 0.01 : 32.0;
    const auto result = pvg::MergeRegions(graph, seeds, options);
    for (std::size_t v = 0; v < values.size(); ++v)
    {
      if (seeds[v] == pvg::ForegroundSeed)
      {
        EXPECT_EQ(result.Foreground[v], 1) << "trial " << trial;
      }
      if (seeds[v] == pvg::BackgroundSeed)
      {
        EXPECT_EQ(result.Foreground[v], 0) << "trial " << trial;
      }
    }
  }
}

TEST(RegionMerging, SmallerQMergesMore)
{
  std::mt19937 random(4);
  const std::array<int, 3> d{ 16, 16, 16 };
  const pvg::RegionMergingGraph graph(TwoBlocks(d, random, 25.0), d);
  const std::vector<std::uint8_t> seeds(graph.VoxelCount(), pvg::NoSeed);
  std::size_t previous = 0;
  for (double q : { 1.0, 8.0, 64.0, 512.0 })
  {
    pvg::RegionMergingOptions options;
    options.Q = q;
    const std::size_t regions = pvg::MergeRegions(graph, seeds, options).Regions;
    EXPECT_GE(regions, previous) << "Q = " << q;
    previous = regions;
  }
  EXPECT_GT(previous, 2u);
}

TEST(RegionMerging, DomainExcludesVoxels)
{
  std::mt19937 random(5);
  const std::array<int, 3> d{ 10, 10, 10 };
  std::vector<std::uint8_t> domain(1000, 1);
  for (int z = 0; z < 10; ++z)
    for (int y = 0; y < 10; ++y)
      domain[Index(d, 0, y, z)] = 0; // the x = 0 face is outside
  const pvg::RegionMergingGraph graph(TwoBlocks(d, random, 5.0), d, &domain);
  EXPECT_EQ(graph.DomainCount(), 900u);
  EXPECT_EQ(graph.PairCount(), std::size_t(8 * 10 * 10 + 9 * 9 * 10 * 2));
  std::vector<std::uint8_t> seeds(1000, pvg::NoSeed);
  seeds[Index(d, 2, 5, 5)] = pvg::ForegroundSeed;
  seeds[Index(d, 0, 5, 5)] = pvg::ForegroundSeed; // outside the domain: ignored
  pvg::RegionMergingOptions options;
  const auto result = pvg::MergeRegions(graph, seeds, options);
  for (int z = 0; z < 10; ++z)
    for (int y = 0; y < 10; ++y)
      EXPECT_EQ(result.Foreground[Index(d, 0, y, z)], 0);
  EXPECT_EQ(result.Foreground[Index(d, 3, 3, 3)], 1);
}

TEST(RegionMerging, BadInputIsRefused)
{
  const std::array<int, 3> d{ 2, 2, 2 };
  EXPECT_THROW(pvg::RegionMergingGraph(std::vector<std::uint8_t>(7), d), pvg::Error);
  const pvg::RegionMergingGraph graph(std::vector<std::uint8_t>(8), d);
  EXPECT_THROW(pvg::MergeRegions(graph, std::vector<std::uint8_t>(3), {}), pvg::Error);
  pvg::RegionMergingOptions bad;
  bad.Q = 0.0;
  EXPECT_THROW(pvg::MergeRegions(graph, std::vector<std::uint8_t>(8), bad), pvg::InputError);
  const float values[4] = { -1.0f, 0.0f, 0.5f, 2.0f };
  const auto q = pvg::QuantiseLevels(values, 4, 0.0f, 1.0f, 256);
  EXPECT_EQ(q[0], 0);
  EXPECT_EQ(q[2], 128);
  EXPECT_EQ(q[3], 255);
}

namespace
{
// Three slabs along x, intensities 200 | 120 | 20 with light noise: SRM at a large Q keeps the
// middle slab apart from both; a foreground seed lies in the bright slab, a background seed in
// the dark one, none in the middle.
std::vector<std::uint8_t> ThreeSlabs(const std::array<int, 3>& d, std::mt19937& random, int middle)
{
  std::normal_distribution<double> gauss(0.0, 3.0);
  std::vector<std::uint8_t> v(std::size_t(d[0]) * d[1] * d[2]);
  for (int z = 0; z < d[2]; ++z)
    for (int y = 0; y < d[1]; ++y)
      for (int x = 0; x < d[0]; ++x)
      {
        const double base = x < d[0] / 3 ? 200.0 : x < 2 * d[0] / 3 ? middle : 20.0;
        v[Index(d, x, y, z)] =
          static_cast<std::uint8_t>(std::clamp(base + gauss(random), 0.0, 255.0));
      }
  return v;
}
}

TEST(RegionMerging, CompletionAssignsUnseededRegionsByTheirMeans)
{
  const std::array<int, 3> d{ 24, 10, 8 };
  for (const int middle : { 150, 70 })
  {
    std::mt19937 random(7);
    const pvg::RegionMergingGraph graph(ThreeSlabs(d, random, middle), d);
    std::vector<std::uint8_t> seeds(graph.VoxelCount(), pvg::NoSeed);
    seeds[Index(d, 2, 5, 4)] = pvg::ForegroundSeed;
    seeds[Index(d, 21, 5, 4)] = pvg::BackgroundSeed;
    pvg::RegionMergingOptions options;
    options.Q = 4096; // fine regions: the middle slab stays apart from both others
    const auto plain = pvg::MergeRegions(graph, seeds, options);
    options.AssignUnseeded = true;
    const auto completed = pvg::MergeRegions(graph, seeds, options);
    std::size_t middlePlain = 0, middleCompleted = 0, brightCompleted = 0, darkCompleted = 0;
    for (int z = 0; z < d[2]; ++z)
      for (int y = 0; y < d[1]; ++y)
        for (int x = 0; x < d[0]; ++x)
        {
          const std::size_t v = Index(d, x, y, z);
          const int slab = x < d[0] / 3 ? 0 : x < 2 * d[0] / 3 ? 1 : 2;
          middlePlain += slab == 1 && plain.Foreground[v];
          middleCompleted += slab == 1 && completed.Foreground[v];
          brightCompleted += slab == 0 && completed.Foreground[v];
          darkCompleted += slab == 2 && completed.Foreground[v];
        }
    const std::size_t slabVoxels = std::size_t(d[0] / 3) * d[1] * d[2];
    EXPECT_LT(middlePlain, slabVoxels / 2)
      << "plain SRM leaves the middle slab (" << middle << ") unseeded";
    EXPECT_EQ(brightCompleted, slabVoxels);
    EXPECT_EQ(darkCompleted, 0u) << "the background seed's slab never joins the foreground";
    if (middle == 150)
    {
      EXPECT_EQ(middleCompleted, slabVoxels) << "150 is nearer 200 than 20: foreground";
    }
    else
    {
      EXPECT_EQ(middleCompleted, 0u) << "70 is nearer 20 than 200: background";
    }
    EXPECT_GT(completed.Assigned, 0u);
  }
}

TEST(RegionMerging, CompletionNeverJoinsForegroundAndBackground)
{
  // Random volumes and random seeds: no voxel seeded as background is ever foreground.
  std::mt19937 random(11);
  std::uniform_int_distribution<int> value(0, 255), coin(0, 40);
  for (int trial = 0; trial < 20; ++trial)
  {
    const std::array<int, 3> d{ 9, 8, 7 };
    std::vector<std::uint8_t> levels(std::size_t(d[0]) * d[1] * d[2]),
      seeds(levels.size(), pvg::NoSeed);
    for (std::size_t v = 0; v < levels.size(); ++v)
    {
      levels[v] = static_cast<std::uint8_t>(value(random) / 32 * 32);
      const int c = coin(random);
      seeds[v] = c == 0 ? pvg::ForegroundSeed : c == 1 ? pvg::BackgroundSeed : pvg::NoSeed;
    }
    const pvg::RegionMergingGraph graph(levels, d);
    pvg::RegionMergingOptions options;
    options.Q = 16;
    options.AssignUnseeded = true;
    const auto result = pvg::MergeRegions(graph, seeds, options);
    for (std::size_t v = 0; v < levels.size(); ++v)
    {
      ASSERT_FALSE(seeds[v] == pvg::BackgroundSeed && result.Foreground[v]) << "trial " << trial;
      ASSERT_FALSE(seeds[v] == pvg::ForegroundSeed && !result.Foreground[v]) << "trial " << trial;
    }
  }
}

TEST(RegionMerging, ParallelPairConstructionEqualsTheSerialStableSort)
{
  // The pairs are counted and placed in parallel slabs of z. The order SRM visits them must be
  // the serial one exactly: every in-domain 6-neighbour pair in voxel order (+x, +y, +z), stably
  // sorted by difference. Otherwise the segmentation would depend on the thread count.
  std::mt19937 random(7);
  const std::array<int, 3> d{ 19, 14, 37 }; // more slices than slabs, not a multiple of them
  std::vector<std::uint8_t> levels = TwoBlocks(d, random, 30.0);
  std::vector<std::uint8_t> domain(levels.size());
  std::bernoulli_distribution keep(0.8);
  for (auto& v : domain)
    v = keep(random);
  for (const bool withDomain : { false, true })
  {
    const pvg::RegionMergingGraph graph(levels, d, withDomain ? &domain : nullptr);
    std::vector<std::uint32_t> expected;
    const std::size_t strides[3] = { 1, std::size_t(d[0]), std::size_t(d[0]) * d[1] };
    for (int z = 0; z < d[2]; ++z)
      for (int y = 0; y < d[1]; ++y)
        for (int x = 0; x < d[0]; ++x)
        {
          const std::size_t v = Index(d, x, y, z);
          const bool has[3] = { x + 1 < d[0], y + 1 < d[1], z + 1 < d[2] };
          for (int axis = 0; axis < 3; ++axis)
          {
            const bool in = !withDomain || (domain[v] && (!has[axis] || domain[v + strides[axis]]));
            if (has[axis] && in)
              expected.push_back(static_cast<std::uint32_t>(v * 3 + axis));
          }
        }
    auto difference = [&](std::uint32_t p) {
      return std::abs(int(levels[p / 3]) - int(levels[graph.Neighbour(p)]));
    };
    std::stable_sort(expected.begin(), expected.end(), [&](std::uint32_t a, std::uint32_t b) {
      return difference(a) < difference(b);
    });
    ASSERT_EQ(graph.SortedPairs(), expected) << (withDomain ? "with" : "without") << " a domain";
  }
}

namespace
{
// Constrained SRM written plainly, as the paper states it, for comparison with the optimised
// MergeRegions (packed nodes, tabulated bounds, prefetching, parallel flattening): separate
// arrays for parent, size, mean and label, the bound b^2 computed anew for every test, the
// pairs and the completion's edges sorted by std::stable_sort.
pvg::RegionMergingResult ReferenceMerge(const std::vector<std::uint8_t>& levels,
                                        const std::array<int, 3>& d,
                                        const std::vector<std::uint8_t>& domain,
                                        const std::vector<std::uint8_t>& seeds,
                                        const pvg::RegionMergingOptions& options)
{
  const std::size_t n = levels.size();
  const std::size_t strides[3] = { 1, std::size_t(d[0]), std::size_t(d[0]) * d[1] };
  auto in = [&](std::size_t v) { return domain.empty() || domain[v]; };
  std::vector<std::pair<std::size_t, std::size_t>> pairs; // (voxel, neighbour) in voxel order
  std::size_t domainCount = 0;
  for (int z = 0; z < d[2]; ++z)
    for (int y = 0; y < d[1]; ++y)
      for (int x = 0; x < d[0]; ++x)
      {
        const std::size_t v = Index(d, x, y, z);
        domainCount += in(v);
        const bool has[3] = { x + 1 < d[0], y + 1 < d[1], z + 1 < d[2] };
        for (int axis = 0; axis < 3; ++axis)
          if (in(v) && has[axis] && in(v + strides[axis]))
            pairs.emplace_back(v, v + strides[axis]);
      }
  std::stable_sort(pairs.begin(), pairs.end(), [&](const auto& a, const auto& b) {
    return std::abs(levels[a.first] - levels[a.second]) <
      std::abs(levels[b.first] - levels[b.second]);
  });
  std::vector<std::size_t> parent(n), size(n, 1);
  std::vector<float> mean(n);
  std::vector<std::uint8_t> label(n);
  for (std::size_t v = 0; v < n; ++v)
  {
    parent[v] = v;
    mean[v] = levels[v];
    label[v] = in(v) ? seeds[v] : std::uint8_t(pvg::NoSeed);
  }
  auto find = [&](std::size_t v) {
    while (parent[v] != v)
      v = parent[v];
    return v;
  };
  auto unite = [&](std::size_t a, std::size_t b) {
    const std::size_t big = size[a] >= size[b] ? a : b, small = big == a ? b : a;
    mean[big] = static_cast<float>((double(mean[big]) * size[big] + double(mean[small]) * size[small]) /
                                   (double(size[big]) + size[small]));
    size[big] += size[small];
    label[big] = std::max(label[big], label[small]);
    parent[small] = big;
  };
  const double g = options.Levels;
  auto b2 = [&](std::size_t r) {
    const double s = double(r);
    return g * g / (2.0 * options.Q) / s *
      (std::min(g, s) * std::log1p(s) + std::log(6.0) + 2.0 * std::log(double(domainCount)));
  };
  pvg::RegionMergingResult result;
  std::size_t merges = 0;
  for (const auto& [v, w] : pairs)
  {
    const std::size_t a = find(v), b = find(w);
    if (a == b)
      continue;
    const double difference = double(mean[a]) - double(mean[b]);
    if (difference * difference > b2(size[a]) + b2(size[b]))
      continue;
    if (label[a] != pvg::NoSeed && label[b] != pvg::NoSeed && label[a] != label[b])
    {
      ++result.RefusedBySeeds;
      continue;
    }
    unite(a, b);
    ++merges;
  }
  result.Regions = domainCount - merges;
  if (options.AssignUnseeded)
  {
    // Edges between distinct regions, one unseeded, by the difference of their SRM means in
    // quarter levels (voxel pairs in voxel order within a quarter level).
    std::vector<std::pair<int, std::pair<std::size_t, std::size_t>>> edges;
    for (int z = 0; z < d[2]; ++z)
      for (int y = 0; y < d[1]; ++y)
        for (int x = 0; x < d[0]; ++x)
        {
          const std::size_t v = Index(d, x, y, z);
          const bool has[3] = { x + 1 < d[0], y + 1 < d[1], z + 1 < d[2] };
          for (int axis = 0; axis < 3; ++axis)
          {
            if (!in(v) || !has[axis] || !in(v + strides[axis]))
              continue;
            const std::size_t a = find(v), b = find(v + strides[axis]);
            if (a != b && (label[a] == pvg::NoSeed || label[b] == pvg::NoSeed))
            {
              const double diff = std::abs(double(mean[a]) - double(mean[b]));
              edges.push_back({ std::min(1023, int(diff * 4.0)), { v, v + strides[axis] } });
            }
          }
        }
    std::stable_sort(edges.begin(), edges.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& edge : edges)
    {
      const std::size_t a = find(edge.second.first), b = find(edge.second.second);
      if (a == b || (label[a] != pvg::NoSeed && label[b] != pvg::NoSeed))
        continue;
      result.Assigned += (label[a] == pvg::NoSeed) != (label[b] == pvg::NoSeed);
      unite(a, b);
    }
  }
  result.Foreground.resize(n);
  for (std::size_t v = 0; v < n; ++v)
    result.Foreground[v] = label[find(v)] == pvg::ForegroundSeed;
  return result;
}
}

TEST(RegionMerging, EqualsThePlainReferenceImplementation)
{
  // The optimised SRM (8-byte packed nodes, tabulated bounds, prefetching, parallel flattening
  // and completion) must give exactly the plain implementation's segmentation: the same
  // foreground, region count, refusals and assignments, with and without a domain and the
  // completion, over volumes with regions larger than the bound's table.
  std::mt19937 random(5);
  for (const auto& d : { std::array<int, 3>{ 23, 17, 13 }, std::array<int, 3>{ 80, 60, 30 } })
  {
    std::vector<std::uint8_t> levels = TwoBlocks(d, random, 25.0);
    std::vector<std::uint8_t> domain(levels.size()), seeds(levels.size(), pvg::NoSeed);
    std::bernoulli_distribution keep(0.9);
    std::uniform_int_distribution<int> coin(0, 300);
    for (std::size_t v = 0; v < levels.size(); ++v)
    {
      domain[v] = keep(random);
      const int c = coin(random);
      seeds[v] = c == 0 ? pvg::ForegroundSeed : c == 1 ? pvg::BackgroundSeed : pvg::NoSeed;
    }
    for (const bool withDomain : { false, true })
      for (const bool complete : { false, true })
        for (const double q : { 8.0, 256.0 })
        {
          pvg::RegionMergingOptions options;
          options.Q = q;
          options.AssignUnseeded = complete;
          const std::vector<std::uint8_t> noDomain;
          const auto expected =
            ReferenceMerge(levels, d, withDomain ? domain : noDomain, seeds, options);
          pvg::RegionMergingGraph graph(levels, d, withDomain ? &domain : nullptr);
          const auto got = pvg::MergeRegions(std::move(graph), seeds, options);
          const std::string what = std::to_string(d[0]) + (withDomain ? " domain" : "") +
            (complete ? " completed" : "") + " Q " + std::to_string(q);
          ASSERT_EQ(got.Regions, expected.Regions) << what;
          ASSERT_EQ(got.RefusedBySeeds, expected.RefusedBySeeds) << what;
          ASSERT_EQ(got.Assigned, expected.Assigned) << what;
          ASSERT_EQ(got.Foreground, expected.Foreground) << what;
          EXPECT_GT(expected.Regions, 1u) << what;
        }
  }
}
