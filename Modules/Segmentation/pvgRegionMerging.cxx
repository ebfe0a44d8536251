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
  const std::uint8_t* I = this->Levels.data();

  // Counting sort by difference (0..255): one pass counts, one places. Stable, so within a
  // difference the pairs stay in voxel order, which keeps the union-find walks cache-friendly.
  // Both passes run in parallel over slabs of z: slab s places its pairs after those of the
  // slabs before it in every bucket, which is exactly the sequential order.
  // Visits the pairs whose first voxel lies in slices [z0, z1), row by row with pointers: this
  // loop runs over every voxel twice, so it is kept free of per-voxel index arithmetic.
  static const std::uint8_t everywhere = 1;
  const std::uint8_t* D = domain ? domain->data() : nullptr;
  auto forEachPair = [&](std::size_t z0, std::size_t z1, auto&& visit) {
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
// b^2(R) of Nock and Nielsen, tabulated for small regions (where nearly all tests happen) and
// cached for large ones: a large region is tested against many neighbours between merges, so
// its size repeats, and log1p would otherwise dominate the pair loop.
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
    this->Cache.fill({ 0u, 0.0 });
  }
  double operator()(std::uint32_t n)
  {
    if (n < TableSize)
    {
      return this->Table[n];
    }
    auto& slot = this->Cache[n % CacheSize];
    if (slot.first != n)
    {
      slot = { n, this->Compute(n) };
    }
    return slot.second;
  }

private:
  static constexpr std::size_t TableSize = 1 << 16;
  static constexpr std::size_t CacheSize = 1024;
  double Compute(std::size_t n) const
  {
    const double size = double(n);
    return this->Factor / size * (std::min<double>(this->G, size) * std::log1p(size) + this->LogDelta);
  }
  double Factor;
  int G;
  double LogDelta;
  std::vector<double> Table;
  std::array<std::pair<std::uint32_t, double>, CacheSize> Cache;
};

// One region node in 12 bytes, so that a root's fields share a cache line: the pair loop is
// bound by the memory walks of Find. The seed label lives in the top two bits of the size.
struct Node
{
  std::uint32_t Parent;
  std::uint32_t SizeAndLabel;
  float Mean;

  std::uint32_t Size() const { return this->SizeAndLabel & SizeMask; }
  std::uint8_t Label() const { return static_cast<std::uint8_t>(this->SizeAndLabel >> 30); }
  static constexpr std::uint32_t SizeMask = (1u << 30) - 1;
};

std::uint32_t Find(std::vector<Node>& nodes, std::uint32_t v)
{
  while (nodes[v].Parent != v)
  {
    nodes[v].Parent = nodes[nodes[v].Parent].Parent; // path halving
    v = nodes[v].Parent;
  }
  return v;
}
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
  if (count > Node::SizeMask)
  {
    throw InputError("region merging: the volume has too many voxels (" + std::to_string(count) + ")");
  }
  std::vector<Node> nodes(count);
  const std::uint8_t* I = graph.Intensities().data();
  vtkSMPTools::For(0, static_cast<vtkIdType>(count), [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType v = begin; v < end; ++v)
    {
      const std::uint32_t label = graph.InDomainAt(v) ? seeds[v] : std::uint8_t(NoSeed);
      nodes[v] = { static_cast<std::uint32_t>(v), 1u | (label << 30), static_cast<float>(I[v]) };
    }
  });
  MergeBound bound(options.Q, options.Levels, graph.DomainCount());

  RegionMergingResult result;
  std::size_t merges = 0;
  for (const std::uint32_t pair : graph.SortedPairs())
  {
    const std::uint32_t a = Find(nodes, pair / 3);
    const std::uint32_t b = Find(nodes, static_cast<std::uint32_t>(graph.Neighbour(pair)));
    if (a == b)
    {
      continue;
    }
    Node& na = nodes[a];
    Node& nb = nodes[b];
    const double difference = double(na.Mean) - double(nb.Mean);
    if (difference * difference > bound(na.Size()) + bound(nb.Size()))
    {
      continue;
    }
    const std::uint8_t la = na.Label(), lb = nb.Label();
    if (la != NoSeed && lb != NoSeed && la != lb)
    {
      ++result.RefusedBySeeds; // the constrained variant: never join foreground and background
      continue;
    }
    const bool aBigger = na.Size() >= nb.Size();
    Node& big = aBigger ? na : nb;
    Node& small = aBigger ? nb : na;
    const double total = double(big.Size()) + small.Size();
    big.Mean = static_cast<float>((double(big.Mean) * big.Size() + double(small.Mean) * small.Size()) / total);
    big.SizeAndLabel = (big.Size() + small.Size()) | (std::uint32_t(std::max(la, lb)) << 30);
    small.Parent = aBigger ? a : b;
    ++merges;
  }
  result.Regions = graph.DomainCount() - merges;

  // Flatten every chain once (sequentially: Find compresses), then read labels in parallel.
  for (std::size_t v = 0; v < count; ++v)
  {
    Find(nodes, static_cast<std::uint32_t>(v));
  }
  result.Foreground.assign(count, 0);
  vtkSMPTools::For(0, static_cast<vtkIdType>(count), [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType v = begin; v < end; ++v)
    {
      std::uint32_t root = nodes[v].Parent;
      while (nodes[root].Parent != root)
      {
        root = nodes[root].Parent;
      }
      result.Foreground[v] = nodes[root].Label() == ForegroundSeed;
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
