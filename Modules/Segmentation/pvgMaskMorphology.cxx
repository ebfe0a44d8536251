// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgMaskMorphology.h"
#include "pvgLargeBuffer.h"

#include "pvgError.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

namespace pvg
{
// The inclusive index box [lo, hi] of the mask's non-zero voxels (hi[0] < 0 when there is
// none), each slice in parallel; with `normalise`, non-zero entries are set to 1 on the way.
void MaskBox(std::vector<std::uint8_t>& mask, const std::array<int, 3>& dims, bool normalise,
             std::array<int, 3>& lo, std::array<int, 3>& hi)
{
  const std::size_t nx = dims[0], ny = dims[1];
  std::vector<std::array<int, 6>> slices(static_cast<std::size_t>(dims[2]));
  vtkSMPTools::For(0, dims[2], [&](vtkIdType k0, vtkIdType k1) {
    for (vtkIdType k = k0; k < k1; ++k)
    {
      std::array<int, 6>& b = slices[k];
      b = { dims[0], dims[1], int(k), -1, -1, int(k) };
      for (int j = 0; j < dims[1]; ++j)
      {
        std::uint8_t* row = mask.data() + nx * (j + ny * std::size_t(k));
        int first = -1, last = -1;
        for (int i = 0; i < dims[0]; ++i)
        {
          if (row[i])
          {
            first = first < 0 ? i : first;
            last = i;
            if (normalise)
            {
              row[i] = 1;
            }
          }
        }
        if (first >= 0)
        {
          b[0] = std::min(b[0], first);
          b[3] = std::max(b[3], last);
          b[1] = std::min(b[1], j);
          b[4] = std::max(b[4], j);
        }
      }
    }
  });
  lo = { dims[0], dims[1], dims[2] };
  hi = { -1, -1, -1 };
  for (const auto& b : slices)
  {
    if (b[3] < 0)
    {
      continue;
    }
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::min(lo[a], b[a]);
      hi[a] = std::max(hi[a], b[a + 3]);
    }
  }
}

std::size_t FillEnclosedHoles(std::vector<std::uint8_t>& mask, const std::array<int, 3>& dims)
{
  const std::size_t nx = dims[0], ny = dims[1], count = nx * ny * std::size_t(dims[2]);
  if (mask.size() != count)
  {
    throw Error("hole filling: the mask does not match the grid");
  }
  // Only the mask's bounding box grown by one voxel (within the grid) can hold an enclosed
  // hole: everything beyond is reached from the border anyway. The flood starts on that box's
  // faces. Labels: 0 background not yet reached, 1 foreground, 2 background reached.
  std::array<int, 3> lo, hi;
  MaskBox(mask, dims, true, lo, hi);
  if (hi[0] < 0)
  {
    return 0;
  }
  for (int a = 0; a < 3; ++a)
  {
    lo[a] = std::max(0, lo[a] - 1);
    hi[a] = std::min(dims[a] - 1, hi[a] + 1);
  }
  std::vector<std::uint32_t> queue;
  auto visit = [&](std::size_t v) {
    if (mask[v] == 0)
    {
      mask[v] = 2;
      queue.push_back(static_cast<std::uint32_t>(v));
    }
  };
  for (int k = lo[2]; k <= hi[2]; ++k)
  {
    for (int j = lo[1]; j <= hi[1]; ++j)
    {
      const std::size_t row = nx * (j + ny * k);
      if (k == lo[2] || k == hi[2] || j == lo[1] || j == hi[1])
      {
        for (int i = lo[0]; i <= hi[0]; ++i)
        {
          visit(row + i);
        }
      }
      else
      {
        visit(row + lo[0]);
        visit(row + hi[0]);
      }
    }
  }
  const std::size_t sy = nx, sz = nx * ny;
  while (!queue.empty())
  {
    const std::size_t v = queue.back();
    queue.pop_back();
    const int i = int(v % nx), j = int((v / nx) % ny), k = int(v / sz);
    if (i > lo[0])
      visit(v - 1);
    if (i < hi[0])
      visit(v + 1);
    if (j > lo[1])
      visit(v - sy);
    if (j < hi[1])
      visit(v + sy);
    if (k > lo[2])
      visit(v - sz);
    if (k < hi[2])
      visit(v + sz);
  }
  std::size_t filled = 0;
  for (int k = lo[2]; k <= hi[2]; ++k)
  {
    for (int j = lo[1]; j <= hi[1]; ++j)
    {
      std::uint8_t* row = mask.data() + nx * (j + ny * k);
      for (int i = lo[0]; i <= hi[0]; ++i)
      {
        filled += row[i] == 0;
        row[i] = row[i] != 2;
      }
    }
  }
  return filled;
}

