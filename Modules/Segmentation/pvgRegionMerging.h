// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgRegionMerging.h
 * @brief Statistical Region Merging of a volume, constrained by foreground/background seeds.
 *
 * R. Nock and F. Nielsen, "Statistical Region Merging", IEEE PAMI 26(11), 2004. Voxel pairs of
 * the 6-neighbourhood are visited in increasing order of their intensity difference; two
 * regions R, R' merge when
 *     |mean(R') - mean(R)| <= sqrt(b^2(R) + b^2(R')),
 *     b^2(R) = g^2 / (2 Q |R|) * ( min(g, |R|) ln(1 + |R|) + ln(6 |I|^2) ),
 * with g the number of intensity levels (256), |I| the number of voxels and Q the complexity
 * parameter (larger Q: more, smaller regions). Semi-supervised as in Nock and Nielsen's
 * constrained variant: a merge that would join a region holding a foreground seed with one
 * holding a background seed is refused. The result is the union of regions holding a
 * foreground seed.
 *
 * Memory: about 22 bytes per voxel (pair list up to 12, union-find 8, intensity 1, domain 1);
 * continuing to completion (AssignUnseeded) adds 4 bytes per pair between distinct regions of
 * which one holds no seed (a small fraction of the pairs: most lie inside regions); a graph
 * used once (MergeRegions(RegionMergingGraph&&)) frees its pair list before that.
 */
#ifndef pvgRegionMerging_h
#define pvgRegionMerging_h

#include "PVGSegmentationModule.h"

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace pvg
{
enum SeedLabel : std::uint8_t
{
  NoSeed = 0,
  ForegroundSeed = 1,
  BackgroundSeed = 2
};

struct RegionMergingOptions
{
  double Q = 32.0;  ///< complexity parameter: PVG's one default Q (measured, pvgVolumeCatcher.h)
  int Levels = 256; ///< g: intensities are quantised to [0, Levels)
  /**
   * Continue the merging to completion (off by default: plain SRM). When SRM stops, regions
   * holding no seed are joined to their neighbours in increasing order of the difference of
   * their means, regardless of the predicate, never joining foreground and background: each
   * unseeded region takes the label of the seeded region it reaches through the smallest
   * differences (a seeded minimum spanning forest of SRM's region graph, the watershed cut of
   * Cousty et al., PAMI 31(8), 2009, on region means). Regions that reach no seed stay unseeded.
   */
  bool AssignUnseeded = false;
};

/// Intensities quantised to g levels, and the pairs of neighbouring voxels sorted by their
/// difference: the part of SRM that does not depend on Q, so that several Q can share it.
class PVGSEGMENTATION_EXPORT RegionMergingGraph
{
public:
  /**
   * `levels` holds one quantised intensity per voxel (x fastest), `dims` the grid size;
   * `domain` (optional, one byte per voxel) excludes voxels where it is 0.
   */
  RegionMergingGraph(std::vector<std::uint8_t> levels, const std::array<int, 3>& dims,
                     const std::vector<std::uint8_t>* domain = nullptr);
  /// The same, taking the domain's storage (empty: every voxel) instead of copying it.
  RegionMergingGraph(std::vector<std::uint8_t> levels, const std::array<int, 3>& dims,
                     std::vector<std::uint8_t>&& domain);

  /// Frees the sorted pair list (SortedPairs() is empty afterwards); see MergeRegions(&&).
  void ReleasePairs()
  {
    std::vector<std::uint32_t>().swap(this->Pairs);
    this->Placed = true;
  }

  const std::array<int, 3>& Dimensions() const { return this->Dims; }
  std::size_t VoxelCount() const { return this->Levels.size(); }
  std::size_t DomainCount() const { return this->InDomain; }
  std::size_t PairCount() const { return this->Pairs.size(); }
  const std::vector<std::uint8_t>& Intensities() const { return this->Levels; }

  /// Pair code p = voxel * 3 + axis (0: +x, 1: +y, 2: +z neighbour), sorted by difference.
  /// The constructor counts the pairs; the first call places them (in parallel).
  const std::vector<std::uint32_t>& SortedPairs() const;
  /**
   * The sorted pairs, placed on a helper thread while `visit(pairs, begin, end)` is called on
   * the calling thread for consecutive ranges [begin, end) of the sorted list as they become
   * ready, in order (MergeRegions(&&): SRM's serial loop overlaps the placement). Where the
   * pairs are already placed, one call covers them all.
   */
  void VisitSortedPairsWhilePlacing(
    const std::function<void(const std::uint32_t*, std::size_t, std::size_t)>& visit);
  std::size_t Neighbour(std::uint32_t pair) const
  {
    const std::size_t v = pair / 3, axis = pair - 3 * v;
    return v + this->Strides[axis];
  }
  /// The domain as given (a voxel is in it where non-zero); empty: every voxel.
  const std::vector<std::uint8_t>& DomainValues() const { return this->Domain; }
  bool InDomainAt(std::size_t voxel) const { return this->Domain.empty() || this->Domain[voxel]; }

private:
  std::vector<std::uint8_t> Levels;
  std::vector<std::uint8_t> Domain; ///< empty: every voxel
  std::array<int, 3> Dims;
  std::array<std::size_t, 3> Strides; ///< voxel index steps to the +x, +y, +z neighbour
  std::size_t InDomain = 0;
  std::vector<std::uint32_t> Pairs;
  std::size_t Slabs = 1;           ///< slabs of z the pairs are counted and placed by
  std::vector<std::size_t> Starts; ///< [d * Slabs + s]: slab s's first pair of difference d
  bool Placed = false;             ///< whether Pairs holds the sorted list yet

  std::size_t SlabStart(std::size_t slab) const;
  void PlaceSlab(std::size_t slab);
};

struct RegionMergingResult
{
  std::vector<std::uint8_t> Foreground; ///< 1 where the voxel's region holds a foreground seed
  std::size_t Regions = 0;              ///< regions left in the domain
  std::size_t RefusedBySeeds = 0;       ///< merges the predicate allowed but the seeds forbade
  std::size_t Assigned = 0;             ///< unseeded SRM regions given a label by completion
};

/**
 * Runs constrained SRM on a graph. `seeds` holds one SeedLabel per voxel (NoSeed, Foreground,
 * Background); seeds outside the domain are ignored.
 */
PVGSEGMENTATION_EXPORT RegionMergingResult MergeRegions(const RegionMergingGraph& graph,
                                                        const std::vector<std::uint8_t>& seeds,
                                                        const RegionMergingOptions& options);

/**
 * The same on a graph used once: its pairs are placed in sorted order on a helper thread while
 * SRM's serial loop follows the placement, and the list (4 bytes per pair, about 12 per voxel)
 * is freed as soon as SRM's pass over it ends, before the completion (AssignUnseeded) and the labelling
 * allocate theirs, which lowers the peak memory. The result is the same as MergeRegions'.
 */
PVGSEGMENTATION_EXPORT RegionMergingResult MergeRegions(RegionMergingGraph&& graph,
                                                        const std::vector<std::uint8_t>& seeds,
                                                        const RegionMergingOptions& options);

/// Quantises values linearly from [low, high] to [0, levels), clamping outside.
PVGSEGMENTATION_EXPORT std::vector<std::uint8_t> QuantiseLevels(const float* values,
                                                                std::size_t count, float low,
                                                                float high, int levels = 256);

/// QuantiseLevels of `count` values into `out` (on the calling thread).
PVGSEGMENTATION_EXPORT void QuantiseLevelsInto(const float* values, std::size_t count, float low,
                                               float high, int levels, std::uint8_t* out);
}

#endif
