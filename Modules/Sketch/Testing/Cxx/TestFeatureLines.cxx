// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// pvg::BuildMeshEdges, ClassifyEdges, ChainEdges and SplitIntoDashes (the NPR display's lines).
#include "pvgFeatureLines.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
// The octahedron with corners on the axes; its equator (±x, ±y) is the silhouette seen along z.
std::vector<pvg::Point3> OctahedronPoints()
{
  return { { { 1, 0, 0 } },  { { 0, 1, 0 } }, { { -1, 0, 0 } },
           { { 0, -1, 0 } }, { { 0, 0, 1 } }, { { 0, 0, -1 } } };
}

std::vector<std::array<std::int64_t, 3>> OctahedronTriangles()
{
  std::vector<std::array<std::int64_t, 3>> t;
  for (std::int64_t i = 0; i < 4; ++i)
  {
    t.push_back({ { i, (i + 1) % 4, 4 } });
    t.push_back({ { (i + 1) % 4, i, 5 } });
  }
  return t;
}

bool IsEquator(const pvg::MeshEdge& e)
{
  return e.A < 4 && e.B < 4;
}

double Length2D(const std::vector<pvg::Point3>& dash)
{
  double length = 0.0;
  for (std::size_t i = 0; i + 1 < dash.size(); ++i)
  {
    length += std::hypot(dash[i + 1][0] - dash[i][0], dash[i + 1][1] - dash[i][1]);
  }
  return length;
}
}

TEST(FeatureLines, OctahedronEdges)
{
  const auto edges = pvg::BuildMeshEdges(OctahedronTriangles());
  ASSERT_EQ(edges.size(), 12u);
  for (const auto& e : edges)
  {
    EXPECT_GE(e.D, 0);
    EXPECT_FALSE(e.NonManifold);
  }
}

TEST(FeatureLines, SilhouetteIsTheEquatorFromAbove)
{
  const auto points = OctahedronPoints();
  const auto edges = pvg::BuildMeshEdges(OctahedronTriangles());
  for (bool parallel : { false, true })
  {
    pvg::FeatureView view;
    view.Eye = { { 0.1, 0.05, 10 } };
    view.Direction = { { 0, 0, -1 } };
    view.Parallel = parallel;
    const auto flags = pvg::ClassifyEdges(points, edges, view, 80.0);
    for (std::size_t i = 0; i < edges.size(); ++i)
    {
      EXPECT_EQ((flags[i] & pvg::FeatureSilhouette) != 0, IsEquator(edges[i])) << i;
      EXPECT_EQ(flags[i] & (pvg::FeatureBoundary | pvg::FeatureCrease), 0) << i;
    }
  }
}

TEST(FeatureLines, SilhouetteIgnoresWinding)
{
  auto triangles = OctahedronTriangles();
  std::swap(triangles[0][0], triangles[0][1]);
  std::swap(triangles[5][1], triangles[5][2]);
  const auto points = OctahedronPoints();
  const auto edges = pvg::BuildMeshEdges(triangles);
  pvg::FeatureView view;
  view.Eye = { { 0.0, 0.2, -8 } };
  const auto flags = pvg::ClassifyEdges(points, edges, view, 60.0);
  for (std::size_t i = 0; i < edges.size(); ++i)
  {
    EXPECT_EQ((flags[i] & pvg::FeatureSilhouette) != 0, IsEquator(edges[i])) << i;
    // The octahedron's faces meet at 109.5 degrees: the normals turn by 70.5 > 60.
    EXPECT_NE(flags[i] & pvg::FeatureCrease, 0) << i;
  }
}

TEST(FeatureLines, EquatorChainsIntoOneLoop)
{
  const auto points = OctahedronPoints();
  const auto edges = pvg::BuildMeshEdges(OctahedronTriangles());
  std::vector<bool> selected(edges.size());
  for (std::size_t i = 0; i < edges.size(); ++i)
  {
    selected[i] = IsEquator(edges[i]);
  }
  const auto chains = pvg::ChainEdges(edges, selected);
  ASSERT_EQ(chains.size(), 1u);
  ASSERT_EQ(chains[0].size(), 5u);
  EXPECT_EQ(chains[0].front(), chains[0].back());
}