namespace
{
// One 1D pass of Felzenszwalb and Huttenlocher's transform in place along a strided line:
// d(p) = min_q (h (p - q))^2 + f(q), the lower envelope of parabolas rooted at the finite f(q).
// `v`, `z` and `line` are scratch space of the line's length (+1 for z).
void DistancePass(float* data, std::size_t n, std::size_t stride, double h, std::vector<int>& v,
                  std::vector<double>& z, std::vector<double>& line)
{
  const double infinity = std::numeric_limits<double>::infinity();
  for (std::size_t p = 0; p < n; ++p)
  {
    line[p] = data[p * stride];
  }
  const double h2 = h * h;
  int k = -1;
  for (int q = 0; q < static_cast<int>(n); ++q)
  {
    if (!std::isfinite(line[q]))
    {
      continue;
    }
    double s = -infinity;
    while (k >= 0)
    {
      const int r = v[k];
      // Where the parabolas of r and q cross, in index units.
      s = ((line[q] + h2 * q * q) - (line[r] + h2 * double(r) * r)) / (2.0 * h2 * (q - r));
      if (s > z[k])
      {
        break;
      }
      --k;
    }
    ++k;
    v[k] = q;
    z[k] = k == 0 ? -infinity : s;
    z[k + 1] = infinity;
  }
  if (k < 0)
  {
    return; // no finite value on this line: it stays infinite
  }
  int j = 0;
  for (int p = 0; p < static_cast<int>(n); ++p)
  {
    while (z[j + 1] < p)
    {
      ++j;
    }
    const double d = h * (p - v[j]);
    data[p * stride] = static_cast<float>(d * d + line[v[j]]);
  }
}

// Runs one pass along `axis` over every line of the grid, the lines in parallel.
void PassAlong(std::vector<float>& data, const std::array<int, 3>& dims, int axis, double h)
{
  const std::size_t nx = dims[0], ny = dims[1], nz = dims[2];
  const std::size_t strides[3] = { 1, nx, nx * ny };
  const int a1 = axis == 0 ? 1 : 0, a2 = axis == 2 ? 1 : 2;
  const std::size_t n = dims[axis], lines1 = dims[a1], lines = lines1 * std::size_t(dims[a2]);
  (void)nz;
  vtkSMPTools::For(0, static_cast<vtkIdType>(lines), 64, [&](vtkIdType begin, vtkIdType end) {
    std::vector<int> v(n);
    std::vector<double> z(n + 1), line(n);
    for (vtkIdType l = begin; l < end; ++l)
    {
      const std::size_t c1 = std::size_t(l) % lines1, c2 = std::size_t(l) / lines1;
      float* start = data.data() + c1 * strides[a1] + c2 * strides[a2];
      DistancePass(start, n, strides[axis], h, v, z, line);
    }
  });
}
}

std::vector<float> SquaredDistanceToMask(const std::vector<std::uint8_t>& mask,
                                         const std::array<int, 3>& dims,
                                         const std::array<double, 3>& spacing)
{
  const std::size_t count = std::size_t(dims[0]) * dims[1] * dims[2];
  if (mask.size() != count)
  {
    throw Error("distance transform: the mask does not match the grid");
  }
  std::vector<float> distance = LargeVector<float>(count);
  const float infinity = std::numeric_limits<float>::infinity();
  vtkSMPTools::For(0, static_cast<vtkIdType>(count), [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType v = begin; v < end; ++v)
    {
      distance[v] = mask[v] ? 0.0f : infinity;
    }
  });
  for (int axis = 0; axis < 3; ++axis)
  {
    PassAlong(distance, dims, axis, spacing[axis]);
  }
  return distance;
}

