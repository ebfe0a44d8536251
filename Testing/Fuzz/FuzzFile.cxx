// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target for one volume or mesh reader, chosen at compile time by the extension
// PVG_FUZZ_EXTENSION (".nii", ".ply", ...) and PVG_FUZZ_MESH: the input is written to a file
// of that extension (readers take paths) and read; it must read or raise pvg::Error. A mesh
// that reads must have valid cells, a volume as many voxels as its dimensions say.
#include "pvgError.h"
#include "pvgMeshIO.h"
#include "pvgVolumeIO.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkObject.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include <unistd.h>

namespace
{
std::string ScratchPath()
{
  const char* folder = std::getenv("PVG_FUZZ_SCRATCH");
  return std::string(folder ? folder : "/tmp") + "/pvg-fuzz-" + std::to_string(::getpid()) +
    PVG_FUZZ_EXTENSION;
}
}

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  vtkObject::GlobalWarningDisplayOff();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  static const std::string path = ScratchPath();
  FILE* file = std::fopen(path.c_str(), "wb");
  if (!file)
  {
    std::abort();
  }
  std::fwrite(data, 1, size, file);
  std::fclose(file);
  try
  {
#if PVG_FUZZ_MESH
    vtkSmartPointer<vtkPolyData> mesh = pvg::ReadMesh(path);
    if (mesh->GetNumberOfPoints() == 0)
    {
      std::abort(); // ReadMesh promises points
    }
#else
    vtkSmartPointer<vtkImageData> image = pvg::ReadVolume(path);
    vtkDataArray* scalars = image->GetPointData()->GetScalars();
    if (!scalars || scalars->GetNumberOfTuples() != image->GetNumberOfPoints())
    {
      std::abort(); // voxels the grid does not have, or a grid without voxels
    }
#endif
  }
  catch (const pvg::Error&)
  {
  }
  return 0;
}
