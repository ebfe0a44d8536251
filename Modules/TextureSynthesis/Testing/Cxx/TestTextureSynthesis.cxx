// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The synthesis core on synthetic exemplars: exact copies and source maps, determinism with 1
// and 2 threads, the coarse level first, masks, layered faithfulness, bad input.
#include "pvgError.h"
#include "pvgSynthesisQuality.h"
#include "pvgSynthesisTestImages.h"
#include "pvgTextureSynthesis.h"

#include <vtkSMPTools.h>

#include <gtest/gtest.h>

#include <cmath>

namespace
{
using pvg::SynthesisImage;

// A smooth random texture: noise blurred a little, so neighbourhoods carry structure.
SynthesisImage Blobs(int w, int h, std::uint32_t seed)
{
  SynthesisImage noise = pvg::synthtest::Noise(w, h, seed);
  SynthesisImage out(w, h, 3);
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      for (int dy = -1; dy <= 1; ++dy)
      {
        for (int dx = -1; dx <= 1; ++dx)
        {
          const float* p = noise.Pixel((x + dx + w) % w, (y + dy + h) % h);
          for (int j = 0; j < 3; ++j)
          {
            out.Pixel(x, y)[j] += std::round(p[j]) / 9.0f;
          }
        }
      }
      for (int j = 0; j < 3; ++j)
      {
        out.Pixel(x, y)[j] = std::round(out.Pixel(x, y)[j]);
      }
    }
  }
  return out;
}

TEST(TextureSynthesis, EveryPixelCopiesItsSource)
{
  const SynthesisImage ref = Blobs(40, 36, 1);
  const pvg::TextureExemplar exemplar(ref);
  pvg::SynthesisOptions options;
  options.Width = 70;
  options.Height = 50;
  const pvg::SynthesisResult r = pvg::SynthesizeTexture(exemplar, options);
  ASSERT_EQ(r.Output.Level, 0);
  ASSERT_EQ(r.Output.Image.Width, 70);
  ASSERT_EQ(r.Output.Image.Height, 50);
  for (std::size_t i = 0; i < r.Output.Source.size(); ++i)
  {
    const int s = r.Output.Source[i];
    ASSERT_GE(s, 0);
    ASSERT_LT(s, 40 * 36);
    for (int j = 0; j < 3; ++j)
    {
      ASSERT_EQ(r.Output.Image.Values[i * 3 + j], ref.Values[static_cast<std::size_t>(s) * 3 + j]);
    }
  }
  // Not a single verbatim copy of the whole reference: the output is mixed from many places.
  const pvg::VerbatimCopy copy = pvg::LargestVerbatimCopy(r.Output.Source, 70, 50, 40);
  EXPECT_LT(copy.Pixels, 40u * 36u / 2u);
  EXPECT_EQ(r.LevelSeconds.size(), 3u);
}

TEST(TextureSynthesis, SameSeedSameBytesWithOneAndTwoThreads)
{
  const SynthesisImage ref = Blobs(48, 48, 2);
  pvg::SynthesisOptions options;
  options.Width = 64;
  options.Height = 64;
  options.Seed = 11;
  vtkSMPTools::Initialize(1);
  const pvg::TextureExemplar one(ref);
  const pvg::SynthesisResult a = pvg::SynthesizeTexture(one, options);
  vtkSMPTools::Initialize(2);
  const pvg::TextureExemplar two(ref);
  const pvg::SynthesisResult b = pvg::SynthesizeTexture(two, options);
  vtkSMPTools::Initialize(0);
  EXPECT_EQ(a.Output.Source, b.Output.Source);
  EXPECT_EQ(a.Output.Image.Values, b.Output.Image.Values);
  for (int l = 0; l < 3; ++l)
  {
    EXPECT_EQ(one.Level(l).Similar, two.Level(l).Similar);
  }
  options.Seed = 12;
  const pvg::SynthesisResult c = pvg::SynthesizeTexture(two, options);
  EXPECT_NE(a.Output.Source, c.Output.Source);
}