std::vector<std::uint8_t> DilateByBall(const std::vector<std::uint8_t>& mask,
                                       const std::array<int, 3>& dims,
                                       const std::array<double, 3>& spacing, double radius,
                                       DilationWorkspace* workspace)
{
  const std::size_t nx = dims[0], ny = dims[1], nz = dims[2], count = nx * ny * nz;
  if (mask.size() != count)
  {
    throw Error("dilation: the mask does not match the grid");
  }
  // The squared distance transform of Felzenszwalb and Huttenlocher is separable: after the
  // pass along x, the pass along y is d(p) = min_t (h t)^2 + f(p + t), and so on for z. Only
  // whether d <= r^2 matters here, so t is limited to |h t| <= r: each pass is a min-plus
  // filter of 2 floor(r / h) + 1 taps, run on whole rows at once (contiguous, vectorised), with
  // the same double arithmetic as the exact transform (the same values wherever d <= r^2).
  const double r2 = radius * radius;
  const double infinity = std::numeric_limits<double>::infinity();
  int window[3];
  for (int a = 0; a < 3; ++a)
  {
    window[a] = std::max(0, static_cast<int>(std::floor(radius / spacing[a])));
  }
  // Every entry of a and b is written before it is read (the x pass fills a, the y pass b,
  // the z pass a again), so borrowed storage needs no clearing, only the size.
  DilationWorkspace local;
  DilationWorkspace& work = workspace ? *workspace : local;
  for (std::vector<double>* buffer : { &work.A, &work.B })
  {
    if (buffer->capacity() < count)
    {
      AssignLarge(*buffer, count);
    }
    buffer->resize(count);
  }
  std::vector<double>& a = work.A;
  std::vector<double>& b = work.B;
  // Along x: the distance to the nearest mask voxel in the row, from two sweeps.
  vtkSMPTools::For(0, static_cast<vtkIdType>(ny * nz), [&](vtkIdType begin, vtkIdType end) {
    std::vector<long> left(nx);
    for (vtkIdType line = begin; line < end; ++line)
    {
      const std::uint8_t* in = mask.data() + nx * line;
      double* out = a.data() + nx * line;
      long last = -1;
      for (std::size_t x = 0; x < nx; ++x)
      {
        last = in[x] ? long(x) : last;
        left[x] = last;
      }
      long next = -1;
      for (std::size_t x = nx; x-- > 0;)
      {
        next = in[x] ? long(x) : next;
        long t = -1;
        if (left[x] >= 0)
        {
          t = long(x) - left[x];
        }
        if (next >= 0 && (t < 0 || next - long(x) < t))
        {
          t = next - long(x);
        }
        const double d = spacing[0] * double(t);
        out[x] = t >= 0 && t <= window[0] ? d * d : infinity;
      }
    }
  });
  // Along y (a to b) and z (b to a): out row = min over t of (h t)^2 + in row (p + t).
  auto pass = [&](const std::vector<double>& in, std::vector<double>& out, int axis) {
    const std::size_t n = dims[axis], stride = axis == 1 ? nx : nx * ny;
    const std::size_t others = axis == 1 ? nz : ny, otherStride = axis == 1 ? nx * ny : nx;
    const int w = window[axis];
    std::vector<double> weight(2 * w + 1);
    for (int t = -w; t <= w; ++t)
    {
      const double d = spacing[axis] * double(t);
      weight[t + w] = d * d;
    }
    vtkSMPTools::For(0, static_cast<vtkIdType>(others * n), [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType job = begin; job < end; ++job)
      {
        const std::size_t o = job / n, p = job % n, base = o * otherStride;
        double* dst = out.data() + base + p * stride;
        std::fill(dst, dst + nx, infinity);
        const long lo = std::max(0L, long(p) - w), hi = std::min(long(n) - 1, long(p) + w);
        for (long q = lo; q <= hi; ++q)
        {
          const double add = weight[q - long(p) + w];
          const double* src = in.data() + base + q * stride;
          for (std::size_t x = 0; x < nx; ++x)
          {
            dst[x] = std::min(dst[x], add + src[x]);
          }
        }
      }
    });
  };
  pass(a, b, 1);
  pass(b, a, 2);
  std::vector<std::uint8_t> out = LargeVector<std::uint8_t>(count);
  vtkSMPTools::For(0, static_cast<vtkIdType>(count), [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType v = begin; v < end; ++v)
    {
      // The exact transform stores distances as float: compare as it would.
      out[v] = static_cast<float>(a[v]) <= static_cast<float>(r2);
    }
  });
  return out;
}

