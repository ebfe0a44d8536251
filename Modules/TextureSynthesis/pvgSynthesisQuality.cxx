// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgSynthesisQuality.h"

#include "pvgError.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <string>

namespace pvg
{
namespace
{
constexpr int Side = 7;
constexpr int Exclusion = 3;

struct Patches
{
  int Dims = 0, Channels = 0, Columns = 0, Rows = 0; // patch positions: Columns x Rows
  std::vector<float> Values, Means;
};

Patches AllPatches(const SynthesisImage& image)
{
  Patches p;
  p.Channels = image.Channels;
  p.Dims = Side * Side * image.Channels;
  p.Columns = image.Width - Side + 1;
  p.Rows = image.Height - Side + 1;
  const std::size_t n = static_cast<std::size_t>(p.Columns) * p.Rows;
  p.Values.resize(n * p.Dims);
  p.Means.assign(n * p.Channels, 0.0f);
  vtkSMPTools::For(0, p.Rows, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y)
    {
      for (int x = 0; x < p.Columns; ++x)
      {
        const std::size_t i = static_cast<std::size_t>(y) * p.Columns + x;
        float* out = p.Values.data() + i * p.Dims;
        float* mean = p.Means.data() + i * p.Channels;
        for (int dy = 0; dy < Side; ++dy)
        {
          const float* row = image.Pixel(x, y + dy);
          for (int j = 0; j < Side * p.Channels; ++j)
          {
            out[dy * Side * p.Channels + j] = row[j];
            mean[j % p.Channels] += row[j];
          }
        }
        for (int c = 0; c < p.Channels; ++c)
        {
          mean[c] /= Side * Side;
        }
      }
    }
  });
  return p;
}

// Reference patches ordered by the sum of their channel means S: since
// |a - b|^2 >= n sum_c (mean_c(a) - mean_c(b))^2 >= (n / C) (S(a) - S(b))^2, a search that walks
// outwards from the query's S can stop on each side once that bound passes the best distance.
struct SortedPatches
{
  std::vector<int> Order;  // patch indices by S
  std::vector<float> Sums; // S in that order
};

SortedPatches SortBySum(const Patches& ref)
{
  SortedPatches sorted;
  const std::size_t n = static_cast<std::size_t>(ref.Columns) * ref.Rows;
  std::vector<std::pair<float, int>> keyed(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    float sum = 0.0f;
    for (int c = 0; c < ref.Channels; ++c)
    {
      sum += ref.Means[i * ref.Channels + c];
    }
    keyed[i] = { sum, static_cast<int>(i) };
  }
  std::sort(keyed.begin(), keyed.end());
  for (const auto& k : keyed)
  {
    sorted.Sums.push_back(k.first);
    sorted.Order.push_back(k.second);
  }
  return sorted;
}

// Squared distance from query patch q to the nearest reference patch, skipping those within
// `exclusion` of (qx, qy) when exclusion >= 0. Exact: only patches that cannot be nearer are
// skipped.
float Nearest(const float* q, const float* qMean, const Patches& ref, const SortedPatches& sorted,
              int qx, int qy, int exclusion)
{
  const int n = static_cast<int>(sorted.Order.size());
  const int rowDims = Side * ref.Channels;
  const float scale = static_cast<float>(Side * Side) / ref.Channels;
  float qSum = 0.0f;
  for (int c = 0; c < ref.Channels; ++c)
  {
    qSum += qMean[c];
  }
  float best = std::numeric_limits<float>::infinity();
  const auto visit = [&](int k) {
    const int i = sorted.Order[k];
    if (exclusion >= 0)
    {
      const int x = i % ref.Columns, y = i / ref.Columns;
      if (std::abs(x - qx) <= exclusion && std::abs(y - qy) <= exclusion)
      {
        return;
      }
    }
    const float* m = ref.Means.data() + static_cast<std::size_t>(i) * ref.Channels;
    float bound = 0.0f;
    for (int c = 0; c < ref.Channels; ++c)
    {
      const float t = m[c] - qMean[c];
      bound += t * t;
    }
    if (bound * (Side * Side) >= best)
    {
      return;
    }
    const float* r = ref.Values.data() + static_cast<std::size_t>(i) * ref.Dims;
    float d = 0.0f;
    for (int row = 0; row < Side && d < best; ++row)
    {
      for (int j = row * rowDims; j < (row + 1) * rowDims; ++j)
      {
        const float t = r[j] - q[j];
        d += t * t;
      }
    }
    best = std::min(best, d);
  };
  int up = static_cast<int>(std::lower_bound(sorted.Sums.begin(), sorted.Sums.end(), qSum) -
                            sorted.Sums.begin());
  int down = up - 1;
  while (up < n || down >= 0)
  {
    const float du = up < n ? sorted.Sums[up] - qSum : std::numeric_limits<float>::infinity();
    const float dd = down >= 0 ? qSum - sorted.Sums[down] : std::numeric_limits<float>::infinity();
    const float step = std::min(du, dd);
    if (scale * step * step >= best)
    {
      break; // every patch left on either side is at least this far
    }
    if (du <= dd)
    {
      visit(up++);
    }
    else
    {
      visit(down--);
    }
  }
  return best;
}

