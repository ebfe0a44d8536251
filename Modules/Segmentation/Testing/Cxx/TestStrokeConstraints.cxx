// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Constraints offset from the 3D path (dissertation 6.3.2) and the inside of a closed stroke.
#include "pvgStrokeConstraints.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
const double Pi = 3.14159265358979323846;

pvg::Stroke Circle(bool clockwise, bool parallel)
{
  pvg::Stroke stroke;
  stroke.Camera.Position = { 0, 0, 300 };
  stroke.Camera.FocalPoint = { 0, 0, 0 };
  stroke.Camera.ViewUp = { 0, 1, 0 };
  stroke.Camera.ParallelProjection = parallel;
  stroke.Camera.ParallelScale = 60;
  stroke.Camera.ClippingRange = { 10, 1000 };
  stroke.Camera.WindowSize = { 300, 300 };
  for (int k = 0; k < 100; ++k)
  {
    const double a = 2 * Pi * k / 100 * (clockwise ? -1 : 1);
    stroke.Points.push_back({ 150 + 70 * std::cos(a), 150 + 70 * std::sin(a) });
  }
  return stroke;
}

const double Bounds[6] = { -40, 40, -40, 40, -40, 40 };
}

TEST(StrokeConstraints, ForegroundIsInsideWhicheverWayTheLoopIsDrawn)
{
  for (bool parallel : { false, true })
  {
    for (bool clockwise : { true, false })
    {
      const pvg::Stroke stroke = Circle(clockwise, parallel);
      const pvg::SweepLattice lattice = pvg::BuildSweepLattice(stroke, Bounds);
      pvg::DepthPath path;
      path.Rows.assign(lattice.StrokeSamples, lattice.DepthSamples / 2);
      const auto c = pvg::MakeStrokeConstraints(lattice, path, stroke, 4.0);
      EXPECT_EQ(c.InsideOnRight, clockwise);
      ASSERT_EQ(c.Foreground.size(), c.Path.size());
      ASSERT_EQ(c.Background.size(), c.Path.size());
      for (std::size_t j = 0; j < c.Path.size(); ++j)
      {
        const double r = std::hypot(c.Path[j][0], c.Path[j][1]);
        EXPECT_NEAR(std::hypot(c.Foreground[j][0], c.Foreground[j][1]), r - 4.0, 0.2);
        EXPECT_NEAR(std::hypot(c.Background[j][0], c.Background[j][1]), r + 4.0, 0.2);
        EXPECT_NEAR(pvg::Norm(pvg::Sub(c.Foreground[j], c.Path[j])), 4.0, 1e-9);
      }
    }
  }
}

TEST(StrokeConstraints, OpenStrokesPutTheRightHandSideInside)
{
  pvg::Stroke stroke = Circle(true, true);
  stroke.Points = { { 100, 150 }, { 150, 150 }, { 200, 150 } }; // left to right
  const pvg::SweepLattice lattice = pvg::BuildSweepLattice(stroke, Bounds);
  pvg::DepthPath path;
  path.Rows.assign(lattice.StrokeSamples, lattice.DepthSamples / 2);
  const auto c = pvg::MakeStrokeConstraints(lattice, path, stroke, 3.0);
  ASSERT_FALSE(c.Foreground.empty());
  for (std::size_t j = 0; j < c.Path.size(); ++j)
  {
    EXPECT_NEAR(c.Foreground[j][1] - c.Path[j][1], -3.0, 1e-9) << "right of rightwards is down";
  }
}

TEST(StrokeConstraints, SeedsGoToNearestVoxelsAndConflictsCancel)
{
  pvg::ScalarGrid grid;
  std::vector<float> values(10 * 10 * 10, 0.0f);
  grid.Values = values.data();
  grid.Dims = { 10, 10, 10 };
  pvg::StrokeConstraints c;
  c.Foreground = { { 2.2, 3.0, 4.0 }, { 5.0, 5.0, 5.0 }, { 50.0, 0.0, 0.0 } };
  c.Background = { { 7.0, 7.0, 7.0 }, { 4.8, 5.1, 5.2 } };
  const auto seeds = pvg::SeedVolume(grid, c);
  EXPECT_EQ(seeds[2 + 10 * (3 + 10 * 4)], pvg::ForegroundSeed);
  EXPECT_EQ(seeds[7 + 10 * (7 + 10 * 7)], pvg::BackgroundSeed);
  EXPECT_EQ(seeds[5 + 10 * (5 + 10 * 5)], pvg::NoSeed) << "claimed by both sides";
  EXPECT_EQ(std::count(seeds.begin(), seeds.end(), pvg::ForegroundSeed), 1);
}

