// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgTextureExemplar.h"

#include "pvgError.h"
#include "pvgFeatureTree.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace pvg
{
namespace
{
constexpr int FeatureRadius = 2; // 5x5 neighbourhoods for the k-coherence sets
constexpr int Exclusion = 2;     // similar pixels lie more than 2 px away (Tong et al.)
constexpr int ProjectedDimensions = 8;

// The 5x5 neighbourhood of every pixel, clamped at the edges, channels interleaved.
std::vector<float> NeighbourhoodVectors(const SynthesisImage& image, int& dims)
{
  const int side = 2 * FeatureRadius + 1;
  dims = side * side * image.Channels;
  std::vector<float> vectors(image.PixelCount() * dims);
  vtkSMPTools::For(0, image.Height, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y)
    {
      for (int x = 0; x < image.Width; ++x)
      {
        float* out = vectors.data() + (static_cast<std::size_t>(y) * image.Width + x) * dims;
        for (int dy = -FeatureRadius; dy <= FeatureRadius; ++dy)
        {
          for (int dx = -FeatureRadius; dx <= FeatureRadius; ++dx)
          {
            const float* p = image.Clamped(x + dx, y + dy);
            out = std::copy(p, p + image.Channels, out);
          }
        }
      }
    }
  });
  return vectors;
}

// The leading principal directions of the vectors (power iteration with deflation on the
// covariance of a regular subsample); deterministic: fixed start vectors, fixed iterations.
std::vector<float> PrincipalProjection(const std::vector<float>& vectors, int dims,
                                       std::size_t count, int components, std::vector<float>& mean)
{
  const std::size_t stride = std::max<std::size_t>(1, count / 4096);
  mean.assign(dims, 0.0f);
  std::vector<double> m(dims, 0.0), cov(static_cast<std::size_t>(dims) * dims, 0.0);
  std::size_t samples = 0;
  for (std::size_t i = 0; i < count; i += stride, ++samples)
  {
    const float* v = vectors.data() + i * dims;
    for (int a = 0; a < dims; ++a)
    {
      m[a] += v[a];
    }
  }
  for (int a = 0; a < dims; ++a)
  {
    m[a] /= static_cast<double>(samples);
    mean[a] = static_cast<float>(m[a]);
  }
  for (std::size_t i = 0; i < count; i += stride)
  {
    const float* v = vectors.data() + i * dims;
    for (int a = 0; a < dims; ++a)
    {
      const double da = v[a] - m[a];
      for (int b = a; b < dims; ++b)
      {
        cov[static_cast<std::size_t>(a) * dims + b] += da * (v[b] - m[b]);
      }
    }
  }
  for (int a = 0; a < dims; ++a)
  {
    for (int b = 0; b < a; ++b)
    {
      cov[static_cast<std::size_t>(a) * dims + b] = cov[static_cast<std::size_t>(b) * dims + a];
    }
  }
  std::vector<float> basis(static_cast<std::size_t>(components) * dims, 0.0f);
  std::vector<double> v(dims), w(dims);
  for (int c = 0; c < components; ++c)
  {
    for (int a = 0; a < dims; ++a)
    {
      v[a] = 1.0 + 0.01 * ((a * 7 + c * 13) % 17);
    }
    for (int iteration = 0; iteration < 60; ++iteration)
    {
      for (int a = 0; a < dims; ++a)
      {
        double s = 0.0;
        for (int b = 0; b < dims; ++b)
        {
          s += cov[static_cast<std::size_t>(a) * dims + b] * v[b];
        }
        w[a] = s;
      }
      // Deflate: remove the components already found.
      for (int e = 0; e < c; ++e)
      {
        double dot = 0.0;
        for (int a = 0; a < dims; ++a)
        {
          dot += w[a] * basis[static_cast<std::size_t>(e) * dims + a];
        }
        for (int a = 0; a < dims; ++a)
        {
          w[a] -= dot * basis[static_cast<std::size_t>(e) * dims + a];
        }
      }
      double norm = 0.0;
      for (double x : w)
      {
        norm += x * x;
      }
      norm = std::sqrt(norm);
      if (norm < 1e-12)
      {
        break; // no variance left: the remaining directions stay zero
      }
      for (int a = 0; a < dims; ++a)
      {
        v[a] = w[a] / norm;
      }
    }
    for (int a = 0; a < dims; ++a)
    {
      basis[static_cast<std::size_t>(c) * dims + a] = static_cast<float>(v[a]);
    }
  }
  return basis;
}

