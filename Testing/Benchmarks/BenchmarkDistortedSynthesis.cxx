// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// PVG::DistortedSynthesis at issue 13's sizes: the alpha shape of 10^5 points (<= 0.5 s), one
// graph cut of a 2 x 10^4-node overlap (<= 20 ms), a 256x256 output from a 128x128 exemplar
// (gimp-data's Paper/crinklepaper) with a curvy field (<= 10 s), the pixel method on the same
// exemplar and size beside it (its exemplar analysis included: a first synthesis), and a
// reference pass in the same run (vtkImageGaussianSmooth over a 256x256 RGB image) that gives
// the machine's speed at that moment.
#include "pvgAlphaShape.h"
#include "pvgDistortedSynthesis.h"
#include "pvgDistortionField.h"
#include "pvgGimpPattern.h"
#include "pvgGraphCut.h"
#include "pvgISI.h"
#include "pvgSynthesisVTK.h"
#include "pvgTextureSynthesis.h"

#include <vtkImageData.h>
#include <vtkImageGaussianSmooth.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <benchmark/benchmark.h>

#include <cmath>
#include <limits>
#include <random>

namespace
{
const char* Pattern = "Paper/crinklepaper.pat"; // 128 x 128 RGB

pvg::SynthesisImage Exemplar()
{
  const std::string path = pvg::FindGimpPattern(Pattern);
  return path.empty() ? pvg::SynthesisImage()
                      : pvg::SynthesisImageFromVTK(pvg::ReadExemplarImage(path), path);
}

// A jittered grid of about n points (pixel spacing, jitter +-0.2).
std::vector<double> Jittered(int side, std::uint32_t seed)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  std::vector<double> xy;
  for (int y = 0; y < side; ++y)
  {
    for (int x = 0; x < side; ++x)
    {
      xy.push_back(x + 0.5 + jitter(random));
      xy.push_back(y + 0.5 + jitter(random));
    }
  }
  return xy;
}

void BM_DistortedReferenceSmooth256(benchmark::State& state)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(256, 256, 1);
  vtkNew<vtkUnsignedCharArray> pixels;
  pixels->SetNumberOfComponents(3);
  pixels->SetNumberOfTuples(256 * 256);
  std::mt19937 random(1);
  for (vtkIdType i = 0; i < 256 * 256 * 3; ++i)
  {
    pixels->SetValue(i, static_cast<unsigned char>(random() % 256));
  }
  image->GetPointData()->SetScalars(pixels);
  for (auto _ : state)
  {
    vtkNew<vtkImageGaussianSmooth> smooth;
    smooth->SetInputData(image);
    smooth->SetDimensionality(2);
    smooth->SetStandardDeviations(2.0, 2.0);
    smooth->SetRadiusFactors(1.5, 1.5);
    smooth->Update();
    benchmark::DoNotOptimize(smooth->GetOutput()->GetScalarPointer());
  }
}

void BM_DistortedAlphaShape(benchmark::State& state)
{
  const std::vector<double> xy = Jittered(static_cast<int>(state.range(0)), 2);
  for (auto _ : state)
  {
    const pvg::AlphaShape shape(xy.data(), xy.size() / 2, 1.0);
    benchmark::DoNotOptimize(shape.Contains(10.0, 10.0));
  }
  state.SetLabel(std::to_string(xy.size() / 2) + " points");
}

