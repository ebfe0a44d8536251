// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgSilhouette.h"

#include "pvgLargeBuffer.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <cmath>

namespace pvg
{
void ScalarGrid::Bounds(double bounds[6]) const
{
  for (int a = 0; a < 3; ++a)
  {
    bounds[2 * a] = this->Origin[a];
    bounds[2 * a + 1] = this->Origin[a] + this->Spacing[a] * (this->Dims[a] - 1);
  }
}

namespace
{
std::vector<float> GaussianKernel(double sigmaVoxels)
{
  if (sigmaVoxels < 0.1)
  {
    return { 1.0f };
  }
  const int radius = std::max(1, static_cast<int>(std::ceil(3.0 * sigmaVoxels)));
  std::vector<float> kernel(2 * radius + 1);
  double sum = 0.0;
  for (int t = -radius; t <= radius; ++t)
  {
    const double w = std::exp(-0.5 * t * t / (sigmaVoxels * sigmaVoxels));
    kernel[t + radius] = static_cast<float>(w);
    sum += w;
  }
  for (float& w : kernel)
  {
    w = static_cast<float>(w / sum);
  }
  return kernel;
}

// One separable pass along `axis` of a dims-sized block, edges replicated. Along x a line is
// contiguous; along y and z the pass accumulates whole x rows (out row += w * in row), so every
// access is contiguous and the inner loop vectorises.
void BlurAxis(const std::vector<float>& in, std::vector<float>& out, const std::array<int, 3>& dims,
              int axis, const std::vector<float>& kernel)
{
  const int radius = static_cast<int>(kernel.size() / 2);
  const std::size_t nx = dims[0], ny = dims[1], nz = dims[2];
  if (axis == 0)
  {
    vtkSMPTools::For(0, static_cast<vtkIdType>(ny * nz), [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType line = begin; line < end; ++line)
      {
        const float* src = in.data() + nx * line;
        float* dst = out.data() + nx * line;
        // Replicated edges only near the ends; the interior reads without clamping (the same
        // sums in the same order).
        auto edge = [&](std::size_t x) {
          float sum = 0.0f;
          for (int k = -radius; k <= radius; ++k)
          {
            const long s = std::clamp(long(x) + k, 0L, long(nx) - 1);
            sum += kernel[k + radius] * src[s];
          }
          dst[x] = sum;
        };
        const std::size_t r = static_cast<std::size_t>(radius);
        const std::size_t x0 = std::min(r, nx), x1 = nx > r ? std::max(x0, nx - r) : x0;
        for (std::size_t x = 0; x < x0; ++x)
        {
          edge(x);
        }
        for (std::size_t x = x0; x < x1; ++x)
        {
          const float* p = src + x - r;
          float sum = 0.0f;
          for (int k = 0; k <= 2 * radius; ++k)
          {
            sum += kernel[k] * p[k];
          }
          dst[x] = sum;
        }
        for (std::size_t x = x1; x < nx; ++x)
        {
          edge(x);
        }
      }
    });
    return;
  }
  const std::size_t n = dims[axis];
  const std::size_t stride = axis == 1 ? nx : nx * ny; // between rows along the axis
  const std::size_t others = axis == 1 ? nz : ny;      // rows not along the axis
  const std::size_t otherStride = axis == 1 ? nx * ny : nx;
  vtkSMPTools::For(0, static_cast<vtkIdType>(others * n), [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType job = begin; job < end; ++job)
    {
      const std::size_t o = job / n, t = job % n;
      const std::size_t base = o * otherStride;
      float* dst = out.data() + base + t * stride;
      std::fill(dst, dst + nx, 0.0f);
      for (int k = -radius; k <= radius; ++k)
      {
        const std::size_t s = static_cast<std::size_t>(std::clamp(long(t) + k, 0L, long(n) - 1));
        const float* src = in.data() + base + s * stride;
        const float w = kernel[k + radius];
        for (std::size_t x = 0; x < nx; ++x)
        {
          dst[x] += w * src[x];
        }
      }
    }
  });
}
}