TEST(FeatureLines, OpenChainsEndAtJunctions)
{
  // Two triangles sharing an edge: the outline is four boundary edges, one loop; with the
  // shared edge too, the two points of degree 3 split it into three chains.
  const std::vector<std::array<std::int64_t, 3>> triangles{ { { 0, 1, 2 } }, { { 2, 1, 3 } } };
  const auto edges = pvg::BuildMeshEdges(triangles);
  ASSERT_EQ(edges.size(), 5u);
  std::vector<bool> boundary(edges.size()), all(edges.size(), true);
  for (std::size_t i = 0; i < edges.size(); ++i)
  {
    boundary[i] = edges[i].D < 0;
  }
  EXPECT_EQ(pvg::ChainEdges(edges, boundary).size(), 1u);
  EXPECT_EQ(pvg::ChainEdges(edges, all).size(), 3u);
}

TEST(FeatureLines, DashesAlongAStraightLine)
{
  const std::vector<pvg::Point3> world{ { { 0, 0, 0 } }, { { 100, 0, 0 } } };
  const std::vector<pvg::Point2> display{ { { 0, 0 } }, { { 100, 0 } } };
  const auto dashes = pvg::SplitIntoDashes(world, display, 6.0, 4.0);
  ASSERT_EQ(dashes.size(), 10u);
  for (std::size_t i = 0; i < dashes.size(); ++i)
  {
    EXPECT_NEAR(dashes[i].front()[0], 10.0 * i, 1e-9);
    EXPECT_NEAR(Length2D(dashes[i]), 6.0, 1e-9);
  }
}

TEST(FeatureLines, DashesRunOnAcrossSegmentsAndFollowDisplayLength)
{
  // The same 100 px as uneven segments, and world coordinates at half the display scale:
  // dashes are measured on screen, and the pattern does not restart at the points.
  const std::vector<double> xs{ 0, 3, 3.5, 17, 61, 100 };
  std::vector<pvg::Point3> world;
  std::vector<pvg::Point2> display;
  for (double x : xs)
  {
    world.push_back({ { x / 2, 0, 0 } });
    display.push_back({ { x, 0 } });
  }
  const auto dashes = pvg::SplitIntoDashes(world, display, 6.0, 4.0);
  ASSERT_EQ(dashes.size(), 10u);
  for (std::size_t i = 0; i < dashes.size(); ++i)
  {
    EXPECT_NEAR(dashes[i].front()[0], 5.0 * i, 1e-9);
    EXPECT_NEAR(dashes[i].back()[0], 5.0 * i + 3.0, 1e-9);
  }
}

TEST(FeatureLines, DashPhaseAndShortLines)
{
  const std::vector<pvg::Point3> world{ { { 0, 0, 0 } }, { { 20, 0, 0 } } };
  const std::vector<pvg::Point2> display{ { { 0, 0 } }, { { 20, 0 } } };
  // Starting 8 px into a 6 + 4 pattern: 2 px of gap, then dashes at 2 and 12.
  const auto dashes = pvg::SplitIntoDashes(world, display, 6.0, 4.0, 8.0);
  ASSERT_EQ(dashes.size(), 2u);
  EXPECT_NEAR(dashes[0].front()[0], 2.0, 1e-9);
  EXPECT_NEAR(dashes[1].front()[0], 12.0, 1e-9);
  EXPECT_NEAR(dashes[1].back()[0], 18.0, 1e-9);
  // A line shorter than a dash is drawn whole.
  const std::vector<pvg::Point2> tiny{ { { 0, 0 } }, { { 2, 0 } } };
  EXPECT_EQ(pvg::SplitIntoDashes(world, tiny, 6.0, 4.0).size(), 1u);
}
