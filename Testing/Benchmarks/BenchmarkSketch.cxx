// The sketch modeler's operations, each timed with its surface update (brick-local
// re-extraction and merge), at 256^3 and 400^3; counters give the undo history's bytes per
// changed voxel. The budget: under 150 ms at 256^3 and 400 ms at 400^3 per operation.
#include "pvgSketchModel.h"
#include "pvgSketchScript.h"
#include "pvgSketchStrokes.h"

#include <benchmark/benchmark.h>

#include <functional>

namespace
{
using namespace pvg::sketchtest;

enum Operation
{
  Create,
  Cut,
  Deactivate,
  ExtrudeAdd,
  ExtrudeDig,
  LoopExtrude,
  Sweep,
  Undo
};

// The script whose last operation is timed, the ones before it set the scene.
pvg::SketchScript Scene(int op, int size)
{
  switch (op)
  {
    case Create: return TorusScript(size);
    case Cut: return CutScript(size);
    case Deactivate:
    {
      pvg::SketchScript s = HollowSphereScript(size);
      s.Operations.resize(2);
      return s;
    }
    case ExtrudeAdd: return ExtrudeScript(size, false);
    case ExtrudeDig: return ExtrudeScript(size, true);
    case LoopExtrude:
    {
      pvg::SketchScript s = HollowSphereScript(size);
      s.Operations.resize(3);
      return s;
    }
    case Sweep: return TubeScript(size);
    default:
    {
      pvg::SketchScript s = TubeScript(size);
      pvg::SketchOperation undo;
      undo.Op = "undo";
      s.Operations.push_back(undo);
      return s;
    }
  }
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
  model.Surface();
  model.DeactivatedSurface();
  const std::size_t historyBefore = model.Grid().HistoryBytes();
  std::size_t changed = 0, historyBytes = 0;
  const std::size_t undone = model.Grid().UndoHistory().empty() ? 0 : model.Grid().UndoHistory().back().ChangedVoxels();
  for (auto _ : state)
  {
    changed = pvg::RunSketchOperation(model, script.Operations.back()).Changed;
    benchmark::DoNotOptimize(model.Surface());
    benchmark::DoNotOptimize(model.DeactivatedSurface());
    state.PauseTiming();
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
    model.Surface();
    model.DeactivatedSurface();
    state.ResumeTiming();
  }
  state.counters["changed_voxels"] = double(changed);
  state.counters["history_bytes"] = double(historyBytes);
  if (changed > 0)
  {
    state.counters["history_bytes_per_voxel"] = double(historyBytes) / double(changed);
  }
  static const char* names[] = { "create", "cut", "deactivate", "extrude-add", "extrude-dig", "loop-extrude",
    "sweep", "undo-sweep" };
  state.SetLabel(std::string(names[op]) + " " + std::to_string(size) + "^3");
}
}

BENCHMARK(SketchOperation)
  ->ArgsProduct({ { Create, Cut, Deactivate, ExtrudeAdd, ExtrudeDig, LoopExtrude, Sweep, Undo }, { 256, 400 } })
  ->Unit(benchmark::kMillisecond)
  ->Iterations(3);