BlurredVolume::BlurredVolume(const ScalarGrid& grid, double sigma, const std::array<int, 6>& roi)
{
  int lo[3], hi[3], size[3];
  for (int a = 0; a < 3; ++a)
  {
    lo[a] = std::clamp(roi[2 * a], 0, grid.Dims[a] - 1);
    hi[a] = std::clamp(roi[2 * a + 1], 0, grid.Dims[a] - 1);
    if (hi[a] < lo[a])
    {
      std::swap(lo[a], hi[a]);
    }
    size[a] = hi[a] - lo[a] + 1;
  }
  // A wide blur loses nothing on a grid of half the resolution: when sigma spans at least
  // 1.5 voxels on every axis, blur a 2x2x2 box-averaged copy (eight times fewer voxels).
  bool coarse = true;
  for (int a = 0; a < 3; ++a)
  {
    coarse = coarse && sigma >= 1.5 * grid.Spacing[a] && size[a] >= 4;
  }
  const int f = coarse ? 2 : 1;
  for (int a = 0; a < 3; ++a)
  {
    this->Dims[a] = (size[a] + f - 1) / f;
    this->Spacing[a] = f * grid.Spacing[a];
    // Sample c stands for the mean of fine voxels lo + f c ... lo + f c + f - 1.
    this->Origin[a] = grid.Origin[a] + (lo[a] + 0.5 * (f - 1)) * grid.Spacing[a];
  }
  this->Offset = { 0, 0, 0 };
  const std::size_t nx = this->Dims[0], ny = this->Dims[1], nz = this->Dims[2];
  std::vector<float> a = LargeVector<float>(nx * ny * nz), b = LargeVector<float>(a.size());
  // Box averages row by row: the (up to) f x f fine rows a coarse row averages are summed
  // along x in f-wide groups, so the loop carries no per-voxel bounds tests.
  vtkSMPTools::For(0, static_cast<vtkIdType>(nz), [&](vtkIdType k0, vtkIdType k1) {
    std::vector<float> sum(nx);
    for (vtkIdType k = k0; k < k1; ++k)
    {
      for (std::size_t j = 0; j < ny; ++j)
      {
        std::fill(sum.begin(), sum.end(), 0.0f);
        int rows = 0;
        for (int dk = 0; dk < f; ++dk)
          for (int dj = 0; dj < f; ++dj)
          {
            const std::size_t y = lo[1] + f * j + dj, z = lo[2] + f * k + dk;
            if (y > std::size_t(hi[1]) || z > std::size_t(hi[2]))
            {
              continue;
            }
            ++rows;
            const float* row =
              grid.Values + std::size_t(grid.Dims[0]) * (y + std::size_t(grid.Dims[1]) * z) + lo[0];
            for (std::size_t i = 0; i < nx; ++i)
            {
              // The same summation order as one voxel after another within a row group.
              for (int di = 0; di < f && f * i + di < std::size_t(size[0]); ++di)
              {
                sum[i] += row[f * i + di];
              }
            }
          }
        float* out = a.data() + nx * (j + ny * k);
        for (std::size_t i = 0; i < nx; ++i)
        {
          const int columns = std::min<int>(f, size[0] - int(f * i));
          out[i] = sum[i] / float(rows * columns);
        }
      }
    }
  });
  for (int axis = 0; axis < 3; ++axis)
  {
    if (this->Dims[axis] > 1)
    {
      BlurAxis(a, b, this->Dims, axis, GaussianKernel(sigma / this->Spacing[axis]));
      std::swap(a, b);
    }
  }
  this->Blurred = std::move(a);
}

double BlurredVolume::Sample(double i, double j, double k) const
{
  const double c[3] = { i, j, k };
  int base[3];
  double frac[3];
  for (int a = 0; a < 3; ++a)
  {
    const double x = std::clamp(c[a], 0.0, double(this->Dims[a] - 1));
    base[a] = std::min(static_cast<int>(x), std::max(this->Dims[a] - 2, 0));
    frac[a] = this->Dims[a] > 1 ? x - base[a] : 0.0;
  }
  const std::size_t sx = 1, sy = this->Dims[0], sz = std::size_t(this->Dims[0]) * this->Dims[1];
  const std::size_t dx = this->Dims[0] > 1 ? sx : 0, dy = this->Dims[1] > 1 ? sy : 0,
                    dz = this->Dims[2] > 1 ? sz : 0;
  const float* p = this->Blurred.data() + base[0] * sx + base[1] * sy + base[2] * sz;
  const double c00 = p[0] * (1 - frac[0]) + p[dx] * frac[0];
  const double c10 = p[dy] * (1 - frac[0]) + p[dy + dx] * frac[0];
  const double c01 = p[dz] * (1 - frac[0]) + p[dz + dx] * frac[0];
  const double c11 = p[dz + dy] * (1 - frac[0]) + p[dz + dy + dx] * frac[0];
  const double c0 = c00 * (1 - frac[1]) + c10 * frac[1];
  const double c1 = c01 * (1 - frac[1]) + c11 * frac[1];
  return c0 * (1 - frac[2]) + c1 * frac[2];
}

