// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgISI.h"
#include "pvgTriangleScan.h"

#include "pvgError.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace pvg
{
void ISI::AppendFrom(const ISI& other, std::size_t i, double x, double y)
{
  this->Points.push_back(x);
  this->Points.push_back(y);
  const auto c = static_cast<std::size_t>(other.Channels);
  this->Colours.insert(this->Colours.end(), other.Colours.begin() + i * c,
                       other.Colours.begin() + (i + 1) * c);
  this->Source.push_back(other.Source[2 * i]);
  this->Source.push_back(other.Source[2 * i + 1]);
}

void ISI::Keep(const std::vector<unsigned char>& keep)
{
  const auto c = static_cast<std::size_t>(this->Channels);
  std::size_t out = 0;
  for (std::size_t i = 0; i < this->Size(); ++i)
  {
    if (!keep[i])
    {
      continue;
    }
    if (out != i)
    {
      this->Points[2 * out] = this->Points[2 * i];
      this->Points[2 * out + 1] = this->Points[2 * i + 1];
      std::copy(this->Colours.begin() + i * c, this->Colours.begin() + (i + 1) * c,
                this->Colours.begin() + out * c);
      this->Source[2 * out] = this->Source[2 * i];
      this->Source[2 * out + 1] = this->Source[2 * i + 1];
    }
    ++out;
  }
  this->Points.resize(2 * out);
  this->Colours.resize(out * c);
  this->Source.resize(2 * out);
}

ISI ISIFromImage(const SynthesisImage& image, bool bottomUp)
{
  if (image.Empty())
  {
    throw InputError("the image is empty");
  }
  if (image.Channels > 4)
  {
    throw InputError("the image has " + std::to_string(image.Channels) +
                     " channels (an ISI holds 1 to 4)");
  }
  ISI isi;
  isi.Channels = image.Channels;
  const std::size_t n = image.PixelCount();
  isi.Points.reserve(2 * n);
  isi.Colours.reserve(n * image.Channels);
  isi.Source.reserve(2 * n);
  for (int v = 0; v < image.Height; ++v)
  {
    const int row = bottomUp ? image.Height - 1 - v : v;
    for (int u = 0; u < image.Width; ++u)
    {
      const float* pixel = image.Pixel(u, row);
      for (int c = 0; c < image.Channels; ++c)
      {
        const float value = pixel[c];
        if (!(value >= 0.0f && value <= 255.0f) || value != std::floor(value))
        {
          throw InputError("the image's values are not 8-bit (pixel " + std::to_string(u) + ", " +
                           std::to_string(v) + " holds " + std::to_string(value) + ")");
        }
        isi.Colours.push_back(static_cast<unsigned char>(value));
      }
      isi.Points.push_back(u + 0.5);
      isi.Points.push_back(v + 0.5);
      isi.Source.push_back(u);
      isi.Source.push_back(v);
    }
  }
  return isi;
}

ISIRaster RasterizeISI(const ISI& isi, const std::vector<std::size_t>& triangles, int width,
                       int height, float background)
{
  if (width <= 0 || height <= 0)
  {
    throw InputError("the raster size must be positive");
  }
  ISIRaster raster;
  raster.Image = SynthesisImage(width, height, isi.Channels, background);
  raster.Covered.assign(static_cast<std::size_t>(width) * height, 0);
  // The first triangle to cover a pixel colours it.
  ScanTriangles(isi.Points.data(), triangles, width, height,
                [&](int x, int y, std::size_t a, std::size_t b, std::size_t c, double wa, double wb,
                    double wc) {
                  const std::size_t index = static_cast<std::size_t>(y) * width + x;
                  if (raster.Covered[index])
                  {
                    return;
                  }
                  raster.Covered[index] = 1;
                  float* out = raster.Image.Pixel(x, y);
                  for (int k = 0; k < isi.Channels; ++k)
                  {
                    const double value = wa * isi.Colours[a * isi.Channels + k] +
                      wb * isi.Colours[b * isi.Channels + k] +
                      wc * isi.Colours[c * isi.Channels + k];
                    out[k] = static_cast<float>(std::round(value));
                  }
                });
  std::size_t covered = 0;
  for (const int c : raster.Covered)
  {
    covered += c;
  }
  raster.CoveredFraction = static_cast<double>(covered) / raster.Covered.size();
  return raster;
}
}
