// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Contour topology: counting and keeping the top 20 candidates of an interspace with 7 and 8
// sibling contours and 1 singular point (181,440 candidates); and 3 singular points
// (9.3 million candidates), where the branch and bound keeps the work small. Peak resident
// memory is reported as a counter: it does not grow with the candidate count.
#include "pvgContourTree.h"
#include "pvgTopologyEnumerator.h"

#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include <cmath>
#include <random>

namespace
{
pvg::SliceGeometry RandomGeometry(int n, unsigned seed)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> u(0.0, 100.0);
  pvg::SliceGeometry g = pvg::SliceGeometry::Neutral(n);
  for (int i = 0; i < n; ++i)
  {
    g.Centroids[i] = { u(random), u(random) };
    g.Areas[i] = 20.0 + u(random);
    g.Radii[i] = std::sqrt(g.Areas[i] / 3.14159);
    for (int j = 0; j < i; ++j)
    {
      g.Gaps[i][j] = g.Gaps[j][i] = 1.0 + u(random) / 10.0;
    }
  }
  return g;
}

double PeakResidentMiB()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_maxrss) / 1024.0;
}

void BM_TopologySevenEight(benchmark::State& state)
{
  const int singular = int(state.range(0));
  const auto lower = pvg::ContourTree::FromParents(std::vector<int>(7, -1));
  const auto upper = pvg::ContourTree::FromParents(std::vector<int>(8, -1));
  const auto gl = RandomGeometry(7, 1), gu = RandomGeometry(8, 2);
  pvg::EnumerationOptions options;
  options.SingularPoints = singular;
  options.TopK = 20;
  std::uint64_t count = 0;
  for (auto _ : state)
  {
    const auto result = pvg::EnumerateInterspace(lower, upper, gl, gu, options);
    count = result.Count;
    benchmark::DoNotOptimize(result.Top.data());
  }
  state.counters["candidates"] = double(count);
  state.counters["peak_rss_MiB"] = PeakResidentMiB();
}
}

BENCHMARK(BM_TopologySevenEight)->Arg(1)->Arg(3)->Unit(benchmark::kMillisecond);

// Whole organs (issue 15): CGAL's liver label map cut every 8 mm (24 slices), ranked stack-wide
// by evidence and by the dissertation's criteria, and the surface of the best candidate (initial
// mesh, Loop smoothing, CGAL self-intersection check). Reference pass in the same run:
// vtkFlyingEdges3D over the same label volume (the counter "ratio" is the time over it).
// The liver is at PVG_CGAL_DEMO_DATA or build/ExternalData/cgal-demo (pvg_fetch_cgal_demo_data).
#include "pvgINRReader.h"
#include "pvgLabelContours.h"
#include "pvgStackRanking.h"
#include "pvgStackSurface.h"

#include <vtkFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>

namespace
{
std::string LiverFile()
{
  std::vector<std::string> folders;
  if (const char* env = std::getenv("PVG_CGAL_DEMO_DATA"))
  {
    folders.push_back(env);
  }
  char self[4096] = {};
  const ssize_t n = readlink("/proc/self/exe", self, sizeof(self) - 1);
  if (n > 0)
  {
    std::string dir(self, std::size_t(n));
    dir = dir.substr(0, dir.rfind('/')); // build/bin
    folders.push_back(dir + "/../ExternalData/cgal-demo");
  }
  for (const std::string& folder : folders)
  {
    if (std::ifstream(folder + "/liver.inr.gz").good())
    {
      return folder + "/liver.inr.gz";
    }
  }
  return "";
}

struct Liver
{
  vtkSmartPointer<vtkImageData> Labels;
  pvg::ContourStack Stack;
  double ReferenceSeconds = 0.0;
};

const Liver* LoadLiver()
{
  static Liver liver;
  static bool loaded = false;
  if (!loaded)
  {
    loaded = true;
    const std::string path = LiverFile();
    if (path.empty())
    {
      return nullptr;
    }
    liver.Labels = pvg::ReadINRImage(path);
    const int step = int(std::lround(8.0 / liver.Labels->GetSpacing()[2]));
    liver.Stack = pvg::ContoursFromLabels(liver.Labels, pvg::EveryNthSlice(liver.Labels, step));
  }
  return liver.Labels ? &liver : nullptr;
}

/// vtkFlyingEdges3D over the label volume at 0.5: the reference, timed now (the machine's load
/// changes).
double ReferenceSeconds(vtkImageData* labels)
{
  const auto start = std::chrono::steady_clock::now();
  vtkNew<vtkFlyingEdges3D> surface;
  surface->SetInputData(labels);
  surface->SetValue(0, 0.5);
  surface->Update();
  benchmark::DoNotOptimize(surface->GetOutput()->GetNumberOfPoints());
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void BM_TopologyLiverRank(benchmark::State& state)
{
  const Liver* liver = LoadLiver();
  if (!liver)
  {
    state.SkipWithError("liver.inr.gz not found (PVG_CGAL_DEMO_DATA, pvg_fetch_cgal_demo_data)");
    return;
  }
  pvg::StackRankingOptions options;
  options.Ranking =
    state.range(0) == 0 ? pvg::TopologyRanking::Evidence : pvg::TopologyRanking::Dissertation;
  double seconds = 0.0, reference = 0.0;
  int components = 0;
  for (auto _ : state)
  {
    const auto start = std::chrono::steady_clock::now();
    const pvg::StackTopology topology = pvg::RankStack(liver->Stack, options);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    components = topology.Candidates.front().Components;
    state.PauseTiming();
    reference += ReferenceSeconds(liver->Labels);
    state.ResumeTiming();
  }
  state.counters["slices"] = double(liver->Stack.Slices.size());
  state.counters["components"] = components;
  state.counters["reference_ms"] = 1e3 * reference / double(state.iterations());
  state.counters["ratio"] = seconds / reference;
  state.counters["peak_rss_MiB"] = PeakResidentMiB();
}

void BM_TopologyLiverSurface(benchmark::State& state)
{
  const Liver* liver = LoadLiver();
  if (!liver)
  {
    state.SkipWithError("liver.inr.gz not found (PVG_CGAL_DEMO_DATA, pvg_fetch_cgal_demo_data)");
    return;
  }
  const pvg::StackTopology topology = pvg::RankStack(liver->Stack, {});
  const auto chosen = pvg::ChosenCandidates(topology, 0);
  double seconds = 0.0, reference = 0.0;
  vtkIdType triangles = 0;
  bool crossing = false;
  for (auto _ : state)
  {
    const auto start = std::chrono::steady_clock::now();
    const pvg::StackMeshResult mesh = pvg::BuildStackSurface(liver->Stack, chosen);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    triangles = mesh.Smoothed->GetNumberOfPolys();
    crossing = mesh.SelfIntersecting;
    state.PauseTiming();
    reference += ReferenceSeconds(liver->Labels);
    state.ResumeTiming();
  }
  state.counters["triangles"] = double(triangles);
  state.counters["self_intersecting"] = crossing ? 1 : 0;
  state.counters["reference_ms"] = 1e3 * reference / double(state.iterations());
  state.counters["ratio"] = seconds / reference;
}
}

BENCHMARK(BM_TopologyLiverRank)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_TopologyLiverSurface)->Unit(benchmark::kMillisecond)->Iterations(3);