std::size_t CloseByBall(std::vector<std::uint8_t>& mask, const std::array<int, 3>& dims,
                        const std::array<double, 3>& spacing, double radius,
                        DilationWorkspace* workspace)
{
  const std::size_t count = std::size_t(dims[0]) * dims[1] * dims[2];
  if (mask.size() != count)
  {
    throw Error("closing: the mask does not match the grid");
  }
  if (!(radius >= *std::min_element(spacing.begin(), spacing.end())))
  {
    return 0;
  }
  // Work on the mask's bounding box grown by twice the radius: the dilation reaches one radius
  // beyond the box, and the erosion needs the outside of the dilation one radius further out.
  // Beyond the grid is background, so the work box may stick out of it.
  std::array<int, 3> lo, hi;
  MaskBox(mask, dims, false, lo, hi);
  if (hi[0] < 0)
  {
    return 0;
  }
  std::array<int, 3> start, size;
  for (int a = 0; a < 3; ++a)
  {
    const int pad = 2 * static_cast<int>(std::ceil(radius / spacing[a])) + 1;
    start[a] = lo[a] - pad;
    size[a] = hi[a] - lo[a] + 1 + 2 * pad;
  }
  const std::size_t workCount = std::size_t(size[0]) * size[1] * size[2];
  std::vector<std::uint8_t> work = LargeVector<std::uint8_t>(workCount, 0);
  vtkSMPTools::For(0, size[2], [&](vtkIdType k0, vtkIdType k1) {
    for (vtkIdType k = k0; k < k1; ++k)
    {
      const int z = start[2] + int(k);
      for (int j = 0; j < size[1] && z >= 0 && z < dims[2]; ++j)
      {
        const int y = start[1] + j;
        if (y < 0 || y >= dims[1])
        {
          continue;
        }
        const int x0 = std::max(0, start[0]), x1 = std::min(dims[0], start[0] + size[0]);
        const std::uint8_t* src =
          mask.data() + std::size_t(dims[0]) * (y + std::size_t(dims[1]) * z);
        std::copy(src + x0, src + x1,
                  work.data() + std::size_t(size[0]) * (j + std::size_t(size[1]) * k) +
                    (x0 - start[0]));
      }
    }
  });

  // Dilation: within the radius of the mask; then the erosion of the dilation: voxels farther
  // than the radius from everything outside it.
  DilationWorkspace local;
  DilationWorkspace* scratch = workspace ? workspace : &local;
  std::vector<std::uint8_t> outside = DilateByBall(work, size, spacing, radius, scratch);
  std::vector<std::uint8_t>().swap(work);
  vtkSMPTools::For(0, static_cast<vtkIdType>(workCount), [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType v = begin; v < end; ++v)
    {
      outside[v] = !outside[v];
    }
  });
  const std::vector<std::uint8_t> nearOutsideAll =
    DilateByBall(outside, size, spacing, radius, scratch);
  std::vector<std::uint8_t>().swap(outside);
  // Copy back what the closing added, each slice in parallel.
  std::vector<std::size_t> addedPerSlice(static_cast<std::size_t>(size[2]), 0);
  vtkSMPTools::For(0, size[2], [&](vtkIdType k0, vtkIdType k1) {
    for (vtkIdType k = k0; k < k1; ++k)
    {
      std::size_t& added = addedPerSlice[k];
      const int z = start[2] + int(k);
      for (int j = 0; j < size[1] && z >= 0 && z < dims[2]; ++j)
      {
        const int y = start[1] + j;
        if (y < 0 || y >= dims[1])
        {
          continue;
        }
        const int x0 = std::max(0, start[0]), x1 = std::min(dims[0], start[0] + size[0]);
        std::uint8_t* row = mask.data() + std::size_t(dims[0]) * (y + std::size_t(dims[1]) * z);
        const std::uint8_t* nearOutside =
          nearOutsideAll.data() + std::size_t(size[0]) * (j + std::size_t(size[1]) * k) - start[0];
        for (int x = x0; x < x1; ++x)
        {
          if (!row[x] && !nearOutside[x])
          {
            row[x] = 1;
            ++added;
          }
        }
      }
    }
  });
  std::size_t added = 0;
  for (const std::size_t n : addedPerSlice)
  {
    added += n;
  }
  return added;
}
}
