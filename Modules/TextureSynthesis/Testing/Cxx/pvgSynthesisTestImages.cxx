// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgSynthesisTestImages.h"

#include "pvgDataLocator.h"
#include "pvgError.h"
#include "pvgGimpPattern.h"
#include "pvgSynthesisVTK.h"

#include <vtkImageData.h>

#include <algorithm>
#include <random>

namespace pvg
{
namespace synthtest
{
SynthesisImage ImageFile(const std::string& path)
{
  if (path.empty())
  {
    return {};
  }
  auto image = ReadExemplarImage(path);
  return SynthesisImageFromVTK(image, path);
}

SynthesisImage Pattern(const std::string& relativePath)
{
  return ImageFile(FindGimpPattern(relativePath));
}

SynthesisImage HeadSlice()
{
  return ImageFile(FindDataFile("VisibleWomanHeadSlice.png"));
}

SynthesisImage Noise(int width, int height, std::uint32_t seed)
{
  SynthesisImage image(width, height, 3);
  std::mt19937 random(seed);
  for (float& v : image.Values)
  {
    v = static_cast<float>(random() % 256);
  }
  return image;
}

const std::vector<std::vector<float>>& BandColours()
{
  static const std::vector<std::vector<float>> colours = {
    { 230, 25, 75 },  { 60, 180, 75 },  { 255, 225, 25 }, { 0, 130, 200 }, { 245, 130, 48 },
    { 145, 30, 180 }, { 70, 240, 240 }, { 240, 50, 230 }, { 128, 128, 0 }, { 0, 0, 128 }
  };
  return colours;
}

int NearestBand(const float* rgb)
{
  int best = 0;
  float bestDistance = 1e30f;
  for (int b = 0; b < 10; ++b)
  {
    // Compare chromaticity-scaled colours: the texture modulates brightness by 0.6 .. 1.0.
    const std::vector<float>& c = BandColours()[b];
    float scale =
      (rgb[0] * c[0] + rgb[1] * c[1] + rgb[2] * c[2]) / (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    scale = std::clamp(scale, 0.5f, 1.1f);
    float d = 0.0f;
    for (int j = 0; j < 3; ++j)
    {
      d += (rgb[j] - scale * c[j]) * (rgb[j] - scale * c[j]);
    }
    if (d < bestDistance)
    {
      bestDistance = d;
      best = b;
    }
  }
  return best;
}

SynthesisImage BandedReference(const SynthesisImage& texture, int width, int height)
{
  SynthesisImage image(width, height, 3);
  for (int y = 0; y < height; ++y)
  {
    const int band = std::min(9, 10 * y / height);
    for (int x = 0; x < width; ++x)
    {
      const float* t = texture.Pixel(x % texture.Width, y % texture.Height);
      float lum = 0.0f;
      for (int j = 0; j < texture.Channels && j < 3; ++j)
      {
        lum += t[j];
      }
      lum /= std::min(texture.Channels, 3) * 255.0f;
      const float modulation = 0.6f + 0.4f * lum;
      for (int j = 0; j < 3; ++j)
      {
        image.Pixel(x, y)[j] = std::round(modulation * BandColours()[band][j]);
      }
    }
  }
  return image;
}
}
}
