#include "pvgRegionMerging.h"

#include "pvgError.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace pvg
{
RegionMergingGraph::RegionMergingGraph(std::vector<std::uint8_t> levels,
  const std::array<int, 3>& dims, const std::vector<std::uint8_t>* domain)
  : Levels(std::move(levels))
  , Dims(dims)
{
  const std::size_t nx = dims[0], ny = dims[1], nz = dims[2];
  const std::size_t count = nx * ny * nz;
  if (this->Levels.size() != count || (domain && domain->size() != count))
  {
    throw Error("region merging: intensity/domain size does not match the grid");
  }
  if (count * 3 > std::numeric_limits<std::uint32_t>::max())
  {
    throw InputError("region merging: the volume has too many voxels (" + std::to_string(count) + ")");
  }
  if (domain)
  {
    this->Domain = *domain;
  }
  auto inside = [&](std::size_t v) { return !domain || (*domain)[v] != 0; };
  const std::size_t strides[3] = { 1, nx, nx * ny };
  const std::uint8_t* I = this->Levels.data();

  // Counting sort by difference (0..255): one pass counts, one places. Stable, so within a
  // difference the pairs stay in voxel order, which keeps the union-find walks cache-friendly.
  // Both passes run in parallel over slabs of z: slab s places its pairs after those of the
  // slabs before it in every bucket, which is exactly the sequential order.
  auto forEachPair = [&](std::size_t z0, std::size_t z1, auto&& visit) {
    for (std::size_t z = z0; z < z1; ++z)
    {
      for (std::size_t y = 0; y < ny; ++y)
      {
        const std::size_t row = nx * (y + ny * z);
        for (std::size_t x = 0; x < nx; ++x)
        {
          const std::size_t v = row + x;
          if (!inside(v))
          {
            continue;
          }
          const bool has[3] = { x + 1 < nx, y + 1 < ny, z + 1 < nz };
          for (int axis = 0; axis < 3; ++axis)
          {
            if (has[axis] && inside(v + strides[axis]))
            {
              visit(v, axis, std::abs(int(I[v]) - int(I[v + strides[axis]])));
            }
          }
        }
      }
    }
  };
  const std::size_t slabs = std::max<std::size_t>(1,
    std::min<std::size_t>(nz, 4 * static_cast<std::size_t>(vtkSMPTools::GetEstimatedNumberOfThreads())));
  auto slabStart = [&](std::size_t s) { return nz * s / slabs; };
  std::vector<std::array<std::size_t, 256>> counts(slabs);
  std::vector<std::size_t> inDomain(slabs, 0);
  vtkSMPTools::For(0, static_cast<vtkIdType>(slabs), [&](vtkIdType s0, vtkIdType s1) {
    for (vtkIdType s = s0; s < s1; ++s)
    {
      counts[s].fill(0);
      forEachPair(slabStart(s), slabStart(s + 1), [&](std::size_t, int, int d) { ++counts[s][d]; });
      for (std::size_t v = nx * ny * slabStart(s); v < nx * ny * slabStart(s + 1); ++v)
      {
        inDomain[s] += inside(v) ? 1 : 0;
      }
    }
  });
  std::size_t total = 0;
  for (int d = 0; d < 256; ++d)
  {
    for (std::size_t s = 0; s < slabs; ++s)
    {
      const std::size_t n = counts[s][d];
      counts[s][d] = total; // from now on: where slab s writes its next pair of difference d
      total += n;
    }
  }
  for (std::size_t n : inDomain)
  {
    this->InDomain += n;
  }
  this->Pairs.resize(total);
  vtkSMPTools::For(0, static_cast<vtkIdType>(slabs), [&](vtkIdType s0, vtkIdType s1) {
    for (vtkIdType s = s0; s < s1; ++s)
    {
      std::array<std::size_t, 256>& next = counts[s];
      forEachPair(slabStart(s), slabStart(s + 1), [&](std::size_t v, int axis, int d) {
        this->Pairs[next[d]++] = static_cast<std::uint32_t>(v * 3 + axis);
      });
    }
  });
}

std::size_t RegionMergingGraph::Neighbour(std::uint32_t pair) const
{
  const std::size_t v = pair / 3;
  switch (pair % 3)
  {
    case 0:
      return v + 1;
    case 1:
      return v + static_cast<std::size_t>(this->Dims[0]);
    default:
      return v + static_cast<std::size_t>(this->Dims[0]) * this->Dims[1];
  }
}

namespace
{
// b^2(R) of Nock and Nielsen, tabulated for small regions (where nearly all tests happen).
class MergeBound
{
public:
  MergeBound(double q, int g, std::size_t voxels)
    : Factor(double(g) * g / (2.0 * q))
    , G(g)
    , LogDelta(std::log(6.0) + 2.0 * std::log(double(std::max<std::size_t>(voxels, 1))))
  {
    this->Table.resize(TableSize);
    for (std::size_t n = 1; n < TableSize; ++n)
    {
      this->Table[n] = this->Compute(n);
    }
  }
  double operator()(std::uint32_t n) const { return n < TableSize ? this->Table[n] : this->Compute(n); }

private:
  static constexpr std::size_t TableSize = 1 << 16;
  double Compute(std::size_t n) const
  {
    const double size = double(n);
    return this->Factor / size * (std::min<double>(this->G, size) * std::log1p(size) + this->LogDelta);
  }
  double Factor;
  int G;
  double LogDelta;
  std::vector<double> Table;
};

struct UnionFind
{
  std::vector<std::uint32_t> Parent;
  std::vector<std::uint32_t> Size;
  std::vector<float> Mean;
  std::vector<std::uint8_t> Label;

  std::uint32_t Find(std::uint32_t v)
  {
    while (this->Parent[v] != v)
    {
      this->Parent[v] = this->Parent[this->Parent[v]]; // path halving
      v = this->Parent[v];
    }
    return v;
  }
};
}

RegionMergingResult MergeRegions(const RegionMergingGraph& graph,
  const std::vector<std::uint8_t>& seeds, const RegionMergingOptions& options)
{
  const std::size_t count = graph.VoxelCount();
  if (seeds.size() != count)
  {
    throw Error("region merging: the seed volume does not match the grid");
  }
  if (!(options.Q > 0.0) || options.Levels < 2 || options.Levels > 256)
  {
    throw InputError("region merging: Q must be positive and levels in [2, 256]");
  }
  UnionFind sets;
  sets.Parent.resize(count);
  sets.Size.assign(count, 1);
  sets.Mean.resize(count);
  sets.Label.resize(count);
  const std::uint8_t* I = graph.Intensities().data();
  for (std::size_t v = 0; v < count; ++v)
  {
    sets.Parent[v] = static_cast<std::uint32_t>(v);
    sets.Mean[v] = I[v];
    sets.Label[v] = graph.InDomainAt(v) ? seeds[v] : std::uint8_t(NoSeed);
  }
  const MergeBound bound(options.Q, options.Levels, graph.DomainCount());

  RegionMergingResult result;
  std::size_t merges = 0;
  for (const std::uint32_t pair : graph.SortedPairs())
  {
    std::uint32_t a = sets.Find(pair / 3);
    std::uint32_t b = sets.Find(static_cast<std::uint32_t>(graph.Neighbour(pair)));
    if (a == b)
    {
      continue;
    }
    const double difference = double(sets.Mean[a]) - double(sets.Mean[b]);
    if (difference * difference > bound(sets.Size[a]) + bound(sets.Size[b]))
    {
      continue;
    }
    const std::uint8_t la = sets.Label[a], lb = sets.Label[b];
    if (la != NoSeed && lb != NoSeed && la != lb)
    {
      ++result.RefusedBySeeds; // the constrained variant: never join foreground and background
      continue;
    }
    if (sets.Size[a] < sets.Size[b])
    {
      std::swap(a, b);
    }
    const double total = double(sets.Size[a]) + sets.Size[b];
    sets.Mean[a] = static_cast<float>((double(sets.Mean[a]) * sets.Size[a] + double(sets.Mean[b]) * sets.Size[b]) / total);
    sets.Size[a] += sets.Size[b];
    sets.Label[a] = std::max(la, lb);
    sets.Parent[b] = a;
    ++merges;
  }
  result.Regions = graph.DomainCount() - merges;
  // Flatten every chain once (sequentially: Find compresses), then read labels in parallel.
  result.Foreground.assign(count, 0);
  for (std::size_t v = 0; v < count; ++v)
  {
    sets.Find(static_cast<std::uint32_t>(v));
  }
  vtkSMPTools::For(0, static_cast<vtkIdType>(count), [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType v = begin; v < end; ++v)
    {
      std::uint32_t root = sets.Parent[v];
      while (sets.Parent[root] != root)
      {
        root = sets.Parent[root];
      }
      result.Foreground[v] = sets.Label[root] == ForegroundSeed;
    }
  });
  return result;
}

std::vector<std::uint8_t> QuantiseLevels(
  const float* values, std::size_t count, float low, float high, int levels)
{
  std::vector<std::uint8_t> out(count);
  const float scale = high > low ? float(levels - 1) / (high - low) : 0.0f;
  for (std::size_t i = 0; i < count; ++i)
  {
    const float t = (values[i] - low) * scale;
    out[i] = static_cast<std::uint8_t>(std::clamp(std::lround(t), 0L, long(levels - 1)));
  }
  return out;
}
}
