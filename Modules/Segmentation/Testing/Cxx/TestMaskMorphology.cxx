// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Masks made solid (pvgMaskMorphology): enclosed holes, exact Euclidean distances, closing.
#include "pvgError.h"
#include "pvgMaskMorphology.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace
{
std::size_t Index(const std::array<int, 3>& d, int x, int y, int z)
{
  return x + d[0] * (y + std::size_t(d[1]) * z);
}

std::size_t Count(const std::vector<std::uint8_t>& m)
{
  std::size_t n = 0;
  for (auto v : m)
    n += v != 0;
  return n;
}

// A box [lo, hi] (inclusive) set to `value`.
void Box(std::vector<std::uint8_t>& m, const std::array<int, 3>& d, std::array<int, 3> lo,
         std::array<int, 3> hi, std::uint8_t value)
{
  for (int z = lo[2]; z <= hi[2]; ++z)
    for (int y = lo[1]; y <= hi[1]; ++y)
      for (int x = lo[0]; x <= hi[0]; ++x)
        m[Index(d, x, y, z)] = value;
}
}

TEST(MaskMorphology, FillsAnEnclosedCavityButNotAnOpenOne)
{
  const std::array<int, 3> d{ 16, 14, 12 };
  std::vector<std::uint8_t> mask(std::size_t(d[0]) * d[1] * d[2], 0);
  Box(mask, d, { 2, 2, 2 }, { 12, 11, 9 }, 1);
  Box(mask, d, { 4, 4, 4 }, { 9, 8, 7 }, 0); // a 6x5x4 cavity inside the solid
  std::vector<std::uint8_t> closed = mask;
  EXPECT_EQ(pvg::FillEnclosedHoles(closed, d), 6u * 5 * 4);
  EXPECT_EQ(Count(closed), 11u * 10 * 8);

  // A tunnel one voxel wide from the cavity to the outside: no longer enclosed.
  std::vector<std::uint8_t> open = mask;
  Box(open, d, { 6, 6, 8 }, { 6, 6, 9 }, 0);
  const std::size_t before = Count(open);
  EXPECT_EQ(pvg::FillEnclosedHoles(open, d), 0u);
  EXPECT_EQ(Count(open), before);

  // A diagonal-only contact does not connect in 6-connectivity: that cavity is enclosed.
  std::vector<std::uint8_t> corner(mask.size(), 0);
  Box(corner, d, { 2, 2, 2 }, { 6, 6, 6 }, 1);
  corner[Index(d, 4, 4, 4)] = 0;
  EXPECT_EQ(pvg::FillEnclosedHoles(corner, d), 1u);
}

TEST(MaskMorphology, DistancesEqualBruteForceWithAnisotropicSpacing)
{
  std::mt19937 random(3);
  std::uniform_int_distribution<int> coin(0, 60);
  const std::array<int, 3> d{ 11, 9, 7 };
  const std::array<double, 3> spacing{ 1.0, 2.0, 3.0 };
  for (int trial = 0; trial < 5; ++trial)
  {
    std::vector<std::uint8_t> mask(std::size_t(d[0]) * d[1] * d[2]);
    for (auto& v : mask)
      v = coin(random) == 0;
    const std::vector<float> distance = pvg::SquaredDistanceToMask(mask, d, spacing);
    for (int z = 0; z < d[2]; ++z)
      for (int y = 0; y < d[1]; ++y)
        for (int x = 0; x < d[0]; ++x)
        {
          double best = std::numeric_limits<double>::infinity();
          for (int c = 0; c < d[2]; ++c)
            for (int b = 0; b < d[1]; ++b)
              for (int a = 0; a < d[0]; ++a)
                if (mask[Index(d, a, b, c)])
                  best =
                    std::min(best,
                             std::pow((x - a) * spacing[0], 2) + std::pow((y - b) * spacing[1], 2) +
                               std::pow((z - c) * spacing[2], 2));
          ASSERT_NEAR(distance[Index(d, x, y, z)], best, 1e-3 * (1 + best))
            << x << " " << y << " " << z;
        }
  }
}

