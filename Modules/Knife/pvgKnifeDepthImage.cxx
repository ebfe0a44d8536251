// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Depth image along the knife's x and its exact distance transform (see pvgKnifeDepthImage.h).
#include "pvgKnifeDepthImage.h"

#include "pvgError.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pvg
{
namespace
{
const double Infinity = std::numeric_limits<double>::infinity();

/// One row of the transform: the lower envelope of the parabolas (q - p)^2 + f(p)
/// (Felzenszwalb and Huttenlocher 2012, algorithm DT(f)). `f` is read, `d` written; every
/// f(p) is finite (a large value stands for "no site").
void Transform1D(const double* f, double* d, int n, std::vector<int>& v, std::vector<double>& z)
{
  int k = 0;
  v[0] = 0;
  z[0] = -Infinity;
  z[1] = Infinity;
  for (int q = 1; q < n; ++q)
  {
    double s = 0;
    while (true)
    {
      const int p = v[k];
      s = ((f[q] + double(q) * q) - (f[p] + double(p) * p)) / (2.0 * q - 2.0 * p);
      if (s <= z[k]) // z[0] is -infinity: k never drops below 0
      {
        --k;
        continue;
      }
      break;
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = Infinity;
  }
  k = 0;
  for (int q = 0; q < n; ++q)
  {
    while (z[k + 1] < q)
    {
      ++k;
    }
    const double dq = q - v[k];
    d[q] = dq * dq + f[v[k]];
  }
}
}

void SquaredDistanceTransform(std::vector<double>& image, int width, int height)
{
  const int n = std::max(width, height);
  std::vector<double> f(n), d(n);
  std::vector<int> v(n);
  std::vector<double> z(n + 1);
  for (int i = 0; i < width; ++i) // columns
  {
    for (int j = 0; j < height; ++j)
    {
      f[j] = image[j * width + i];
    }
    Transform1D(f.data(), d.data(), height, v, z);
    for (int j = 0; j < height; ++j)
    {
      image[j * width + i] = d[j];
    }
  }
  for (int j = 0; j < height; ++j) // rows
  {
    std::copy(image.begin() + j * width, image.begin() + (j + 1) * width, f.begin());
    Transform1D(f.data(), d.data(), width, v, z);
    std::copy(d.begin(), d.begin() + width, image.begin() + j * width);
  }
}

KnifeImage::KnifeImage(const IndexedMesh& mesh, const KnifeFrame& frame,
                       const KnifeImageOptions& options)
{
  if (mesh.Points.empty() || mesh.Triangles.empty())
  {
    throw InputError("knife: the model is empty");
  }
  std::vector<Vec3> local(mesh.Points.size());
  double lo[2] = { Infinity, Infinity }, hi[2] = { -Infinity, -Infinity };
  for (std::size_t p = 0; p < mesh.Points.size(); ++p)
  {
    local[p] = frame.ToLocal(mesh.Points[p]);
    for (int k = 0; k < 2; ++k)
    {
      lo[k] = std::min(lo[k], local[p][k + 1]);
      hi[k] = std::max(hi[k], local[p][k + 1]);
    }
  }
  const int resolution = std::max(options.Resolution, 16);
  const int border = std::max(options.Border, 2);
  const double extent = std::max({ hi[0] - lo[0], hi[1] - lo[1], 1e-12 });
  this->Pixel = extent / (resolution - 1);
  this->Columns = static_cast<int>(std::ceil((hi[0] - lo[0]) / this->Pixel)) + 1 + 2 * border;
  this->Rows = static_cast<int>(std::ceil((hi[1] - lo[1]) / this->Pixel)) + 1 + 2 * border;
  this->U0 = lo[0] - border * this->Pixel;
  this->W0 = lo[1] - border * this->Pixel;
  this->DepthBuffer.assign(std::size_t(this->Columns) * this->Rows, Infinity);
  this->Mask.assign(std::size_t(this->Columns) * this->Rows, 0);

  // z-buffer rasterisation: every pixel centre inside a triangle's projection (edges included)
  // takes the triangle's depth there if it is nearer.
  for (const auto& t : mesh.Triangles)
  {
    double px[3], py[3], pd[3];
    for (int c = 0; c < 3; ++c)
    {
      px[c] = (local[t[c]][1] - this->U0) / this->Pixel;
      py[c] = (local[t[c]][2] - this->W0) / this->Pixel;
      pd[c] = local[t[c]][0];
    }
    const double area = (px[1] - px[0]) * (py[2] - py[0]) - (px[2] - px[0]) * (py[1] - py[0]);
    if (std::abs(area) < 1e-14)
    {
      continue; // seen edge-on: its neighbours cover it
    }
    const int i0 = std::max(0, static_cast<int>(std::ceil(std::min({ px[0], px[1], px[2] }))));
    const int i1 =
      std::min(this->Columns - 1, static_cast<int>(std::floor(std::max({ px[0], px[1], px[2] }))));
    const int j0 = std::max(0, static_cast<int>(std::ceil(std::min({ py[0], py[1], py[2] }))));
    const int j1 =
      std::min(this->Rows - 1, static_cast<int>(std::floor(std::max({ py[0], py[1], py[2] }))));
    const double eps = -1e-9 * std::abs(area);
    for (int j = j0; j <= j1; ++j)
    {
      for (int i = i0; i <= i1; ++i)
      {
        // Barycentric weights of the pixel centre (i, j).
        const double w0 = ((px[1] - i) * (py[2] - j) - (px[2] - i) * (py[1] - j)) / area;
        const double w1 = ((px[2] - i) * (py[0] - j) - (px[0] - i) * (py[2] - j)) / area;
        const double w2 = 1.0 - w0 - w1;
        if (w0 * std::abs(area) < eps || w1 * std::abs(area) < eps || w2 * std::abs(area) < eps)
        {
          continue;
        }
        const double depth = w0 * pd[0] + w1 * pd[1] + w2 * pd[2];
        const std::size_t index = std::size_t(j) * this->Columns + i;
        this->Mask[index] = 1;
        this->DepthBuffer[index] = std::min(this->DepthBuffer[index], depth);
      }
    }
  }

  this->Edt.assign(this->Mask.size(), 0.0);
  const double far = double(this->Columns) * this->Columns + double(this->Rows) * this->Rows;
  for (std::size_t k = 0; k < this->Mask.size(); ++k)
  {
    this->Edt[k] = this->Mask[k] ? far : 0.0;
  }
  SquaredDistanceTransform(this->Edt, this->Columns, this->Rows);
  for (double& d : this->Edt)
  {
    d = std::sqrt(d);
  }
}

bool KnifeImage::InForeground(double y, double z) const
{
  const int i = static_cast<int>(std::lround((y - this->U0) / this->Pixel));
  const int j = static_cast<int>(std::lround((z - this->W0) / this->Pixel));
  if (i < 0 || j < 0 || i >= this->Columns || j >= this->Rows)
  {
    return false;
  }
  return this->Foreground(i, j);
}

double KnifeImage::SampleDistance(double y, double z) const
{
  const double fx = (y - this->U0) / this->Pixel, fy = (z - this->W0) / this->Pixel;
  if (!(fx >= 0 && fy >= 0 && fx <= this->Columns - 1 && fy <= this->Rows - 1))
  {
    return 0.0;
  }
  const int i = std::min(static_cast<int>(fx), this->Columns - 2);
  const int j = std::min(static_cast<int>(fy), this->Rows - 2);
  const double a = fx - i, b = fy - j;
  const double* e = this->Edt.data();
  const double d = (1 - a) * (1 - b) * e[j * this->Columns + i] +
    a * (1 - b) * e[j * this->Columns + i + 1] + (1 - a) * b * e[(j + 1) * this->Columns + i] +
    a * b * e[(j + 1) * this->Columns + i + 1];
  return d * this->Pixel;
}

std::array<double, 4> KnifeImage::Extent() const
{
  return { this->U0, this->U(this->Columns - 1), this->W0, this->W(this->Rows - 1) };
}
}
