// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The k-d tree of the k-coherence sets against brute force, and the exemplar's sets.
#include "pvgFeatureTree.h"
#include "pvgSynthesisTestImages.h"
#include "pvgTextureExemplar.h"

#include "pvgError.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <random>

namespace
{
TEST(FeatureTree, MatchesBruteForceWithExclusion)
{
  const int w = 23, h = 17, dims = 5;
  std::mt19937 random(7);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  std::vector<float> features(static_cast<std::size_t>(w) * h * dims);
  for (float& f : features)
  {
    f = uniform(random);
  }
  const pvg::FeatureTree tree(features, dims, w, h);
  for (int q = 0; q < w * h; q += 7)
  {
    std::vector<std::pair<float, int>> all;
    for (int p = 0; p < w * h; ++p)
    {
      if (std::abs(p % w - q % w) <= 2 && std::abs(p / w - q / w) <= 2)
      {
        continue;
      }
      float d = 0.0f;
      for (int j = 0; j < dims; ++j)
      {
        const float t = features[p * dims + j] - features[q * dims + j];
        d += t * t;
      }
      all.emplace_back(d, p);
    }
    std::sort(all.begin(), all.end());
    const std::vector<int> near = tree.Nearest(q, 6, 2);
    ASSERT_EQ(near.size(), 6u);
    for (int j = 0; j < 6; ++j)
    {
      EXPECT_EQ(near[j], all[j].second) << "query " << q << " rank " << j;
    }
  }
}

TEST(TextureExemplar, SimilarSetsLieOutsideTheExclusionAndFindRepeats)
{
  // A texture made of one 16x16 tile repeated: each pixel's most similar pixel is the same
  // position in another tile (identical neighbourhood) away from the borders.
  const pvg::SynthesisImage tile = pvg::synthtest::Noise(16, 16, 3);
  pvg::SynthesisImage image(48, 48, 3);
  for (int y = 0; y < 48; ++y)
  {
    for (int x = 0; x < 48; ++x)
    {
      std::copy(tile.Pixel(x % 16, y % 16), tile.Pixel(x % 16, y % 16) + 3, image.Pixel(x, y));
    }
  }
  pvg::ExemplarOptions options;
  options.Levels = 1;
  const pvg::TextureExemplar exemplar(image, options);
  const pvg::ExemplarLevel& level = exemplar.Level(0);
  ASSERT_EQ(level.K, 4);
  int repeats = 0, checked = 0;
  for (int y = 4; y < 44; ++y)
  {
    for (int x = 4; x < 44; ++x)
    {
      const int i = y * 48 + x;
      const int s = level.Similar[i * 4];
      ASSERT_GE(s, 0);
      EXPECT_TRUE(std::abs(s % 48 - x) > 2 || std::abs(s / 48 - y) > 2);
      repeats += (s % 48) % 16 == x % 16 && (s / 48) % 16 == y % 16;
      ++checked;
    }
  }
  EXPECT_GT(repeats, 0.95 * checked);
}

TEST(TextureExemplar, RefusesBadInput)
{
  EXPECT_THROW(pvg::TextureExemplar(pvg::SynthesisImage()), pvg::InputError);
  EXPECT_THROW(pvg::TextureExemplar(pvg::synthtest::Noise(10, 40, 1)),
               pvg::InputError); // < 12 px for 3 levels
  const pvg::SynthesisImage ok = pvg::synthtest::Noise(32, 32, 1);
  pvg::ExemplarOptions bad;
  bad.CoherenceK = 0;
  EXPECT_THROW(pvg::TextureExemplar(ok, bad), pvg::InputError);
  const pvg::SynthesisImage control(31, 32, 1);
  EXPECT_THROW(pvg::TextureExemplar(ok, {}, &control), pvg::InputError);
}
}