TEST(StrokeConstraints, ZonesFollowTheProjection)
{
  pvg::ScalarGrid grid;
  std::vector<float> values(81 * 81 * 3, 0.0f);
  grid.Values = values.data();
  grid.Dims = { 81, 81, 3 };
  grid.Origin = { -40, -40, -1 };
  // Radius 70 px of a 300 px window over 120 world units: 28 units. Margin 10 px (4 units),
  // ring 20 px (8 units). The dilation is square, so check along the axes, where it is exact.
  const pvg::Stroke stroke = Circle(true, true);
  const auto zones = pvg::InsideStrokeMask(grid, stroke, 10.0, 20.0);
  auto zoneAt = [&](int x, int y) { return zones[x + 81 * (y + 81 * 1)]; };
  for (int d = -40; d <= 40; ++d)
  {
    const double r = std::abs(d);
    for (const auto& at : { std::make_pair(40 + d, 40), std::make_pair(40, 40 + d) })
    {
      const std::uint8_t z = zoneAt(at.first, at.second);
      if (r < 27)
        EXPECT_EQ(z, pvg::InsideZone) << r;
      else if (r > 29 && r < 31)
        EXPECT_EQ(z, pvg::MarginZone) << r;
      else if (r > 33 && r < 35)
        EXPECT_EQ(z, pvg::RingZone) << r;
      else if (r > 37)
        EXPECT_EQ(z, pvg::OutsideZone) << r;
    }
  }
  EXPECT_GT(std::count(zones.begin(), zones.end(), pvg::InsideZone), 3 * 2000);
}

TEST(StrokeConstraints, OpenStrokesHaveABackgroundBandOnTheirLeft)
{
  pvg::ScalarGrid grid;
  std::vector<float> values(81 * 81 * 3, 0.0f);
  grid.Values = values.data();
  grid.Dims = { 81, 81, 3 };
  grid.Origin = { -40, -40, -1 };
  pvg::Stroke stroke = Circle(true, true);        // 300 px over 120 world units: 2.5 px per unit
  stroke.Points = { { 100, 150 }, { 200, 150 } }; // left to right along y = 0, x in [-20, 20]
  stroke.Closed = false;
  const auto band = pvg::OutsideBandMask(grid, stroke, 5.0, 10.0); // 2 to 6 units above
  auto zoneAt = [&](int x, int y) { return band[x + 81 * (y + 81 * 1)]; };
  EXPECT_EQ(zoneAt(40, 40 + 4), pvg::RingZone) << "left of a rightward stroke is up";
  EXPECT_EQ(zoneAt(40, 40 + 1), pvg::OutsideZone) << "within the margin";
  EXPECT_EQ(zoneAt(40, 40 + 8), pvg::OutsideZone) << "beyond the band";
  EXPECT_EQ(zoneAt(40, 40 - 4), pvg::OutsideZone) << "the right-hand side is inside";
  EXPECT_EQ(zoneAt(10, 40 + 4), pvg::OutsideZone) << "not beyond the stroke's ends";
}

TEST(StrokeConstraints, DepthBoundMakesZoneVoxelsFarAlongTheViewBackground)
{
  // A 40^3 grid seen along +x by a parallel camera; a square silhouette path 10 wide across
  // the view at depths 18..22. Factor 1: reach 5, so zone voxels nearer than 13 or farther
  // than 27 along the view become RingZone; others, and voxels of other zones, stay.
  pvg::ScalarGrid grid;
  grid.Dims = { 40, 40, 40 };
  grid.Spacing = { 1, 1, 1 };
  grid.Origin = { 0, 0, 0 };
  pvg::Camera camera;
  camera.Position = { -100, 20, 20 };
  camera.FocalPoint = { 20, 20, 20 };
  camera.ViewUp = { 0, 0, 1 };
  camera.ParallelProjection = true;
  camera.ParallelScale = 30;
  camera.WindowSize = { 400, 400 };
  std::vector<pvg::Vec3> path;
  for (int i = 0; i <= 10; ++i)
  {
    path.push_back({ 18.0 + 0.4 * i, 15.0 + i, 15.0 });
    path.push_back({ 20.0, 25.0, 15.0 + i });
  }
  std::vector<std::uint8_t> zones(grid.Count(), pvg::InsideZone);
  for (std::size_t v = 0; v < zones.size(); v += 7)
    zones[v] = pvg::OutsideZone;
  const std::vector<std::uint8_t> before = zones;
  EXPECT_EQ(pvg::BoundZonesAlongView(grid, camera, path, 0.0, zones), 0u);
  EXPECT_EQ(zones, before);
  const std::size_t changed = pvg::BoundZonesAlongView(grid, camera, path, 1.0, zones);
  std::size_t expected = 0;
  for (int k = 0; k < 40; ++k)
    for (int j = 0; j < 40; ++j)
      for (int i = 0; i < 40; ++i)
      {
        const std::size_t v = i + 40 * (j + 40 * std::size_t(k));
        const double depth = i + 100.0; // from the eye at x = -100
        const bool far = depth < 118.0 - 5.0 || depth > 122.0 + 5.0;
        const std::uint8_t want =
          before[v] == pvg::InsideZone && far ? std::uint8_t(pvg::RingZone) : before[v];
        expected += want != before[v];
        ASSERT_EQ(zones[v], want) << i << " " << j << " " << k;
      }
  EXPECT_EQ(changed, expected);
  EXPECT_GT(changed, 0u);
}
