// The volume catcher on a 256^3 head: stroke to mask and surface (target: under 1.5 s on the
// 2-core machine), each stage as a counter, and the peak memory beyond the input per voxel
// (target: under 32 bytes).
//
// The volume is the ITK example T1 head resampled to 256^3 (trilinear; its brain label map
// with nearest neighbours), so the data is real anatomy at the size the target names. The
// stroke is the brain's outline seen from the left, jittered by 3 pixels.
#include "pvgAnatomicalView.h"
#include "pvgDataLocator.h"
#include "pvgOutlineStroke.h"
#include "pvgVolumeIO.h"
#include "vtkPVGStroke.h"
#include "vtkPVGTransferFunctionPreset.h"
#include "vtkPVGVolumeCatcher.h"

#include <vtkImageData.h>
#include <vtkImageResize.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <benchmark/benchmark.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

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

vtkSmartPointer<vtkImageData> Resized(vtkImageData* image, int size, bool nearest)
{
  vtkNew<vtkImageResize> resize;
  resize->SetInputData(image);
  resize->SetOutputDimensions(size, size, size);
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
  const std::string t1 = pvg::FindDataFile("KmeansTest_T1UCharRaw.nii.gz");
  const std::string brainPath = pvg::FindDataFile("KmeansTest_T1RawSkullStrip.nii.gz");
  if (t1.empty() || brainPath.empty())
  {
    state.SkipWithError("the ITK example head (insighttoolkit5-examples) is not installed");
    return;
  }
  auto head = Resized(pvg::ReadVolume(t1), size, false);
  auto brain = Resized(pvg::ReadVolume(brainPath), size, true);
  double bounds[6];
  head->GetBounds(bounds);
  const pvg::Camera camera = pvg::AnatomicalCamera(
    pvg::AnatomicalView::Left, bounds, pvg::PatientDirection(head), 800, 600);
  vtkNew<vtkPVGStroke> stroke;
  stroke->SetStroke(pvg::testing::OutlineStroke(brain, camera, 3.0, 1));
  brain = nullptr;
  vtkNew<vtkPVGTransferFunctionPreset> preset;
  preset->Load("mri-head");

  const double before = ResidentMemory().first;
  nlohmann::json stages;
  double voxels = 0;
  for (auto _ : state)
  {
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
  }
  const double peak = ResidentMemory().second;
  const double count = double(size) * size * size;
  for (auto it = stages.begin(); it != stages.end(); ++it)
  {
    state.counters[it.key() + "_ms"] = it.value().get<double>();
  }
  state.counters["caught_voxels"] = voxels;
  state.counters["peak_bytes_per_voxel"] = (peak - before) / count;
}
}

// Arguments: volume size, Q (0: chosen per stroke).
BENCHMARK(CatchHead)->Args({ 256, 32 })->Args({ 256, 0 })->Args({ 128, 32 })->Args({ 128, 0 })->Unit(benchmark::kMillisecond)->Iterations(3);