TEST(MaskMorphology, ClosingBridgesANarrowGapOnly)
{
  const std::array<int, 3> d{ 30, 12, 12 };
  const std::array<double, 3> spacing{ 1.0, 1.0, 1.0 };
  auto twoBlocks = [&](int gap) {
    std::vector<std::uint8_t> m(std::size_t(d[0]) * d[1] * d[2], 0);
    Box(m, d, { 2, 2, 2 }, { 12, 9, 9 }, 1);
    Box(m, d, { 13 + gap, 2, 2 }, { 27, 9, 9 }, 1);
    return m;
  };
  std::vector<std::uint8_t> narrow = twoBlocks(2), wide = twoBlocks(6);
  const std::vector<std::uint8_t> narrowBefore = narrow;
  EXPECT_GT(pvg::CloseByBall(narrow, d, spacing, 2.0), 0u);
  for (int x = 13; x < 15; ++x)
    EXPECT_TRUE(narrow[Index(d, x, 5, 5)]) << "the 2-voxel gap closes at x = " << x;
  for (std::size_t v = 0; v < narrow.size(); ++v)
    ASSERT_TRUE(!narrowBefore[v] || narrow[v]) << "closing never removes";
  EXPECT_FALSE(narrow[Index(d, 13, 0, 5)]) << "nothing grows beyond the blocks' hull";
  EXPECT_EQ(pvg::CloseByBall(wide, d, spacing, 2.0), 0u) << "a 6-voxel gap stays open";
  std::vector<std::uint8_t> untouched = twoBlocks(2);
  EXPECT_EQ(pvg::CloseByBall(untouched, d, spacing, 0.5), 0u)
    << "a radius under a voxel does nothing";
}

TEST(MaskMorphology, WindowedDilationEqualsTheExactTransformWithinItsRadius)
{
  // The closing's windowed passes (DilateByBall) against the exact transform's threshold, on
  // random masks, anisotropic spacing, radii that are and are not multiples of the spacing.
  std::mt19937 random(5);
  std::uniform_int_distribution<int> coin(0, 40);
  const std::array<int, 3> d{ 23, 17, 13 };
  const std::array<double, 3> spacing{ 1.0, 1.5, 2.2 };
  std::size_t inside = 0, outside = 0;
  for (const double radius : { 0.9, 2.0, 3.3, 5.0 })
  {
    std::vector<std::uint8_t> mask(std::size_t(d[0]) * d[1] * d[2]);
    for (auto& v : mask)
      v = coin(random) == 0;
    const std::vector<float> distance = pvg::SquaredDistanceToMask(mask, d, spacing);
    const std::vector<std::uint8_t> dilated = pvg::DilateByBall(mask, d, spacing, radius);
    ASSERT_EQ(dilated.size(), mask.size());
    for (std::size_t v = 0; v < mask.size(); ++v)
    {
      const bool expected = distance[v] <= static_cast<float>(radius * radius);
      ASSERT_EQ(dilated[v] != 0, expected) << "voxel " << v << " radius " << radius;
      (expected ? inside : outside) += 1;
    }
  }
  EXPECT_GT(inside, 1000u);
  EXPECT_GT(outside, 1000u) << "the radii must leave voxels outside the dilation too";
  EXPECT_THROW(pvg::DilateByBall(std::vector<std::uint8_t>(5), d, spacing, 1.0), pvg::Error);
}

TEST(MaskMorphology, ABorrowedWorkspaceChangesNoDilation)
{
  // The catcher lends one workspace to its three dilations, on grids of different sizes: what
  // an earlier dilation left in it must not leak into a later one.
  std::mt19937 random(11);
  std::uniform_int_distribution<int> coin(0, 30);
  const std::array<double, 3> spacing{ 1.0, 1.5, 2.2 };
  pvg::DilationWorkspace workspace;
  for (const std::array<int, 3> d :
       { std::array<int, 3>{ 21, 17, 13 }, std::array<int, 3>{ 9, 8, 7 },
         std::array<int, 3>{ 25, 19, 15 } })
  {
    std::vector<std::uint8_t> mask(std::size_t(d[0]) * d[1] * d[2]);
    for (auto& v : mask)
      v = coin(random) == 0;
    const auto alone = pvg::DilateByBall(mask, d, spacing, 3.3);
    const auto borrowed = pvg::DilateByBall(mask, d, spacing, 3.3, &workspace);
    ASSERT_TRUE(alone == borrowed) << d[0] << "x" << d[1] << "x" << d[2];
    EXPECT_GT(std::count(alone.begin(), alone.end(), 1), std::count(mask.begin(), mask.end(), 1));
    std::vector<std::uint8_t> closedAlone = mask, closedBorrowed = mask;
    EXPECT_EQ(pvg::CloseByBall(closedAlone, d, spacing, 2.0),
              pvg::CloseByBall(closedBorrowed, d, spacing, 2.0, &workspace));
    ASSERT_TRUE(closedAlone == closedBorrowed);
  }
}