double MeanNearest(const Patches& queries, const Patches& ref, int stride, bool leaveOneOut,
                   const std::vector<unsigned char>* usable)
{
  std::vector<int> chosen;
  for (int y = 0; y < queries.Rows; y += stride)
  {
    for (int x = 0; x < queries.Columns; x += stride)
    {
      const int i = y * queries.Columns + x;
      if (!usable || (*usable)[i])
      {
        chosen.push_back(i);
      }
    }
  }
  if (chosen.empty())
  {
    throw InputError("no 7x7 patch of synthesized pixels to measure");
  }
  const SortedPatches sorted = SortBySum(ref);
  std::vector<double> distances(chosen.size());
  vtkSMPTools::For(0, static_cast<vtkIdType>(chosen.size()), [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType k = b; k < e; ++k)
    {
      const int i = chosen[k];
      distances[k] =
        Nearest(queries.Values.data() + static_cast<std::size_t>(i) * queries.Dims,
                queries.Means.data() + static_cast<std::size_t>(i) * queries.Channels, ref, sorted,
                i % queries.Columns, i / queries.Columns, leaveOneOut ? Exclusion : -1);
    }
  });
  double sum = 0.0;
  for (double d : distances)
  {
    sum += d;
  }
  return sum / static_cast<double>(chosen.size()) / queries.Dims;
}
}

double PatchCoherenceEnergy(const SynthesisImage& image, const SynthesisImage& reference,
                            int stride, const std::vector<int>* source)
{
  if (image.Width < Side || image.Height < Side || reference.Width < Side ||
      reference.Height < Side)
  {
    throw InputError("patch-coherence energy needs images of at least 7x7 pixels");
  }
  if (image.Channels != reference.Channels)
  {
    throw InputError("the image has " + std::to_string(image.Channels) +
                     " channels, the reference " + std::to_string(reference.Channels));
  }
  if (source && source->size() != image.PixelCount())
  {
    throw InputError("the source map must have the image's size");
  }
  const Patches queries = AllPatches(image);
  const Patches ref = AllPatches(reference);
  std::vector<unsigned char> usable;
  if (source)
  {
    usable.assign(static_cast<std::size_t>(queries.Columns) * queries.Rows, 1);
    for (int y = 0; y < image.Height; ++y)
    {
      for (int x = 0; x < image.Width; ++x)
      {
        if ((*source)[static_cast<std::size_t>(y) * image.Width + x] >= 0)
        {
          continue;
        }
        for (int py = std::max(0, y - Side + 1); py <= std::min(y, queries.Rows - 1); ++py)
        {
          for (int px = std::max(0, x - Side + 1); px <= std::min(x, queries.Columns - 1); ++px)
          {
            usable[static_cast<std::size_t>(py) * queries.Columns + px] = 0;
          }
        }
      }
    }
  }
  return MeanNearest(queries, ref, std::max(1, stride), false, source ? &usable : nullptr);
}

double LeaveOneOutEnergy(const SynthesisImage& reference, int stride)
{
  if (reference.Width < 2 * Side + 1 || reference.Height < 2 * Side + 1)
  {
    throw InputError("leave-one-out energy needs a reference of at least 15x15 pixels");
  }
  const Patches ref = AllPatches(reference);
  return MeanNearest(ref, ref, std::max(1, stride), true, nullptr);
}

VerbatimCopy LargestVerbatimCopy(const std::vector<int>& source, int width, int height,
                                 int referenceWidth)
{
  const std::size_t n = static_cast<std::size_t>(width) * height;
  if (source.size() != n || referenceWidth < 1)
  {
    throw InputError(
      "the source map must have width x height entries and a positive reference width");
  }
  const auto offset = [&](std::size_t i, int& ox, int& oy) {
    ox = source[i] % referenceWidth - static_cast<int>(i % width);
    oy = source[i] / referenceWidth - static_cast<int>(i / width);
  };
  std::vector<unsigned char> seen(n, 0);
  std::vector<std::size_t> stack;
  VerbatimCopy largest;
  for (std::size_t start = 0; start < n; ++start)
  {
    if (seen[start] || source[start] < 0)
    {
      continue;
    }
    int ox, oy;
    offset(start, ox, oy);
    VerbatimCopy copy;
    copy.OffsetX = ox;
    copy.OffsetY = oy;
    copy.X0 = width;
    copy.Y0 = height;
    seen[start] = 1;
    stack.assign(1, start);
    while (!stack.empty())
    {
      const std::size_t i = stack.back();
      stack.pop_back();
      ++copy.Pixels;
      const int x = static_cast<int>(i % width), y = static_cast<int>(i / width);
      copy.X0 = std::min(copy.X0, x);
      copy.Y0 = std::min(copy.Y0, y);
      copy.X1 = std::max(copy.X1, x);
      copy.Y1 = std::max(copy.Y1, y);
      const int nx[4] = { x - 1, x + 1, x, x };
      const int ny[4] = { y, y, y - 1, y + 1 };
      for (int k = 0; k < 4; ++k)
      {
        if (nx[k] < 0 || ny[k] < 0 || nx[k] >= width || ny[k] >= height)
        {
          continue;
        }
        const std::size_t j = static_cast<std::size_t>(ny[k]) * width + nx[k];
        if (seen[j] || source[j] < 0)
        {
          continue;
        }
        int jx, jy;
        offset(j, jx, jy);
        if (jx == ox && jy == oy)
        {
          seen[j] = 1;
          stack.push_back(j);
        }
      }
    }
    if (copy.Pixels > largest.Pixels)
    {
      largest = copy;
    }
  }
  return largest;
}
}
