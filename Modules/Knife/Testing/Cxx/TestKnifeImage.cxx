// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The knife's depth image (the z-buffer rasteriser) and its exact distance transform, against
// brute force and closed forms; the knife frame, the view's rotation and picking.
#include "pvgCuttingTestMeshes.h"
#include "pvgError.h"
#include "pvgKnifeDepthImage.h"
#include "pvgKnifeFrame.h"
#include "pvgKnifeTestSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace
{
using namespace pvg;
const double Pi = std::acos(-1.0);

TEST(KnifeImage, DistanceTransformIsExact)
{
  std::mt19937 random(7);
  std::bernoulli_distribution site(0.03);
  const int w = 61, h = 47;
  std::vector<double> image(w * h);
  std::vector<std::pair<int, int>> sites;
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      const bool s = site(random) || i == 0;
      image[j * w + i] = s ? 0.0 : 1e9;
      if (s)
      {
        sites.push_back({ i, j });
      }
    }
  }
  SquaredDistanceTransform(image, w, h);
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      double best = 1e18;
      for (const auto& s : sites)
      {
        best = std::min(
          best, double(s.first - i) * (s.first - i) + double(s.second - j) * (s.second - j));
      }
      ASSERT_EQ(image[j * w + i], best) << i << ", " << j;
    }
  }
}

TEST(KnifeImage, SphereSeenAlongXIsADiscWithItsDepths)
{
  const IndexedMesh sphere = test::ScenarioSphere();
  KnifeFrame frame; // axes of the world; origin at the centre
  const KnifeImage image(sphere, frame);
  int covered = 0;
  double worstDepth = 0.0;
  for (int j = 0; j < image.Height(); ++j)
  {
    for (int i = 0; i < image.Width(); ++i)
    {
      if (!image.Foreground(i, j))
      {
        EXPECT_EQ(image.Distance(i, j), 0.0);
        continue;
      }
      ++covered;
      const double rho2 = image.U(i) * image.U(i) + image.W(j) * image.W(j);
      if (rho2 < 0.8)
      {
        // The nearest surface along +x is the sphere's back half: x = -sqrt(1 - rho^2).
        worstDepth = std::max(worstDepth, std::abs(image.Depth(i, j) + std::sqrt(1.0 - rho2)));
        // Distance to the background: 1 - rho, to the polygon's and the pixels' resolution.
        EXPECT_NEAR(image.Distance(i, j), 1.0 - std::sqrt(rho2), 2.5 * image.PixelSize());
      }
    }
  }
  const double area = covered * image.PixelSize() * image.PixelSize();
  EXPECT_NEAR(area, Pi, 0.01 * Pi); // the disc (the 96-gon's area is 0.07 % less)
  // The polygon's sagitta: quads 3.75 degrees a side, 1 - cos(2.65 deg) = 1.1e-3 radially,
  // seen at slopes up to 1 / sqrt(1 - 0.8): 2.4e-3 along x.
  EXPECT_LT(worstDepth, 2.5e-3);
}

TEST(KnifeImage, EmptyMeshIsRefused)
{
  EXPECT_THROW(KnifeImage(IndexedMesh(), KnifeFrame()), InputError);
}

TEST(KnifeFrame, ClickPutsXUpTheScreenAndYAlongTheView)
{
  Camera camera = test::ScenarioCamera();
  const KnifeFrame frame = ClickFrame(camera, { 0.1, 0.2, 0.3 });
  EXPECT_NEAR(frame.X[1], 1.0, 1e-12);
  EXPECT_NEAR(frame.Y[2], -1.0, 1e-12);
  EXPECT_NEAR(Dot(frame.Z, Cross(frame.X, frame.Y)), 1.0, 1e-12);
  const Vec3 local = frame.ToLocal({ 1, 2, 3 });
  const Vec3 back = frame.ToWorld(local[0], local[1], local[2]);
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_NEAR(back[k], (Vec3{ 1, 2, 3 })[k], 1e-12);
  }
  // A 150-pixel drag to the right turns y from into the screen to the screen's right.
  const KnifeFrame turned = OrientedFrame(camera, { 0, 0, 0 }, 150, 0);
  EXPECT_NEAR(turned.Y[0], 1.0, 1e-9);
  EXPECT_NEAR(turned.X[1], 1.0, 1e-9);
  // Upwards: y turns to the screen's up, x towards the viewer.
  const KnifeFrame tilted = OrientedFrame(camera, { 0, 0, 0 }, 0, 150);
  EXPECT_NEAR(tilted.Y[1], 1.0, 1e-9);
  EXPECT_NEAR(tilted.X[2], 1.0, 1e-9);
}

TEST(KnifeFrame, RightDragTurnsTheViewLikeVTKsTrackball)
{
  const Camera camera = test::ScenarioCamera();
  // -270 pixels of 600: azimuth +90 degrees, the camera goes round to +x.
  const Camera turned = RotateView(camera, -270.0, 0.0);
  EXPECT_NEAR(turned.Position[0], 10.0 * 1.5, 1e-9 * 15);
  EXPECT_NEAR(turned.Position[2], 0.0, 1e-9);
  EXPECT_NEAR(turned.ViewUp[1], 1.0, 1e-12);
  // Straight back again.
  const Camera back = RotateView(turned, 270.0, 0.0);
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_NEAR(back.Position[k], camera.Position[k], 1e-9);
  }
  // Motion along a direction on screen: the knife's y (into the screen at first) cannot be
  // moved; once the view is turned, 200 pixels are one world unit.
  const KnifeFrame frame = ClickFrame(camera, { 0, 0, 1 });
  EXPECT_EQ(MotionAlong(camera, frame.Origin, frame.Y, 50, 0), 0.0);
  EXPECT_NEAR(MotionAlong(turned, frame.Origin, frame.Y, 200, 0), 1.0, 1e-9);
  EXPECT_NEAR(MotionAlong(turned, frame.Origin, frame.Y, 0, 200), 0.0, 1e-9);
}

TEST(KnifeFrame, PickFindsTheNearestSurface)
{
  const IndexedMesh sphere = test::ScenarioSphere();
  const Camera camera = test::ScenarioCamera();
  const auto hit = PickMesh(sphere, camera, 300, 300);
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR((*hit)[2], 1.0, 1e-9);
  EXPECT_FALSE(PickMesh(sphere, camera, 5, 5).has_value());
}
}
