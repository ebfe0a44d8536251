// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgIllustrationQuality.h"

#include "pvgError.h"
#include "pvgStructureTensor.h"
#include "pvgSynthesisQuality.h"

#include <algorithm>
#include <cmath>

namespace pvg
{
namespace
{
void Isotropic(const IllustrationModel& model, const IllustrationSection& s, int stride,
               RegionQuality& q)
{
  const RegionTexture& t = model.Regions[q.Region].Texture;
  const int rw = t.Rect[2] - t.Rect[0], rh = t.Rect[3] - t.Rect[1];
  const int c = t.Reference.Channels >= 3 ? 3 : 1;
  SynthesisImage reference(rw, rh, c), section(s.Width, s.Height, c);
  for (int y = 0; y < rh; ++y)
  {
    for (int x = 0; x < rw; ++x)
    {
      std::copy_n(t.Reference.Pixel(t.Rect[0] + x, t.Rect[1] + y), c, reference.Pixel(x, y));
    }
  }
  std::vector<int> source(s.Region.size(), -1);
  for (std::size_t i = 0; i < s.Region.size(); ++i)
  {
    std::copy_n(s.Colour.Values.data() + 3 * i, c, section.Values.data() + i * c);
    if (s.Region[i] == static_cast<int>(q.Region) && s.SourceX[i] >= 0)
    {
      source[i] = (s.SourceY[i] - t.Rect[1]) * rw + (s.SourceX[i] - t.Rect[0]);
    }
  }
  const VerbatimCopy copy = LargestVerbatimCopy(source, s.Width, s.Height, rw);
  q.Energy = PatchCoherenceEnergy(section, reference, stride, &source);
  q.LeaveOneOut = LeaveOneOutEnergy(reference, stride);
  q.LargestCopy = copy.Pixels;
  q.LargestCopyShare = static_cast<double>(copy.Pixels) / (static_cast<double>(rw) * rh);
}

void Layered(const PreparedIllustration& prepared, const IllustrationSection& s, int bands,
             RegionQuality& q)
{
  const PreparedIllustration::Region& ready = prepared.At(q.Region);
  const ExemplarLevel& ex = ready.Exemplar->Level(0);
  const int w = ex.Colour.Width, h = ex.Colour.Height;
  for (std::size_t i = 0; i < s.Region.size(); ++i)
  {
    if (s.Region[i] != static_cast<int>(q.Region) || s.SourceX[i] < 0)
    {
      continue;
    }
    const int x = std::clamp(
      static_cast<int>((s.SourceX[i] - ready.OffsetX + 0.5) * ready.Scale), 0, w - 1);
    const int y = std::clamp(
      static_cast<int>((s.SourceY[i] - ready.OffsetY + 0.5) * ready.Scale), 0, h - 1);
    const float reference = ex.Control[static_cast<std::size_t>(y) * w + x];
    q.WithinOneBand +=
      std::abs(DepthLevelOf(reference, bands) - DepthLevelOf(s.Control[i], bands)) <= 1;
  }
}

void Oriented(const PreparedIllustration& prepared, const SectionGrid& grid,
              const IllustrationSection& s, RegionQuality& q)
{
  const PreparedIllustration::Region& ready = prepared.At(q.Region);
  const int W = s.Width, H = s.Height;
  const int bins = ready.Slices->Bins, steps = bins - 1;
  std::vector<unsigned char> mask(s.Region.size()), along(mask.size(), 0),
    across(mask.size(), 0);
  std::vector<float> expected(mask.size(), 0.0f);
  for (int y = 0; y < H; ++y)
  {
    for (int x = 0; x < W; ++x)
    {
      const std::size_t i = static_cast<std::size_t>(y) * W + x;
      mask[i] = s.Region[i] == static_cast<int>(q.Region);
      if (!mask[i])
      {
        continue;
      }
      const double cx = x + 0.5, cy = y + 0.5;
      const Vec3 ex = Normalized(Sub(grid.PointAt(cx + 0.5, cy), grid.PointAt(cx - 0.5, cy)));
      const Vec3 ey = Normalized(Sub(grid.PointAt(cx, cy + 0.5), grid.PointAt(cx, cy - 0.5)));
      const OrientedTarget t = OrientedTargetAt(*ready.Flow, grid.PointAt(cx, cy), ex, ey, steps);
      along[i] = !t.Singular && 8 * t.Bin >= 6 * steps;  // slant >= 3 pi / 8
      across[i] = !t.Singular && 8 * t.Bin <= 2 * steps; // slant <= pi / 8
      expected[i] = static_cast<float>(std::atan2(t.DirectionY, t.DirectionX));
    }
  }
  const StructureTensorField field = StructureTensor(s.Colour, 2.5, &mask);
  for (std::size_t i = 0; i < mask.size(); ++i)
  {
    if (along[i] && field.Jxx[i] + field.Jyy[i] > 0)
    {
      ++q.AlongPixels;
      q.AlongFollowing += OrientationDifference(field.Orientation(i), expected[i]) <= M_PI / 12;
    }
    q.AcrossPixels += across[i];
  }
  if (q.AlongPixels > 0)
  {
    q.AlongCoherence = GlobalCoherence(field, &along);
  }
  if (q.AcrossPixels > 0)
  {
    q.AcrossCoherence = GlobalCoherence(field, &across);
  }
}
}

RegionQuality MeasureRegionQuality(const PreparedIllustration& prepared, const SectionGrid& grid,
                                   const IllustrationSection& section, std::size_t region,
                                   int stride, int bands)
{
  const IllustrationModel& model = prepared.Model();
  if (section.Level != 0)
  {
    throw InputError("quality is measured on full-resolution sections, not coarse previews");
  }
  if (region >= model.Regions.size() || section.Reports.at(region).Pixels == 0)
  {
    throw InputError("region " + std::to_string(region) + " has no pixels on this section");
  }
  RegionQuality q;
  q.Region = region;
  q.Type = model.Regions[region].Texture.Type;
  q.Pixels = section.Reports[region].Pixels;
  switch (q.Type)
  {
    case TextureType::Isotropic:
      Isotropic(model, section, stride, q);
      break;
    case TextureType::Layered:
      Layered(prepared, section, bands, q);
      break;
    case TextureType::Oriented:
      Oriented(prepared, grid, section, q);
      break;
  }
  return q;
}
}
