// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgISI.h"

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
  const double* p = isi.Points.data();
  for (std::size_t t = 0; t + 2 < triangles.size(); t += 3)
  {
    const std::size_t a = triangles[t], b = triangles[t + 1], c = triangles[t + 2];
    const double ax = p[2 * a], ay = p[2 * a + 1], bx = p[2 * b], by = p[2 * b + 1];
    const double cx = p[2 * c], cy = p[2 * c + 1];
    const double area = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
    if (area == 0.0)
    {
      continue;
    }
    // Pixel centres (i + 0.5, j + 0.5) within the triangle's bounding box.
    const int x0 = std::max(0, static_cast<int>(std::ceil(std::min({ ax, bx, cx }) - 0.5)));
    const int x1 = std::min(width - 1, static_cast<int>(std::floor(std::max({ ax, bx, cx }) - 0.5)));
    const int y0 = std::max(0, static_cast<int>(std::ceil(std::min({ ay, by, cy }) - 0.5)));
    const int y1 =
      std::min(height - 1, static_cast<int>(std::floor(std::max({ ay, by, cy }) - 0.5)));
    for (int y = y0; y <= y1; ++y)
    {
      for (int x = x0; x <= x1; ++x)
      {
        const std::size_t index = static_cast<std::size_t>(y) * width + x;
        if (raster.Covered[index])
        {
          continue;
        }
        const double px = x + 0.5, py = y + 0.5;
        const double wa = ((bx - px) * (cy - py) - (by - py) * (cx - px)) / area;
        const double wb = ((cx - px) * (ay - py) - (cy - py) * (ax - px)) / area;
        const double wc = 1.0 - wa - wb;
        const double eps = -1e-9;
        if (wa < eps || wb < eps || wc < eps)
        {
          continue;
        }
        raster.Covered[index] = 1;
        float* out = raster.Image.Pixel(x, y);
        for (int k = 0; k < isi.Channels; ++k)
        {
          const double value = wa * isi.Colours[a * isi.Channels + k] +
            wb * isi.Colours[b * isi.Channels + k] + wc * isi.Colours[c * isi.Channels + k];
          out[k] = static_cast<float>(std::round(value));
        }
      }
    }
  }
  std::size_t covered = 0;
  for (const int c : raster.Covered)
  {
    covered += c;
  }
  raster.CoveredFraction = static_cast<double>(covered) / raster.Covered.size();
  return raster;
}
}
