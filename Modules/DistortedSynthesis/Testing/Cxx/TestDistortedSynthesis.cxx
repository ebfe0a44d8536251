// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Distorted synthesis on a synthetic exemplar: no resampling, distorted positions, coverage,
// determinism, the patch distortion in a uniform field, bad input.
#include "pvgDistortedSynthesis.h"
#include "pvgDistortionMeasure.h"
#include "pvgError.h"
#include "pvgPatchDistortion.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>

namespace
{
constexpr double Pi = 3.14159265358979323846;

// A 48 x 40 exemplar of smooth stripes plus noise, 3 channels.
pvg::SynthesisImage Exemplar()
{
  pvg::SynthesisImage image(48, 40, 3);
  std::mt19937 random(11);
  for (int y = 0; y < image.Height; ++y)
  {
    for (int x = 0; x < image.Width; ++x)
    {
      float* p = image.Pixel(x, y);
      p[0] = static_cast<float>(std::round(127 + 100 * std::sin(0.4 * x + 0.2 * y)));
      p[1] = static_cast<float>(random() % 256);
      p[2] = static_cast<float>((x * 5 + y * 3) % 256);
    }
  }
  return image;
}
}

TEST(PatchDistortion, UniformFieldIsASimilarity)
{
  const pvg::PatchGeometry patch(16);
  const pvg::UniformField field(1.7, 0.6);
  const pvg::DistortedPatch out = pvg::DistortPatch(patch, field, 40.0, 30.0, {});
  const std::size_t seed = patch.Seed;
  EXPECT_DOUBLE_EQ(out.Positions[2 * seed], 40.0);
  for (std::size_t i = 0; i < patch.Local.size() / 2; ++i)
  {
    const double lx = patch.Local[2 * i] - patch.Local[2 * seed];
    const double ly = patch.Local[2 * i + 1] - patch.Local[2 * seed + 1];
    const double x = 40.0 + 1.7 * (std::cos(0.6) * lx - std::sin(0.6) * ly);
    const double y = 30.0 + 1.7 * (std::sin(0.6) * lx + std::cos(0.6) * ly);
    EXPECT_NEAR(out.Positions[2 * i], x, 1e-6);
    EXPECT_NEAR(out.Positions[2 * i + 1], y, 1e-6);
  }
  EXPECT_LT(out.MeanEnergy, 1e-12);
}

TEST(PatchDistortion, FollowsAVaryingField)
{
  // Scale 1 to 1.8 and angle -0.2 to 0.4 rad across 40 px: the optimised patch follows the
  // field within 10 % and 10 degrees on most of it, the prediction alone does not (0.77).
  const pvg::GridField field(2, 2, 40.0, 40.0, { 1.0, 1.5, 1.2, 1.8 }, { 0.0, 0.3, -0.2, 0.4 });
  const pvg::PatchGeometry patch(24);
  auto agreement = [&](int iterations) {
    pvg::PatchDistortionOptions options;
    options.Iterations = iterations;
    const pvg::DistortedPatch out = pvg::DistortPatch(patch, field, 20.0, 20.0, options);
    pvg::ISI isi;
    isi.Channels = 1;
    isi.Points = out.Positions;
    for (int j = 0; j < 24; ++j)
    {
      for (int i = 0; i < 24; ++i)
      {
        isi.Source.insert(isi.Source.end(), { i, j });
        isi.Colours.push_back(0);
      }
    }
    return pvg::MeasureDistortion(isi, 2.5, field, 40, 40).Fraction;
  };
  const double predicted = agreement(0);
  const double optimised = agreement(4);
  EXPECT_LT(predicted, 0.85);
  EXPECT_GT(optimised, 0.90);
  EXPECT_GT(agreement(6), 0.88);
}

