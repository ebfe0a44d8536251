// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// PVG::TextureSynthesis at the size of an illustration's section (300x300), from a real GIMP
// pattern (Stone/granite1, 100x100, and Wood/walnut, 128x128, when gimp-data is installed).
// Issue 11's budget: isotropic <= 0.5 s, layered <= 1.5 s, the coarse preview <= 0.1 s. The
// exemplar's analysis (pyramid and k-coherence sets) is timed on its own: it is done once per
// reference, not per section. A reference pass in the same run, vtkImageGaussianSmooth over a
// 300x300 RGB image, gives the machine's speed at that moment (the machine is shared).
#include "pvgGimpPattern.h"
#include "pvgSynthesisVTK.h"
#include "pvgTextureSynthesis.h"

#include <vtkImageData.h>
#include <vtkImageGaussianSmooth.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <random>

namespace
{
const char* Patterns[] = { "Stone/granite1.pat", "Wood/walnut.pat" };

pvg::SynthesisImage Reference(int which)
{
  const std::string path = pvg::FindGimpPattern(Patterns[which]);
  if (path.empty())
  {
    return {};
  }
  return pvg::SynthesisImageFromVTK(pvg::ReadExemplarImage(path), path);
}

pvg::SynthesisImage Ramp(int w, int h, bool radial)
{
  pvg::SynthesisImage c(w, h, 1);
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      c.Pixel(x, y)[0] = radial
        ? std::min(1.0f, std::hypot(x - 0.5f * w, y - 0.5f * h) / (0.5f * w))
        : (y + 0.5f) / h;
    }
  }
  return c;
}

void BM_ExemplarAnalysis(benchmark::State& state)
{
  const pvg::SynthesisImage ref = Reference(static_cast<int>(state.range(0)));
  if (ref.Empty())
  {
    state.SkipWithError("gimp-data is not installed");
    return;
  }
  for (auto _ : state)
  {
    const pvg::TextureExemplar exemplar(ref);
    benchmark::DoNotOptimize(exemplar.Level(0).Similar.data());
  }
  state.SetLabel(Patterns[state.range(0)]);
}

// range(0): pattern; range(1): 0 isotropic, 1 layered, 2 coarse preview (isotropic).
void BM_Synthesis300(benchmark::State& state)
{
  const int which = static_cast<int>(state.range(0));
  const int mode = static_cast<int>(state.range(1));
  const pvg::SynthesisImage ref = Reference(which);
  if (ref.Empty())
  {
    state.SkipWithError("gimp-data is not installed");
    return;
  }
  const pvg::SynthesisImage refControl = Ramp(ref.Width, ref.Height, false);
  const pvg::SynthesisImage target = Ramp(300, 300, true);
  const pvg::TextureExemplar exemplar(ref, {}, mode == 1 ? &refControl : nullptr);
  pvg::SynthesisOptions options;
  options.Width = 300;
  options.Height = 300;
  options.Seed = 1;
  options.TargetControl = mode == 1 ? &target : nullptr;
  options.FinestLevel = mode == 2 ? exemplar.Levels() - 1 : 0;
  for (auto _ : state)
  {
    const pvg::SynthesisResult r = pvg::SynthesizeTexture(exemplar, options);
    benchmark::DoNotOptimize(r.Output.Source.data());
    state.counters["exhaustive"] = static_cast<double>(r.ExhaustiveSearches);
  }
  static const char* modes[] = { "isotropic", "layered", "coarse preview" };
  state.SetLabel(std::string(Patterns[which]) + " " + modes[mode]);
}

// The reference pass: a Gaussian smoothing (standard deviation 2, radius factor 1.5) of a
// 300x300 RGB image, VTK's own multi-threaded imaging code.
void BM_ReferenceGaussianSmooth300(benchmark::State& state)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(300, 300, 1);
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(300 * 300);
  std::mt19937 random(1);
  for (vtkIdType i = 0; i < 300 * 300 * 3; ++i)
  {
    rgb->SetValue(i, static_cast<unsigned char>(random()));
  }
  image->GetPointData()->SetScalars(rgb);
  vtkNew<vtkImageGaussianSmooth> smooth;
  smooth->SetInputData(image);
  smooth->SetDimensionality(2);
  smooth->SetStandardDeviations(2.0, 2.0);
  smooth->SetRadiusFactors(1.5, 1.5);
  for (auto _ : state)
  {
    smooth->Modified();
    smooth->Update();
    benchmark::DoNotOptimize(smooth->GetOutput()->GetScalarPointer());
  }
}
}

BENCHMARK(BM_ReferenceGaussianSmooth300)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ExemplarAnalysis)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Synthesis300)
  ->Args({ 0, 0 })
  ->Args({ 0, 1 })
  ->Args({ 0, 2 })
  ->Args({ 1, 0 })
  ->Args({ 1, 1 })
  ->Args({ 1, 2 })
  ->Unit(benchmark::kMillisecond);
