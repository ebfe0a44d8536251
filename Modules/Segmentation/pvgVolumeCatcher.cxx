// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgVolumeCatcher.h"
#include "pvgLargeBuffer.h"

#include "pvgError.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

namespace pvg
{
namespace
{
class Stopwatch
{
public:
  explicit Stopwatch(std::vector<StageTiming>& timings)
    : Timings(timings)
    , Start(std::chrono::steady_clock::now())
  {
  }
  void Lap(const char* stage)
  {
    const auto now = std::chrono::steady_clock::now();
    this->Timings.push_back(
      { stage, std::chrono::duration<double, std::milli>(now - this->Start).count() });
    this->Start = now;
  }

private:
  std::vector<StageTiming>& Timings;
  std::chrono::steady_clock::time_point Start;
};

// An index box [Lo, Hi] (inclusive) of a grid.
struct Box
{
  std::array<int, 3> Lo{ 0, 0, 0 };
  std::array<int, 3> Hi{ -1, -1, -1 };

  static Box Whole(const std::array<int, 3>& dims)
  {
    return { { 0, 0, 0 }, { dims[0] - 1, dims[1] - 1, dims[2] - 1 } };
  }
  // The box around the non-zero entries of a grid-sized array.
  static Box Around(const std::vector<std::uint8_t>& values, const std::array<int, 3>& dims)
  {
    // Each slice's box in parallel, then their union.
    std::vector<Box> slices(static_cast<std::size_t>(dims[2]));
    vtkSMPTools::For(0, dims[2], [&](vtkIdType k0, vtkIdType k1) {
      for (vtkIdType k = k0; k < k1; ++k)
      {
        Box& b = slices[k];
        b = { { dims[0], dims[1], int(k) }, { -1, -1, int(k) } };
        for (int j = 0; j < dims[1]; ++j)
        {
          const std::uint8_t* row =
            values.data() + std::size_t(dims[0]) * (j + std::size_t(dims[1]) * k);
          const std::uint8_t* first =
            std::find_if(row, row + dims[0], [](std::uint8_t v) { return v != 0; });
          if (first == row + dims[0])
          {
            continue;
          }
          int last = dims[0] - 1;
          while (!row[last])
          {
            --last;
          }
          b.Lo[0] = std::min(b.Lo[0], int(first - row));
          b.Hi[0] = std::max(b.Hi[0], last);
          b.Lo[1] = std::min(b.Lo[1], j);
          b.Hi[1] = std::max(b.Hi[1], j);
        }
      }
    });
    Box b{ { dims[0], dims[1], dims[2] }, { -1, -1, -1 } };
    for (const Box& slice : slices)
    {
      if (slice.Hi[0] < 0)
      {
        continue;
      }
      for (int a = 0; a < 3; ++a)
      {
        b.Lo[a] = std::min(b.Lo[a], slice.Lo[a]);
        b.Hi[a] = std::max(b.Hi[a], slice.Hi[a]);
      }
    }
    return b;
  }
  bool Empty() const { return this->Hi[0] < this->Lo[0]; }
  std::array<int, 3> Size() const
  {
    return { this->Hi[0] - this->Lo[0] + 1, this->Hi[1] - this->Lo[1] + 1,
             this->Hi[2] - this->Lo[2] + 1 };
  }
};

template<typename T>
std::vector<T> Crop(const std::vector<T>& full, const std::array<int, 3>& dims, const Box& box)
{
  const auto size = box.Size();
  std::vector<T> out = LargeVector<T>(std::size_t(size[0]) * size[1] * size[2]);
  vtkSMPTools::For(0, size[2], [&](vtkIdType k0, vtkIdType k1) {
    for (vtkIdType k = k0; k < k1; ++k)
      for (int j = 0; j < size[1]; ++j)
      {
        const auto* src = full.data() + box.Lo[0] +
          std::size_t(dims[0]) * (box.Lo[1] + j + std::size_t(dims[1]) * (box.Lo[2] + k));
        std::copy(src, src + size[0],
                  out.data() + std::size_t(size[0]) * (j + std::size_t(size[1]) * k));
      }
  });
  return out;
}

// The grey values of a box quantised to 256 levels over `range` (QuantiseLevels of Crop,
// without the box's float copy).
std::vector<std::uint8_t> CropQuantised(const std::vector<float>& full,
                                        const std::array<int, 3>& dims, const Box& box,
                                        const std::pair<float, float>& range)
{
  const auto size = box.Size();
  std::vector<std::uint8_t> out =
    LargeVector<std::uint8_t>(std::size_t(size[0]) * size[1] * size[2]);
  vtkSMPTools::For(0, size[2], [&](vtkIdType k0, vtkIdType k1) {
    for (vtkIdType k = k0; k < k1; ++k)
      for (int j = 0; j < size[1]; ++j)
      {
        const float* src = full.data() + box.Lo[0] +
          std::size_t(dims[0]) * (box.Lo[1] + j + std::size_t(dims[1]) * (box.Lo[2] + k));
        QuantiseLevelsInto(src, std::size_t(size[0]), range.first, range.second, 256,
                           out.data() + std::size_t(size[0]) * (j + std::size_t(size[1]) * k));
      }
  });
  return out;
}

void Paste(const std::vector<std::uint8_t>& part, const Box& box, const std::array<int, 3>& dims,
           std::vector<std::uint8_t>& full)
{
  const auto size = box.Size();
  vtkSMPTools::For(0, size[2], [&](vtkIdType k0, vtkIdType k1) {
    for (vtkIdType k = k0; k < k1; ++k)
      for (int j = 0; j < size[1]; ++j)
      {
        const auto* src = part.data() + std::size_t(size[0]) * (j + std::size_t(size[1]) * k);
        std::copy(src, src + size[0],
                  full.data() + box.Lo[0] +
                    std::size_t(dims[0]) *
                      (box.Lo[1] + j + std::size_t(dims[1]) * (box.Lo[2] + k)));
      }
  });
}

// f(v) for every v in [0, count), in parallel (the per-voxel passes over the whole grid).
template<typename F>
void ForEachVoxel(std::size_t count, F&& f)
{
  vtkSMPTools::For(0, static_cast<vtkIdType>(count), [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType v = begin; v < end; ++v)
    {
      f(static_cast<std::size_t>(v));
    }
  });
}

std::size_t CountNonZero(const std::vector<std::uint8_t>& values)
{
  constexpr std::size_t chunk = 1 << 20;
  const std::size_t chunks = (values.size() + chunk - 1) / chunk;
  std::vector<std::size_t> partial(chunks, 0);
  vtkSMPTools::For(0, static_cast<vtkIdType>(chunks), [&](vtkIdType c0, vtkIdType c1) {
    for (vtkIdType c = c0; c < c1; ++c)
    {
      const auto* begin = values.data() + std::size_t(c) * chunk;
      const auto* end = values.data() + std::min(values.size(), std::size_t(c + 1) * chunk);
      partial[c] =
        static_cast<std::size_t>(std::count_if(begin, end, [](std::uint8_t v) { return v != 0; }));
    }
  });
  std::size_t total = 0;
  for (std::size_t n : partial)
  {
    total += n;
  }
  return total;
}

// Frees a vector's memory (`v = {}` would keep its capacity: it assigns an empty list).
template<typename T>
void Release(std::vector<T>& v)
{
  std::vector<T>().swap(v);
}

ScalarGrid View(const CatcherInput& input, const std::vector<float>& values)
{
  ScalarGrid grid;
  grid.Values = values.data();
  grid.Dims = input.Dims;
  grid.Spacing = input.Spacing;
  grid.Origin = input.Origin;
  return grid;
}
}

