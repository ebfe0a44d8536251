// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The boundary peel (issue 14, the catcher's precision): Otsu's threshold of the band within
// the error margin of the region's outside, the dark voxels reached from the outside removed.
#include "pvgLargeBuffer.h"
#include "pvgMaskMorphology.h"

#include "pvgError.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <cmath>

namespace pvg
{
namespace
{
std::size_t PeelOnGrid(std::vector<std::uint8_t>& mask, const std::vector<std::uint8_t>& levels,
                       const std::array<int, 3>& dims, const std::array<double, 3>& spacing,
                       double radius, int* threshold, DilationWorkspace* workspace);

// Copies a box of `size` voxels from one grid (at fromStart) to another (at toStart).
template<typename T>
void CopyBox(const T* from, const std::array<int, 3>& fromDims, const std::array<int, 3>& fromStart,
             T* to, const std::array<int, 3>& toDims, const std::array<int, 3>& toStart,
             const std::array<int, 3>& size)
{
  vtkSMPTools::For(0, size[2], [&](vtkIdType k0, vtkIdType k1) {
    for (vtkIdType k = k0; k < k1; ++k)
    {
      for (int j = 0; j < size[1]; ++j)
      {
        const T* src = from + fromStart[0] +
          std::size_t(fromDims[0]) *
            (fromStart[1] + j + std::size_t(fromDims[1]) * (fromStart[2] + k));
        T* dst = to + toStart[0] +
          std::size_t(toDims[0]) * (toStart[1] + j + std::size_t(toDims[1]) * (toStart[2] + k));
        std::copy(src, src + size[0], dst);
      }
    }
  });
}
}

std::size_t PeelDarkBoundary(std::vector<std::uint8_t>& mask,
                             const std::vector<std::uint8_t>& levels,
                             const std::array<int, 3>& dims, const std::array<double, 3>& spacing,
                             double radius, int* threshold, DilationWorkspace* workspace)
{
  const std::size_t count = std::size_t(dims[0]) * dims[1] * dims[2];
  if (mask.size() != count || levels.size() != count)
  {
    throw Error("boundary peel: the mask or the levels do not match the grid");
  }
  // Only the mask's box grown by the band's reach (and a voxel) matters: every outside voxel
  // within the radius of the region lies in it, and the flood runs through region voxels. On
  // that box (clipped to the grid, whose border stays a border) the peel removes the same
  // voxels as on the whole grid.
  std::array<int, 3> lo, hi;
  MaskBox(mask, dims, false, lo, hi);
  std::array<int, 3> start{ 0, 0, 0 }, size = dims;
  for (int a = 0; a < 3 && hi[0] >= 0; ++a)
  {
    const int pad = static_cast<int>(std::ceil(std::max(0.0, radius) / spacing[a])) + 1;
    start[a] = std::max(0, lo[a] - pad);
    size[a] = std::min(dims[a] - 1, hi[a] + pad) - start[a] + 1;
  }
  if (size == dims)
  {
    return PeelOnGrid(mask, levels, dims, spacing, radius, threshold, workspace);
  }
  const std::size_t boxCount = std::size_t(size[0]) * size[1] * size[2];
  const std::array<int, 3> origin{ 0, 0, 0 };
  std::vector<std::uint8_t> boxMask = LargeVector<std::uint8_t>(boxCount);
  std::vector<std::uint8_t> boxLevels = LargeVector<std::uint8_t>(boxCount);
  CopyBox(mask.data(), dims, start, boxMask.data(), size, origin, size);
  CopyBox(levels.data(), dims, start, boxLevels.data(), size, origin, size);
  const std::size_t removed =
    PeelOnGrid(boxMask, boxLevels, size, spacing, radius, threshold, workspace);
  CopyBox(boxMask.data(), size, origin, mask.data(), dims, start, size);
  return removed;
}

namespace
{
std::size_t PeelOnGrid(std::vector<std::uint8_t>& mask, const std::vector<std::uint8_t>& levels,
                       const std::array<int, 3>& dims, const std::array<double, 3>& spacing,
                       double radius, int* threshold, DilationWorkspace* workspace)
{
  const std::size_t nx = dims[0], ny = dims[1], nz = dims[2], count = nx * ny * nz;
  // The band: region voxels within the radius of its outside.
  std::vector<std::uint8_t> band = LargeVector<std::uint8_t>(count);
  vtkSMPTools::For(0, static_cast<vtkIdType>(count), [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType v = begin; v < end; ++v)
    {
      band[v] = !mask[v];
    }
  });
  band = DilateByBall(band, dims, spacing, radius, workspace);
  // The band's histogram, per slice in parallel, then summed.
  std::vector<std::array<double, 256>> slices(nz);
  vtkSMPTools::For(0, static_cast<vtkIdType>(nz), [&](vtkIdType k0, vtkIdType k1) {
    for (vtkIdType k = k0; k < k1; ++k)
    {
      std::array<double, 256>& h = slices[k];
      h.fill(0.0);
      for (std::size_t v = std::size_t(k) * nx * ny; v < std::size_t(k + 1) * nx * ny; ++v)
      {
        band[v] = band[v] && mask[v];
        h[levels[v]] += band[v];
      }
    }
  });
  std::array<double, 256> histogram{};
  for (const auto& h : slices)
  {
    for (int l = 0; l < 256; ++l)
    {
      histogram[l] += h[l];
    }
  }
  // Otsu: the level t maximising w0 w1 (m0 - m1)^2, class 0 being the levels <= t.
  double total = 0.0, sum = 0.0;
  for (int l = 0; l < 256; ++l)
  {
    total += histogram[l];
    sum += l * histogram[l];
  }
  double w0 = 0.0, sum0 = 0.0, best = -1.0;
  int t = -1;
  for (int l = 0; l < 256; ++l)
  {
    w0 += histogram[l];
    sum0 += l * histogram[l];
    const double w1 = total - w0;
    if (w0 == 0.0 || w1 == 0.0)
    {
      continue;
    }
    const double m0 = sum0 / w0, m1 = (sum - sum0) / w1;
    const double between = w0 * w1 * (m0 - m1) * (m0 - m1);
    if (between > best)
    {
      best = between;
      t = l;
    }
  }
  if (threshold)
  {
    *threshold = t;
  }
  if (t < 0)
  {
    return 0; // an empty band or one grey level: no edge to follow
  }
  // Flood the dark band voxels from those touching the outside (or the grid's border), through
  // dark band voxels only; band now marks 2 for dark, 3 for removed.
  const std::size_t sy = nx, sz = nx * ny;
  vtkSMPTools::For(0, static_cast<vtkIdType>(count), [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType v = begin; v < end; ++v)
    {
      band[v] = band[v] && levels[v] <= t ? 2 : 0;
    }
  });
  // The flood's starts, per slice in parallel (only reading the mask and the dark marks).
  std::vector<std::vector<std::uint32_t>> starts(nz);
  vtkSMPTools::For(0, static_cast<vtkIdType>(nz), [&](vtkIdType k0, vtkIdType k1) {
    for (vtkIdType k = k0; k < k1; ++k)
    {
      for (std::size_t j = 0; j < ny; ++j)
      {
        for (std::size_t i = 0, v = nx * (j + ny * k); i < nx; ++i, ++v)
        {
          if (band[v] != 2)
          {
            continue;
          }
          const bool touches = i == 0 || j == 0 || k == 0 || i + 1 == nx || j + 1 == ny ||
            std::size_t(k) + 1 == nz || !mask[v - 1] || !mask[v + 1] || !mask[v - sy] ||
            !mask[v + sy] || !mask[v - sz] || !mask[v + sz];
          if (touches)
          {
            starts[k].push_back(static_cast<std::uint32_t>(v));
          }
        }
      }
    }
  });
  std::vector<std::uint32_t> queue;
  for (const auto& slice : starts)
  {
    for (const std::uint32_t v : slice)
    {
      band[v] = 3;
      queue.push_back(v);
    }
  }
  std::size_t removed = 0;
  while (!queue.empty())
  {
    const std::size_t v = queue.back();
    queue.pop_back();
    mask[v] = 0;
    ++removed;
    const std::size_t i = v % nx, j = (v / nx) % ny, k = v / sz;
    const std::size_t next[6] = { i > 0 ? v - 1 : v,  i + 1 < nx ? v + 1 : v,
                                  j > 0 ? v - sy : v, j + 1 < ny ? v + sy : v,
                                  k > 0 ? v - sz : v, k + 1 < nz ? v + sz : v };
    for (const std::size_t n : next)
    {
      if (band[n] == 2)
      {
        band[n] = 3;
        queue.push_back(static_cast<std::uint32_t>(n));
      }
    }
  }
  return removed;
}
}
}
