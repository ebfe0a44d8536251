// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Thin-plate fields (Turk & O'Brien 1999): constraints interpolated to 1e-6 in 2D and 3D, linear
// functions reproduced, bad input refused, and the layered depth field between two nested spheres
// monotone along every radius.
#include "pvgCuttingTestMeshes.h"
#include "pvgError.h"
#include "pvgIllustrationModel.h"
#include "pvgLayeredGuidance.h"
#include "pvgThinPlate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace
{
TEST(ThinPlate, Interpolates2DConstraints)
{
  std::mt19937 random(3);
  std::uniform_real_distribution<double> coordinate(-50.0, 150.0), value(-1.0, 2.0);
  std::vector<pvg::ThinPlate2::Point> points;
  std::vector<double> values;
  for (int i = 0; i < 400; ++i)
  {
    points.push_back({ coordinate(random), coordinate(random) });
    values.push_back(value(random));
  }
  const pvg::ThinPlate2 field(points, values);
  double worst = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    worst = std::max(worst, std::abs(field.Evaluate(points[i]) - values[i]));
  }
  EXPECT_LT(worst, 1e-6);
  EXPECT_LT(field.ConstraintResidual(), 1e-6);
  // Between constraints the field is smooth, not wild: within a few times the data's range.
  EXPECT_LT(std::abs(field.Evaluate({ 50.0, 50.0 })), 10.0);
}

TEST(ThinPlate, Interpolates3DConstraints)
{
  std::mt19937 random(5);
  std::uniform_real_distribution<double> coordinate(-2.0, 3.0), value(0.0, 1.0);
  std::vector<pvg::ThinPlate3::Point> points;
  std::vector<double> values;
  for (int i = 0; i < 1500; ++i)
  {
    points.push_back({ coordinate(random), coordinate(random), coordinate(random) });
    values.push_back(value(random));
  }
  const pvg::ThinPlate3 field(points, values);
  double worst = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    worst = std::max(worst, std::abs(field.Evaluate(points[i]) - values[i]));
  }
  EXPECT_LT(worst, 1e-6);
}

TEST(ThinPlate, ReproducesLinearFunctions)
{
  // The linear term: a linear function of the constraints is reproduced everywhere.
  std::vector<pvg::ThinPlate3::Point> points;
  std::vector<double> values;
  for (int i = 0; i < 30; ++i)
  {
    const double x = std::cos(i * 1.3) * 2, y = std::sin(i * 0.7) * 3, z = i * 0.1;
    points.push_back({ x, y, z });
    values.push_back(0.5 + 2 * x - y + 0.25 * z);
  }
  const pvg::ThinPlate3 field(points, values);
  EXPECT_NEAR(field.Evaluate({ 0.3, -0.2, 1.0 }), 0.5 + 0.6 + 0.2 + 0.25, 1e-7);
  EXPECT_NEAR(field.Evaluate({ -4.0, 5.0, -2.0 }), 0.5 - 8 - 5 - 0.5, 1e-6);
}

TEST(ThinPlate, RefusesDegenerateInput)
{
  // Collinear points leave the linear term undetermined; too few points; non-finite values.
  std::vector<pvg::ThinPlate2::Point> line{ { 0, 0 }, { 1, 1 }, { 2, 2 }, { 3, 3 } };
  EXPECT_THROW(pvg::ThinPlate2(line, { 0, 1, 0, 1 }), pvg::InputError);
  EXPECT_THROW(pvg::ThinPlate2({ { 0, 0 }, { 1, 0 } }, { 0, 1 }), pvg::InputError);
  EXPECT_THROW(pvg::ThinPlate2({ { 0, 0 }, { 1, 0 }, { 0, 1 } }, { 0, NAN, 1 }), pvg::InputError);
  EXPECT_THROW(pvg::ThinPlate2({ { 0, 0 }, { 1, 0 } }, { 0 }), pvg::InputError);
  std::vector<pvg::ThinPlate3::Point> many(pvg::MaximumThinPlateConstraints + 1);
  EXPECT_THROW(pvg::ThinPlate3(many, std::vector<double>(many.size(), 0.0)), pvg::InputError);
  // Coincident points are merged (the first value kept), not a singular system.
  const pvg::ThinPlate2 merged({ { 0, 0 }, { 1, 0 }, { 0, 1 }, { 0, 0 } }, { 0, 1, 1, 5 });
  EXPECT_EQ(merged.NumberOfCentres(), 3u);
  EXPECT_NEAR(merged.Evaluate({ 0, 0 }), 0.0, 1e-9);
}