double Dice(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b)
{
  std::size_t both = 0, na = 0, nb = 0;
  for (std::size_t i = 0, n = std::min(a.size(), b.size()); i < n; ++i)
  {
    na += a[i] != 0;
    nb += b[i] != 0;
    both += (a[i] != 0) && (b[i] != 0);
  }
  return na + nb == 0 ? 1.0 : 2.0 * double(both) / double(na + nb);
}

std::size_t ChooseStableQ(const std::vector<std::vector<std::uint8_t>>& masks)
{
  const std::size_t n = masks.size();
  if (n <= 1)
  {
    return 0;
  }
  std::vector<double> neighbour(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k)
  {
    neighbour[k] = Dice(masks[k], masks[k + 1]);
  }
  std::size_t best = n - 1;
  double bestScore = -1.0;
  for (std::size_t k = 0; k < n; ++k)
  {
    const bool empty =
      std::none_of(masks[k].begin(), masks[k].end(), [](std::uint8_t v) { return v != 0; });
    if (empty)
    {
      continue;
    }
    const double left = k > 0 ? neighbour[k - 1] : 1.0;
    const double right = k + 1 < n ? neighbour[k] : 1.0;
    const double score = std::min(left, right);
    if (score >= bestScore)
    {
      bestScore = score;
      best = k;
    }
  }
  return best;
}