TEST(MaskMorphology, PeelRemovesTheDarkShellButNotAnEnclosedDarkCavity)
{
  // A bright ball (200) in a dark shell (50) two voxels thick, the mask holding both, and a dark
  // cavity (50) deep inside the ball: the peel within 3 voxels of the outside removes the shell
  // (dark and reached from the outside) and keeps the cavity (dark, but enclosed and deep).
  const std::array<int, 3> d{ 33, 33, 33 };
  const std::array<double, 3> spacing{ 1.0, 1.0, 1.0 };
  std::vector<std::uint8_t> mask(std::size_t(d[0]) * d[1] * d[2], 0), levels(mask.size(), 10);
  std::size_t shell = 0;
  for (int z = 0; z < d[2]; ++z)
    for (int y = 0; y < d[1]; ++y)
      for (int x = 0; x < d[0]; ++x)
      {
        const double r =
          std::sqrt(double((x - 16) * (x - 16) + (y - 16) * (y - 16) + (z - 16) * (z - 16)));
        const std::size_t v = Index(d, x, y, z);
        if (r <= 12.0)
        {
          mask[v] = 1;
          levels[v] = r > 10.0 || r <= 2.0 ? 50 : 200;
          shell += r > 10.0;
        }
      }
  const std::vector<std::uint8_t> before = mask;
  int threshold = -1;
  const std::size_t removed = pvg::PeelDarkBoundary(mask, levels, d, spacing, 3.0, &threshold);
  EXPECT_GE(threshold, 50);
  EXPECT_LT(threshold, 200);
  EXPECT_EQ(removed, shell);
  for (std::size_t v = 0; v < mask.size(); ++v)
  {
    const bool expected = before[v] && !(levels[v] == 50 && before[v] && mask[v] != before[v]);
    ASSERT_EQ(mask[v] != 0, expected);
    if (before[v] && levels[v] == 200)
      ASSERT_TRUE(mask[v]) << "the bright ball is kept";
  }
  EXPECT_TRUE(mask[Index(d, 16, 16, 16)]) << "the enclosed dark cavity is kept";
  EXPECT_FALSE(mask[Index(d, 16, 16, 27)]) << "the shell is peeled";
  std::vector<std::uint8_t> wrong(7);
  EXPECT_THROW(pvg::PeelDarkBoundary(wrong, levels, d, spacing, 3.0), pvg::Error);
}

TEST(MaskMorphology, PeelOnTheMasksBoxEqualsThePeelOnTheWholeGrid)
{
  // The peel works on the mask's box grown by the band's reach. A noisy ball whose grown box is
  // exactly its 33^3 grid (peeled on the whole grid) and the same ball placed in a 45^3 grid
  // (peeled on its box) must lose the same voxels.
  std::mt19937 random(3);
  std::uniform_int_distribution<int> noise(-40, 40);
  const std::array<double, 3> spacing{ 1.0, 1.0, 1.0 };
  const std::array<int, 3> small{ 33, 33, 33 }, large{ 45, 45, 45 };
  const int shift = 6;
  std::vector<std::uint8_t> mask(std::size_t(33) * 33 * 33, 0), levels(mask.size(), 10);
  std::vector<std::uint8_t> bigMask(std::size_t(45) * 45 * 45, 0), bigLevels(bigMask.size(), 10);
  for (int z = 0; z < 33; ++z)
    for (int y = 0; y < 33; ++y)
      for (int x = 0; x < 33; ++x)
      {
        const double r =
          std::sqrt(double((x - 16) * (x - 16) + (y - 16) * (y - 16) + (z - 16) * (z - 16)));
        const std::size_t v = Index(small, x, y, z),
                          w = Index(large, x + shift, y + shift, z + shift);
        if (r <= 12.0)
        {
          mask[v] = bigMask[w] = 1;
          levels[v] = bigLevels[w] =
            static_cast<std::uint8_t>(std::clamp((r > 9.5 ? 60 : 170) + noise(random), 0, 255));
        }
      }
  int threshold = -1, bigThreshold = -2;
  const std::size_t removed = pvg::PeelDarkBoundary(mask, levels, small, spacing, 3.0, &threshold);
  const std::size_t bigRemoved =
    pvg::PeelDarkBoundary(bigMask, bigLevels, large, spacing, 3.0, &bigThreshold);
  EXPECT_GT(removed, 500u);
  EXPECT_EQ(removed, bigRemoved);
  EXPECT_EQ(threshold, bigThreshold);
  for (int z = 0; z < 33; ++z)
    for (int y = 0; y < 33; ++y)
      for (int x = 0; x < 33; ++x)
      {
        ASSERT_EQ(mask[Index(small, x, y, z)],
                  bigMask[Index(large, x + shift, y + shift, z + shift)]);
      }
  EXPECT_EQ(std::count(bigMask.begin(), bigMask.end(), 1), std::count(mask.begin(), mask.end(), 1));
}
