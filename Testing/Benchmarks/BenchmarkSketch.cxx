// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The sketch modeler's operations at the size people model (issue 15): a ball from a circle
// of radius 0.8 fills 27 % of the grid; the hollow-sphere sequence on it (create, an "L"
// deactivation, a loop extrusion on the cut face, reactivate), then the smaller scenes of
// issue 5. Each iteration times the operation with its display update (the dirty bricks
// re-extracted and their pieces rebuilt, SketchModel::SurfacePieces); the merged export mesh
// is timed apart (export_ms). The machine is shared: every run also times a reference pass,
// vtkFlyingEdges3D over the model's own grid as the operation leaves it (a size^3 volume), and
// reports ratio = time / reference. Budget: 150 ms at 256^3 and 400 ms at 400^3 per operation.
#include "pvgSketchModel.h"
#include "pvgSketchScript.h"
#include "pvgSketchStrokes.h"

#include <benchmark/benchmark.h>

#include <vtkFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <ctime>

namespace
{
using namespace pvg::sketchtest;
using Clock = std::chrono::steady_clock;

enum Operation
{
  Create,
  Deactivate,
  LoopExtrude,
  Reactivate,
  Cut,
  ExtrudeAdd,
  ExtrudeDig,
  Sweep,
  Undo
};

const char* Names[] = {
  "create (ball r 0.8)", "deactivate (L)", "loop extrusion", "reactivate",       "cut",
  "extrude add",         "extrude dig",    "sweep",          "undo of the sweep"
};

// The script whose last operation is timed, the ones before it set the scene.
pvg::SketchScript Scene(int op, int size)
{
  pvg::SketchScript s = HollowSphereScript(size, 0.8, 90.0);
  switch (op)
  {
    case Create:
      s.Operations.resize(1);
      return s;
    case Deactivate:
      s.Operations.resize(2);
      return s;
    case LoopExtrude:
      s.Operations.resize(3);
      return s;
    case Reactivate:
      return s;
    case Cut:
      return CutScript(size);
    case ExtrudeAdd:
      return ExtrudeScript(size, false);
    case ExtrudeDig:
      return ExtrudeScript(size, true);
    case Sweep:
      return TubeScript(size);
    default:
    {
      s = TubeScript(size);
      pvg::SketchOperation undo;
      undo.Op = "undo";
      s.Operations.push_back(undo);
      return s;
    }
  }
}

double Milliseconds(Clock::time_point from, Clock::time_point to)
{
  return std::chrono::duration<double, std::milli>(to - from).count();
}

// CPU time of the whole process (every thread), in milliseconds: steadier than wall time on a
// shared machine, and it shows what the parallel parts cost in all.
double ProcessCpuMilliseconds()
{
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

// The reference pass: vtkFlyingEdges3D over the grid's states as a size^3 unsigned char volume.
double ReferenceMilliseconds(const pvg::SketchGrid& grid)
{
  vtkNew<vtkImageData> image;
  const int n = grid.Size();
  image->SetDimensions(n, n, n);
  vtkNew<vtkUnsignedCharArray> states;
  states->SetNumberOfTuples(vtkIdType(n) * n * n);
  std::memcpy(states->GetPointer(0), grid.Data().data(), grid.Data().size());
  image->GetPointData()->SetScalars(states);
  double best = 1e300;
  for (int repeat = 0; repeat < 3; ++repeat)
  {
    vtkNew<vtkFlyingEdges3D> contour;
    contour->SetInputData(image);
    contour->SetValue(0, 0.5);
    contour->ComputeNormalsOff();
    contour->ComputeGradientsOff();
    contour->ComputeScalarsOff();
    const auto start = Clock::now();
    contour->Update();
    best = std::min(best, Milliseconds(start, Clock::now()));
  }
  return best;
}

void Display(pvg::SketchModel& model)
{
  benchmark::DoNotOptimize(model.SurfacePieces());
  benchmark::DoNotOptimize(model.DeactivatedSurfacePieces());
}

void SketchOperation(benchmark::State& state)
{
  const int op = int(state.range(0)), size = int(state.range(1));
  const pvg::SketchScript script = Scene(op, size);
  pvg::SketchModel model(size);
  for (std::size_t i = 0; i + 1 < script.Operations.size(); ++i)
  {
    pvg::RunSketchOperation(model, script.Operations[i]);
  }
  Display(model);
  const std::size_t historyBefore = model.Grid().HistoryBytes();
  std::size_t changed = 0, historyBytes = 0;
  const std::size_t undone =
    model.Grid().UndoHistory().empty() ? 0 : model.Grid().UndoHistory().back().ChangedVoxels();
  double total = 0.0, exportTotal = 0.0, filled = 0.0, operationTotal = 0.0, surfaceTotal = 0.0,
         piecesTotal = 0.0, cpuTotal = 0.0;
  std::size_t dirty = 0;
  int iterations = 0;
  for (auto _ : state)
  {
    // Stages: the operation on the voxels, the re-extraction of the dirty bricks
    // (UpdateSurfaces), and the rebuilt display blocks (SurfacePieces).
    const double cpu = ProcessCpuMilliseconds();
    const auto start = Clock::now();
    pvg::RunSketchOperation(model, script.Operations.back());
    const auto operated = Clock::now();
    dirty = model.UpdateSurfaces();
    const auto extracted = Clock::now();
    Display(model);
    const auto shown = Clock::now();
    const double ms = Milliseconds(start, shown);
    cpuTotal += ProcessCpuMilliseconds() - cpu;
    operationTotal += Milliseconds(start, operated);
    surfaceTotal += Milliseconds(operated, extracted);
    piecesTotal += Milliseconds(extracted, shown);
    state.SetIterationTime(ms / 1000.0);
    total += ms;
    ++iterations;
    const auto merge = Clock::now();
    benchmark::DoNotOptimize(model.Surface());
    benchmark::DoNotOptimize(model.DeactivatedSurface());
    exportTotal += Milliseconds(merge, Clock::now());
    filled =
      double(model.Grid().Count(pvg::VoxelActive) + model.Grid().Count(pvg::VoxelDeactivated)) /
      double(model.Grid().Data().size());
    if (op == Undo)
    {
      changed = undone;
      historyBytes = model.Grid().HistoryBytes();
      model.Redo();
    }
    else
    {
      historyBytes = model.Grid().HistoryBytes() - historyBefore;
      changed = model.Grid().UndoHistory().back().ChangedVoxels();
      model.Undo();
    }
    Display(model);
  }
  // The reference over the grid as the operation leaves it (a ball filling a quarter of it).
  pvg::RunSketchOperation(model, script.Operations.back());
  const double reference = ReferenceMilliseconds(model.Grid());
  const double runs = std::max(1, iterations);
  state.counters["operation_ms"] = operationTotal / runs;
  state.counters["surface_ms"] = surfaceTotal / runs;
  state.counters["pieces_ms"] = piecesTotal / runs;
  state.counters["process_cpu_ms"] = cpuTotal / runs;
  state.counters["dirty_bricks"] = double(dirty);
  state.counters["changed_voxels"] = double(changed);
  state.counters["filled"] = filled;
  state.counters["export_ms"] = exportTotal / std::max(1, iterations);
  state.counters["reference_ms"] = reference;
  state.counters["ratio"] = total / std::max(1, iterations) / reference;
  if (changed > 0)
  {
    state.counters["history_bytes_per_voxel"] = double(historyBytes) / double(changed);
  }
  state.SetLabel(std::string(Names[op]) + " " + std::to_string(size) + "^3");
}
}

BENCHMARK(SketchOperation)
  ->ArgsProduct({ { Create, Deactivate, LoopExtrude, Reactivate, Cut, ExtrudeAdd, ExtrudeDig, Sweep,
                    Undo },
                  { 256, 400 } })
  ->Unit(benchmark::kMillisecond)
  ->UseManualTime()
  ->Iterations(3);
