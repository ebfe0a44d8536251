// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Distorted synthesis on a synthetic exemplar: no resampling, distorted positions, coverage,
// determinism, the patch distortion in a uniform field, bad input.
#include "pvgDistortedSynthesis.h"
#include "pvgDistortionMeasure.h"
#include "pvgError.h"
#include "pvgPatchDistortion.h"

#include <gtest/gtest.h>

#include <cmath>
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