TEST(TextureSynthesis, CoarseLevelComesFirst)
{
  const pvg::TextureExemplar exemplar(Blobs(40, 40, 3));
  pvg::SynthesisOptions options;
  options.Width = 50;
  options.Height = 30;
  std::vector<int> seen;
  options.LevelDone = [&seen](const pvg::SynthesisLevel& level) {
    seen.push_back(level.Level);
    return true;
  };
  const pvg::SynthesisResult full = pvg::SynthesizeTexture(exemplar, options);
  EXPECT_EQ(seen, (std::vector<int>{ 2, 1, 0 }));
  options.FinestLevel = 2;
  options.LevelDone = nullptr;
  const pvg::SynthesisResult coarse = pvg::SynthesizeTexture(exemplar, options);
  EXPECT_EQ(coarse.Output.Level, 2);
  EXPECT_EQ(coarse.Output.Image.Width, 13);
  EXPECT_EQ(coarse.Output.Image.Height, 8);
  EXPECT_EQ(coarse.LevelSeconds[0], 0.0);
  // Stopping from the callback after the coarse level delivers that level.
  options.FinestLevel = 0;
  options.LevelDone = [](const pvg::SynthesisLevel&) { return false; };
  const pvg::SynthesisResult stopped = pvg::SynthesizeTexture(exemplar, options);
  EXPECT_TRUE(stopped.Aborted);
  EXPECT_EQ(stopped.Output.Level, 2);
  EXPECT_EQ(stopped.Output.Source, coarse.Output.Source);
}

TEST(TextureSynthesis, MaskLeavesOtherPixelsEmpty)
{
  const pvg::TextureExemplar exemplar(Blobs(40, 40, 4));
  pvg::SynthesisOptions options;
  options.Width = 60;
  options.Height = 60;
  std::vector<unsigned char> mask(3600, 0);
  for (int y = 0; y < 60; ++y)
  {
    for (int x = 0; x < 60; ++x)
    {
      mask[y * 60 + x] = (x - 30) * (x - 30) + (y - 30) * (y - 30) < 400 ? 1 : 0;
    }
  }
  options.Mask = &mask;
  const pvg::SynthesisResult r = pvg::SynthesizeTexture(exemplar, options);
  for (std::size_t i = 0; i < mask.size(); ++i)
  {
    EXPECT_EQ(r.Output.Source[i] >= 0, mask[i] != 0) << i;
  }
}

TEST(TextureSynthesis, RefusesBadInput)
{
  const pvg::TextureExemplar exemplar(Blobs(32, 32, 5));
  pvg::SynthesisOptions options;
  options.Width = 0;
  EXPECT_THROW(pvg::SynthesizeTexture(exemplar, options), pvg::InputError);
  options.Width = 20;
  options.FinestLevel = 3;
  EXPECT_THROW(pvg::SynthesizeTexture(exemplar, options), pvg::InputError);
  options.FinestLevel = 0;
  const std::vector<unsigned char> mask(10, 1);
  options.Mask = &mask;
  EXPECT_THROW(pvg::SynthesizeTexture(exemplar, options), pvg::InputError);
  options.Mask = nullptr;
  const SynthesisImage control(20, 300, 1);
  options.TargetControl = &control;
  EXPECT_THROW(pvg::SynthesizeTexture(exemplar, options), pvg::InputError); // not layered
}

