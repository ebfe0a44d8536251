// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The volume catcher on a 256^3 head: stroke to mask and surface, each stage as a counter, and
// the peak memory beyond the input per voxel. Issue 14's targets: 1.0 s at 256^3, 0.8 s for a
// 256x256x176 head, 24 bytes per voxel; and, because machines and their loads differ, at most
// 10 times one vtkFlyingEdges3D pass over the same volume, timed in the same run
// ("flying_edges_ms" and "ratio_to_flying_edges").
//
// The volume is the ITK example T1 head resampled to N x N x M (trilinear; its brain label map
// with nearest neighbours), so the data is real anatomy at the size the target names. The
// stroke is the brain's outline seen from the left, jittered by 3 pixels.
//
//   build/bin/pvg-benchmarks --benchmark_filter=CatchHead
#include "pvgAnatomicalView.h"
#include "pvgDataLocator.h"
#include "pvgOutlineStroke.h"
#include "pvgVolumeIO.h"
#include "vtkPVGStroke.h"
#include "vtkPVGTransferFunctionPreset.h"
#include "vtkPVGVolumeCatcher.h"

#include <vtkFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkImageResize.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include <sys/resource.h>

namespace
{
// Resident and peak resident memory of this process, in bytes (Linux /proc/self/status).
std::pair<double, double> ResidentMemory()
{
  std::ifstream status("/proc/self/status");
  std::string key;
  double rss = 0, hwm = 0;
  while (status >> key)
  {
    double kb = 0;
    if (key == "VmRSS:" && status >> kb)
      rss = kb * 1024.0;
    else if (key == "VmHWM:" && status >> kb)
      hwm = kb * 1024.0;
  }
  return { rss, hwm };
}

// User and system CPU time of this process so far, in milliseconds (both threads summed).
std::pair<double, double> ProcessCpuMs()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  auto ms = [](const timeval& t) { return 1e3 * double(t.tv_sec) + 1e-3 * double(t.tv_usec); };
  return { ms(usage.ru_utime), ms(usage.ru_stime) };
}

vtkSmartPointer<vtkImageData> Resized(vtkImageData* image, int size, int slices, bool nearest)
{
  vtkNew<vtkImageResize> resize;
  resize->SetInputData(image);
  resize->SetOutputDimensions(size, size, slices);
  resize->SetInterpolate(!nearest);
  resize->Update();
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->DeepCopy(resize->GetOutput());
  pvg::CopyVolumeHeader(image, out);
  return out;
}

void CatchHead(benchmark::State& state)
{
  const int size = static_cast<int>(state.range(0));
  const double q = static_cast<double>(state.range(1));
  const int slices = static_cast<int>(state.range(2));
  const std::string t1 = pvg::FindDataFile("KmeansTest_T1UCharRaw.nii.gz");
  const std::string brainPath = pvg::FindDataFile("KmeansTest_T1RawSkullStrip.nii.gz");
  if (t1.empty() || brainPath.empty())
  {
    state.SkipWithError("the ITK example head (insighttoolkit5-examples) is not installed");
    return;
  }
  auto head = Resized(pvg::ReadVolume(t1), size, slices, false);
  auto brain = Resized(pvg::ReadVolume(brainPath), size, slices, true);
  double bounds[6];
  head->GetBounds(bounds);
  const pvg::Camera camera =
    pvg::AnatomicalCamera(pvg::AnatomicalView::Left, bounds, pvg::PatientDirection(head), 800, 600);
  vtkNew<vtkPVGStroke> stroke;
  stroke->SetStroke(pvg::testing::OutlineStroke(brain, camera, 3.0, 1));
  brain = nullptr;
  vtkNew<vtkPVGTransferFunctionPreset> preset;
  preset->Load("mri-head");

  // The reference: one vtkFlyingEdges3D pass over the same volume (the head's mid grey, a
  // typical isosurface), timed in each iteration outside the catch's timing.
  auto flyingEdges = [&]() {
    vtkNew<vtkFlyingEdges3D> edges;
    edges->SetInputData(head);
    edges->SetValue(0, 0.5 * (head->GetScalarRange()[0] + head->GetScalarRange()[1]));
    const auto t0 = std::chrono::steady_clock::now();
    edges->Update();
    benchmark::DoNotOptimize(edges->GetOutput()->GetNumberOfPoints());
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  };
  flyingEdges(); // warm the threads and caches as the catch will find them
  std::vector<double> referenceMs, catchMs, userMs, systemMs;

  const double before = ResidentMemory().first;
  nlohmann::json stages;
  double voxels = 0;
  for (auto _ : state)
  {
    state.PauseTiming();
    referenceMs.push_back(flyingEdges());
    state.ResumeTiming();
    const auto cpu0 = ProcessCpuMs();
    const auto c0 = std::chrono::steady_clock::now();
    vtkNew<vtkPVGVolumeCatcher> catcher;
    catcher->SetInputData(head);
    catcher->SetStroke(stroke);
    catcher->SetPreset(preset);
    catcher->SetQ(q);
    catcher->Update();
    if (catcher->GetVoxelCount() == 0)
    {
      state.SkipWithError(catcher->GetErrorMessage());
      return;
    }
    stages = nlohmann::json::parse(catcher->GetTimingsJSON());
    voxels = static_cast<double>(catcher->GetVoxelCount());
    benchmark::DoNotOptimize(catcher->GetSurface()->GetNumberOfPoints());
    catchMs.push_back(
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - c0).count());
    const auto cpu1 = ProcessCpuMs();
    userMs.push_back(cpu1.first - cpu0.first);
    systemMs.push_back(cpu1.second - cpu0.second);
  }
  const double peak = ResidentMemory().second;
  const double count = double(size) * size * slices;
  for (auto it = stages.begin(); it != stages.end(); ++it)
  {
    state.counters[it.key() + "_ms"] = it.value().get<double>();
  }
  state.counters["caught_voxels"] = voxels;
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
  };
  state.counters["flying_edges_ms"] = median(referenceMs);
  state.counters["catch_median_ms"] = median(catchMs);
  // CPU of the catch alone (user and system, both threads summed; system time is mostly the
  // kernel zeroing pages of fresh allocations), beside its wall time.
  state.counters["catch_user_ms"] = median(userMs);
  state.counters["catch_system_ms"] = median(systemMs);
  state.counters["ratio_to_flying_edges"] = median(catchMs) / std::max(1e-9, median(referenceMs));
  state.counters["peak_bytes_per_voxel"] = (peak - before) / count;
}
}

// Arguments: volume size N (x and y), Q (0: chosen per stroke), slices M.
BENCHMARK(CatchHead)
  ->Args({ 256, 32, 256 })
  ->Args({ 256, 32, 176 })
  ->Args({ 256, 0, 256 })
  ->Args({ 128, 32, 128 })
  ->Unit(benchmark::kMillisecond)
  ->Iterations(3);
