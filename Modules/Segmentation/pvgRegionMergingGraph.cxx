// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The part of SRM that does not depend on Q: the 6-neighbour pairs of a volume sorted by their
// intensity difference (a counting sort in slabs of z), and the quantisation of intensities.
// The merging itself is in pvgRegionMerging.cxx.
#include "pvgLargeBuffer.h"
#include "pvgRegionMerging.h"

#include "pvgError.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <limits>
#include <thread>

namespace pvg
{
RegionMergingGraph::RegionMergingGraph(std::vector<std::uint8_t> levels,
                                       const std::array<int, 3>& dims,
                                       const std::vector<std::uint8_t>* domain)
  : RegionMergingGraph(std::move(levels), dims,
                       domain ? std::vector<std::uint8_t>(*domain) : std::vector<std::uint8_t>())
{
  if (domain && domain->empty() && !this->Levels.empty())
  {
    throw Error("region merging: intensity/domain size does not match the grid");
  }
}

namespace
{
// Visits the pairs whose first voxel lies in slices [z0, z1), row by row with pointers: this
// loop runs over every voxel twice (count, place), so it is kept free of per-voxel index
// arithmetic. `D` (the domain) may be null: every voxel is in it.
template<typename Visit>
void ForEachPairInSlices(const std::uint8_t* I, const std::uint8_t* D, std::size_t nx,
                         std::size_t ny, std::size_t nz, std::size_t z0, std::size_t z1,
                         Visit&& visit)
{
  static const std::uint8_t everywhere = 1;
  for (std::size_t z = z0; z < z1; ++z)
  {
    for (std::size_t y = 0; y < ny; ++y)
    {
      const std::size_t row = nx * (y + ny * z);
      const std::uint8_t* in = I + row;
      const std::uint8_t* dom = D ? D + row : &everywhere;
      const std::size_t step = D ? 1 : 0; // without a domain, every voxel is in it
      const bool hasY = y + 1 < ny, hasZ = z + 1 < nz;
      for (std::size_t x = 0; x < nx; ++x)
      {
        if (!dom[x * step])
        {
          continue;
        }
        const int value = in[x];
        if (x + 1 < nx && dom[(x + 1) * step])
        {
          visit(row + x, 0, std::abs(value - int(in[x + 1])));
        }
        if (hasY && dom[(x + nx) * step])
        {
          visit(row + x, 1, std::abs(value - int(in[x + nx])));
        }
        if (hasZ && dom[(x + nx * ny) * step])
        {
          visit(row + x, 2, std::abs(value - int(in[x + nx * ny])));
        }
      }
    }
  }
}
}

RegionMergingGraph::RegionMergingGraph(std::vector<std::uint8_t> levels,
                                       const std::array<int, 3>& dims,
                                       std::vector<std::uint8_t>&& domainValues)
  : Levels(std::move(levels))
  , Domain(std::move(domainValues))
  , Dims(dims)
  , Strides{ 1, std::size_t(dims[0]), std::size_t(dims[0]) * std::size_t(dims[1]) }
{
  const std::size_t nx = dims[0], ny = dims[1], nz = dims[2];
  const std::size_t count = nx * ny * nz;
  if (this->Levels.size() != count || (!this->Domain.empty() && this->Domain.size() != count))
  {
    throw Error("region merging: intensity/domain size does not match the grid");
  }
  if (count * 3 > std::numeric_limits<std::uint32_t>::max())
  {
    throw InputError("region merging: the volume has too many voxels (" + std::to_string(count) +
                     ")");
  }
  const std::uint8_t* I = this->Levels.data();
  const std::uint8_t* D = this->Domain.empty() ? nullptr : this->Domain.data();

  // Counting sort by difference (0..255): one pass counts, one places (PlaceSlab). Stable, so
  // within a difference the pairs stay in voxel order, which keeps the union-find walks
  // cache-friendly. Both passes run over slabs of z: slab s places its pairs after those of
  // the slabs before it in every bucket, which is exactly the sequential order. The slabs are
  // thin (a few slices) so that a merge following the placement (MergeRegions(&&)) waits little.
  this->Slabs = std::max<std::size_t>(1, std::min<std::size_t>(nz, 64));
  std::vector<std::array<std::size_t, 256>> counts(this->Slabs);
  std::vector<std::size_t> inDomain(this->Slabs, 0);
  vtkSMPTools::For(0, static_cast<vtkIdType>(this->Slabs), [&](vtkIdType s0, vtkIdType s1) {
    for (vtkIdType s = s0; s < s1; ++s)
    {
      counts[s].fill(0);
      ForEachPairInSlices(I, D, nx, ny, nz, this->SlabStart(s), this->SlabStart(s + 1),
                          [&](std::size_t, int, int d) { ++counts[s][d]; });
      const std::size_t v0 = nx * ny * this->SlabStart(s), v1 = nx * ny * this->SlabStart(s + 1);
      inDomain[s] = D ? static_cast<std::size_t>(std::count_if(
                          D + v0, D + v1, [](std::uint8_t b) { return b != 0; }))
                      : v1 - v0;
    }
  });
  // Starts[d * Slabs + s]: where slab s's pairs of difference d begin in the sorted list.
  this->Starts.resize(256 * this->Slabs + 1);
  std::size_t total = 0;
  for (std::size_t d = 0; d < 256; ++d)
  {
    for (std::size_t s = 0; s < this->Slabs; ++s)
    {
      this->Starts[d * this->Slabs + s] = total;
      total += counts[s][d];
    }
  }
  this->Starts.back() = total;
  for (std::size_t n : inDomain)
  {
    this->InDomain += n;
  }
  AssignLarge(this->Pairs, total);
}

std::size_t RegionMergingGraph::SlabStart(std::size_t s) const
{
  return std::size_t(this->Dims[2]) * s / this->Slabs;
}

void RegionMergingGraph::PlaceSlab(std::size_t s)
{
  std::array<std::size_t, 256> next;
  for (std::size_t d = 0; d < 256; ++d)
  {
    next[d] = this->Starts[d * this->Slabs + s];
  }
  std::uint32_t* pairs = this->Pairs.data();
  ForEachPairInSlices(this->Levels.data(), this->Domain.empty() ? nullptr : this->Domain.data(),
                      std::size_t(this->Dims[0]), std::size_t(this->Dims[1]),
                      std::size_t(this->Dims[2]), this->SlabStart(s), this->SlabStart(s + 1),
                      [&](std::size_t v, int axis, int d) {
                        pairs[next[d]++] = static_cast<std::uint32_t>(v * 3 + axis);
                      });
}

const std::vector<std::uint32_t>& RegionMergingGraph::SortedPairs() const
{
  if (!this->Placed)
  {
    auto* self = const_cast<RegionMergingGraph*>(this);
    vtkSMPTools::For(0, static_cast<vtkIdType>(this->Slabs), [&](vtkIdType s0, vtkIdType s1) {
      for (vtkIdType s = s0; s < s1; ++s)
      {
        self->PlaceSlab(static_cast<std::size_t>(s));
      }
    });
    self->Placed = true;
  }
  return this->Pairs;
}

void RegionMergingGraph::VisitSortedPairsWhilePlacing(
  const std::function<void(const std::uint32_t*, std::size_t, std::size_t)>& visit)
{
  const std::size_t total = this->Pairs.size();
  if (this->Placed || this->Slabs < 2 || total == 0)
  {
    const std::vector<std::uint32_t>& pairs = this->SortedPairs();
    visit(pairs.data(), 0, total);
    return;
  }
  // The list is ordered by difference, then slab. Entries of difference 0 of slab s are ready
  // once slab s is placed; those of any larger difference come after every slab's difference-0
  // entries, so by the time the merge reaches them the whole list is placed. Until then the
  // merge follows the placement through the difference-0 entries.
  std::atomic<std::size_t> placed{ 0 };
  std::thread placer([&]() {
    for (std::size_t s = 0; s < this->Slabs; ++s)
    {
      this->PlaceSlab(s);
      placed.store(s + 1, std::memory_order_release);
    }
  });
  std::size_t done = 0;
  while (done < total)
  {
    const std::size_t p = placed.load(std::memory_order_acquire);
    const std::size_t ready = p == this->Slabs ? total : this->Starts[p];
    if (ready > done)
    {
      visit(this->Pairs.data(), done, ready);
      done = ready;
    }
    else
    {
      std::this_thread::yield();
    }
  }
  placer.join();
  this->Placed = true;
}

void QuantiseLevelsInto(const float* values, std::size_t count, float low, float high, int levels,
                        std::uint8_t* out)
{
  const float scale = high > low ? float(levels - 1) / (high - low) : 0.0f;
  const float top = float(levels - 1);
  for (std::size_t i = 0; i < count; ++i)
  {
    // Clamped first, then rounded half up (t >= 0, its fraction exact): the same as lround
    // then clamp, without the library call.
    const float t = std::clamp((values[i] - low) * scale, 0.0f, top);
    const int whole = static_cast<int>(t);
    out[i] = static_cast<std::uint8_t>(whole + (t - float(whole) >= 0.5f ? 1 : 0));
  }
}

std::vector<std::uint8_t> QuantiseLevels(const float* values, std::size_t count, float low,
                                         float high, int levels)
{
  std::vector<std::uint8_t> out = LargeVector<std::uint8_t>(count);
  vtkSMPTools::For(0, static_cast<vtkIdType>(count), [&](vtkIdType begin, vtkIdType end) {
    QuantiseLevelsInto(values + begin, std::size_t(end - begin), low, high, levels,
                       out.data() + begin);
  });
  return out;
}
}
