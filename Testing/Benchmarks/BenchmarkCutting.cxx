// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// PVG::Cutting: a stroke cut of a closed ~100k-triangle mesh (the budget: 150 ms on the
// 2-core machine), the one-time check of a mesh when it is loaded, and a reference pass in the
// same run: vtkClipPolyData of the same mesh by the stroke's plane (no caps, inexact), so that
// the ratio stays meaningful on a loaded machine.
#include "pvgCuttingTestMeshes.h"
#include "pvgDataLocator.h"
#include "pvgMeshCut.h"
#include "pvgPolyDataMesh.h"
#include "pvgSolidMesh.h"
#include "pvgStrokeCutSurface.h"

#include "vtkClipPolyData.h"
#include "vtkLinearSubdivisionFilter.h"
#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPlane.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <memory>

namespace
{
using namespace pvg;

struct Model
{
  std::string Name;
  IndexedMesh Mesh;
  std::unique_ptr<SolidMesh> Solid;
  vtkSmartPointer<vtkPolyData> Data;
};

/// 0: a UV sphere of 99,904 triangles; 1: the shared pepper, subdivided once (119,824).
Model& Get(int which)
{
  static std::unique_ptr<Model> models[2];
  if (!models[which])
  {
    auto model = std::make_unique<Model>();
    if (which == 0)
    {
      model->Name = "sphere";
      model->Mesh = test::Sphere(1.0, 224, 224);
    }
    else
    {
      model->Name = "pepper";
      const std::string path = FindDataFile("pepper.ply");
      if (!path.empty())
      {
        vtkNew<vtkPLYReader> reader;
        reader->SetFileName(path.c_str());
        vtkNew<vtkLinearSubdivisionFilter> subdivide;
        subdivide->SetInputConnection(reader->GetOutputPort());
        subdivide->SetNumberOfSubdivisions(1);
        subdivide->Update();
        model->Mesh = IndexedMeshFromPolyData(subdivide->GetOutput(), "pepper");
      }
    }
    if (!model->Mesh.Triangles.empty())
    {
      model->Solid =
        std::make_unique<SolidMesh>(SolidMesh::FromIndexedMesh(model->Mesh, model->Name));
      model->Data = vtkSmartPointer<vtkPolyData>::New();
      IndexedMeshToPolyData(model->Mesh, model->Data);
    }
    models[which] = std::move(model);
  }
  return *models[which];
}

/// A slightly slanted stroke across the middle of a top view of the model.
Stroke AcrossStroke(const SolidMesh& solid, double& y)
{
  const auto b = solid.Bounds();
  const Vec3 centre{ (b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2 };
  const Camera camera = test::TopCamera(centre, std::max(b[1] - b[0], b[3] - b[2]));
  y = centre[1] + 0.1 * (b[3] - b[2]);
  return test::WorldLineStroke(camera, b[0] - 1, y, b[1] + 1, y, 30);
}

/// AcrossStroke and the model's box: what the stroke cut sweeps (built again per cut, as the
/// filter does).
struct AcrossCut
{
  explicit AcrossCut(const SolidMesh& solid)
  {
    double y = 0;
    this->Line = AcrossStroke(solid, y);
    const auto b = solid.Bounds();
    std::copy(b.begin(), b.end(), this->Bounds);
  }
  auto Surface() const { return SweptStrokeSurface(this->Line, this->Bounds); }

  Stroke Line;
  double Bounds[6];
};

/// The model of the benchmark's argument, or null (and the run skipped) where it is absent.
Model* ModelFor(benchmark::State& state)
{
  Model& model = Get(static_cast<int>(state.range(0)));
  if (!model.Solid)
  {
    state.SkipWithError("pepper.ply not found (../shared/data is absent)");
    return nullptr;
  }
  return &model;
}

void BM_CutStroke(benchmark::State& state)
{
  Model* found = ModelFor(state);
  if (!found)
  {
    return;
  }
  Model& model = *found;
  const AcrossCut across(*model.Solid);
  std::size_t pieces = 0;
  for (auto _ : state)
  {
    const CutResult cut = CutSolids({ model.Solid.get() }, across.Surface());
    pieces = cut.Pieces.size();
    benchmark::DoNotOptimize(pieces);
  }
  state.SetLabel(model.Name);
  state.counters["triangles"] = static_cast<double>(model.Solid->NumberOfTriangles());
  state.counters["pieces"] = static_cast<double>(pieces);
}
BENCHMARK(BM_CutStroke)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

/// The same cut written into a vtkPolyData with its arrays (what vtkPVGMeshCut does).
void BM_CutStrokeToPolyData(benchmark::State& state)
{
  Model* found = ModelFor(state);
  if (!found)
  {
    return;
  }
  Model& model = *found;
  const AcrossCut across(*model.Solid);
  for (auto _ : state)
  {
    const CutResult cut = CutSolids({ model.Solid.get() }, across.Surface());
    vtkNew<vtkPolyData> output;
    CutResultToPolyData(cut, output);
    benchmark::DoNotOptimize(output->GetNumberOfCells());
  }
  state.SetLabel(model.Name);
}
BENCHMARK(BM_CutStrokeToPolyData)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

/// The check a mesh gets once, when it is loaded (closed, manifold, self-intersections).
void BM_CheckSolid(benchmark::State& state)
{
  Model* found = ModelFor(state);
  if (!found)
  {
    return;
  }
  Model& model = *found;
  for (auto _ : state)
  {
    benchmark::DoNotOptimize(
      SolidMesh::FromIndexedMesh(model.Mesh, model.Name).NumberOfTriangles());
  }
  state.SetLabel(model.Name);
}
BENCHMARK(BM_CheckSolid)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

/// Reference: vtkClipPolyData of the same mesh by the stroke's plane (y = const), no caps.
void BM_ReferenceClipPolyData(benchmark::State& state)
{
  Model* found = ModelFor(state);
  if (!found)
  {
    return;
  }
  Model& model = *found;
  double y = 0;
  AcrossStroke(*model.Solid, y);
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(0, y, 0);
  plane->SetNormal(0, 1, 0);
  for (auto _ : state)
  {
    vtkNew<vtkClipPolyData> clip;
    clip->SetInputData(model.Data);
    clip->SetClipFunction(plane);
    clip->GenerateClippedOutputOn();
    clip->Update();
    benchmark::DoNotOptimize(clip->GetOutput()->GetNumberOfCells());
  }
  state.SetLabel(model.Name);
}
BENCHMARK(BM_ReferenceClipPolyData)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
}
