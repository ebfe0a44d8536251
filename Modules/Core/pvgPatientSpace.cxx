// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgPatientSpace.h"

#include "pvgError.h"
#include "pvgMeshIO.h"
#include "pvgVolumeIO.h"

#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkReverseSense.h>
#include <vtkStringArray.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>

namespace pvg
{
namespace
{
std::string Lower(std::string text)
{
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

// The tag in a header's text, if it names one.
std::optional<MeshSpace> TagIn(const std::string& text)
{
  if (text.find("SPACE=LPS") != std::string::npos)
  {
    return MeshSpace::LPS;
  }
  if (text.find("SPACE=RAS") != std::string::npos)
  {
    return MeshSpace::RAS;
  }
  return std::nullopt;
}

double Determinant3(const std::array<double, 9>& d)
{
  return d[0] * (d[4] * d[8] - d[5] * d[7]) - d[1] * (d[3] * d[8] - d[5] * d[6]) +
    d[2] * (d[3] * d[7] - d[4] * d[6]);
}

vtkSmartPointer<vtkPolyData> Transformed(vtkPolyData* mesh, const std::array<double, 16>& m,
                                         MeshSpace tag)
{
  if (!mesh)
  {
    throw InputError("no mesh to transform");
  }
  vtkNew<vtkMatrix4x4> matrix;
  matrix->DeepCopy(m.data());
  vtkNew<vtkTransform> transform;
  transform->SetMatrix(matrix);
  vtkNew<vtkTransformPolyDataFilter> apply;
  apply->SetInputData(mesh);
  apply->SetTransform(transform);
  // Keep the input's precision: float meshes stay float, double stay double.
  apply->SetOutputPointsPrecision(vtkAlgorithm::DEFAULT_PRECISION);
  apply->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  if (matrix->Determinant() < 0.0)
  {
    // A reflection turns the winding inside out; the normals were already mapped correctly.
    vtkNew<vtkReverseSense> reverse;
    reverse->SetInputConnection(apply->GetOutputPort());
    reverse->ReverseCellsOn();
    reverse->ReverseNormalsOff();
    reverse->Update();
    out->ShallowCopy(reverse->GetOutput());
  }
  else
  {
    out->ShallowCopy(apply->GetOutput());
  }
  // Field data is shared by ShallowCopy: give the copy its own before tagging it.
  vtkNew<vtkFieldData> fields;
  fields->DeepCopy(mesh->GetFieldData());
  out->SetFieldData(fields);
  SetMeshSpace(out, tag);
  return out;
}
}

MeshSpace ParseMeshSpace(const std::string& name)
{
  const std::string lower = Lower(name);
  if (lower == "lps")
  {
    return MeshSpace::LPS;
  }
  if (lower == "ras")
  {
    return MeshSpace::RAS;
  }
  if (lower == "data")
  {
    return MeshSpace::Data;
  }
  throw InputError("unknown space '" + name + "' (expected lps, ras or data)");
}

const char* MeshSpaceName(MeshSpace space)
{
  switch (space)
  {
    case MeshSpace::LPS:
      return "LPS";
    case MeshSpace::RAS:
      return "RAS";
    default:
      return "data";
  }
}

std::array<double, 16> DataToSpaceMatrix(vtkImageData* volume, MeshSpace space)
{
  if (!volume)
  {
    throw InputError("no volume to take the patient frame from");
  }
  std::array<double, 16> m = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
  if (space == MeshSpace::Data)
  {
    return m;
  }
  const std::array<double, 9> d = PatientDirection(volume);
  if (!(std::abs(Determinant3(d)) > 1e-9))
  {
    throw InputError("the volume's direction cosines are singular: no patient frame");
  }
  double o[3];
  volume->GetOrigin(o);
  // p = o + D (x - o): the linear part D, the translation o - D o (pvgPatientSpace.h).
  const double flip = space == MeshSpace::RAS ? -1.0 : 1.0;
  for (int r = 0; r < 3; ++r)
  {
    const double sign = r < 2 ? flip : 1.0;
    double t = o[r];
    for (int c = 0; c < 3; ++c)
    {
      m[4 * r + c] = sign * d[3 * r + c];
      t -= d[3 * r + c] * o[c];
    }
    m[4 * r + 3] = sign * t;
  }
  return m;
}

vtkSmartPointer<vtkPolyData> MeshToSpace(vtkPolyData* mesh, vtkImageData* volume, MeshSpace space)
{
  return Transformed(mesh, DataToSpaceMatrix(volume, space), space);
}

vtkSmartPointer<vtkPolyData> MeshFromSpace(vtkPolyData* mesh, vtkImageData* volume, MeshSpace space)
{
  const std::array<double, 16> forward = DataToSpaceMatrix(volume, space);
  std::array<double, 16> inverse;
  vtkMatrix4x4::Invert(forward.data(), inverse.data());
  return Transformed(mesh, inverse, MeshSpace::Data);
}

std::optional<MeshSpace> MeshSpaceOf(vtkPolyData* mesh)
{
  auto* tag = mesh
    ? vtkStringArray::SafeDownCast(mesh->GetFieldData()->GetAbstractArray(MeshSpaceTag))
    : nullptr;
  if (!tag || tag->GetNumberOfValues() < 1)
  {
    return std::nullopt;
  }
  return TagIn(std::string(MeshSpaceTag) + "=" + tag->GetValue(0));
}

void SetMeshSpace(vtkPolyData* mesh, MeshSpace space)
{
  if (!mesh)
  {
    return;
  }
  mesh->GetFieldData()->RemoveArray(MeshSpaceTag);
  if (space == MeshSpace::Data)
  {
    return;
  }
  vtkNew<vtkStringArray> tag;
  tag->SetName(MeshSpaceTag);
  tag->InsertNextValue(MeshSpaceName(space));
  mesh->GetFieldData()->AddArray(tag);
}

std::optional<MeshSpace> MeshFileSpace(const std::string& path, vtkPolyData* read)
{
  const std::string ext = Lower(std::filesystem::path(path).extension().string());
  if (ext == ".vtp")
  {
    return MeshSpaceOf(read ? read : ReadMesh(path).GetPointer());
  }
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    throw InputError(path + ": cannot read");
  }
  if (ext == ".stl")
  {
    // Binary STL: an 80-byte header; ASCII STL: the "solid NAME" line. Both hold the tag.
    std::string header(80, '\0');
    in.read(&header[0], 80);
    header.resize(static_cast<std::size_t>(in.gcount()));
    return TagIn(header.substr(0, header.find('\n')));
  }
  // OBJ and OFF: comment lines ('#'); PLY: "comment" lines of the header. Look at the header only.
  std::string line;
  for (int n = 0; n < 64 && std::getline(in, line); ++n)
  {
    if (line.rfind("end_header", 0) == 0)
    {
      break;
    }
    if (line.rfind("#", 0) == 0 || line.rfind("comment", 0) == 0)
    {
      if (const auto tag = TagIn(line))
      {
        return tag;
      }
    }
  }
  return std::nullopt;
}

vtkSmartPointer<vtkPolyData> ReadMeshForVolume(const std::string& path, vtkImageData* volume)
{
  vtkSmartPointer<vtkPolyData> mesh = ReadMesh(path);
  const std::optional<MeshSpace> space = MeshFileSpace(path, mesh);
  if (!space || *space == MeshSpace::Data)
  {
    return mesh;
  }
  return MeshFromSpace(mesh, volume, *space);
}
}
