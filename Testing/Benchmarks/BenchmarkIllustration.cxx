// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// PVG::Illustration: one cut of a model at the dissertation's resolution (pixel 1/300 of the
// model's size), the section about 300x300. Issue 11's budget on this machine: isotropic <= 0.5
// s, layered <= 1.5 s, the coarse preview <= 0.1 s. Models: the shipped egg's white
// (Data/Illustration/egg-white.ply) alone, textured isotropic (gimp-data's Paper/crinklepaper) or
// layered (the ITK example cryosection between two strokes, depth 0 on the surface and 1 on a
// line through the middle) or oriented (gimp-data's Animal/leather, flow along the stroke,
// issue 11's budget 1.5 s); and the whole egg (white and yolk). What one cut costs is timed
// apart from what a model costs once (reading, exemplar analysis, the depth field's solve):
// section = grid + synthesis of every region; cut = the CGAL cut of every region's mesh.
// The reference pass is BM_ReferenceGaussianSmooth300 (BenchmarkTextureSynthesis.cxx): run it
// in the same command.
#include "pvgDataLocator.h"
#include "pvgError.h"
#include "pvgIllustrationModel.h"
#include "pvgIllustrationSection.h"
#include "pvgJsonFormats.h"
#include "pvgAtomicFile.h"
#include "pvgMeshCut.h"
#include "pvgStrokeCutSurface.h"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>

namespace
{
const char* Isotropic = R"({"type": "isotropic", "image": "gimp:Paper/crinklepaper.pat",
 "rect": [0, 0, 128, 128]})";
const char* Layered = R"({"type": "layered", "image": "data:VisibleWomanHeadSlice.png",
 "image_upper": [[28, 128], [50, 150], [71, 157], [92, 150], [114, 128]],
 "image_lower": [[40, 118], [56, 135], [71, 140], [86, 135], [102, 118]],
 "upper": {"surface": "white"}, "lower": {"polyline": [[0, -0.05, 0], [0, 0.05, 0]]}})";
// Oriented: gimp-data's Animal/leather (red, cellular: muscle fibres across) as the fibres'
// cross-section, the flow along y (the stroke's direction: the section runs along the fibres)
// from four arrows spanning the egg (a 3D thin-plate per component).
const char* Oriented = R"({"type": "oriented", "image": "gimp:Animal/leather.pat",
 "rect": [0, 0, 64, 64], "arrows": [
  {"at": [0.3, 0.3, 0.3], "direction": [0.2, 1, 0]}, {"at": [-0.3, -0.3, 0.3], "direction": [0, 1, 0]},
  {"at": [-0.3, 0.3, -0.3], "direction": [-0.2, 1, 0.1]}, {"at": [0.3, -0.3, -0.3], "direction": [0, 1, 0.2]}]})";

std::unique_ptr<pvg::IllustrationModel> Model(int which)
{
  const std::string data = pvg::ProjectDataDirectory() + "/Illustration";
  std::string text;
  if (which < 2 || which == 3)
  {
    text = std::string(R"({"format": "pvg-illustration", "version": 1, "regions": [)") +
      R"({"name": "white", "mesh": "egg-white.ply", "texture": )" +
      (which == 0 ? Isotropic : which == 1 ? Layered : Oriented) + "}]}";
  }
  else
  {
    text = pvg::ReadTextFile(data + "/egg.json");
  }
  return std::make_unique<pvg::IllustrationModel>(
    pvg::ParseIllustrationModel(text, "benchmark model", data));
}

// state.range(0): 0 isotropic, 1 layered, 2 the egg, 3 oriented; range(1): 1 for the coarse preview.
void BM_IllustrationSection(benchmark::State& state)
{
  std::unique_ptr<pvg::IllustrationModel> model;
  pvg::Stroke stroke;
  try
  {
    model = Model(static_cast<int>(state.range(0)));
    stroke = pvg::ReadStrokeFile(pvg::ProjectDataDirectory() + "/Illustration/egg-cut.json");
  }
  catch (const pvg::Error& e)
  {
    state.SkipWithError(e.what()); // gimp-data or insighttoolkit5-examples missing
    return;
  }
  pvg::IllustrationOptions options;
  options.Coarse = state.range(1) != 0;
  const pvg::PreparedIllustration prepared(*model, options);
  std::size_t pixels = 0;
  for (auto _ : state)
  {
    const pvg::SectionGrid grid(*model, stroke, options.Section);
    const pvg::IllustrationSection section = pvg::SynthesizeSection(prepared, grid, stroke);
    pixels = static_cast<std::size_t>(section.Width) * section.Height;
    benchmark::DoNotOptimize(section.Colour.Values.data());
  }
  state.counters["section_pixels"] = static_cast<double>(pixels);
}

void BM_IllustrationCut(benchmark::State& state)
{
  std::unique_ptr<pvg::IllustrationModel> model;
  pvg::Stroke stroke;
  try
  {
    model = Model(2);
    stroke = pvg::ReadStrokeFile(pvg::ProjectDataDirectory() + "/Illustration/egg-cut.json");
  }
  catch (const pvg::Error& e)
  {
    state.SkipWithError(e.what());
    return;
  }
  std::vector<const pvg::SolidMesh*> solids;
  for (const auto& r : model->Regions)
  {
    solids.push_back(&r.Solid);
  }
  const auto bounds = model->Bounds();
  for (auto _ : state)
  {
    const pvg::CutResult cut =
      pvg::CutSolids(solids, pvg::SweptStrokeSurface(stroke, bounds.data()), "stroke");
    benchmark::DoNotOptimize(cut.Pieces.data());
  }
}

void BM_IllustrationPrepare(benchmark::State& state)
{
  for (auto _ : state)
  {
    try
    {
      const auto model = Model(static_cast<int>(state.range(0)));
      const pvg::PreparedIllustration prepared(*model, pvg::IllustrationOptions());
      benchmark::DoNotOptimize(&prepared);
    }
    catch (const pvg::Error& e)
    {
      state.SkipWithError(e.what());
      return;
    }
  }
}
}

BENCHMARK(BM_IllustrationSection)
  ->Args({ 0, 0 })
  ->Args({ 1, 0 })
  ->Args({ 2, 0 })
  ->Args({ 3, 0 })
  ->Args({ 0, 1 })
  ->Args({ 1, 1 })
  ->Args({ 2, 1 })
  ->Args({ 3, 1 })
  ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_IllustrationCut)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_IllustrationPrepare)->Arg(0)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond);
