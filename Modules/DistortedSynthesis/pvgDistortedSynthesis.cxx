// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgDistortedSynthesis.h"
#include "pvgTriangleScan.h"

#include "pvgAlphaShape.h"
#include "pvgError.h"
#include "pvgPatchDistortion.h"

#include <algorithm>
#include <array>
#include <memory>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <string>

namespace pvg
{
namespace
{
using Clock = std::chrono::steady_clock;
double Since(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Marks the pixel centres inside the triangles (closed) in `covered` (width x height).
void CoverTriangles(const double* p, const std::vector<std::size_t>& triangles, int width,
                    int height, std::vector<unsigned char>& covered)
{
  ScanTriangles(p, triangles, width, height,
                [&](int x, int y, std::size_t, std::size_t, std::size_t, double, double, double) {
                  covered[static_cast<std::size_t>(y) * width + x] = 1;
                });
}

// The output's points in square cells, rebuilt after every merge.
struct PointGrid
{
  double Cell = 8.0, Margin = 0.0;
  int NX = 0, NY = 0;
  std::vector<std::vector<std::size_t>> Cells;

  void Build(const ISI& isi, int width, int height, double cell, double margin)
  {
    this->Cell = cell;
    this->Margin = margin;
    this->NX = static_cast<int>(std::ceil((width + 2 * margin) / cell)) + 1;
    this->NY = static_cast<int>(std::ceil((height + 2 * margin) / cell)) + 1;
    this->Cells.assign(static_cast<std::size_t>(this->NX) * this->NY, {});
    for (std::size_t i = 0; i < isi.Size(); ++i)
    {
      this->Cells[this->CellOf(isi.Points[2 * i], isi.Points[2 * i + 1])].push_back(i);
    }
  }
  int Column(double x) const
  {
    return std::clamp(static_cast<int>(std::floor((x + this->Margin) / this->Cell)), 0,
                      this->NX - 1);
  }
  int Row(double y) const
  {
    return std::clamp(static_cast<int>(std::floor((y + this->Margin) / this->Cell)), 0,
                      this->NY - 1);
  }
  std::size_t CellOf(double x, double y) const
  {
    return static_cast<std::size_t>(this->Row(y)) * this->NX + this->Column(x);
  }
  template<typename F>
  void ForEachIn(double x0, double y0, double x1, double y1, F&& f) const
  {
    for (int r = this->Row(y0); r <= this->Row(y1); ++r)
    {
      for (int c = this->Column(x0); c <= this->Column(x1); ++c)
      {
        for (const std::size_t i : this->Cells[static_cast<std::size_t>(r) * this->NX + c])
        {
          f(i);
        }
      }
    }
  }
};

// Rows pinned: a point belongs to the band when its level lies in [0, 1], give or take half a
// row (the level at the nearest pixel centre).
bool InBand(double level, int rows)
{
  const double half = 0.5 / rows;
  return level >= -half && level <= 1.0 + half;
}

// The exemplar blocks (origins) a patch may take, by the level of their centre (32 bins):
// appendix A.3's constraint that the exemplar's rows follow the curves (figure A.6).
struct BlockBins
{
  static constexpr int Bins = 32;
  std::vector<std::vector<std::array<int, 2>>> ByLevel;

  BlockBins(const std::vector<double>* level, int w, int h, int size)
    : ByLevel(Bins)
  {
    // Usable pixels counted by a summed-area table, so that a block is checked in O(1).
    std::vector<int> sum(static_cast<std::size_t>(w + 1) * (h + 1), 0);
    for (int y = 0; y < h; ++y)
    {
      for (int x = 0; x < w; ++x)
      {
        const bool usable = !level || (*level)[static_cast<std::size_t>(y) * w + x] >= 0.0;
        sum[static_cast<std::size_t>(y + 1) * (w + 1) + x + 1] = (usable ? 1 : 0) +
          sum[static_cast<std::size_t>(y) * (w + 1) + x + 1] +
          sum[static_cast<std::size_t>(y + 1) * (w + 1) + x] -
          sum[static_cast<std::size_t>(y) * (w + 1) + x];
      }
    }
    auto at = [&](int x, int y) { return sum[static_cast<std::size_t>(y) * (w + 1) + x]; };
    for (int oy = 0; oy + size <= h; ++oy)
    {
      for (int ox = 0; ox + size <= w; ++ox)
      {
        if (at(ox + size, oy + size) - at(ox, oy + size) - at(ox + size, oy) + at(ox, oy) !=
            size * size)
        {
          continue;
        }
        const int cx = ox + size / 2, cy = oy + size / 2;
        const double l =
          level ? (*level)[static_cast<std::size_t>(cy) * w + cx] : (cy + 0.5) / h;
        this->ByLevel[std::clamp(static_cast<int>(l * Bins), 0, Bins - 1)].push_back({ ox, oy });
      }
    }
  }

  bool Empty() const
  {
    return std::all_of(this->ByLevel.begin(), this->ByLevel.end(),
                       [](const auto& b) { return b.empty(); });
  }

  // The non-empty bin nearest the level.
  const std::vector<std::array<int, 2>>& Nearest(double level) const
  {
    const int b = std::clamp(static_cast<int>(level * Bins), 0, Bins - 1);
    for (int d = 0;; ++d)
    {
      if (b - d >= 0 && !this->ByLevel[b - d].empty())
      {
        return this->ByLevel[b - d];
      }
      if (b + d < Bins && !this->ByLevel[b + d].empty())
      {
        return this->ByLevel[b + d];
      }
    }
  }
};
}

DistortedSynthesisResult SynthesizeDistorted(const ISI& exemplar, int exemplarWidth,
                                             int exemplarHeight,
                                             const DistortedSynthesisOptions& options)
{
  if (exemplar.Size() == 0 || exemplarWidth <= 0 || exemplarHeight <= 0 ||
      exemplar.Size() != static_cast<std::size_t>(exemplarWidth) * exemplarHeight)
  {
    throw InputError("the exemplar is empty or not the ISI of a whole image");
  }
  if (options.Width <= 0 || options.Height <= 0)
  {
    throw InputError("the output size must be positive (got " + std::to_string(options.Width) +
                     "x" + std::to_string(options.Height) + ")");
  }
  if (options.Width > 16384 || options.Height > 16384)
  {
    throw InputError("the output size is at most 16384x16384");
  }
  if (options.PatchSize < 4 || options.PatchSize > 512)
  {
    throw InputError("the patch size must be from 4 to 512 pixels");
  }
  if (!(options.AlphaFactor >= 0.75 && options.AlphaFactor <= 4.0))
  {
    throw InputError("the alpha factor must be from 0.75 to 4 (a unit grid needs 0.71)");
  }
  if (!(options.Gamma >= 0.0) || options.Iterations < 0 || options.Iterations > 20 ||
      options.Candidates < 1 || options.Candidates > 4096)
  {
    throw InputError("gamma must be >= 0, iterations 0 to 20, candidates 1 to 4096");
  }
  const UniformField identity;
  const DistortionField& field = options.Field ? *options.Field : identity;
  const int size = std::min({ options.PatchSize, exemplarWidth, exemplarHeight });
  if (size < 4)
  {
    throw InputError("the exemplar must be at least 4x4 pixels");
  }
  const std::size_t exemplarPixels = static_cast<std::size_t>(exemplarWidth) * exemplarHeight;
  const std::size_t outputPixels = static_cast<std::size_t>(options.Width) * options.Height;
  if ((options.TargetLevel && options.TargetLevel->size() != outputPixels) ||
      (options.Mask && options.Mask->size() != outputPixels) ||
      (options.ExemplarLevel && options.ExemplarLevel->size() != exemplarPixels))
  {
    throw InputError("a level map does not have one value per pixel");
  }
  // Constrained blocks (kiwi constraint, or an exemplar with unusable pixels).
  std::unique_ptr<BlockBins> blocks;
  if (options.TargetLevel || options.ExemplarLevel)
  {
    blocks = std::make_unique<BlockBins>(options.ExemplarLevel, exemplarWidth, exemplarHeight,
                                         size);
    if (blocks->Empty())
    {
      throw InputError("no " + std::to_string(size) + "x" + std::to_string(size) +
                       " block of the exemplar lies wholly in its usable part");
    }
    if (!options.TargetLevel)
    {
      // Usable blocks only, any level: one bin.
      for (int b = 1; b < BlockBins::Bins; ++b)
      {
        auto& all = blocks->ByLevel[0];
        all.insert(all.end(), blocks->ByLevel[b].begin(), blocks->ByLevel[b].end());
        blocks->ByLevel[b].clear();
      }
    }
  }
  const PatchGeometry geometry(size);
  // Rows pinned: the level and its gradient (central differences) at a position.
  const bool pinned = options.TargetLevel && !options.ExemplarLevel;
  auto levelAt = [&](double x, double y, double* gx, double* gy) {
    const int px = std::clamp(static_cast<int>(x), 0, options.Width - 1);
    const int py = std::clamp(static_cast<int>(y), 0, options.Height - 1);
    const auto at = [&](int i, int j) {
      return (*options.TargetLevel)[static_cast<std::size_t>(j) * options.Width + i];
    };
    if (gx && gy)
    {
      const int xa = std::max(px - 1, 0), xb = std::min(px + 1, options.Width - 1);
      const int ya = std::max(py - 1, 0), yb = std::min(py + 1, options.Height - 1);
      *gx = xb > xa ? (at(xb, py) - at(xa, py)) / (xb - xa) : 0.0;
      *gy = yb > ya ? (at(px, yb) - at(px, ya)) / (yb - ya) : 0.0;
    }
    return at(px, py);
  };
  // The levels of the blocks' centres span [low, high] (rows pinned).
  const double lowLevel = (size / 2 + 0.5) / exemplarHeight;
  const double highLevel = (exemplarHeight - size + size / 2 + 0.5) / exemplarHeight;
  const int width = options.Width, height = options.Height;
  DistortedSynthesisResult result;
  const double alpha = options.AlphaFactor * field.MaxScale();
  result.Alpha = alpha;
  result.Output.Channels = exemplar.Channels;
  ISI& out = result.Output;
  std::vector<SeamNode>& seams = result.Seams;
  std::vector<unsigned char> covered(static_cast<std::size_t>(width) * height, 0);
  std::size_t cursor = 0;
  if (options.Mask)
  {
    for (std::size_t i = 0; i < covered.size(); ++i)
    {
      covered[i] = (*options.Mask)[i] ? 0 : 1; // not to be covered
    }
  }
  if (pinned)
  {
    for (std::size_t i = 0; i < covered.size(); ++i)
    {
      const double l = (*options.TargetLevel)[i];
      covered[i] = covered[i] || !(l >= 0.0 && l <= 1.0); // outside the band: not synthesized
    }
  }
  std::mt19937_64 random(options.Seed);
  std::uniform_int_distribution<int> pickX(0, exemplarWidth - size);
  std::uniform_int_distribution<int> pickY(0, exemplarHeight - size);
  PointGrid grid;
  const double cell = std::max(4.0, 2.0 * alpha);
  grid.Build(out, width, height, cell, 4.0 * alpha);
  PatchDistortionOptions distortion;
  distortion.Gamma = options.Gamma;
  distortion.Iterations = options.Iterations;
  const int channels = exemplar.Channels;
  double energySum = 0.0;
  int patches = 0;
  int refinementTarget = -1;

  // One patch centred at (cx, cy); `refine` ties its centre to it.
  auto place = [&](double cx, double cy, bool refine) {
    if (pinned)
    {
      // Move the centre along the level's gradient until a block's centre level matches.
      for (int step = 0; step < 3; ++step)
      {
        double gx = 0.0, gy = 0.0;
        const double l = levelAt(cx, cy, &gx, &gy);
        const double target = std::clamp(l, lowLevel, highLevel);
        const double g2 = gx * gx + gy * gy;
        if (target == l || !(g2 > 0.0))
        {
          break;
        }
        cx += (target - l) * gx / g2;
        cy += (target - l) * gy / g2;
      }
    }
    auto start = Clock::now();
    const DistortedPatch distorted = DistortPatch(geometry, field, cx, cy, distortion);
    result.DistortSeconds += Since(start);
    energySum += distorted.MeanEnergy;
    start = Clock::now();
    // Patch points inside the output grown by alpha.
    std::vector<std::size_t> inside;
    double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
    for (std::size_t j = 0; j < distorted.Positions.size() / 2; ++j)
    {
      const double x = distorted.Positions[2 * j], y = distorted.Positions[2 * j + 1];
      if (x >= -alpha && x <= width + alpha && y >= -alpha && y <= height + alpha &&
          (!pinned || InBand(levelAt(x, y, nullptr, nullptr), exemplarHeight)))
      {
        inside.push_back(j);
        x0 = std::min(x0, x);
        x1 = std::max(x1, x);
        y0 = std::min(y0, y);
        y1 = std::max(y1, y);
      }
    }
    if (inside.empty())
    {
      return;
    }
    // The synthesized points near the patch.
    const double margin = 3.0 * alpha;
    ISI old;
    old.Channels = channels;
    std::vector<std::size_t> globalOf;
    grid.ForEachIn(x0 - margin, y0 - margin, x1 + margin, y1 + margin, [&](std::size_t i) {
      const double x = out.Points[2 * i], y = out.Points[2 * i + 1];
      if (x >= x0 - margin && x <= x1 + margin && y >= y0 - margin && y <= y1 + margin)
      {
        old.AppendFrom(out, i, x, y);
        globalOf.push_back(i);
      }
    });
    // Sub-patch matching: the nearest synthesized point within alpha of each patch point.
    std::vector<std::pair<std::size_t, std::size_t>> overlap; // (patch point, old local index)
    if (!old.Points.empty())
    {
      PointGrid local;
      local.Build(old, width, height, cell, 4.0 * alpha + margin);
      for (const std::size_t j : inside)
      {
        const double x = distorted.Positions[2 * j], y = distorted.Positions[2 * j + 1];
        double best = alpha * alpha;
        std::size_t nearest = old.Size();
        local.ForEachIn(x - alpha, y - alpha, x + alpha, y + alpha, [&](std::size_t k) {
          const double dx = old.Points[2 * k] - x, dy = old.Points[2 * k + 1] - y;
          if (dx * dx + dy * dy <= best)
          {
            best = dx * dx + dy * dy;
            nearest = k;
          }
        });
        if (nearest < old.Size())
        {
          overlap.emplace_back(j, nearest);
        }
      }
    }
    // Candidate blocks: anywhere, or among those of the level wanted at the centre.
    const std::vector<std::array<int, 2>>* allowed = nullptr;
    if (blocks)
    {
      double level = 0.0;
      if (options.TargetLevel)
      {
        const int px = std::clamp(static_cast<int>(cx), 0, width - 1);
        const int py = std::clamp(static_cast<int>(cy), 0, height - 1);
        level = std::clamp((*options.TargetLevel)[static_cast<std::size_t>(py) * width + px],
                           0.0, 1.0);
      }
      allowed = &blocks->Nearest(level);
    }
    auto pick = [&](int& ox, int& oy) {
      if (allowed)
      {
        const auto& b = (*allowed)[std::uniform_int_distribution<std::size_t>(
          0, allowed->size() - 1)(random)];
        ox = b[0];
        oy = b[1];
      }
      else
      {
        ox = pickX(random);
        oy = pickY(random);
      }
    };
    int bestX = 0, bestY = 0;
    pick(bestX, bestY);
    if (!overlap.empty())
    {
      double bestCost = std::numeric_limits<double>::infinity();
      for (int c = 0; c < options.Candidates; ++c)
      {
        int ox = bestX, oy = bestY;
        if (c > 0)
        {
          pick(ox, oy);
        }
        double cost = 0.0;
        for (const auto& [j, k] : overlap)
        {
          const std::size_t pixel = static_cast<std::size_t>(oy + j / size) * exemplarWidth +
            static_cast<std::size_t>(ox + j % size);
          for (int ch = 0; ch < channels; ++ch)
          {
            const double d = static_cast<double>(exemplar.Colours[pixel * channels + ch]) -
              old.Colours[k * channels + ch];
            cost += d * d;
          }
          if (cost >= bestCost)
          {
            break;
          }
        }
        if (cost < bestCost)
        {
          bestCost = cost;
          bestX = ox;
          bestY = oy;
        }
      }
    }
    ISI patch;
    patch.Channels = channels;
    for (const std::size_t j : inside)
    {
      const std::size_t pixel = static_cast<std::size_t>(bestY + j / size) * exemplarWidth +
        static_cast<std::size_t>(bestX + j % size);
      patch.AppendFrom(exemplar, pixel, distorted.Positions[2 * j], distorted.Positions[2 * j + 1]);
    }
    result.MatchSeconds += Since(start);

    start = Clock::now();
    StitchOptions stitchOptions;
    stitchOptions.Alpha = alpha;
    const double r = 0.5 * size * field.Scale(cx, cy);
    if (refine)
    {
      stitchOptions.CentreX = cx;
      stitchOptions.CentreY = cy;
      stitchOptions.CentreRadius = r / 3.0;
    }
    std::vector<double> queries;
    std::vector<std::size_t> queried;
    for (std::size_t s = 0; s < seams.size(); ++s)
    {
      if (seams[s].X >= x0 - alpha && seams[s].X <= x1 + alpha && seams[s].Y >= y0 - alpha &&
          seams[s].Y <= y1 + alpha)
      {
        queries.push_back(seams[s].X);
        queries.push_back(seams[s].Y);
        queried.push_back(s);
      }
    }
    stitchOptions.Queries = &queries;
    const StitchResult stitch = StitchISIs(old, patch, stitchOptions);
    result.StitchSeconds += Since(start);
    result.SeamCost += std::isfinite(stitch.CutCost) ? stitch.CutCost : 0.0;
    if (stitch.GraphNodes > 0)
    {
      ++result.Cuts;
      result.DualCuts += stitch.DualCut ? 1 : 0;
    }

    start = Clock::now();
    std::vector<unsigned char> keep(out.Size(), 1);
    for (std::size_t k = 0; k < old.Size(); ++k)
    {
      keep[globalOf[k]] = stitch.KeepOld[k];
    }
    out.Keep(keep);
    for (std::size_t j = 0; j < patch.Size(); ++j)
    {
      if (stitch.KeepNew[j])
      {
        out.AppendFrom(patch, j, patch.Points[2 * j], patch.Points[2 * j + 1]);
      }
    }
    std::vector<unsigned char> keepSeam(seams.size(), 1);
    for (std::size_t q = 0; q < queried.size(); ++q)
    {
      keepSeam[queried[q]] = !stitch.QueriesInNew[q];
    }
    std::vector<SeamNode> remaining;
    for (std::size_t s = 0; s < seams.size(); ++s)
    {
      if (keepSeam[s])
      {
        remaining.push_back(seams[s]);
      }
    }
    remaining.insert(remaining.end(), stitch.Seam.begin(), stitch.Seam.end());
    seams.swap(remaining);
    CoverTriangles(patch.Points.data(), stitch.NewTriangles, width, height, covered);
    grid.Build(out, width, height, cell, 4.0 * alpha);
    result.MergeSeconds += Since(start);
    ++patches;
  };

  bool going = true;
  // Covering: the first uncovered pixel in scan order gets a patch reaching up and left of it.
  while (going)
  {
    while (cursor < covered.size() && covered[cursor])
    {
      ++cursor;
    }
    if (cursor == covered.size())
    {
      break;
    }
    const double ux = static_cast<double>(cursor % width) + 0.5;
    const double uy = static_cast<double>(cursor / width) + 0.5;
    const double r = 0.5 * size * field.Scale(ux, uy);
    // Centres on pixel centres: with no distortion every point lands on the output's grid.
    const double cx = std::floor(ux + 0.5 * r) + 0.5, cy = std::floor(uy + 0.5 * r) + 0.5;
    place(cx, cy, false);
    covered[cursor] = 1; // a patch that could not cover it (clipped away) does not stall the scan
    ++result.CoveringPatches;
    if (options.PatchDone && !options.PatchDone(out, patches))
    {
      going = false;
      result.Aborted = true;
    }
  }
  refinementTarget =
    options.RefinementPatches >= 0 ? options.RefinementPatches : result.CoveringPatches / 4;
  // Refinement: patches over the seam node of largest cost.
  while (going && result.RefinementPatches < refinementTarget && !seams.empty())
  {
    std::size_t worst = 0;
    for (std::size_t s = 1; s < seams.size(); ++s)
    {
      if (seams[s].Cost > seams[worst].Cost)
      {
        worst = s;
      }
    }
    const SeamNode node = seams[worst];
    seams.erase(seams.begin() + static_cast<std::ptrdiff_t>(worst));
    if (!(node.Cost > 0.0))
    {
      break; // every remaining seam is invisible
    }
    place(std::floor(node.X) + 0.5, std::floor(node.Y) + 0.5, true);
    ++result.RefinementPatches;
    if (options.PatchDone && !options.PatchDone(out, patches))
    {
      going = false;
      result.Aborted = true;
    }
  }
  result.MeanDistortionEnergy = patches ? energySum / patches : 0.0;
  const auto start = Clock::now();
  const AlphaShape shape(out.Points.data(), out.Size(), alpha);
  result.Triangles = shape.Triangles();
  std::vector<unsigned char> final(covered.size(), 0);
  CoverTriangles(out.Points.data(), result.Triangles, width, height, final);
  std::size_t count = 0;
  for (const unsigned char c : final)
  {
    count += c;
  }
  result.CoveredFraction = static_cast<double>(count) / final.size();
  result.ShapeSeconds = Since(start);
  return result;
}
}
