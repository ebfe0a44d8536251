// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgStructureTensor.h"

#include "pvgError.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace pvg
{
double StructureTensorField::Orientation(std::size_t i) const
{
  const double gradient = 0.5 * std::atan2(2.0 * this->Jxy[i], this->Jxx[i] - this->Jyy[i]);
  double o = gradient + 0.5 * M_PI;
  o = std::fmod(o, M_PI);
  return o < 0 ? o + M_PI : o;
}

double StructureTensorField::Coherence(std::size_t i) const
{
  const double trace = this->Jxx[i] + this->Jyy[i];
  if (!(trace > 0))
  {
    return 0.0;
  }
  const double d = this->Jxx[i] - this->Jyy[i];
  return std::sqrt(d * d + 4.0 * this->Jxy[i] * this->Jxy[i]) / trace;
}

StructureTensorField StructureTensor(const SynthesisImage& image, double sigma,
                                     const std::vector<unsigned char>* mask)
{
  if (image.Empty())
  {
    throw InputError("the structure tensor needs an image");
  }
  if (!(sigma > 0 && sigma <= 32))
  {
    throw InputError("the structure tensor's sigma must lie in (0, 32] pixels");
  }
  const int w = image.Width, h = image.Height;
  const std::size_t n = image.PixelCount();
  if (mask && mask->size() != n)
  {
    throw InputError("the structure tensor's mask must have the image's size");
  }
  const auto in = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < w && y < h &&
      (!mask || (*mask)[static_cast<std::size_t>(y) * w + x]);
  };
  std::vector<float> lum(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    float s = 0;
    for (int c = 0; c < image.Channels; ++c)
    {
      s += image.Values[i * image.Channels + c];
    }
    lum[i] = s / image.Channels;
  }
  // The products of the gradient, and a weight: 1 where the gradient exists.
  std::vector<float> xx(n, 0), xy(n, 0), yy(n, 0), valid(n, 0);
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      if (!in(x, y) || !in(x - 1, y) || !in(x + 1, y) || !in(x, y - 1) || !in(x, y + 1))
      {
        continue;
      }
      const std::size_t i = static_cast<std::size_t>(y) * w + x;
      const float gx = 0.5f * (lum[i + 1] - lum[i - 1]);
      const float gy = 0.5f * (lum[i + w] - lum[i - w]);
      xx[i] = gx * gx;
      xy[i] = gx * gy;
      yy[i] = gy * gy;
      valid[i] = 1;
    }
  }
  const int r = static_cast<int>(std::ceil(3 * sigma));
  std::vector<float> kernel(2 * r + 1);
  for (int k = -r; k <= r; ++k)
  {
    kernel[k + r] = static_cast<float>(std::exp(-0.5 * k * k / (sigma * sigma)));
  }
  // Separable normalised convolution of the four fields.
  const auto blur = [&](std::vector<float>& f, bool alongX) {
    std::vector<float> out(n, 0);
    for (int y = 0; y < h; ++y)
    {
      for (int x = 0; x < w; ++x)
      {
        float s = 0;
        for (int k = -r; k <= r; ++k)
        {
          const int qx = alongX ? x + k : x, qy = alongX ? y : y + k;
          if (qx >= 0 && qy >= 0 && qx < w && qy < h)
          {
            s += kernel[k + r] * f[static_cast<std::size_t>(qy) * w + qx];
          }
        }
        out[static_cast<std::size_t>(y) * w + x] = s;
      }
    }
    f.swap(out);
  };
  for (std::vector<float>* f : { &xx, &xy, &yy, &valid })
  {
    blur(*f, true);
    blur(*f, false);
  }
  StructureTensorField field;
  field.Width = w;
  field.Height = h;
  field.Jxx.assign(n, 0);
  field.Jxy.assign(n, 0);
  field.Jyy.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i)
  {
    if (valid[i] > 1e-6f && (!mask || (*mask)[i]))
    {
      field.Jxx[i] = xx[i] / valid[i];
      field.Jxy[i] = xy[i] / valid[i];
      field.Jyy[i] = yy[i] / valid[i];
    }
  }
  return field;
}

double GlobalCoherence(const StructureTensorField& field, const std::vector<unsigned char>* mask)
{
  double xx = 0, xy = 0, yy = 0;
  for (std::size_t i = 0; i < field.Jxx.size(); ++i)
  {
    if (!mask || (*mask)[i])
    {
      xx += field.Jxx[i];
      xy += field.Jxy[i];
      yy += field.Jyy[i];
    }
  }
  const double trace = xx + yy;
  return trace > 0 ? std::sqrt((xx - yy) * (xx - yy) + 4 * xy * xy) / trace : 0.0;
}

double OrientationDifference(double a, double b)
{
  double d = std::fmod(std::abs(a - b), M_PI);
  return std::min(d, M_PI - d);
}
}
