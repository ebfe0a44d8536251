// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The point-based seam: it runs where the two ISIs agree, and merging leaves no point of the
// removed side inside the kept region.
#include "pvgAlphaShape.h"
#include "pvgError.h"
#include "pvgISISeam.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace
{
// A w x h grid ISI at (x0 + u + 0.5, v + 0.5) coloured by `colour(x, y)`.
template <typename F>
pvg::ISI GridISI(double x0, int w, int h, F colour)
{
  pvg::ISI isi;
  isi.Channels = 3;
  for (int v = 0; v < h; ++v)
  {
    for (int u = 0; u < w; ++u)
    {
      const double x = x0 + u + 0.5, y = v + 0.5;
      isi.Points.push_back(x);
      isi.Points.push_back(y);
      const unsigned char c = colour(x, y);
      isi.Colours.insert(isi.Colours.end(), { c, static_cast<unsigned char>(255 - c), c });
      isi.Source.push_back(u);
      isi.Source.push_back(v);
    }
  }
  return isi;
}

void ExpectNothingRemovedInsideKept(const pvg::ISI& old, const pvg::ISI& patch,
                                    const pvg::StitchResult& stitch)
{
  const pvg::ISI& nodes = stitch.NewIsDenser ? patch : old;
  const pvg::ISI& others = stitch.NewIsDenser ? old : patch;
  const auto& keepNodes = stitch.NewIsDenser ? stitch.KeepNew : stitch.KeepOld;
  const auto& keepOthers = stitch.NewIsDenser ? stitch.KeepOld : stitch.KeepNew;
  std::vector<double> kept;
  for (std::size_t i = 0; i < nodes.Size(); ++i)
  {
    if (keepNodes[i])
    {
      kept.push_back(nodes.Points[2 * i]);
      kept.push_back(nodes.Points[2 * i + 1]);
    }
  }
  const pvg::AlphaShape region(kept.data(), kept.size() / 2, 1.0);
  int surviving = 0;
  for (std::size_t i = 0; i < others.Size(); ++i)
  {
    if (keepOthers[i])
    {
      ++surviving;
      EXPECT_FALSE(region.Contains(others.Points[2 * i], others.Points[2 * i + 1]))
        << others.Points[2 * i] << ", " << others.Points[2 * i + 1];
    }
  }
  EXPECT_GT(surviving, 0);
}
}

TEST(ISISeam, RunsWhereTheImagesAgree)
{
  std::mt19937 random(3);
  std::vector<unsigned char> noise(100 * 30);
  for (auto& v : noise)
  {
    v = static_cast<unsigned char>(random() % 256);
  }
  auto base = [&](double x, double y) {
    return noise[static_cast<int>(std::floor(y)) * 100 + static_cast<int>(std::floor(x))];
  };
  // The old ISI covers x in [0, 40), the new one [20.3, 60.3): they overlap over 20 px and
  // agree (the nearest old point has the same colour) only in the strip 29 < x < 32.
  const pvg::ISI old = GridISI(0.0, 40, 30, base);
  const pvg::ISI patch = GridISI(20.3, 40, 30, [&](double x, double y) {
    const double nearest = std::floor(x - 0.3) + 0.5; // the old point's x
    return nearest > 29.0 && nearest < 32.0 ? base(nearest, y)
                                            : static_cast<unsigned char>(base(nearest, y) + 128);
  });
  pvg::StitchOptions options;
  options.Alpha = 1.0;
  const pvg::StitchResult stitch = pvg::StitchISIs(old, patch, options);
  EXPECT_GT(stitch.OverlapOld, 500u);
  EXPECT_GT(stitch.OverlapNew, 500u);
  EXPECT_GT(stitch.GraphNodes, 500u);
  EXPECT_FALSE(stitch.Seam.empty());
  for (const pvg::SeamNode& node : stitch.Seam)
  {
    EXPECT_GT(node.X, 28.5);
    EXPECT_LT(node.X, 33.0);
  }
  // Far from the overlap everything is kept.
  for (std::size_t i = 0; i < old.Size(); ++i)
  {
    if (old.Points[2 * i] < 19.0)
    {
      EXPECT_TRUE(stitch.KeepOld[i]);
    }
    if (old.Points[2 * i] > 34.0)
    {
      EXPECT_FALSE(stitch.KeepOld[i]) << old.Points[2 * i];
    }
  }
  for (std::size_t i = 0; i < patch.Size(); ++i)
  {
    if (patch.Points[2 * i] > 41.0)
    {
      EXPECT_TRUE(stitch.KeepNew[i]);
    }
    if (patch.Points[2 * i] < 28.0)
    {
      EXPECT_FALSE(stitch.KeepNew[i]) << patch.Points[2 * i];
    }
  }
  ExpectNothingRemovedInsideKept(old, patch, stitch);
  // The merged ISI still covers the union.
  const pvg::ISI merged = pvg::MergeISIs(old, patch, stitch);
  const pvg::AlphaShape all(merged.Points.data(), merged.Size(), 1.0);
  for (double x = 1.0; x < 60.0; x += 0.5)
  {
    EXPECT_TRUE(all.Contains(x, 15.2)) << x;
  }
}

TEST(ISISeam, PatchInsideKeepsItsCentre)
{
  // A new patch wholly inside the old ISI (a refinement patch): tied at its centre.
  const pvg::ISI old = GridISI(0.0, 60, 60, [](double x, double) { return x < 30 ? 10 : 200; });
  pvg::ISI patch = GridISI(20.25, 20, 20, [](double, double) { return 100; });
  for (std::size_t i = 0; i < patch.Size(); ++i)
  {
    patch.Points[2 * i + 1] += 20.25;
  }
  pvg::StitchOptions options;
  options.CentreX = 30.25;
  options.CentreY = 30.25;
  options.CentreRadius = 3.0;
  const pvg::StitchResult stitch = pvg::StitchISIs(old, patch, options);
  std::size_t kept = 0;
  for (std::size_t i = 0; i < patch.Size(); ++i)
  {
    kept += stitch.KeepNew[i];
    if (std::hypot(patch.Points[2 * i] - 30.25, patch.Points[2 * i + 1] - 30.25) <= 3.0)
    {
      EXPECT_TRUE(stitch.KeepNew[i]);
    }
  }
  EXPECT_GT(kept, 20u);
  EXPECT_LT(kept, patch.Size());
  ExpectNothingRemovedInsideKept(old, patch, stitch);
}

TEST(ISISeam, NoOverlapKeepsBoth)
{
  const pvg::ISI a = GridISI(0.0, 10, 10, [](double, double) { return 1; });
  const pvg::ISI b = GridISI(30.0, 10, 10, [](double, double) { return 2; });
  const pvg::StitchResult stitch = pvg::StitchISIs(a, b, {});
  EXPECT_EQ(stitch.OverlapOld + stitch.OverlapNew, 0u);
  EXPECT_EQ(pvg::MergeISIs(a, b, stitch).Size(), 200u);
}

TEST(ISISeam, ChannelsMustMatch)
{
  pvg::ISI a = GridISI(0.0, 4, 4, [](double, double) { return 1; });
  pvg::ISI b = a;
  b.Channels = 1;
  b.Colours.resize(16);
  EXPECT_THROW(pvg::StitchISIs(a, b, {}), pvg::InputError);
}