std::pair<float, float> SegmentationRange(const ScalarGrid& grid)
{
  const std::size_t n = grid.Count();
  // The range, in chunks in parallel (a serial pass over the volume was a tenth of the
  // catch's instructions outside SRM under callgrind at 128^3).
  constexpr std::size_t chunk = 1 << 20;
  const std::size_t chunks = (n + chunk - 1) / chunk;
  std::vector<std::pair<float, float>> ranges(chunks);
  vtkSMPTools::For(0, static_cast<vtkIdType>(chunks), [&](vtkIdType c0, vtkIdType c1) {
    for (vtkIdType c = c0; c < c1; ++c)
    {
      const float* begin = grid.Values + std::size_t(c) * chunk;
      const float* end = grid.Values + std::min(n, std::size_t(c + 1) * chunk);
      float low = *begin, high = *begin;
      for (const float* v = begin; v < end; ++v)
      {
        low = std::min(low, *v);
        high = std::max(high, *v);
      }
      ranges[c] = { low, high };
    }
  });
  float lo = ranges.empty() ? 0.0f : ranges[0].first, hi = lo;
  for (const auto& r : ranges)
  {
    lo = std::min(lo, r.first);
    hi = std::max(hi, r.second);
  }
  const bool integral = std::all_of(grid.Values, grid.Values + std::min<std::size_t>(n, 100000),
                                    [](float v) { return v == std::floor(v); });
  if (integral && hi - lo <= 255.0f)
  {
    return { lo, hi };
  }
  // A subsample's percentiles: robust to a few outlying voxels, cheap on big volumes.
  std::vector<float> sample;
  const std::size_t stride = std::max<std::size_t>(1, n / 1000000);
  for (std::size_t i = 0; i < n; i += stride)
  {
    sample.push_back(grid.Values[i]);
  }
  auto at = [&](double q) {
    auto it = sample.begin() + static_cast<std::ptrdiff_t>(q * (sample.size() - 1));
    std::nth_element(sample.begin(), it, sample.end());
    return *it;
  };
  return { at(0.001), at(0.999) };
}

