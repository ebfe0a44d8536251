// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The alpha shape: a grid's is its rectangle, a hole stays a hole, the graph and boundary.
#include "pvgAlphaShape.h"
#include "pvgError.h"

#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <array>
#include <random>
#include <set>

namespace
{
std::vector<double> Grid(int w, int h, double spacing = 1.0)
{
  std::vector<double> xy;
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      xy.push_back((x + 0.5) * spacing);
      xy.push_back((y + 0.5) * spacing);
    }
  }
  return xy;
}
}

TEST(AlphaShape, GridIsItsRectangle)
{
  const std::vector<double> xy = Grid(20, 10);
  const pvg::AlphaShape shape(xy.data(), xy.size() / 2, 1.0);
  // Every probe inside the rectangle of the pixel centres [0.5, 19.5] x [0.5, 9.5] is in,
  // everything outside it is out.
  for (double y = -0.75; y <= 10.75; y += 0.25)
  {
    for (double x = -0.75; x <= 20.75; x += 0.25)
    {
      const bool inside = x >= 0.5 && x <= 19.5 && y >= 0.5 && y <= 9.5;
      EXPECT_EQ(shape.Contains(x, y), inside) << x << ", " << y;
    }
  }
  // Two triangles per grid square; 2(w-1)(h-1) triangles.
  EXPECT_EQ(shape.Triangles().size(), 3u * 2 * 19 * 9);
  // The outermost points are the rectangle's border: 2 (w + h) - 4 of them.
  const std::vector<unsigned char> boundary = shape.BoundaryPoints();
  int count = 0;
  for (std::size_t i = 0; i < boundary.size(); ++i)
  {
    const int x = static_cast<int>(i % 20), y = static_cast<int>(i / 20);
    const bool border = x == 0 || y == 0 || x == 19 || y == 9;
    EXPECT_EQ(boundary[i] != 0, border) << x << ", " << y;
    count += boundary[i];
  }
  EXPECT_EQ(count, 2 * (20 + 10) - 4);
  // Edges: grid edges plus one diagonal per square.
  EXPECT_EQ(shape.Edges().size(), static_cast<std::size_t>(19 * 10 + 20 * 9 + 19 * 9));
  for (const auto& e : shape.Edges())
  {
    const double d = std::hypot(xy[2 * e.first] - xy[2 * e.second],
                                xy[2 * e.first + 1] - xy[2 * e.second + 1]);
    EXPECT_LE(d, std::sqrt(2.0) + 1e-12);
  }
}

TEST(AlphaShape, SmallAlphaLeavesNothing)
{
  const std::vector<double> xy = Grid(10, 10);
  const pvg::AlphaShape shape(xy.data(), xy.size() / 2, 0.6); // below the 0.71 circumradius
  EXPECT_TRUE(shape.Triangles().empty());
  EXPECT_FALSE(shape.Contains(5.0, 5.0));
}

TEST(AlphaShape, HoleStaysAHole)
{
  std::vector<double> xy;
  for (int y = 0; y < 40; ++y)
  {
    for (int x = 0; x < 40; ++x)
    {
      const double px = x + 0.5, py = y + 0.5;
      if (std::hypot(px - 20.0, py - 20.0) > 6.0)
      {
        xy.push_back(px);
        xy.push_back(py);
      }
    }
  }
  const pvg::AlphaShape shape(xy.data(), xy.size() / 2, 1.0);
  EXPECT_FALSE(shape.Contains(20.0, 20.0));
  EXPECT_FALSE(shape.Contains(24.0, 20.0));
  EXPECT_FALSE(shape.Contains(20.0, 15.0));
  EXPECT_TRUE(shape.Contains(20.0, 12.0));
  EXPECT_TRUE(shape.Contains(5.0, 5.0));
  // The hole's rim is boundary too: points next to the hole are outermost.
  const std::vector<unsigned char> boundary = shape.BoundaryPoints();
  int rim = 0;
  for (std::size_t i = 0; i < boundary.size(); ++i)
  {
    const double r = std::hypot(xy[2 * i] - 20.0, xy[2 * i + 1] - 20.0);
    if (boundary[i] && r < 8.0)
    {
      ++rim;
    }
    if (r > 8.0 && xy[2 * i] > 2 && xy[2 * i] < 38 && xy[2 * i + 1] > 2 && xy[2 * i + 1] < 38)
    {
      EXPECT_FALSE(boundary[i]) << xy[2 * i] << ", " << xy[2 * i + 1];
    }
  }
  EXPECT_GT(rim, 20);
  // A large alpha closes the hole.
  const pvg::AlphaShape closed(xy.data(), xy.size() / 2, 8.0);
  EXPECT_TRUE(closed.Contains(20.0, 20.0));
}

TEST(AlphaShape, NearestAndDuplicates)
{
  std::vector<double> xy = Grid(5, 5);
  xy.push_back(2.5); // a duplicate of point 12 (2.5, 2.5)
  xy.push_back(2.5);
  const pvg::AlphaShape shape(xy.data(), xy.size() / 2, 1.0);
  EXPECT_EQ(shape.Nearest(0.4, 0.6), 0u);
  EXPECT_EQ(shape.Nearest(4.4, 4.6), 24u);
  const std::size_t centre = shape.Nearest(2.4, 2.6);
  EXPECT_TRUE(centre == 12u || centre == 25u);
  EXPECT_EQ(shape.Triangles().size(), 3u * 2 * 16);
}

TEST(AlphaShape, BadInput)
{
  const std::vector<double> xy = Grid(3, 3);
  EXPECT_THROW(pvg::AlphaShape(xy.data(), 9, 0.0), pvg::InputError);
  EXPECT_THROW(pvg::AlphaShape(xy.data(), 9, -1.0), pvg::InputError);
  std::vector<double> bad = xy;
  bad[3] = std::nan("");
  EXPECT_THROW(pvg::AlphaShape(bad.data(), 9, 1.0), pvg::InputError);
  const pvg::AlphaShape empty(xy.data(), 0, 1.0);
  EXPECT_FALSE(empty.Contains(0.5, 0.5));
  EXPECT_EQ(empty.Nearest(0, 0), 0u);
}

TEST(AlphaShape, SameTrianglesAsCGALsAlphaShape2)
{
  std::mt19937 random(9);
  std::uniform_real_distribution<double> jitter(-0.45, 0.45);
  for (const double alpha : { 0.6, 0.8, 1.0, 1.5, 3.0 })
  {
    std::vector<double> xy;
    for (int y = 0; y < 30; ++y)
    {
      for (int x = 0; x < 30; ++x)
      {
        if (random() % 5 != 0) // holes of missing points
        {
          xy.push_back(x + 0.5 + jitter(random));
          xy.push_back(y + 0.5 + jitter(random));
        }
      }
    }
    auto canonical = [](std::vector<std::size_t> t) {
      std::set<std::array<std::size_t, 3>> set;
      for (std::size_t i = 0; i + 2 < t.size(); i += 3)
      {
        std::array<std::size_t, 3> tri{ t[i], t[i + 1], t[i + 2] };
        std::sort(tri.begin(), tri.end());
        set.insert(tri);
      }
      return set;
    };
    const pvg::AlphaShape shape(xy.data(), xy.size() / 2, alpha);
    const auto mine = canonical(shape.Triangles());
    const auto reference =
      canonical(pvg::ReferenceAlphaShapeTriangles(xy.data(), xy.size() / 2, alpha));
    EXPECT_FALSE(reference.empty());
    EXPECT_EQ(mine, reference) << "alpha " << alpha;
  }
}
