// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The quality measures on images whose answers are known.
#include "pvgError.h"
#include "pvgSynthesisQuality.h"
#include "pvgSynthesisTestImages.h"

#include <gtest/gtest.h>

namespace
{
using pvg::SynthesisImage;

SynthesisImage Crop(const SynthesisImage& image, int x0, int y0, int w, int h)
{
  SynthesisImage out(w, h, image.Channels);
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      std::copy(image.Pixel(x0 + x, y0 + y), image.Pixel(x0 + x, y0 + y) + image.Channels,
                out.Pixel(x, y));
    }
  }
  return out;
}

TEST(SynthesisQuality, EnergyOfAPieceOfTheReferenceIsZero)
{
  const SynthesisImage ref = pvg::synthtest::Noise(40, 40, 1);
  EXPECT_EQ(pvg::PatchCoherenceEnergy(Crop(ref, 5, 9, 20, 25), ref), 0.0);
  // Another noise image is far: independent uniform values differ by 255^2/6 per value on
  // average; the nearest of 34^2 patches is somewhat closer, but far from zero.
  const double other = pvg::PatchCoherenceEnergy(pvg::synthtest::Noise(20, 20, 2), ref);
  EXPECT_GT(other, 4000.0);
  EXPECT_LT(other, 255.0 * 255.0 / 6.0);
}

TEST(SynthesisQuality, EnergyIsPerChannelValue)
{
  SynthesisImage ref(16, 16, 1, 10.0f);
  SynthesisImage image(8, 8, 1, 13.0f);
  EXPECT_DOUBLE_EQ(pvg::PatchCoherenceEnergy(image, ref), 9.0);
  EXPECT_DOUBLE_EQ(pvg::PatchCoherenceEnergy(image, ref, 2), 9.0);
}

TEST(SynthesisQuality, LeaveOneOutSeesRepetitionOnly)
{
  // A texture repeating every 8 pixels has exact copies of every patch 8 px away: zero.
  const SynthesisImage tile = pvg::synthtest::Noise(8, 8, 3);
  SynthesisImage periodic(32, 32, 3);
  for (int y = 0; y < 32; ++y)
  {
    for (int x = 0; x < 32; ++x)
    {
      std::copy(tile.Pixel(x % 8, y % 8), tile.Pixel(x % 8, y % 8) + 3, periodic.Pixel(x, y));
    }
  }
  EXPECT_EQ(pvg::LeaveOneOutEnergy(periodic), 0.0);
  // Noise has no repeats: its leave-one-out energy is large.
  EXPECT_GT(pvg::LeaveOneOutEnergy(pvg::synthtest::Noise(32, 32, 4)), 4000.0);
  EXPECT_THROW(pvg::LeaveOneOutEnergy(pvg::synthtest::Noise(14, 30, 4)), pvg::InputError);
}

TEST(SynthesisQuality, SourceMapLimitsThePatches)
{
  const SynthesisImage ref = pvg::synthtest::Noise(30, 30, 5);
  SynthesisImage image = Crop(ref, 0, 0, 20, 20);
  std::vector<int> source(400);
  for (int i = 0; i < 400; ++i)
  {
    source[i] = (i / 20) * 30 + i % 20;
  }
  // Spoil the right half and mark it unsynthesized: the energy over the left half stays 0.
  for (int y = 0; y < 20; ++y)
  {
    for (int x = 10; x < 20; ++x)
    {
      image.Pixel(x, y)[0] = 255.0f - image.Pixel(x, y)[0];
      source[y * 20 + x] = -1;
    }
  }
  EXPECT_EQ(pvg::PatchCoherenceEnergy(image, ref, 1, &source), 0.0);
  EXPECT_GT(pvg::PatchCoherenceEnergy(image, ref), 0.0);
}

TEST(SynthesisQuality, LargestVerbatimCopy)
{
  // Two copies side by side (offsets (5, 2) and (-12, 0)), one pixel elsewhere.
  const int w = 20, h = 10, rw = 40;
  std::vector<int> source(w * h);
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      source[y * w + x] = x < 12 ? (y + 2) * rw + x + 5 : y * rw + x - 12;
    }
  }
  source[3 * w + 4] = 0;
  const pvg::VerbatimCopy copy = pvg::LargestVerbatimCopy(source, w, h, rw);
  EXPECT_EQ(copy.Pixels, 12u * 10u - 1u);
  EXPECT_EQ(copy.OffsetX, 5);
  EXPECT_EQ(copy.OffsetY, 2);
  EXPECT_EQ(copy.X0, 0);
  EXPECT_EQ(copy.X1, 11);
}
}
