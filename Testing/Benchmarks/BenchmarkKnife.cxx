// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// PVG::Knife, sized like the budgets on the 2-core machine: a knife cut of a closed
// 100k-triangle mesh (<= 150 ms; skin peel and normal mode), putting the knife (the depth image
// and its distance transform, once per put), the preview under the moving knife (<= 30 ms per
// mouse move at 100k), and the deformation (>= 30 updates a second at 50k: one update is
// every vertex turned and written into the vtkPoints a renderer draws). Reference pass in the
// same run: vtkClipPolyData of the same mesh by the knife's plane. Textured caps: the cut's caps
// refined and coloured by a volume through a preset.
#include "pvgCuttingTestMeshes.h"
#include "pvgKnifeCapTexture.h"
#include "pvgKnifeDeformation.h"
#include "pvgKnifePath.h"
#include "pvgKnifePreview.h"
#include "pvgKnifeSession.h"
#include "pvgKnifeVolumeColours.h"
#include "pvgMeshCut.h"
#include "pvgPolyDataMesh.h"
#include "pvgSolidMesh.h"

#include "vtkClipPolyData.h"
#include "vtkNew.h"
#include "vtkPlane.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>

namespace
{
using namespace pvg;

struct KnifeModel
{
  IndexedMesh Mesh;
  std::unique_ptr<SolidMesh> Solid;
  vtkSmartPointer<vtkPolyData> Data;
};

/// 224 x 224: a UV sphere of 99,904 triangles; 158 x 158: 49,612.
KnifeModel& Sphere(int rings)
{
  static std::map<int, std::unique_ptr<KnifeModel>> models;
  auto& model = models[rings];
  if (!model)
  {
    model = std::make_unique<KnifeModel>();
    model->Mesh = test::Sphere(1.0, rings, rings);
    model->Solid = std::make_unique<SolidMesh>(SolidMesh::FromIndexedMesh(model->Mesh, "sphere"));
    model->Data = vtkSmartPointer<vtkPolyData>::New();
    IndexedMeshToPolyData(model->Mesh, model->Data);
  }
  return *model;
}

/// The knife of the test scenarios, put by a click at (px, py) on the front of the unit sphere
/// with the view along -z: skin peel (0.6, 0.45; r = 0.15) or normal mode (0.4, 0.6).
KnifeFrame Put(bool peel)
{
  const double px = peel ? 0.6 : 0.4, py = peel ? 0.45 : 0.6;
  const Vec3 front{ px, py, std::sqrt(1 - px * px - py * py) };
  return ClickFrame(test::TopCamera({ 0, 0, 0 }, 1.5), front);
}

void BM_KnifeCut(benchmark::State& state)
{
  const bool peel = state.range(0) == 0;
  KnifeModel& model = Sphere(224);
  KnifePathOptions options;
  options.XSegments = static_cast<int>(state.range(1));
  options.SurfacePixels = static_cast<double>(state.range(2));
  KnifeFrame frame = Put(peel);
  if (state.range(0) == 2)
  {
    // Oriented by a diagonal drag: the knife's x runs oblique to the world's axes.
    frame = OrientedFrame(test::TopCamera({ 0, 0, 0 }, 1.5), frame.Origin, 90.0, 60.0);
  }
  KnifePath path(model.Mesh, frame, options);
  path.AdvanceTo(peel ? 1.2 : 0.8);
  std::size_t pieces = 0;
  for (auto _ : state)
  {
    const IndexedMesh surface = path.CuttingSurface(path.Finished());
    const CutResult cut = CutSolids({ model.Solid.get() }, surface);
    pieces = cut.Pieces.size();
    benchmark::DoNotOptimize(pieces);
  }
  state.SetLabel(KnifeModeName(path.Mode()));
  state.counters["triangles"] = static_cast<double>(model.Solid->NumberOfTriangles());
  state.counters["pieces"] = static_cast<double>(pieces);
}
// Arguments: knife (0 skin peel, 1 normal, 2 oblique), segments along x, path spacing in pixels.
BENCHMARK(BM_KnifeCut)
  ->ArgsProduct({ { 0, 1, 2 }, { 1, 4, 8 }, { 4 } })
  ->Unit(benchmark::kMillisecond)->UseRealTime();

/// Putting the knife: the model rendered along its x, the distance transform, mode and r.
void BM_KnifePut(benchmark::State& state)
{
  KnifeModel& model = Sphere(224);
  for (auto _ : state)
  {
    KnifePath path(model.Mesh, Put(true));
    benchmark::DoNotOptimize(path.Radius());
  }
}
BENCHMARK(BM_KnifePut)->Unit(benchmark::kMillisecond)->UseRealTime();

/// One mouse move of 4 pixels (0.02 world units): the blade advanced, the path finished as a
/// release would, and the section curve under it computed.
void BM_KnifePreview(benchmark::State& state)
{
  KnifeModel& model = Sphere(224);
  std::unique_ptr<KnifePath> path;
  std::unique_ptr<KnifePreview> preview;
  double s = 0.0;
  std::size_t segments = 0;
  for (auto _ : state)
  {
    if (!path || s > 2.5)
    {
      state.PauseTiming();
      path = std::make_unique<KnifePath>(model.Mesh, Put(true));
      preview = std::make_unique<KnifePreview>(model.Mesh, path->Frame());
      s = 0.0;
      state.ResumeTiming();
    }
    s += 0.02;
    path->AdvanceTo(s);
    Polyline2 swept;
    path->CuttingSurface(path->Finished(), &swept);
    segments = preview->Section(swept).size();
    benchmark::DoNotOptimize(segments);
  }
  state.counters["segments"] = static_cast<double>(segments);
}
BENCHMARK(BM_KnifePreview)->Unit(benchmark::kMillisecond)->UseRealTime();

/// One deformation update at 50k triangles: every vertex of the flap turned and copied into
/// the vtkPoints of its polydata.
void BM_KnifeDeformation(benchmark::State& state)
{
  KnifeModel& model = Sphere(158);
  KnifePath path(model.Mesh, Put(false));
  path.AdvanceTo(0.8);
  Polyline2 swept;
  const IndexedMesh surface = path.CuttingSurface(path.Finished(), &swept);
  const CutResult cut = CutSolids({ model.Solid.get() }, surface);
  // The larger part turns: the heavier update.
  const CutPiece* part = &cut.Pieces[0];
  for (const CutPiece& piece : cut.Pieces)
  {
    part = piece.Volume > part->Volume ? &piece : part;
  }
  const IndexedMesh mesh = part->Solid.ToIndexedMesh();
  const KnifeDeformation deformation(mesh, path.Frame(), swept, path.Traced().back(), part->Side);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.Points.size()));
  double motion = 0.0;
  for (auto _ : state)
  {
    motion += 0.01;
    const IndexedMesh turned = deformation.Apply(deformation.KappaForMotion(motion));
    for (std::size_t v = 0; v < turned.Points.size(); ++v)
    {
      points->SetPoint(static_cast<vtkIdType>(v), turned.Points[v].data());
    }
    points->Modified();
  }
  state.counters["triangles"] = static_cast<double>(mesh.Triangles.size());
  state.counters["updates_per_s"] =
    benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_KnifeDeformation)->Unit(benchmark::kMillisecond)->UseRealTime();

