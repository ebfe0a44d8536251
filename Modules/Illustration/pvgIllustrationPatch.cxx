// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgIllustrationPatch.h"

#include "pvgDistortedSynthesis.h"
#include "pvgDistortionField.h"
#include "pvgError.h"
#include "pvgISI.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>

namespace pvg
{
namespace
{
// The colour channels of the reference's pixels x0 <= x < x1, y0 <= y < y1 as 8-bit values
// (grey or RGB; alpha dropped), for an ISI.
SynthesisImage CropColour(const SynthesisImage& image, int x0, int y0, int x1, int y1)
{
  const int c = image.Channels == 2 || image.Channels == 4 ? image.Channels - 1 : image.Channels;
  SynthesisImage out(x1 - x0, y1 - y0, c);
  for (int y = y0; y < y1; ++y)
  {
    for (int x = x0; x < x1; ++x)
    {
      for (int k = 0; k < c; ++k)
      {
        out.Pixel(x - x0, y - y0)[k] = std::clamp(std::round(image.Pixel(x, y)[k]), 0.0f, 255.0f);
      }
    }
  }
  return out;
}

// Central differences of `value` at (x, y) over pixels where `inside` holds (one-sided at its
// edge); false when neither direction has a neighbour.
template<typename Value, typename Inside>
bool Gradient(const Value& value, const Inside& inside, int x, int y, int w, int h, double& gx,
              double& gy)
{
  auto diff = [&](int xa, int ya, int xb, int yb, double& g) {
    const bool a = xa >= 0 && ya >= 0 && xa < w && ya < h && inside(xa, ya);
    const bool b = xb >= 0 && yb >= 0 && xb < w && yb < h && inside(xb, yb);
    if (a && b)
    {
      g = 0.5 * (value(xb, yb) - value(xa, ya));
    }
    else if (b)
    {
      g = value(xb, yb) - value(x, y);
    }
    else if (a)
    {
      g = value(x, y) - value(xa, ya);
    }
    return a || b;
  };
  const bool okX = diff(x - 1, y, x + 1, y, gx);
  const bool okY = diff(x, y - 1, x, y + 1, gy);
  if (!okX)
  {
    gx = 0.0;
  }
  if (!okY)
  {
    gy = 0.0;
  }
  return okX || okY;
}

double Median(std::vector<double> v)
{
  if (v.empty())
  {
    return 0.0;
  }
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}
}

PatchRegionResult SynthesizePatchRegion(const RegionTexture& texture, const std::string& what,
                                        const std::vector<unsigned char>& mask, int width,
                                        int height, const std::vector<float>* control,
                                        std::uint64_t seed, const LayeredGuidanceOptions& guidance,
                                        const std::function<bool(double)>& progress)
{
  PatchRegionResult result;
  const std::size_t n = static_cast<std::size_t>(width) * height;
  result.SourceX.assign(n, -1);
  result.SourceY.assign(n, -1);
  // The region's bounding box on the section: synthesis covers it (its mask only).
  int x0 = width, y0 = height, x1 = -1, y1 = -1;
  for (int y = 0; y < height; ++y)
  {
    for (int x = 0; x < width; ++x)
    {
      if (mask[static_cast<std::size_t>(y) * width + x])
      {
        x0 = std::min(x0, x);
        x1 = std::max(x1, x);
        y0 = std::min(y0, y);
        y1 = std::max(y1, y);
      }
    }
  }
  if (x1 < 0)
  {
    return result;
  }
  const int bw = x1 - x0 + 1, bh = y1 - y0 + 1;
  const std::size_t bn = static_cast<std::size_t>(bw) * bh;
  std::vector<unsigned char> boxMask(bn);
  for (int y = 0; y < bh; ++y)
  {
    for (int x = 0; x < bw; ++x)
    {
      boxMask[static_cast<std::size_t>(y) * bw + x] =
        mask[static_cast<std::size_t>(y + y0) * width + x + x0];
    }
  }
  const bool layered = texture.Type == TextureType::Layered;
  if (layered && !control)
  {
    throw Error(what + ": the patch method of a layered texture needs its depth field");
  }

  // The exemplar: the rectangle, or the layered crop with its depth per admissible pixel.
  SynthesisImage colour;
  int offsetX = 0, offsetY = 0;
  std::vector<double> exemplarLevel;
  std::unique_ptr<DistortionField> field;
  std::vector<double> targetLevel;
  if (!layered)
  {
    const auto& r = texture.Rect;
    colour = CropColour(texture.Reference, r[0], r[1], r[2], r[3]);
    offsetX = r[0];
    offsetY = r[1];
    field = std::make_unique<UniformField>(texture.Scale);
  }
  else
  {
    const LayeredReference reference = MakeLayeredReference(texture, what, guidance);
    offsetX = reference.OffsetX;
    offsetY = reference.OffsetY;
    colour = CropColour(texture.Reference, offsetX, offsetY, offsetX + reference.Colour.Width,
                        offsetY + reference.Colour.Height);
    const int ew = colour.Width, eh = colour.Height;
    exemplarLevel.assign(static_cast<std::size_t>(ew) * eh, -1.0);
    // The reference depth gradient: its mean direction and median magnitude.
    auto admissible = [&](int x, int y) {
      return reference.Admissible[static_cast<std::size_t>(y) * ew + x] != 0;
    };
    auto depth = [&](int x, int y) {
      return static_cast<double>(reference.Control.Values[static_cast<std::size_t>(y) * ew + x]);
    };
    double sx = 0.0, sy = 0.0;
    std::vector<double> magnitudes;
    for (int y = 0; y < eh; ++y)
    {
      for (int x = 0; x < ew; ++x)
      {
        if (!admissible(x, y))
        {
          continue;
        }
        exemplarLevel[static_cast<std::size_t>(y) * ew + x] = std::clamp(depth(x, y), 0.0, 1.0);
        double gx = 0.0, gy = 0.0;
        if (Gradient(depth, admissible, x, y, ew, eh, gx, gy) && std::hypot(gx, gy) > 0.0)
        {
          sx += gx / std::hypot(gx, gy);
          sy += gy / std::hypot(gx, gy);
          magnitudes.push_back(std::hypot(gx, gy));
        }
      }
    }
    const double exemplarAngle = std::atan2(sy, sx);
    const double exemplarGradient = Median(magnitudes);
    if (!(exemplarGradient > 0.0))
    {
      throw InputError(what + ": the reference's depth does not vary between its strokes");
    }
    // The target depth on the box; outside the region, the nearest region pixel's (by
    // repeated dilation), so that patches reaching past the region see a sensible field.
    auto boxDepth = [&](int x, int y) {
      return static_cast<double>((*control)[static_cast<std::size_t>(y + y0) * width + x + x0]);
    };
    auto inRegion = [&](int x, int y) {
      return boxMask[static_cast<std::size_t>(y) * bw + x] != 0;
    };
    std::vector<double> scale(bn, 0.0), angle(bn, 0.0);
    std::vector<unsigned char> known(bn, 0);
    std::vector<double> scales;
    double ax = 0.0, ay = 0.0;
    targetLevel.assign(bn, 0.0);
    for (int y = 0; y < bh; ++y)
    {
      for (int x = 0; x < bw; ++x)
      {
        const std::size_t i = static_cast<std::size_t>(y) * bw + x;
        if (!inRegion(x, y))
        {
          continue;
        }
        targetLevel[i] = boxDepth(x, y);
        double gx = 0.0, gy = 0.0;
        if (Gradient(boxDepth, inRegion, x, y, bw, bh, gx, gy) && std::hypot(gx, gy) > 0.0)
        {
          const double g = std::hypot(gx, gy);
          // Exemplar vectors turn by the angle between the two gradients and scale by the
          // ratio of depth per pixel (output pixels per exemplar pixel).
          angle[i] = std::atan2(gy, gx) - exemplarAngle;
          scale[i] = texture.Scale * std::clamp(exemplarGradient / g, 0.25, 4.0);
          known[i] = 1;
          scales.push_back(scale[i]);
          ax += std::cos(angle[i]);
          ay += std::sin(angle[i]);
        }
      }
    }
    if (scales.empty())
    {
      throw InputError(what + ": the depth field does not vary over the section");
    }
    const double typicalScale = Median(scales), typicalAngle = std::atan2(ay, ax);
    std::vector<unsigned char> level(bn, 0);
    for (std::size_t i = 0; i < bn; ++i)
    {
      level[i] = boxMask[i];
      if (!known[i])
      {
        scale[i] = typicalScale;
        angle[i] = typicalAngle;
      }
    }
    // Dilate the region's depth outwards (4-neighbours, a few passes cover the box).
    for (bool changed = true; changed;)
    {
      changed = false;
      std::vector<unsigned char> next = level;
      for (int y = 0; y < bh; ++y)
      {
        for (int x = 0; x < bw; ++x)
        {
          const std::size_t i = static_cast<std::size_t>(y) * bw + x;
          if (level[i])
          {
            continue;
          }
          const int nx[4] = { x - 1, x + 1, x, x }, ny[4] = { y, y, y - 1, y + 1 };
          for (int k = 0; k < 4; ++k)
          {
            if (nx[k] >= 0 && ny[k] >= 0 && nx[k] < bw && ny[k] < bh &&
                level[static_cast<std::size_t>(ny[k]) * bw + nx[k]])
            {
              targetLevel[i] = targetLevel[static_cast<std::size_t>(ny[k]) * bw + nx[k]];
              next[i] = 1;
              changed = true;
              break;
            }
          }
        }
      }
      level.swap(next);
    }
    for (double& s : scale)
    {
      s = std::clamp(s, 0.05, 20.0);
    }
    field = std::make_unique<GridField>(bw, bh, bw, bh, std::move(scale), std::move(angle));
  }

  const ISI exemplar = ISIFromImage(colour, false);
  DistortedSynthesisOptions options;
  options.Width = bw;
  options.Height = bh;
  options.Seed = seed;
  options.Field = field.get();
  options.Mask = &boxMask;
  if (layered)
  {
    options.TargetLevel = &targetLevel;
    options.ExemplarLevel = &exemplarLevel;
  }
  const double patchArea = std::pow(0.75 * options.PatchSize * texture.Scale, 2.0);
  std::size_t regionPixels = 0;
  for (const unsigned char m : boxMask)
  {
    regionPixels += m;
  }
  const double expected = 1.25 * regionPixels / patchArea + 1.0;
  if (progress)
  {
    options.PatchDone = [&](const ISI&, int placed) {
      return progress(std::min(0.95, placed / expected));
    };
  }
  // The largest patch (32 px, then smaller) that fits the usable part of the reference: a
  // layered reference between close strokes leaves no large block.
  DistortedSynthesisResult synthesized;
  for (const int size : { 32, 24, 16, 12, 8, 6 })
  {
    options.PatchSize = size;
    try
    {
      synthesized = SynthesizeDistorted(exemplar, colour.Width, colour.Height, options);
      result.PatchSize = std::min({ size, colour.Width, colour.Height });
      break;
    }
    catch (const InputError& e)
    {
      const std::string message = e.what();
      if (message.find("block of the exemplar") == std::string::npos || size == 6)
      {
        throw InputError(what + ": " + message);
      }
    }
  }
  if (synthesized.Aborted)
  {
    throw Error(what + ": synthesis was stopped");
  }
  result.Patches = synthesized.CoveringPatches + synthesized.RefinementPatches;
  result.Cuts = synthesized.Cuts;
  result.DualCuts = synthesized.DualCuts;

  // Each region pixel takes the point nearest its centre (points bucketed by pixel).
  const ISI& out = synthesized.Output;
  std::vector<std::vector<std::size_t>> cells(bn);
  for (std::size_t i = 0; i < out.Size(); ++i)
  {
    const int cx = static_cast<int>(std::floor(out.Points[2 * i]));
    const int cy = static_cast<int>(std::floor(out.Points[2 * i + 1]));
    if (cx >= 0 && cy >= 0 && cx < bw && cy < bh)
    {
      cells[static_cast<std::size_t>(cy) * bw + cx].push_back(i);
    }
  }
  const int reach = std::max(2, static_cast<int>(std::ceil(2.0 * synthesized.Alpha)));
  for (int y = 0; y < bh; ++y)
  {
    for (int x = 0; x < bw; ++x)
    {
      if (!boxMask[static_cast<std::size_t>(y) * bw + x])
      {
        continue;
      }
      double best = std::numeric_limits<double>::infinity();
      std::size_t nearest = out.Size();
      for (int radius = 1; radius <= reach && nearest == out.Size(); radius *= 2)
      {
        for (int j = std::max(0, y - radius); j <= std::min(bh - 1, y + radius); ++j)
        {
          for (int i = std::max(0, x - radius); i <= std::min(bw - 1, x + radius); ++i)
          {
            for (const std::size_t p : cells[static_cast<std::size_t>(j) * bw + i])
            {
              const double dx = out.Points[2 * p] - (x + 0.5),
                           dy = out.Points[2 * p + 1] - (y + 0.5);
              if (dx * dx + dy * dy < best)
              {
                best = dx * dx + dy * dy;
                nearest = p;
              }
            }
          }
        }
      }
      if (nearest == out.Size())
      {
        ++result.Unfilled;
        continue;
      }
      const std::size_t i = static_cast<std::size_t>(y + y0) * width + x + x0;
      result.SourceX[i] = offsetX + out.Source[2 * nearest];
      result.SourceY[i] = offsetY + out.Source[2 * nearest + 1];
    }
  }
  return result;
}
}