TEST(DistortedSynthesis, NoResamplingAndDistortedPositions)
{
  const pvg::SynthesisImage image = Exemplar();
  const pvg::ISI exemplar = pvg::ISIFromImage(image, false);
  const pvg::UniformField field(1.3, 0.5);
  pvg::DistortedSynthesisOptions options;
  options.Width = 90;
  options.Height = 70;
  options.PatchSize = 16;
  options.Field = &field;
  const pvg::DistortedSynthesisResult result =
    pvg::SynthesizeDistorted(exemplar, image.Width, image.Height, options);
  const pvg::ISI& out = result.Output;
  ASSERT_GT(out.Size(), 1000u);
  // Every point carries exactly its source pixel's colour.
  for (std::size_t i = 0; i < out.Size(); ++i)
  {
    const int u = out.Source[2 * i], v = out.Source[2 * i + 1];
    ASSERT_TRUE(u >= 0 && u < image.Width && v >= 0 && v < image.Height);
    for (int c = 0; c < 3; ++c)
    {
      ASSERT_EQ(out.Colours[3 * i + c], image.Pixel(u, v)[c]) << i;
    }
  }
  // And lies at a distorted input position: source neighbours are 1.3 R(0.5) apart.
  const pvg::DistortionAgreement agreement =
    pvg::MeasureDistortion(out, result.Alpha, field, options.Width, options.Height, 0.01, 0.5);
  EXPECT_GT(agreement.Fraction, 0.97);
  EXPECT_LT(agreement.MedianScaleError, 1e-6);
  EXPECT_GE(result.CoveredFraction, 0.99);
  EXPECT_GT(result.CoveringPatches, 4);
  EXPECT_GE(result.RefinementPatches, 1);
}

TEST(DistortedSynthesis, NoFieldPutsPointsOnPixelCentres)
{
  const pvg::SynthesisImage image = Exemplar();
  const pvg::ISI exemplar = pvg::ISIFromImage(image, false);
  pvg::DistortedSynthesisOptions options;
  options.Width = 64;
  options.Height = 48;
  options.PatchSize = 16;
  const auto result = pvg::SynthesizeDistorted(exemplar, image.Width, image.Height, options);
  for (std::size_t i = 0; i < result.Output.Size(); ++i)
  {
    for (int k = 0; k < 2; ++k)
    {
      const double p = result.Output.Points[2 * i + k];
      ASSERT_DOUBLE_EQ(p - std::floor(p), 0.5);
    }
  }
  EXPECT_GE(result.CoveredFraction, 0.999);
}

TEST(DistortedSynthesis, Deterministic)
{
  const pvg::SynthesisImage image = Exemplar();
  const pvg::ISI exemplar = pvg::ISIFromImage(image, false);
  pvg::DistortedSynthesisOptions options;
  options.Width = 50;
  options.Height = 40;
  options.PatchSize = 12;
  options.Seed = 5;
  const auto a = pvg::SynthesizeDistorted(exemplar, image.Width, image.Height, options);
  const auto b = pvg::SynthesizeDistorted(exemplar, image.Width, image.Height, options);
  EXPECT_EQ(a.Output.Points, b.Output.Points);
  EXPECT_EQ(a.Output.Source, b.Output.Source);
  options.Seed = 6;
  const auto c = pvg::SynthesizeDistorted(exemplar, image.Width, image.Height, options);
  EXPECT_NE(a.Output.Source, c.Output.Source);
}

TEST(DistortedSynthesis, BadInput)
{
  const pvg::SynthesisImage image = Exemplar();
  const pvg::ISI exemplar = pvg::ISIFromImage(image, false);
  pvg::DistortedSynthesisOptions options;
  options.Width = 0;
  EXPECT_THROW(pvg::SynthesizeDistorted(exemplar, 48, 40, options), pvg::InputError);
  options.Width = 32;
  options.PatchSize = 2;
  EXPECT_THROW(pvg::SynthesizeDistorted(exemplar, 48, 40, options), pvg::InputError);
  options.PatchSize = 16;
  EXPECT_THROW(pvg::SynthesizeDistorted(exemplar, 40, 40, options), pvg::InputError);
  pvg::SynthesisImage grey(4, 4, 1, 0.5f);
  EXPECT_THROW(pvg::ISIFromImage(grey, false), pvg::InputError);
  EXPECT_THROW(pvg::ISIFromImage(pvg::SynthesisImage(), false), pvg::InputError);
}