double BlurredVolume::Value(const Vec3& world) const
{
  return this->Sample((world[0] - this->Origin[0]) / this->Spacing[0] - this->Offset[0],
                      (world[1] - this->Origin[1]) / this->Spacing[1] - this->Offset[1],
                      (world[2] - this->Origin[2]) / this->Spacing[2] - this->Offset[2]);
}

Vec3 BlurredVolume::Gradient(const Vec3& world) const
{
  double c[3];
  for (int a = 0; a < 3; ++a)
  {
    c[a] = (world[a] - this->Origin[a]) / this->Spacing[a] - this->Offset[a];
    if (c[a] < 0.0 || c[a] > this->Dims[a] - 1)
    {
      return { 0.0, 0.0, 0.0 };
    }
  }
  Vec3 g{ 0.0, 0.0, 0.0 };
  for (int a = 0; a < 3; ++a)
  {
    if (this->Dims[a] < 2)
    {
      continue;
    }
    double lo[3] = { c[0], c[1], c[2] }, hi[3] = { c[0], c[1], c[2] };
    lo[a] -= 1.0;
    hi[a] += 1.0;
    const double h =
      (std::min(hi[a], double(this->Dims[a] - 1)) - std::max(lo[a], 0.0)) * this->Spacing[a];
    g[a] = (this->Sample(hi[0], hi[1], hi[2]) - this->Sample(lo[0], lo[1], lo[2])) / h;
  }
  return g;
}

std::array<int, 6> LatticeRegionOfInterest(const SweepLattice& lattice, const ScalarGrid& grid,
                                           double margin)
{
  double lo[3] = { 1e300, 1e300, 1e300 }, hi[3] = { -1e300, -1e300, -1e300 };
  for (const Vec3& p : lattice.Points)
  {
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::min(lo[a], p[a]);
      hi[a] = std::max(hi[a], p[a]);
    }
  }
  std::array<int, 6> roi{};
  for (int a = 0; a < 3; ++a)
  {
    roi[2 * a] =
      std::clamp(static_cast<int>(std::floor((lo[a] - margin - grid.Origin[a]) / grid.Spacing[a])),
                 0, grid.Dims[a] - 1);
    roi[2 * a + 1] =
      std::clamp(static_cast<int>(std::ceil((hi[a] + margin - grid.Origin[a]) / grid.Spacing[a])),
                 0, grid.Dims[a] - 1);
  }
  return roi;
}

std::vector<float> SilhouetteCoefficients(const SweepLattice& lattice, const BlurredVolume& blurred,
                                          const SilhouetteOptions& options)
{
  const std::size_t count = lattice.Points.size();
  std::vector<float> magnitude(count), dot(count);
  vtkSMPTools::For(0, static_cast<vtkIdType>(count), [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType id = begin; id < end; ++id)
    {
      const Vec3 g = blurred.Gradient(lattice.Points[id]);
      magnitude[id] = static_cast<float>(Norm(g));
      dot[id] = static_cast<float>(std::abs(Dot(lattice.Normals[id], g)));
    }
  });
  const float largest = count ? *std::max_element(magnitude.begin(), magnitude.end()) : 0.0f;
  const float floor = static_cast<float>(options.GradientFloor) * largest;
  std::vector<float> s(count, 0.0f);
  for (std::size_t id = 0; id < count; ++id)
  {
    if (magnitude[id] > floor && magnitude[id] > 0.0f)
    {
      s[id] = dot[id] / magnitude[id];
      if (options.GradientWeighting > 0.0)
      {
        s[id] *= static_cast<float>(std::pow(magnitude[id] / largest, options.GradientWeighting));
      }
    }
  }
  return s;
}

double BlurRadiusForMargin(const SweepLattice& lattice, double marginPixels)
{
  // World units per pixel at the centre depth is one lattice step over its pixel length.
  return marginPixels * lattice.Step / lattice.PixelsPerStep;
}
}
