// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Constrained SRM's merging (Nock & Nielsen, PAMI 2004) and its completion; the sorted pairs
// are built in pvgRegionMergingGraph.cxx.
#include "pvgRegionMerging.h"
#include "pvgLargeBuffer.h"

#include "pvgError.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>

namespace pvg
{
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
    return this->Factor / size *
      (std::min<double>(this->G, size) * std::log1p(size) + this->LogDelta);
  }
  double Factor;
  int G;
  double LogDelta;
  std::vector<double> Table;
  std::array<std::pair<std::uint32_t, double>, CacheSize> Cache;
};

// One region node in 8 bytes, so that eight share a cache line: the pair loop is bound by the
// memory walks of Find. A root needs its size, seed label and mean, any other node only its
// parent, so one word holds either: with the top bit set it is a root's size (29 bits) and
// label (2 bits), without it the parent's index. The mean is read at roots only.
struct Node
{
  std::uint32_t Link;
  float Mean;

  static constexpr std::uint32_t RootBit = 1u << 31;
  static constexpr std::uint32_t SizeMask = (1u << 29) - 1;
  bool IsRoot() const { return (this->Link & RootBit) != 0; }
  std::uint32_t Size() const { return this->Link & SizeMask; }
  std::uint8_t Label() const { return static_cast<std::uint8_t>((this->Link >> 29) & 3u); }
  static std::uint32_t RootLink(std::uint32_t size, std::uint32_t label)
  {
    return RootBit | (label << 29) | size;
  }
};

std::uint32_t Find(Node* nodes, std::uint32_t v)
{
  while (!nodes[v].IsRoot())
  {
    const std::uint32_t parent = nodes[v].Link;
    if (nodes[parent].IsRoot())
    {
      return parent;
    }
    nodes[v].Link = nodes[parent].Link; // path halving: v to its grandparent
    v = nodes[v].Link;
  }
  return v;
}

// The root of v in a flat forest (every node a root or a root's child).
std::uint32_t FlatRoot(const Node* nodes, std::uint32_t v)
{
  return nodes[v].IsRoot() ? v : nodes[v].Link;
}

// Joins roots a and b: the smaller under the larger, the mean and size summed, the seed label
// kept (at most one of them has one).
void Union(Node* nodes, std::uint32_t a, std::uint32_t b)
{
  Node& na = nodes[a];
  Node& nb = nodes[b];
  const bool aBigger = na.Size() >= nb.Size();
  Node& big = aBigger ? na : nb;
  Node& small = aBigger ? nb : na;
  const double total = double(big.Size()) + small.Size();
  big.Mean =
    static_cast<float>((double(big.Mean) * big.Size() + double(small.Mean) * small.Size()) / total);
  big.Link = Node::RootLink(big.Size() + small.Size(), std::max(na.Label(), nb.Label()));
  small.Link = aBigger ? a : b;
}

// Visits the in-domain neighbour pairs (v, axis) whose first voxel lies in slices [z0, z1).
template<typename Visit>
void ForEachDomainPair(const RegionMergingGraph& graph, std::size_t z0, std::size_t z1,
                       Visit&& visit)
{
  const std::size_t nx = graph.Dimensions()[0], ny = graph.Dimensions()[1],
                    nz = graph.Dimensions()[2];
  const std::size_t strides[3] = { 1, nx, nx * ny };
  for (std::size_t z = z0; z < z1; ++z)
  {
    for (std::size_t y = 0; y < ny; ++y)
    {
      for (std::size_t x = 0, v = nx * (y + ny * z); x < nx; ++x, ++v)
      {
        if (!graph.InDomainAt(v))
        {
          continue;
        }
        const bool has[3] = { x + 1 < nx, y + 1 < ny, z + 1 < nz };
        for (int axis = 0; axis < 3; ++axis)
        {
          if (has[axis] && graph.InDomainAt(v + strides[axis]))
          {
            visit(v, axis, v + strides[axis]);
          }
        }
      }
    }
  }
}