// The seam graph of a 100 x 200 overlap (2 x 10^4 nodes, alpha-shape edges, costs from random
// colours), tied on its left and right columns; only the cut is timed. Arg 0: the seam's cut,
// the dual shortest path (pvg::MinimumCutPlanar); arg 1: PVG's Boykov-Kolmogorov
// (pvg::MinimumCut); arg 2: Boost's (pvg::MinimumCutBoost), the reference.
void BM_DistortedGraphCut(benchmark::State& state)
{
  const int method = static_cast<int>(state.range(0));
  const int w = 100, h = 200;
  std::vector<double> xy;
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      xy.push_back(x + 0.5);
      xy.push_back(y + 0.5);
    }
  }
  const pvg::AlphaShape shape(xy.data(), xy.size() / 2, 1.0);
  std::mt19937 random(3);
  std::vector<double> cost(xy.size() / 2);
  for (double& c : cost)
  {
    const double d = static_cast<double>(random() % 64);
    c = 3.0 * d * d;
  }
  std::vector<pvg::CutEdge> edges;
  for (const auto& e : shape.Edges())
  {
    edges.push_back({ e.first, e.second, cost[e.first] + cost[e.second] });
  }
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> source(cost.size(), 0.0), sink(cost.size(), 0.0);
  for (int y = 0; y < h; ++y)
  {
    source[static_cast<std::size_t>(y) * w] = inf;
    sink[static_cast<std::size_t>(y) * w + w - 1] = inf;
  }
  for (auto _ : state)
  {
    bool dual = false;
    const pvg::CutResult cut =
      method == 0 ? pvg::MinimumCutPlanar(cost.size(), xy, edges, source, sink, &dual)
      : method == 1 ? pvg::MinimumCut(cost.size(), edges, source, sink)
                    : pvg::MinimumCutBoost(cost.size(), edges, source, sink);
    benchmark::DoNotOptimize(cut.Value);
    if (method == 0 && !dual)
    {
      state.SkipWithError("the planar cut fell back to Boykov-Kolmogorov");
      break;
    }
  }
  const char* names[] = { "dual shortest path, ", "PVG Boykov-Kolmogorov, ",
                          "Boost Boykov-Kolmogorov, " };
  state.SetLabel(names[method] + std::to_string(cost.size()) + " nodes, " +
                 std::to_string(edges.size()) + " edges");
}

// Two arcs across the output: the curvy field of the documentation's example.
pvg::Curve Arc(double y0, double bulge)
{
  pvg::Curve curve;
  for (int i = 0; i <= 16; ++i)
  {
    const double x = 256.0 * i / 16;
    curve.push_back({ x, y0 - bulge * std::sin(3.14159265358979 * i / 16) });
  }
  return curve;
}

void BM_DistortedSynthesis256(benchmark::State& state)
{
  const pvg::SynthesisImage image = Exemplar();
  if (image.Empty())
  {
    state.SkipWithError("gimp-data is not installed");
    return;
  }
  const pvg::ISI exemplar = pvg::ISIFromImage(image, true);
  const bool curvy = state.range(0) != 0;
  const auto field = pvg::CurvyField(Arc(70, 40), Arc(230, 60), 256, 256, false);
  pvg::DistortedSynthesisOptions options;
  options.Width = 256;
  options.Height = 256;
  options.Seed = 1;
  options.Field = curvy ? field.get() : nullptr;
  int patches = 0;
  for (auto _ : state)
  {
    const pvg::DistortedSynthesisResult result =
      pvg::SynthesizeDistorted(exemplar, image.Width, image.Height, options);
    patches = result.CoveringPatches + result.RefinementPatches;
    benchmark::DoNotOptimize(result.Output.Points.data());
  }
  state.SetLabel(std::string(curvy ? "curvy field" : "no field") + ", " +
                 std::to_string(patches) + " patches");
}

void BM_DistortedPixelMethod256(benchmark::State& state)
{
  const pvg::SynthesisImage image = Exemplar();
  if (image.Empty())
  {
    state.SkipWithError("gimp-data is not installed");
    return;
  }
  pvg::SynthesisOptions options;
  options.Width = 256;
  options.Height = 256;
  options.Seed = 1;
  for (auto _ : state)
  {
    const pvg::TextureExemplar exemplar(image);
    const pvg::SynthesisResult result = pvg::SynthesizeTexture(exemplar, options);
    benchmark::DoNotOptimize(result.Output.Image.Values.data());
  }
  state.SetLabel("analysis + isotropic synthesis");
}
}

BENCHMARK(BM_DistortedReferenceSmooth256)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DistortedAlphaShape)->Arg(317)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_DistortedGraphCut)
  ->Arg(0)
  ->Arg(1)
  ->Arg(2)
  ->Unit(benchmark::kMillisecond)
  ->Iterations(5);
BENCHMARK(BM_DistortedSynthesis256)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_DistortedPixelMethod256)->Unit(benchmark::kMillisecond)->Iterations(1);
