// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The stroke's depth by dynamic programming equals exhaustive search (dissertation 6.3.1, 5).
#include "pvgDepthPath.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <random>

namespace
{
std::vector<float> RandomMatrix(int rows, int columns, std::mt19937& random)
{
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  std::vector<float> s(static_cast<std::size_t>(rows) * columns);
  for (float& v : s)
  {
    v = uniform(random);
  }
  return s;
}

double Sum(const std::vector<float>& s, int rows, const std::vector<int>& path)
{
  double sum = 0.0;
  for (std::size_t y = 0; y < path.size(); ++y)
  {
    sum += s[path[y] + static_cast<std::size_t>(rows) * y];
  }
  return sum;
}

void ExpectAdmissible(const std::vector<int>& path, int rows, int c, bool closed)
{
  for (std::size_t y = 0; y < path.size(); ++y)
  {
    ASSERT_GE(path[y], 0);
    ASSERT_LT(path[y], rows);
    if (y > 0)
    {
      ASSERT_LE(std::abs(path[y] - path[y - 1]), c);
    }
  }
  if (closed)
  {
    ASSERT_LE(std::abs(path.front() - path.back()), c);
  }
}
}

TEST(DepthPath, EqualsBruteForceOnRandomMatrices)
{
  std::mt19937 random(20261214);
  int trials = 0;
  for (int rows = 1; rows <= 6; ++rows)
  {
    for (int columns = 1; columns <= 7; ++columns)
    {
      for (int c = 0; c <= 2; ++c)
      {
        for (bool closed : { false, true })
        {
          for (int repeat = 0; repeat < 3; ++repeat)
          {
            const auto s = RandomMatrix(rows, columns, random);
            const pvg::DepthPath dp = pvg::OptimalDepthPath(s, rows, columns, c, closed);
            const pvg::DepthPath brute = pvg::BruteForceDepthPath(s, rows, columns, c, closed);
            ASSERT_EQ(dp.Rows.size(), static_cast<std::size_t>(columns));
            ExpectAdmissible(dp.Rows, rows, c, closed);
            EXPECT_NEAR(dp.Score, brute.Score, 1e-9)
              << rows << "x" << columns << " c=" << c << " closed=" << closed;
            EXPECT_NEAR(Sum(s, rows, dp.Rows), dp.Score, 1e-9);
            ++trials;
          }
        }
      }
    }
  }
  EXPECT_EQ(trials, 6 * 7 * 3 * 2 * 3);
}

TEST(DepthPath, ClosedConstraintBindsWhereTheOpenOptimumWouldNotClose)
{
  // Column 0 rewards row 0, the last column row 4: the open optimum jumps ends apart.
  const int rows = 5, columns = 5;
  std::vector<float> s(rows * columns, 0.0f);
  s[0 + rows * 0] = 10.0f;
  s[4 + rows * 4] = 10.0f;
  for (int y = 1; y < 4; ++y)
  {
    s[2 + rows * y] = 1.0f;
  }
  const pvg::DepthPath open = pvg::OptimalDepthPath(s, rows, columns, 1, false);
  EXPECT_EQ(open.Rows.front(), 0);
  EXPECT_EQ(open.Rows.back(), 4);
  const pvg::DepthPath closed = pvg::OptimalDepthPath(s, rows, columns, 1, true);
  ExpectAdmissible(closed.Rows, rows, 1, true);
  EXPECT_LT(closed.Score, open.Score);
  EXPECT_NEAR(closed.Score, pvg::BruteForceDepthPath(s, rows, columns, 1, true).Score, 1e-9);
}

TEST(DepthPath, LargeClosedLatticeMatchesAFullSearchOverStarts)
{
  // On a lattice of the size a real stroke makes, compare the branch and bound with the
  // plain method it replaces: one fixed-start dynamic programme per start row.
  std::mt19937 random(7);
  const int rows = 60, columns = 200, c = 1;
  auto s = RandomMatrix(rows, columns, random);
  const pvg::DepthPath fast = pvg::OptimalDepthPath(s, rows, columns, c, true);
  double best = -1.0;
  for (int start = 0; start < rows; ++start)
  {
    std::vector<float> masked = s;
    for (int x = 0; x < rows; ++x)
    {
      if (x != start)
      {
        masked[x] = -1e6f; // only this start
      }
    }
    // Best path from `start` whose end is within c of it: force that by masking the end too.
    for (int x = 0; x < rows; ++x)
    {
      if (std::abs(x - start) > c)
      {
        masked[x + static_cast<std::size_t>(rows) * (columns - 1)] = -1e6f;
      }
    }
    best = std::max(best, pvg::OptimalDepthPath(masked, rows, columns, c, false).Score);
  }
  EXPECT_NEAR(fast.Score, best, 1e-6);
  ExpectAdmissible(fast.Rows, rows, c, true);
}

TEST(DepthPath, EmptyInputGivesEmptyPath)
{
  EXPECT_TRUE(pvg::OptimalDepthPath({}, 0, 0, 1, false).Rows.empty());
  EXPECT_TRUE(pvg::OptimalDepthPath({ 1.0f }, 2, 2, 1, false).Rows.empty()) << "too few scores";
}
