// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgDistortedSynthesis.h"
#include "pvgTriangleScan.h"

#include "pvgAlphaShape.h"
#include "pvgError.h"
#include "pvgPatchDistortion.h"

#include <algorithm>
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
  const PatchGeometry geometry(size);
  const int width = options.Width, height = options.Height;
  DistortedSynthesisResult result;
  const double alpha = options.AlphaFactor * field.MaxScale();
  result.Alpha = alpha;
  result.Output.Channels = exemplar.Channels;
  ISI& out = result.Output;
  std::vector<SeamNode>& seams = result.Seams;
  std::vector<unsigned char> covered(static_cast<std::size_t>(width) * height, 0);
  std::size_t cursor = 0;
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
      if (x >= -alpha && x <= width + alpha && y >= -alpha && y <= height + alpha)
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
    int bestX = pickX(random), bestY = pickY(random);
    if (!overlap.empty())
    {
      double bestCost = std::numeric_limits<double>::infinity();
      for (int c = 0; c < options.Candidates; ++c)
      {
        const int ox = c == 0 ? bestX : pickX(random), oy = c == 0 ? bestY : pickY(random);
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