void SimilarSets(ExemplarLevel& level, int k)
{
  const SynthesisImage& image = level.Colour;
  int dims = 0;
  const std::vector<float> vectors = NeighbourhoodVectors(image, dims);
  const std::size_t n = image.PixelCount();
  const int components = std::min(ProjectedDimensions, dims);
  std::vector<float> mean;
  const std::vector<float> basis = PrincipalProjection(vectors, dims, n, components, mean);
  std::vector<float> projected(n * components);
  vtkSMPTools::For(0, static_cast<vtkIdType>(n), [&](vtkIdType i0, vtkIdType i1) {
    for (vtkIdType i = i0; i < i1; ++i)
    {
      const float* v = vectors.data() + i * dims;
      for (int c = 0; c < components; ++c)
      {
        const float* b = basis.data() + static_cast<std::size_t>(c) * dims;
        float s = 0.0f;
        for (int a = 0; a < dims; ++a)
        {
          s += (v[a] - mean[a]) * b[a];
        }
        projected[i * components + c] = s;
      }
    }
  });
  const FeatureTree tree(projected, components, image.Width, image.Height);
  level.K = k;
  level.Similar.assign(n * k, -1);
  vtkSMPTools::For(0, static_cast<vtkIdType>(n), [&](vtkIdType i0, vtkIdType i1) {
    std::vector<std::pair<float, int>> ranked;
    for (vtkIdType i = i0; i < i1; ++i)
    {
      const std::vector<int> near = tree.Nearest(static_cast<int>(i), 2 * k, Exclusion);
      ranked.clear();
      const float* q = vectors.data() + i * dims;
      for (int p : near)
      {
        const float* v = vectors.data() + static_cast<std::size_t>(p) * dims;
        float d = 0.0f;
        for (int a = 0; a < dims; ++a)
        {
          const float t = v[a] - q[a];
          d += t * t;
        }
        ranked.emplace_back(d, p);
      }
      std::sort(ranked.begin(), ranked.end());
      for (int j = 0; j < k && j < static_cast<int>(ranked.size()); ++j)
      {
        level.Similar[i * k + j] = ranked[j].second;
      }
    }
  });
}

void ControlLevel(ExemplarLevel& level, const SynthesisImage& control, int depthLevels,
                  const std::vector<unsigned char>* admissible)
{
  const int w = control.Width;
  const int h = control.Height;
  level.Control = control.Values;
  level.GradientX.assign(control.PixelCount(), 1.0f);
  level.GradientY.assign(control.PixelCount(), 0.0f);
  level.Depth.resize(control.PixelCount());
  level.Buckets.assign(depthLevels, {});
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      const std::size_t i = static_cast<std::size_t>(y) * w + x;
      const float gx = 0.5f * (control.Clamped(x + 1, y)[0] - control.Clamped(x - 1, y)[0]);
      const float gy = 0.5f * (control.Clamped(x, y + 1)[0] - control.Clamped(x, y - 1)[0]);
      const float norm = std::sqrt(gx * gx + gy * gy);
      if (norm > 1e-9f)
      {
        level.GradientX[i] = gx / norm;
        level.GradientY[i] = gy / norm;
      }
      if (admissible && !(*admissible)[i])
      {
        level.Depth[i] = -1; // never a source
        continue;
      }
      level.Depth[i] = DepthLevelOf(control.Values[i], depthLevels);
      level.Buckets[level.Depth[i]].push_back(static_cast<int>(i));
    }
  }
}
}