CatcherResult CatchVolume(CatcherInput input, const CatcherOptions& options,
                          const CatcherProgress& progress)
{
  auto report = [&](double f, const char* stage) {
    if (progress)
    {
      progress(f, stage);
    }
  };
  report(0.0, "sweep surface");
  const std::size_t count = std::size_t(input.Dims[0]) * input.Dims[1] * input.Dims[2];
  if (count == 0 || input.Grey.size() != count)
  {
    throw InputError("the volume is empty");
  }
  if (!input.Perceived.empty() && input.Perceived.size() != count)
  {
    throw Error("catcher: perceived and grey volumes differ in size");
  }
  const ScalarGrid grid = View(input, input.Grey); // geometry; its values live until quantised
  if ((input.Mode != CatchMode::Replace) &&
      (!input.CurrentMask || input.CurrentMask->size() != count))
  {
    throw InputError("a correction stroke needs a current result of the volume's size");
  }
  const std::pair<float, float> range = SegmentationRange(grid);
  if (!(range.second > range.first))
  {
    throw InputError("the volume is constant: there is no boundary to find");
  }

  CatcherResult result;
  Stopwatch clock(result.Timings);

  // 1. Sweep lattice.
  double bounds[6];
  grid.Bounds(bounds);
  SweepOptions sweepOptions;
  sweepOptions.StepFraction = options.StepFraction;
  result.Lattice = BuildSweepLattice(input.TheStroke, bounds, sweepOptions);
  clock.Lap("sweep");
  report(0.05, "silhouette coefficients");

  // 2. Silhouette coefficients from the blurred gradient.
  result.BlurRadius = BlurRadiusForMargin(result.Lattice, options.ErrorMarginPixels);
  result.Offset = 2.0 * result.BlurRadius;
  const double sigma = 0.5 * result.BlurRadius; // the kernel's radius R spans two sigma
  {
    const ScalarGrid seen = View(input, input.Perceived.empty() ? input.Grey : input.Perceived);
    const double margin =
      3.0 * sigma + 2.0 * *std::max_element(grid.Spacing.begin(), grid.Spacing.end());
    const BlurredVolume blurred(seen, sigma, LatticeRegionOfInterest(result.Lattice, seen, margin));
    SilhouetteOptions silhouetteOptions;
    silhouetteOptions.GradientFloor = options.GradientFloor;
    silhouetteOptions.GradientWeighting = options.GradientWeighting;
    result.Silhouette = SilhouetteCoefficients(result.Lattice, blurred, silhouetteOptions);
  }
  clock.Lap("silhouette");
  report(0.2, "stroke depth");

  // 3. Depth: the optimal path through the silhouette matrix.
  result.Path =
    OptimalDepthPath(result.Silhouette, result.Lattice.DepthSamples, result.Lattice.StrokeSamples,
                     options.Continuity, result.Lattice.Closed);
  clock.Lap("depth");
  report(0.22, "constraints");

  // 4. Constraints, and the domain SRM runs on.
  result.Constraints =
    MakeStrokeConstraints(result.Lattice, result.Path, input.TheStroke, result.Offset);
  std::vector<std::uint8_t> seeds = SeedVolume(grid, result.Constraints);
  if (options.DropInvisibleSeeds && !input.Perceived.empty())
  {
    // The person traced a structure they saw: an inside point that the view's transfer
    // function makes fully transparent (CSF in a sulcus, reached past the cortex by the offset
    // e) is not part of it, and as a seed it would catch the dark layer that the sulcus opens
    // onto, all along the depth of the stroke.
    for (const Vec3& p : result.Constraints.Foreground)
    {
      std::size_t index = 0, stride = 1;
      bool inGrid = true;
      for (int a = 0; a < 3 && inGrid; ++a)
      {
        const long i = std::lround((p[a] - grid.Origin[a]) / grid.Spacing[a]);
        inGrid = i >= 0 && i < grid.Dims[a];
        index += static_cast<std::size_t>(std::max(i, 0L)) * stride;
        stride *= static_cast<std::size_t>(grid.Dims[a]);
      }
      if (inGrid && seeds[index] == ForegroundSeed && !(input.Perceived[index] > 0.0f))
      {
        seeds[index] = NoSeed;
        ++result.DroppedSeeds;
      }
    }
  }
  Release(input.Perceived);
  std::vector<std::uint8_t> inside;
  if (result.Lattice.Closed)
  {
    // Everything well outside a closed stroke is background: seeding it stops a region that a
    // stray foreground seed reached from spilling through the air around the object. A ring
    // 6 pixels wide beyond the error margin is barrier enough; SRM runs inside it.
    inside = InsideStrokeMask(grid, input.TheStroke, options.ErrorMarginPixels,
                              options.ErrorMarginPixels + 6.0);
    if (options.SeedOutsideStroke && options.DepthBound > 0.0)
    {
      result.DepthBounded = BoundZonesAlongView(grid, input.TheStroke.Camera,
                                                result.Constraints.Path, options.DepthBound, inside);
    }
    if (options.SeedOutsideStroke)
    {
      ForEachVoxel(count, [&](std::size_t v) {
        seeds[v] = inside[v] == RingZone ? std::uint8_t(BackgroundSeed) : seeds[v];
      });
    }
  }
  else if (options.SeedOutsideStroke)
  {
    // An open stroke's outside is its left: a band there beyond the margin is background.
    const std::vector<std::uint8_t> band =
      OutsideBandMask(grid, input.TheStroke, options.ErrorMarginPixels, 6.0);
    ForEachVoxel(count, [&](std::size_t v) {
      seeds[v] = band[v] == RingZone ? std::uint8_t(BackgroundSeed) : seeds[v];
    });
  }
  // An added stroke's region is caught on its own and united with the current result below.
  // (Seeding the current result as foreground would let the regions its solid filling touches
  // -- the CSF of a closed sulcus, and the dark layer it opens onto -- join the foreground, so
  // adding the same stroke again would grow the result.)
  if (input.Mode == CatchMode::Subtract)
  {
    // What stays of the current result (outside this stroke) must not be taken away.
    for (std::size_t v = 0; v < count; ++v)
    {
      const bool keep = (*input.CurrentMask)[v] && (inside.empty() || inside[v] != InsideZone);
      seeds[v] = keep ? std::uint8_t(BackgroundSeed) : seeds[v];
    }
  }
  const bool anyForeground =
    std::any_of(seeds.begin(), seeds.end(), [](std::uint8_t s) { return s == ForegroundSeed; });
  if (!anyForeground)
  {
    throw InputError(
      "no foreground constraint falls inside the volume: draw the stroke over the data");
  }
  clock.Lap("constraints");
  report(0.3, "sorting voxel pairs");

  // 5. Constrained SRM, on the grown inside of a closed stroke or on everything, and only
  // within the bounding box of that domain: arrays, pairs and union-find shrink with it.
  const Box box = inside.empty() ? Box::Whole(input.Dims) : Box::Around(inside, input.Dims);
  if (box.Empty())
  {
    throw InputError("the stroke encloses no voxel of the volume");
  }
  const std::array<int, 3> subDims = box.Size();
  std::vector<std::uint8_t> levels = CropQuantised(input.Grey, input.Dims, box, range);
  Release(input.Grey);
  const std::vector<std::uint8_t> subSeeds = Crop(seeds, input.Dims, box);
  Release(seeds);
  // The zones double as SRM's domain (OutsideZone is 0): the graph holds them, and they clip
  // the result to the stroke's inside below.
  std::vector<std::uint8_t> zones =
    inside.empty() ? std::vector<std::uint8_t>() : Crop(inside, input.Dims, box);
  Release(inside); // a byte per voxel of the whole volume, not needed beyond the box
  auto graph = std::make_unique<RegionMergingGraph>(std::move(levels), subDims, std::move(zones));
  const std::vector<std::uint8_t>& subInside = graph->DomainValues();
  clock.Lap("pairs");
  report(0.45, "region merging");

  auto segment = [&](double q) {
    RegionMergingOptions srm;
    srm.Q = q;
    srm.AssignUnseeded = options.AssignUnseeded && result.Lattice.Closed;
    // One Q: the pairs are freed as soon as SRM is done with them (a lower peak); a ladder
    // of Q shares them.
    RegionMergingResult merged = options.Q > 0.0 ? MergeRegions(std::move(*graph), subSeeds, srm)
                                                 : MergeRegions(*graph, subSeeds, srm);
    result.AssignedRegions = merged.Assigned;
    std::vector<std::uint8_t> mask = std::move(merged.Foreground);
    if (!subInside.empty())
    {
      ForEachVoxel(mask.size(),
                   [&](std::size_t v) { mask[v] = mask[v] && subInside[v] == InsideZone; });
    }
    return mask;
  };
  std::vector<std::uint8_t> subMask;
  if (options.Q > 0.0)
  {
    result.QUsed = options.Q;
    subMask = segment(options.Q);
  }
  else
  {
    std::vector<std::vector<std::uint8_t>> masks;
    for (std::size_t k = 0; k < options.CandidateQ.size(); ++k)
    {
      masks.push_back(segment(options.CandidateQ[k]));
      result.VoxelsPerQ.emplace_back(
        options.CandidateQ[k],
        static_cast<std::size_t>(std::count(masks.back().begin(), masks.back().end(), 1)));
      report(0.45 + 0.4 * double(k + 1) / options.CandidateQ.size(), "region merging");
    }
    if (masks.empty())
    {
      throw InputError("no Q to try: give a Q or candidate values");
    }
    const std::size_t chosen = ChooseStableQ(masks);
    result.QUsed = options.CandidateQ[chosen];
    subMask = std::move(masks[chosen]);
  }
  // The graph's grey levels (for the peel) and zones (for the clipping) serve the solid stage.
  graph->ReleasePairs();
  const std::vector<std::uint8_t>& peelLevels = graph->Intensities();
  clock.Lap("segmentation");

  if (!options.KeepHoles)
  {
    // A solid region (issue 14): cavities that open only through gaps narrower than about
    // twice the error margin close, the closing never reaches beyond the stroke, and what the
    // region then encloses in 3D is filled.
    report(0.85, "filling holes");
    DilationWorkspace workspace; // shared by the closing's two dilations and the peel's
    result.ClosedVoxels =
      CloseByBall(subMask, subDims, input.Spacing, result.BlurRadius, &workspace);
    if (!subInside.empty())
    {
      const std::size_t before = CountNonZero(subMask);
      ForEachVoxel(subMask.size(),
                   [&](std::size_t v) { subMask[v] = subMask[v] && subInside[v] == InsideZone; });
      result.ClosedVoxels -= before - CountNonZero(subMask);
    }
    result.FilledVoxels = FillEnclosedHoles(subMask, subDims);
    if (options.PeelBoundary)
    {
      // The dark shell (CSF, meninges, inner table of the skull) that the region took in front
      // of and behind the structure along the view, where no background seed bounds it: within
      // the error margin of the boundary, the boundary moves to the band's strongest edge.
      result.PeeledVoxels = PeelDarkBoundary(subMask, peelLevels, subDims, input.Spacing,
                                             result.BlurRadius, nullptr, &workspace);
    }
    clock.Lap("solid");
  }
  graph.reset();
  AssignLarge<std::uint8_t>(result.Mask, count, 0);
  Paste(subMask, box, input.Dims, result.Mask);

  // Corrections combine with the current result.
  if (input.Mode == CatchMode::Add)
  {
    for (std::size_t v = 0; v < count; ++v)
    {
      result.Mask[v] = result.Mask[v] || (*input.CurrentMask)[v];
    }
  }
  else if (input.Mode == CatchMode::Subtract)
  {
    for (std::size_t v = 0; v < count; ++v)
    {
      result.Mask[v] = (*input.CurrentMask)[v] && !result.Mask[v];
    }
  }
  result.Voxels = CountNonZero(result.Mask);
  report(1.0, "done");
  return result;
}
}