TEST(ThinPlate, FarthestPointSubsetSpreadsEvenly)
{
  std::vector<pvg::Vec3> points;
  for (int i = 0; i < 1000; ++i)
  {
    points.push_back({ i < 900 ? i * 1e-4 : 1.0 + (i - 900) * 0.01, 0.0, 0.0 }); // a dense clump
  }
  const auto subset = pvg::FarthestPointSubset(points, 20);
  ASSERT_EQ(subset.size(), 20u);
  int inClump = 0;
  for (std::size_t i : subset)
  {
    inClump += i < 900;
  }
  EXPECT_LT(inClump, 5); // the clump spans 0.09 of a 2-unit line: it gets few samples
  EXPECT_EQ(pvg::FarthestPointSubset(points, 2000).size(), 1000u);
}

// A layered field between two nested spheres, 0 on the outer one and 1 on the inner one
// (the model's bounds), is monotone (non-increasing) along every radius between them.
TEST(ThinPlate, LayeredFieldBetweenNestedSpheresIsMonotone)
{
  pvg::IllustrationModel model;
  pvg::IllustrationRegion outer, inner;
  outer.Name = "outer";
  outer.Surface = pvg::test::Sphere(1.0, 24, 48);
  inner.Name = "inner";
  inner.Surface = pvg::test::Sphere(0.4, 16, 32, { 0.1, -0.05, 0.0 });
  inner.Parent = 0;
  inner.Texture.Type = pvg::TextureType::Layered;
  inner.Texture.Upper.Surface = "outer";
  inner.Texture.Upper.SurfaceRegion = 0;
  inner.Texture.Lower.Surface = "inner";
  inner.Texture.Lower.SurfaceRegion = 1;
  model.Regions.push_back(std::move(outer));
  model.Regions.push_back(std::move(inner));
  pvg::LayeredGuidanceOptions options;
  options.MaximumConstraints = 1200; // subsampled: the spheres have 1,106 and 482 vertices
  const pvg::ThinPlate3 field = pvg::MakeDepthField(model, 1, options);
  EXPECT_EQ(field.NumberOfCentres(), 1082u);
  std::mt19937 random(11);
  std::normal_distribution<double> gaussian;
  int radii = 0;
  for (int k = 0; k < 300; ++k)
  {
    pvg::Vec3 d{ gaussian(random), gaussian(random), gaussian(random) };
    d = pvg::Normalized(d);
    // From the inner sphere's surface out to the outer one's along the ray from its centre.
    const pvg::Vec3 c{ 0.1, -0.05, 0.0 };
    const double b = pvg::Dot(c, d), cc = pvg::Dot(c, c);
    const double outerT = -b + std::sqrt(b * b - cc + 1.0);
    double previous = 2.0;
    for (int s = 0; s <= 100; ++s)
    {
      const double t = 0.4 + (outerT - 0.4) * s / 100.0;
      const pvg::Vec3 p = pvg::Add(c, pvg::Scale(d, t));
      const double v = field.Evaluate({ p[0], p[1], p[2] });
      ASSERT_LE(v, previous + 1e-9) << "radius " << k << " step " << s;
      previous = v;
    }
    ++radii;
    const pvg::Vec3 a = pvg::Add(c, pvg::Scale(d, 0.4)), e = pvg::Add(c, pvg::Scale(d, outerT));
    EXPECT_NEAR(field.Evaluate({ a[0], a[1], a[2] }), 1.0, 0.02);
    EXPECT_NEAR(field.Evaluate({ e[0], e[1], e[2] }), 0.0, 0.02);
  }
  EXPECT_EQ(radii, 300);
}
}