int DepthLevelOf(float value, int levels)
{
  const float v = std::clamp(value, 0.0f, 1.0f);
  return std::min(levels - 1, static_cast<int>(std::floor(v * levels)));
}

TextureExemplar::TextureExemplar(const SynthesisImage& reference, const ExemplarOptions& options,
                                 const SynthesisImage* control,
                                 const std::vector<unsigned char>* admissible)
  : Settings(options)
{
  if (options.Levels < 1 || options.Levels > 6)
  {
    throw InputError("synthesis needs 1 to 6 pyramid levels, not " +
                     std::to_string(options.Levels));
  }
  if (options.CoherenceK < 1 || options.CoherenceK > 32)
  {
    throw InputError("the k of k-coherence must lie in 1..32, not " +
                     std::to_string(options.CoherenceK));
  }
  if (options.DepthLevels < 2 || options.DepthLevels > 1024)
  {
    throw InputError("depth levels must lie in 2..1024, not " +
                     std::to_string(options.DepthLevels));
  }
  if (reference.Empty() || reference.Values.size() != reference.PixelCount() * reference.Channels)
  {
    throw InputError("the reference image is empty");
  }
  if (reference.Channels > 4)
  {
    throw InputError("the reference image has " + std::to_string(reference.Channels) +
                     " channels (1 to 4 supported)");
  }
  const int minimum = 3 << (options.Levels - 1);
  if (reference.Width < minimum || reference.Height < minimum)
  {
    throw InputError("the reference image is " + std::to_string(reference.Width) + "x" +
                     std::to_string(reference.Height) + " pixels; " +
                     std::to_string(options.Levels) + " pyramid levels need at least " +
                     std::to_string(minimum) + "x" + std::to_string(minimum));
  }
  for (float v : reference.Values)
  {
    if (!std::isfinite(v))
    {
      throw InputError("the reference image has non-finite values");
    }
  }
  std::vector<SynthesisImage> controls;
  if (control)
  {
    if (control->Width != reference.Width || control->Height != reference.Height ||
        control->Channels != 1)
    {
      throw InputError("the reference control map must be one channel of the reference's size (" +
                       std::to_string(reference.Width) + "x" + std::to_string(reference.Height) +
                       ")");
    }
    for (float v : control->Values)
    {
      if (!std::isfinite(v))
      {
        throw InputError("the reference control map has non-finite values");
      }
    }
    controls = GaussianPyramid(*control, options.Levels);
  }
  std::vector<std::vector<unsigned char>> masks;
  if (admissible)
  {
    if (!control)
    {
      throw InputError("admissible reference pixels are for layered synthesis (a control map)");
    }
    if (admissible->size() != reference.PixelCount())
    {
      throw InputError("the admissible pixels must cover the reference (" +
                       std::to_string(reference.Width) + "x" + std::to_string(reference.Height) +
                       ")");
    }
    masks.push_back(*admissible);
    int w = reference.Width, h = reference.Height;
    for (int l = 1; l < options.Levels; ++l)
    {
      masks.push_back(DownsampleMask(masks.back(), w, h));
      w = (w + 1) / 2;
      h = (h + 1) / 2;
    }
    if (std::count(masks.back().begin(), masks.back().end(), 0) ==
        static_cast<std::ptrdiff_t>(masks.back().size()))
    {
      throw InputError("no reference pixel is admissible");
    }
  }
  const std::vector<SynthesisImage> colours = GaussianPyramid(reference, options.Levels);
  this->Pyramid.resize(options.Levels);
  for (int l = 0; l < options.Levels; ++l)
  {
    ExemplarLevel& level = this->Pyramid[l];
    level.Colour = colours[l];
    SimilarSets(level, options.CoherenceK);
    if (control)
    {
      ControlLevel(level, controls[l], options.DepthLevels, masks.empty() ? nullptr : &masks[l]);
    }
  }
}
}