// Continues merging after SRM stopped: every pair of adjacent regions of which at least one
// holds no seed, in increasing order of the difference of their SRM means (Kruskal on the
// region graph, by a counting sort of the differences in quarter levels), joined unless that
// would put foreground and background together. Nodes must be flat (each pointing at its
// root). Returns the number of unseeded regions that joined a seeded one.
std::size_t CompleteMerging(const RegionMergingGraph& graph, Node* nodes)
{
  constexpr int buckets = 1024;
  const std::size_t nz = graph.Dimensions()[2];
  const std::size_t slabs = std::max<std::size_t>(
    1,
    std::min<std::size_t>(
      nz, 4 * static_cast<std::size_t>(vtkSMPTools::GetEstimatedNumberOfThreads())));
  auto slabStart = [&](std::size_t s) { return nz * s / slabs; };
  auto bucketOf = [&](std::uint32_t ra, std::uint32_t rb) {
    const double d = std::abs(double(nodes[ra].Mean) - double(nodes[rb].Mean));
    return std::min(buckets - 1, static_cast<int>(d * 4.0));
  };
  auto wanted = [&](std::size_t v, std::size_t n, std::uint32_t& ra, std::uint32_t& rb) {
    ra = FlatRoot(nodes, static_cast<std::uint32_t>(v));
    rb = FlatRoot(nodes, static_cast<std::uint32_t>(n));
    return ra != rb && (nodes[ra].Label() == NoSeed || nodes[rb].Label() == NoSeed);
  };
  std::vector<std::vector<std::size_t>> counts(slabs, std::vector<std::size_t>(buckets, 0));
  vtkSMPTools::For(0, static_cast<vtkIdType>(slabs), [&](vtkIdType s0, vtkIdType s1) {
    for (vtkIdType s = s0; s < s1; ++s)
    {
      ForEachDomainPair(graph, slabStart(s), slabStart(s + 1),
                        [&](std::size_t v, int, std::size_t n) {
                          std::uint32_t ra, rb;
                          if (wanted(v, n, ra, rb))
                          {
                            ++counts[s][bucketOf(ra, rb)];
                          }
                        });
    }
  });
  std::size_t total = 0;
  for (int d = 0; d < buckets; ++d)
  {
    for (std::size_t s = 0; s < slabs; ++s)
    {
      const std::size_t n = counts[s][d];
      counts[s][d] = total;
      total += n;
    }
  }
  std::vector<std::uint32_t> edges = LargeVector<std::uint32_t>(total);
  vtkSMPTools::For(0, static_cast<vtkIdType>(slabs), [&](vtkIdType s0, vtkIdType s1) {
    for (vtkIdType s = s0; s < s1; ++s)
    {
      ForEachDomainPair(
        graph, slabStart(s), slabStart(s + 1), [&](std::size_t v, int axis, std::size_t n) {
          std::uint32_t ra, rb;
          if (wanted(v, n, ra, rb))
          {
            edges[counts[s][bucketOf(ra, rb)]++] = static_cast<std::uint32_t>(v * 3 + axis);
          }
        });
    }
  });
  std::size_t assigned = 0;
  for (const std::uint32_t edge : edges)
  {
    const std::uint32_t a = Find(nodes, edge / 3);
    const std::uint32_t b = Find(nodes, static_cast<std::uint32_t>(graph.Neighbour(edge)));
    if (a == b)
    {
      continue;
    }
    const std::uint8_t la = nodes[a].Label(), lb = nodes[b].Label();
    if (la != NoSeed && lb != NoSeed)
    {
      continue; // both decided: foreground and background stay apart, equal labels gain nothing
    }
    assigned += (la == NoSeed) != (lb == NoSeed);
    Union(nodes, a, b);
  }
  return assigned;
}
}

