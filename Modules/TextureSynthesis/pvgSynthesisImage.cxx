// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgSynthesisImage.h"

#include <algorithm>

namespace pvg
{
SynthesisImage::SynthesisImage(int width, int height, int channels, float value)
  : Width(width)
  , Height(height)
  , Channels(channels)
  , Values(static_cast<std::size_t>(std::max(width, 0)) * std::max(height, 0) *
             std::max(channels, 0),
           value)
{
}

const float* SynthesisImage::Clamped(int x, int y) const
{
  return this->Pixel(std::clamp(x, 0, this->Width - 1), std::clamp(y, 0, this->Height - 1));
}

SynthesisImage Downsample(const SynthesisImage& image)
{
  static const float kernel[5] = { 1.0f / 16, 4.0f / 16, 6.0f / 16, 4.0f / 16, 1.0f / 16 };
  const int w = image.Width;
  const int h = image.Height;
  const int c = image.Channels;
  const int cw = (w + 1) / 2;
  const int ch = (h + 1) / 2;
  // Horizontal pass at the kept columns, then vertical pass at the kept rows.
  SynthesisImage rows(cw, h, c);
  for (int y = 0; y < h; ++y)
  {
    for (int i = 0; i < cw; ++i)
    {
      float* out = rows.Pixel(i, y);
      for (int k = -2; k <= 2; ++k)
      {
        const float* in = image.Clamped(2 * i + k, y);
        for (int j = 0; j < c; ++j)
        {
          out[j] += kernel[k + 2] * in[j];
        }
      }
    }
  }
  SynthesisImage result(cw, ch, c);
  for (int i = 0; i < ch; ++i)
  {
    for (int x = 0; x < cw; ++x)
    {
      float* out = result.Pixel(x, i);
      for (int k = -2; k <= 2; ++k)
      {
        const float* in = rows.Clamped(x, 2 * i + k);
        for (int j = 0; j < c; ++j)
        {
          out[j] += kernel[k + 2] * in[j];
        }
      }
    }
  }
  return result;
}

std::vector<SynthesisImage> GaussianPyramid(const SynthesisImage& image, int levels)
{
  std::vector<SynthesisImage> pyramid;
  pyramid.push_back(image);
  for (int l = 1; l < levels; ++l)
  {
    pyramid.push_back(Downsample(pyramid.back()));
  }
  return pyramid;
}

std::vector<unsigned char> DownsampleMask(const std::vector<unsigned char>& mask, int width,
                                          int height)
{
  const int cw = (width + 1) / 2;
  const int ch = (height + 1) / 2;
  std::vector<unsigned char> coarse(static_cast<std::size_t>(cw) * ch, 0);
  for (int y = 0; y < height; ++y)
  {
    for (int x = 0; x < width; ++x)
    {
      if (mask[static_cast<std::size_t>(y) * width + x])
      {
        coarse[static_cast<std::size_t>(y / 2) * cw + x / 2] = 1;
      }
    }
  }
  return coarse;
}
}
