// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// pvg info: what a volume or mesh file holds, as JSON on stdout, so that scripts can check a
// file before they use it (and so that a bad file is reported as one line, exit status 2).
#include "pvgCommand.h"
#include "pvgCommandLine.h"
#include "pvgError.h"
#include "pvgMeshIO.h"
#include "pvgVolumeIO.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <iostream>

namespace fs = std::filesystem;

namespace
{
// The mesh formats come from Core (pvg::MeshExtensionList): written once, there.
const std::string Usage = std::string() +
  "usage: pvg info FILE\n\n"
  "Prints what FILE holds as JSON on stdout.\n\n"
  "A volume (.nii, .nii.gz, .nrrd, .nhdr, .mha, .mhd, .vti, .vtk, .slc, or a DICOM folder):\n"
  "  {\"file\", \"kind\": \"volume\", \"format\", \"dimensions\", \"spacing\", \"origin\",\n"
  "   \"direction\" (9 numbers, row-major, LPS), \"components\", \"scalar_type\" (uint8, int16,\n"
  "   float32, ...), \"range\" ([min, max] per component), \"voxels\", \"bounds\"}\n"
  "A mesh (" +
  pvg::MeshExtensionList() +
  "):\n"
  "  {\"file\", \"kind\": \"mesh\", \"format\", \"points\", \"cells\", \"polys\", \"lines\",\n"
  "   \"strips\", \"verts\", \"bounds\", \"point_arrays\" ([{\"name\", \"components\", "
  "\"type\"}])}\n\n"
  "A file that cannot be read is reported as one line on stderr, with exit status 2.\n";

// Numpy-style names: the same on every platform, unlike C type names.
std::string TypeName(int vtkType, int size)
{
  switch (vtkType)
  {
    case VTK_FLOAT:
      return "float32";
    case VTK_DOUBLE:
      return "float64";
    case VTK_UNSIGNED_CHAR:
    case VTK_UNSIGNED_SHORT:
    case VTK_UNSIGNED_INT:
    case VTK_UNSIGNED_LONG:
    case VTK_UNSIGNED_LONG_LONG:
      return "uint" + std::to_string(8 * size);
    case VTK_CHAR:
    case VTK_SIGNED_CHAR:
    case VTK_SHORT:
    case VTK_INT:
    case VTK_LONG:
    case VTK_LONG_LONG:
    case VTK_ID_TYPE:
      return "int" + std::to_string(8 * size);
    default:
      return "other";
  }
}

nlohmann::ordered_json Triple(const double* v)
{
  return nlohmann::ordered_json::array({ v[0], v[1], v[2] });
}

nlohmann::ordered_json Bounds(const double* b)
{
  return nlohmann::ordered_json::array({ b[0], b[1], b[2], b[3], b[4], b[5] });
}

nlohmann::ordered_json VolumeInfo(const std::string& path)
{
  vtkSmartPointer<vtkImageData> image = pvg::ReadVolume(path);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  int dims[3];
  image->GetDimensions(dims);
  auto* format =
    vtkStringArray::SafeDownCast(image->GetFieldData()->GetAbstractArray("PVGSourceFormat"));
  nlohmann::ordered_json ranges = nlohmann::ordered_json::array();
  for (int c = 0; c < scalars->GetNumberOfComponents(); ++c)
  {
    double range[2];
    scalars->GetRange(range, c);
    ranges.push_back({ range[0], range[1] });
  }
  const auto direction = pvg::PatientDirection(image);
  return { { "file", path },
           { "kind", "volume" },
           { "format", format && format->GetNumberOfValues() ? format->GetValue(0) : "unknown" },
           { "dimensions", { dims[0], dims[1], dims[2] } },
           { "spacing", Triple(image->GetSpacing()) },
           { "origin", Triple(image->GetOrigin()) },
           { "direction", std::vector<double>(direction.begin(), direction.end()) },
           { "components", scalars->GetNumberOfComponents() },
           { "scalar_type", TypeName(scalars->GetDataType(), scalars->GetDataTypeSize()) },
           { "range", ranges },
           { "voxels", image->GetNumberOfPoints() },
           { "bounds", Bounds(image->GetBounds()) } };
}

nlohmann::ordered_json MeshInfo(const std::string& path)
{
  vtkSmartPointer<vtkPolyData> mesh = pvg::ReadMesh(path);
  nlohmann::ordered_json arrays = nlohmann::ordered_json::array();
  vtkPointData* pointData = mesh->GetPointData();
  for (int i = 0; i < pointData->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* array = pointData->GetAbstractArray(i);
    arrays.push_back({ { "name", array->GetName() ? array->GetName() : "" },
                       { "components", array->GetNumberOfComponents() },
                       { "type", TypeName(array->GetDataType(), array->GetDataTypeSize()) } });
  }
  std::string format = fs::path(path).extension().string().substr(1);
  std::transform(format.begin(), format.end(), format.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return { { "file", path },
           { "kind", "mesh" },
           { "format", format },
           { "points", mesh->GetNumberOfPoints() },
           { "cells", mesh->GetNumberOfCells() },
           { "polys", mesh->GetNumberOfPolys() },
           { "lines", mesh->GetNumberOfLines() },
           { "strips", mesh->GetNumberOfStrips() },
           { "verts", mesh->GetNumberOfVerts() },
           { "bounds", Bounds(mesh->GetBounds()) },
           { "point_arrays", arrays } };
}

int Info(const pvg::cli::Arguments& args)
{
  const pvg::cli::ParsedArguments parsed(args, {}, {});
  parsed.ExpectPositionals(1, 1, "FILE (see 'pvg info --help')");
  const std::string path = parsed.Positionals().front();
  std::error_code ec;
  if (!fs::exists(path, ec))
  {
    throw pvg::InputError(path + ": no such file");
  }
  nlohmann::ordered_json info;
  if (pvg::IsMeshPath(path) && !fs::is_directory(path, ec))
  {
    info = MeshInfo(path);
  }
  else if (pvg::IsVolumePath(path))
  {
    info = VolumeInfo(path);
  }
  else
  {
    throw pvg::InputError(
      path +
      ": unknown format (volumes: .nii, .nii.gz, .nrrd, .nhdr, .mha, .mhd, .vti, .vtk, .slc or a "
      "DICOM folder; meshes: " +
      pvg::MeshExtensionList() + ")");
  }
  std::cout << info.dump(2) << "\n";
  return pvg::cli::ExitSuccess;
}

const pvg::cli::Registration InfoRegistration({ "info",
                                                "print what a volume or mesh file holds, as JSON",
                                                Usage, Info });
}