namespace
{
// Constrained SRM; `pairsDone` (if any) is the graph used once: its pairs are placed while SRM
// merges them, and freed as soon as SRM is done with them.
RegionMergingResult Merge(const RegionMergingGraph& graph, const std::vector<std::uint8_t>& seeds,
                          const RegionMergingOptions& options, RegionMergingGraph* pairsDone)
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
    throw InputError("region merging: the volume has too many voxels (" + std::to_string(count) +
                     ")");
  }
  // Left uninitialised and first written by the parallel loop below: the pages are touched by
  // both threads at once, not zeroed by one and then written again.
  std::unique_ptr<Node[]> storage(new Node[count]);
  AdviseHugePages(storage.get(), count * sizeof(Node));
  Node* nodes = storage.get();
  const std::uint8_t* I = graph.Intensities().data();
  vtkSMPTools::For(0, static_cast<vtkIdType>(count), [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType v = begin; v < end; ++v)
    {
      const std::uint32_t label = graph.InDomainAt(v) ? seeds[v] : std::uint8_t(NoSeed);
      nodes[v] = { Node::RootLink(1u, label), static_cast<float>(I[v]) };
    }
  });
  MergeBound bound(options.Q, options.Levels, graph.DomainCount());

  RegionMergingResult result;
  std::size_t merges = 0;
  // The walks of Find are memory-latency bound: the pairs to come are known, so their two
  // voxels' nodes are fetched a few pairs ahead (within the range that is ready).
  auto mergeRange = [&](const std::uint32_t* pairs, std::size_t begin, std::size_t end) {
    constexpr std::size_t ahead = 12;
    for (std::size_t i = begin; i < end; ++i)
    {
      if (i + ahead < end)
      {
        const std::uint32_t next = pairs[i + ahead];
        __builtin_prefetch(&nodes[next / 3]);
        __builtin_prefetch(&nodes[graph.Neighbour(next)]);
      }
      const std::uint32_t pair = pairs[i];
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
      Union(nodes, a, b);
      ++merges;
    }
  };
  if (pairsDone)
  {
    // A graph used once: SRM's serial loop follows the pairs' placement on another thread.
    pairsDone->VisitSortedPairsWhilePlacing(mergeRange);
  }
  else
  {
    const std::vector<std::uint32_t>& pairs = graph.SortedPairs();
    mergeRange(pairs.data(), 0, pairs.size());
  }
  result.Regions = graph.DomainCount() - merges;
  if (pairsDone)
  {
    pairsDone->ReleasePairs();
  }

  // Flatten every chain, each node then pointing at its root, in parallel. A thread walking a
  // chain through v reads v's parent while another may be replacing it by v's root; both are
  // ancestors of v, so every walk ends at the same root (roots are never written). The links
  // are therefore read and written atomically (relaxed: free on x86) to make that race well
  // defined.
  vtkSMPTools::For(0, static_cast<vtkIdType>(count), [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType v = begin; v < end; ++v)
    {
      std::uint32_t link = __atomic_load_n(&nodes[v].Link, __ATOMIC_RELAXED);
      if (link & Node::RootBit)
      {
        continue;
      }
      std::uint32_t root = link;
      for (std::uint32_t up; !((up = __atomic_load_n(&nodes[root].Link, __ATOMIC_RELAXED)) &
                               Node::RootBit);)
      {
        root = up;
      }
      __atomic_store_n(&nodes[v].Link, root, __ATOMIC_RELAXED);
    }
  });
  if (options.AssignUnseeded)
  {
    result.Assigned = CompleteMerging(graph, nodes);
  }
  AssignLarge<std::uint8_t>(result.Foreground, count, 0);
  vtkSMPTools::For(0, static_cast<vtkIdType>(count), [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType v = begin; v < end; ++v)
    {
      std::uint32_t root = static_cast<std::uint32_t>(v);
      while (!nodes[root].IsRoot())
      {
        root = nodes[root].Link;
      }
      result.Foreground[v] = nodes[root].Label() == ForegroundSeed;
    }
  });
  return result;
}
}

RegionMergingResult MergeRegions(const RegionMergingGraph& graph,
                                 const std::vector<std::uint8_t>& seeds,
                                 const RegionMergingOptions& options)
{
  return Merge(graph, seeds, options, nullptr);
}

RegionMergingResult MergeRegions(RegionMergingGraph&& graph, const std::vector<std::uint8_t>& seeds,
                                 const RegionMergingOptions& options)
{
  return Merge(graph, seeds, options, &graph);
}
}
