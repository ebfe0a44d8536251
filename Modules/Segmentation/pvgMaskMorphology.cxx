#include "pvgMaskMorphology.h"

#include "pvgError.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pvg
{
std::size_t FillEnclosedHoles(std::vector<std::uint8_t>& mask, const std::array<int, 3>& dims)
{
  const std::size_t nx = dims[0], ny = dims[1], nz = dims[2], count = nx * ny * nz;
  if (mask.size() != count)
  {
    throw Error("hole filling: the mask does not match the grid");
  }
  // 0: background not yet reached, 1: foreground, 2: background reached from the border.
  std::vector<std::uint32_t> queue;
  auto visit = [&](std::size_t v) {
    if (mask[v] == 0)
    {
      mask[v] = 2;
      queue.push_back(static_cast<std::uint32_t>(v));
    }
  };
  for (std::size_t v = 0; v < count; ++v)
  {
    mask[v] = mask[v] != 0;
  }
  for (std::size_t k = 0; k < nz; ++k)
  {
    for (std::size_t j = 0; j < ny; ++j)
    {
      const std::size_t row = nx * (j + ny * k);
      if (k == 0 || k + 1 == nz || j == 0 || j + 1 == ny)
      {
        for (std::size_t i = 0; i < nx; ++i)
        {
          visit(row + i);
        }
      }
      else
      {
        visit(row);
        visit(row + nx - 1);
      }
    }
  }
  const std::size_t sx = 1, sy = nx, sz = nx * ny;
  while (!queue.empty())
  {
    const std::size_t v = queue.back();
    queue.pop_back();
    const std::size_t i = v % nx, j = (v / nx) % ny, k = v / sz;
    if (i > 0)
      visit(v - sx);
    if (i + 1 < nx)
      visit(v + sx);
    if (j > 0)
      visit(v - sy);
    if (j + 1 < ny)
      visit(v + sy);
    if (k > 0)
      visit(v - sz);
    if (k + 1 < nz)
      visit(v + sz);
  }
  std::size_t filled = 0;
  for (std::size_t v = 0; v < count; ++v)
  {
    filled += mask[v] == 0;
    mask[v] = mask[v] != 2;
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
  const std::array<int, 3>& dims, const std::array<double, 3>& spacing)
{
  const std::size_t count = std::size_t(dims[0]) * dims[1] * dims[2];
  if (mask.size() != count)
  {
    throw Error("distance transform: the mask does not match the grid");
  }
  std::vector<float> distance(count);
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

std::size_t CloseByBall(std::vector<std::uint8_t>& mask, const std::array<int, 3>& dims,
  const std::array<double, 3>& spacing, double radius)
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
  const float r2 = static_cast<float>(radius * radius);
  // Dilation: within the radius of the mask. Then the erosion of the dilation: voxels farther
  // than the radius from everything outside it. One distance array serves both in turn.
  std::vector<float> distance = SquaredDistanceToMask(mask, dims, spacing);
  std::vector<std::uint8_t> outside(count);
  vtkSMPTools::For(0, static_cast<vtkIdType>(count), [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType v = begin; v < end; ++v)
    {
      outside[v] = !(distance[v] <= r2);
    }
  });
  std::vector<float>().swap(distance);
  // Beyond the grid is outside too: pad by the radius so the border erodes as it should.
  std::array<int, 3> padded;
  std::array<int, 3> pad;
  for (int a = 0; a < 3; ++a)
  {
    pad[a] = static_cast<int>(std::ceil(radius / spacing[a]));
    padded[a] = dims[a] + 2 * pad[a];
  }
  const std::size_t pcount = std::size_t(padded[0]) * padded[1] * padded[2];
  std::vector<std::uint8_t> paddedOutside(pcount, 1);
  for (int k = 0; k < dims[2]; ++k)
  {
    for (int j = 0; j < dims[1]; ++j)
    {
      const std::uint8_t* src = outside.data() + std::size_t(dims[0]) * (j + std::size_t(dims[1]) * k);
      std::copy(src, src + dims[0],
        paddedOutside.data() + pad[0] + std::size_t(padded[0]) * (j + pad[1] + std::size_t(padded[1]) * (k + pad[2])));
    }
  }
  std::vector<std::uint8_t>().swap(outside);
  distance = SquaredDistanceToMask(paddedOutside, padded, spacing);
  std::vector<std::uint8_t>().swap(paddedOutside);
  std::size_t added = 0;
  for (int k = 0; k < dims[2]; ++k)
  {
    for (int j = 0; j < dims[1]; ++j)
    {
      std::uint8_t* row = mask.data() + std::size_t(dims[0]) * (j + std::size_t(dims[1]) * k);
      const float* d = distance.data() + pad[0] + std::size_t(padded[0]) * (j + pad[1] + std::size_t(padded[1]) * (k + pad[2]));
      for (int i = 0; i < dims[0]; ++i)
      {
        if (!row[i] && d[i] > r2)
        {
          row[i] = 1;
          ++added;
        }
      }
    }
  }
  return added;
}
}
