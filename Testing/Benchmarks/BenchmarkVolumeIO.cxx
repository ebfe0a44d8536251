// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// What the reliability checks of volume IO cost (issue 9): reading a 256^3 head through
// pvg::ReadVolume (header checks, the whole gzip stream and its CRC, then ITK) against VTK's own
// NIfTI reader on the same file, and writing through pvg::WriteVolume (temporary, read back,
// rename) against VTK's NIfTI writer. Both passes run in the same benchmark, so the ratio holds
// on a loaded machine. The volume is the ITK example T1 head resampled to 256^3 (real anatomy
// at the size people bring).
#include "pvgDataLocator.h"
#include "pvgVolumeIO.h"

#include <vtkImageData.h>
#include <vtkImageResize.h>
#include <vtkNIFTIImageReader.h>
#include <vtkNIFTIImageWriter.h>
#include <vtkNew.h>

#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <string>

namespace
{
double Seconds(const std::chrono::steady_clock::time_point& start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The head at 256^3 written as .nii.gz in a scratch folder; empty when the data is absent.
std::string HeadFile(vtkSmartPointer<vtkImageData>& head)
{
  const std::string t1 = pvg::FindDataFile("KmeansTest_T1UCharRaw.nii.gz");
  if (t1.empty())
  {
    return "";
  }
  vtkNew<vtkImageResize> resize;
  resize->SetInputData(pvg::ReadVolume(t1));
  resize->SetOutputDimensions(256, 256, 256);
  resize->Update();
  head = vtkSmartPointer<vtkImageData>::New();
  head->DeepCopy(resize->GetOutput());
  const auto folder = std::filesystem::temp_directory_path() / "pvg-benchmark-volume-io";
  std::filesystem::create_directories(folder);
  const std::string path = (folder / "head256.nii.gz").string();
  pvg::WriteVolume(path, head);
  return path;
}

void ReadHead(benchmark::State& state)
{
  vtkSmartPointer<vtkImageData> head;
  const std::string path = HeadFile(head);
  if (path.empty())
  {
    state.SkipWithError("the ITK example head (insighttoolkit5-examples) is not installed");
    return;
  }
  double pvgSeconds = 0, referenceSeconds = 0;
  for (auto _ : state)
  {
    auto start = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(pvg::ReadVolume(path));
    pvgSeconds += Seconds(start);
    start = std::chrono::steady_clock::now();
    vtkNew<vtkNIFTIImageReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    benchmark::DoNotOptimize(reader->GetOutput());
    referenceSeconds += Seconds(start);
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["pvg_s"] = pvgSeconds / n;
  state.counters["vtk_nifti_s"] = referenceSeconds / n;
  state.counters["ratio"] = pvgSeconds / referenceSeconds;
}

void WriteHead(benchmark::State& state)
{
  vtkSmartPointer<vtkImageData> head;
  const std::string path = HeadFile(head);
  if (path.empty())
  {
    state.SkipWithError("the ITK example head (insighttoolkit5-examples) is not installed");
    return;
  }
  const std::string out = path + "-out.nii.gz";
  const std::string reference = path + "-vtk.nii.gz";
  double pvgSeconds = 0, referenceSeconds = 0;
  for (auto _ : state)
  {
    auto start = std::chrono::steady_clock::now();
    pvg::WriteVolume(out, head);
    pvgSeconds += Seconds(start);
    start = std::chrono::steady_clock::now();
    vtkNew<vtkNIFTIImageWriter> writer;
    writer->SetInputData(head);
    writer->SetFileName(reference.c_str());
    writer->Write();
    referenceSeconds += Seconds(start);
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["pvg_s"] = pvgSeconds / n;
  state.counters["vtk_nifti_s"] = referenceSeconds / n;
  state.counters["ratio"] = pvgSeconds / referenceSeconds;
}
}

BENCHMARK(ReadHead)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(WriteHead)->Unit(benchmark::kMillisecond)->Iterations(3);