// The kiwi constraint (appendix A.3, figure A.6): with the rows pinned, the exemplar's top rows
// lie along the first curve and its bottom rows along the second; without, rows are anywhere.
TEST(DistortedSynthesis, PinnedRowsFollowTheCurves)
{
  const pvg::SynthesisImage image = Exemplar();
  const pvg::ISI exemplar = pvg::ISIFromImage(image, false);
  pvg::Curve outer, inner;
  for (int i = 0; i <= 12; ++i)
  {
    const double x = 120.0 * i / 12;
    const double bump = std::sin(Pi * i / 12);
    outer.push_back({ x, 25.0 - 12.0 * bump });
    inner.push_back({ x, 85.0 - 20.0 * bump });
  }
  std::vector<double> level;
  const auto field = pvg::PinnedCurvyField(outer, inner, 120, 100, image.Height, level);
  pvg::DistortedSynthesisOptions options;
  options.Width = 120;
  options.Height = 100;
  options.PatchSize = 16;
  options.Seed = 3;
  options.Field = field.get();
  auto meanRows = [&](bool pinned, double& nearOuter, double& nearInner, std::size_t& outside) {
    options.TargetLevel = pinned ? &level : nullptr;
    const auto result = pvg::SynthesizeDistorted(exemplar, image.Width, image.Height, options);
    const pvg::ISI& out = result.Output;
    double sumOuter = 0.0, sumInner = 0.0;
    std::size_t countOuter = 0, countInner = 0;
    outside = 0;
    for (std::size_t i = 0; i < out.Size(); ++i)
    {
      const int px = std::clamp(static_cast<int>(out.Points[2 * i]), 0, 119);
      const int py = std::clamp(static_cast<int>(out.Points[2 * i + 1]), 0, 99);
      const double f = level[static_cast<std::size_t>(py) * 120 + px];
      const double v = (out.Source[2 * i + 1] + 0.5) / image.Height; // source row, 0 to 1
      if (f >= 0.0 && f < 0.1)
      {
        sumOuter += v;
        ++countOuter;
      }
      else if (f > 0.9 && f <= 1.0)
      {
        sumInner += v;
        ++countInner;
      }
      outside += (f < -0.05 || f > 1.05) ? 1 : 0;
    }
    ASSERT_GT(countOuter, 100u);
    ASSERT_GT(countInner, 100u);
    nearOuter = sumOuter / countOuter;
    nearInner = sumInner / countInner;
    if (pinned)
    {
      EXPECT_GT(result.CoveredFraction, 0.4); // the band, about half of the output
    }
  };
  double pinnedOuter = 0, pinnedInner = 0, freeOuter = 0, freeInner = 0;
  std::size_t pinnedOutside = 0, freeOutside = 0;
  meanRows(true, pinnedOuter, pinnedInner, pinnedOutside);
  meanRows(false, freeOuter, freeInner, freeOutside);
  std::cout << "mean source row (0 top, 1 bottom) within 0.1 of the outer / inner curve: pinned "
            << pinnedOuter << " / " << pinnedInner << ", free " << freeOuter << " / "
            << freeInner << "\n";
  // Within 0.1 of a curve in f, the source rows lie within about 0.1 of the exemplar's edge.
  EXPECT_LT(pinnedOuter, 0.15);
  EXPECT_GT(pinnedInner, 0.85);
  EXPECT_EQ(pinnedOutside, 0u); // nothing beyond the curves
  // Free rows: the same field, rows from anywhere (a mean near the middle).
  EXPECT_GT(freeOuter, 0.25);
  EXPECT_LT(freeInner, 0.75);
  EXPECT_GT(freeOutside, 100u);
}