// Layered faithfulness (issue 11): a reference whose colour encodes its depth band (10 bands
// from depth 0 to depth 1), the target's depth a ring; >= 95 % of pixels must come from within
// one band of their target depth, judged by their colour and by their source.
TEST(TextureSynthesis, LayeredFollowsTheTargetDepth)
{
  const SynthesisImage texture = Blobs(32, 32, 6);
  const SynthesisImage ref = pvg::synthtest::BandedReference(texture, 64, 100);
  SynthesisImage refControl(64, 100, 1);
  for (int y = 0; y < 100; ++y)
  {
    for (int x = 0; x < 64; ++x)
    {
      refControl.Pixel(x, y)[0] = (y + 0.5f) / 100.0f;
    }
  }
  const pvg::TextureExemplar exemplar(ref, {}, &refControl);
  ASSERT_TRUE(exemplar.Layered());
  const int w = 120, h = 120;
  SynthesisImage target(w, h, 1);
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      // Depth grows from the centre outwards: the bands become rings, so the neighbourhoods
      // must turn with the gradient.
      const float r = std::hypot(x - 60.0f, y - 60.0f) / 60.0f;
      target.Pixel(x, y)[0] = std::min(r, 1.0f);
    }
  }
  pvg::SynthesisOptions options;
  options.Width = w;
  options.Height = h;
  options.TargetControl = &target;
  const pvg::SynthesisResult r = pvg::SynthesizeTexture(exemplar, options);
  int byColour = 0, bySource = 0;
  for (int i = 0; i < w * h; ++i)
  {
    const int band = std::min(9, static_cast<int>(target.Values[i] * 10));
    byColour +=
      std::abs(pvg::synthtest::NearestBand(r.Output.Image.Values.data() + i * 3) - band) <= 1;
    const int s = r.Output.Source[i];
    bySource += std::abs(std::min(9, static_cast<int>(refControl.Values[s] * 10)) - band) <= 1;
  }
  EXPECT_GE(byColour, 0.95 * w * h);
  EXPECT_GE(bySource, 0.95 * w * h);
}

// Admissible reference pixels (a layered texture's carved part, dissertation section 4.3.6):
// pixels outside it are never copied, at any level, and a mask without any is refused.
TEST(TextureSynthesis, LayeredCopiesOnlyAdmissiblePixels)
{
  const SynthesisImage ref = Blobs(64, 64, 5);
  SynthesisImage control(64, 64, 1);
  std::vector<unsigned char> admissible(64 * 64, 0);
  for (int y = 0; y < 64; ++y)
  {
    for (int x = 0; x < 64; ++x)
    {
      control.Pixel(x, y)[0] = (y + 0.5f) / 64.0f;
      admissible[y * 64 + x] = x >= 16 && x < 48 ? 1 : 0; // a vertical strip
    }
  }
  const pvg::TextureExemplar exemplar(ref, {}, &control, &admissible);
  SynthesisImage target(80, 80, 1);
  for (int i = 0; i < 80 * 80; ++i)
  {
    target.Values[i] = (i / 80 + 0.5f) / 80.0f;
  }
  pvg::SynthesisOptions options;
  options.Width = 80;
  options.Height = 80;
  options.TargetControl = &target;
  for (int finest : { 2, 0 })
  {
    options.FinestLevel = finest;
    const pvg::SynthesisResult r = pvg::SynthesizeTexture(exemplar, options);
    const int rw = exemplar.Level(finest).Colour.Width;
    const std::vector<unsigned char>* mask = &admissible;
    std::vector<unsigned char> coarse = admissible;
    int w = 64, h = 64;
    for (int l = 0; l < finest; ++l)
    {
      coarse = pvg::DownsampleMask(coarse, w, h);
      w = (w + 1) / 2;
      h = (h + 1) / 2;
      mask = &coarse;
    }
    int outside = 0;
    for (int s : r.Output.Source)
    {
      ASSERT_GE(s, 0);
      outside += (*mask)[s] == 0;
    }
    EXPECT_EQ(outside, 0) << "level " << finest << " (" << rw << " wide)";
  }
  // Unlayered use and wrong sizes are refused; so is a mask admitting nothing.
  EXPECT_THROW(pvg::TextureExemplar(ref, {}, nullptr, &admissible), pvg::InputError);
  const std::vector<unsigned char> small(10, 1), none(64 * 64, 0);
  EXPECT_THROW(pvg::TextureExemplar(ref, {}, &control, &small), pvg::InputError);
  EXPECT_THROW(pvg::TextureExemplar(ref, {}, &control, &none), pvg::InputError);
}
}