/**
 * Textured caps (section 7.2): the normal knife's pieces of the 100k sphere (cut once), their
 * caps refined and coloured by a 128^3 volume (a smooth field, spacing 2/127 over the sphere's
 * box, like a head MRI's 2 mm over 25 cm) through the grey-ramp preset: one iteration is
 * pvg::TextureKnifeCaps of both pieces, copied in.
 */
void BM_KnifeCapTexture(benchmark::State& state)
{
  KnifeModel& model = Sphere(224);
  KnifePath path(model.Mesh, Put(false), KnifePathOptions());
  path.AdvanceTo(0.8);
  const CutResult cut = CutSolids({ model.Solid.get() }, path.CuttingSurface(path.Finished()));
  KnifeOutcome cutOutcome;
  for (const CutPiece& piece : cut.Pieces)
  {
    cutOutcome.Pieces.push_back(ToKnifePiece(piece, true));
  }
  ScalarVolume volume;
  volume.Dimensions = { 128, 128, 128 };
  volume.Origin = { -1, -1, -1 };
  volume.Spacing = { 2.0 / 127, 2.0 / 127, 2.0 / 127 };
  volume.Values.resize(std::size_t(128) * 128 * 128);
  for (int z = 0, i = 0; z < 128; ++z)
  {
    for (int y = 0; y < 128; ++y)
    {
      for (int x = 0; x < 128; ++x, ++i)
      {
        volume.Values[i] = static_cast<float>(100 + 50 * std::sin(0.2 * x) * std::cos(0.15 * y) + z);
      }
    }
  }
  volume.Range = { 0, 300 };
  const VolumeColourMap map("grey-ramp", volume.Range);
  KnifeCapTextureOptions options;
  options.EdgeLength = volume.SmallestSpacing();
  std::size_t coloured = 0, triangles = 0;
  for (auto _ : state)
  {
    state.PauseTiming();
    KnifeOutcome outcome = cutOutcome;
    state.ResumeTiming();
    coloured = TextureKnifeCaps(outcome, VolumeCapColours(volume, map, IdentityMatrix4()), options);
    triangles = 0;
    for (const KnifePiece& piece : outcome.Pieces)
    {
      triangles += piece.Mesh.Triangles.size();
    }
    benchmark::DoNotOptimize(coloured);
  }
  state.counters["cap_vertices"] = static_cast<double>(coloured);
  state.counters["triangles_after"] = static_cast<double>(triangles);
  state.counters["triangles"] = static_cast<double>(model.Solid->NumberOfTriangles());
}
BENCHMARK(BM_KnifeCapTexture)->Unit(benchmark::kMillisecond)->UseRealTime();

/// Reference: vtkClipPolyData of the 100k sphere by the normal-mode knife's plane, no caps.
void BM_KnifeReferenceClip(benchmark::State& state)
{
  KnifeModel& model = Sphere(224);
  const KnifeFrame frame = Put(false);
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(frame.Origin.data());
  plane->SetNormal(frame.Z.data());
  for (auto _ : state)
  {
    vtkNew<vtkClipPolyData> clip;
    clip->SetInputData(model.Data);
    clip->SetClipFunction(plane);
    clip->GenerateClippedOutputOn();
    clip->Update();
    benchmark::DoNotOptimize(clip->GetOutput()->GetNumberOfCells());
  }
}
BENCHMARK(BM_KnifeReferenceClip)->Unit(benchmark::kMillisecond)->UseRealTime();
}
