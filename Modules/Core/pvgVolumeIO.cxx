// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgVolumeIO.h"

#include "pvgAtomicFile.h"
#include "pvgError.h"
#include "pvgVTKErrorCatcher.h"
#include "pvgVolumeIOInternal.h"

#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkStringArray.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

namespace fs = std::filesystem;

namespace pvg
{
namespace
{
constexpr const char* DirectionArrayName = "PVGDirection";
constexpr const char* FormatArrayName = "PVGSourceFormat";
constexpr std::array<double, 9> Identity = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
}

namespace volumeio
{
namespace
{
struct FormatEntry
{
  const char* Extension;
  Format Kind;
};

// Longest extensions first, so ".nii.gz" wins over ".gz".
constexpr FormatEntry Extensions[] = { { ".nii.gz", Format::Nifti },  { ".nii", Format::Nifti },
                                       { ".nrrd", Format::Nrrd },     { ".nhdr", Format::Nrrd },
                                       { ".mha", Format::MetaImage }, { ".mhd", Format::MetaImage },
                                       { ".vti", Format::Vti },       { ".vtk", Format::LegacyVtk },
                                       { ".slc", Format::Slc } };
}

const char* FormatName(Format format)
{
  switch (format)
  {
    case Format::Nifti:
      return "nifti";
    case Format::Nrrd:
      return "nrrd";
    case Format::MetaImage:
      return "metaimage";
    case Format::Vti:
      return "vti";
    case Format::LegacyVtk:
      return "vtk";
    case Format::Slc:
      return "slc";
    case Format::Dicom:
      return "dicom";
    default:
      return "unknown";
  }
}

const char* FormatTitle(Format format)
{
  switch (format)
  {
    case Format::Nifti:
      return "NIfTI";
    case Format::Nrrd:
      return "NRRD";
    case Format::MetaImage:
      return "MetaImage";
    case Format::Vti:
      return "VTK XML image (.vti)";
    case Format::LegacyVtk:
      return "legacy VTK";
    case Format::Slc:
      return "SLC";
    case Format::Dicom:
      return "DICOM";
    default:
      return "volume";
  }
}

std::string Lower(std::string text)
{
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

bool EndsWith(const std::string& text, const std::string& end)
{
  return text.size() >= end.size() && text.compare(text.size() - end.size(), end.size(), end) == 0;
}

// --- header arrays -------------------------------------------------------------------------

void SetSourceFormat(vtkImageData* image, const std::string& format)
{
  vtkNew<vtkStringArray> array;
  array->SetName(FormatArrayName);
  array->InsertNextValue(format);
  image->GetFieldData()->AddArray(array);
}

// Moves a VTK 9 image direction matrix into PVG's header, leaving data coordinates axis-aligned.
void TakeImageDirection(vtkImageData* image)
{
  vtkMatrix3x3* matrix = image->GetDirectionMatrix();
  if (!image->GetFieldData()->GetArray(DirectionArrayName))
  {
    std::array<double, 9> direction;
    std::copy(matrix->GetData(), matrix->GetData() + 9, direction.begin());
    SetPatientDirection(image, direction);
  }
  matrix->Identity();
}

// --- limits --------------------------------------------------------------------------------

std::uint64_t CheckVolumeSize(const std::string& path,
                              const std::array<std::int64_t, 3>& dimensions,
                              std::int64_t components, std::int64_t componentBytes)
{
  for (int i = 0; i < 3; ++i)
  {
    if (dimensions[i] < 1 || dimensions[i] > MaximumDimension)
    {
      throw InputError(path + ": bad dimensions " + std::to_string(dimensions[0]) + " x " +
                       std::to_string(dimensions[1]) + " x " + std::to_string(dimensions[2]) +
                       " (each must lie in [1, " + std::to_string(MaximumDimension) + "])");
    }
  }
  if (components < 1 || components > 4 || componentBytes < 1 || componentBytes > 8)
  {
    throw InputError(path + ": unsupported voxel layout (" + std::to_string(components) +
                     " components of " + std::to_string(componentBytes) + " bytes)");
  }
  const std::uint64_t voxels = static_cast<std::uint64_t>(dimensions[0]) *
    static_cast<std::uint64_t>(dimensions[1]) * static_cast<std::uint64_t>(dimensions[2]);
  const std::uint64_t bytes = voxels * static_cast<std::uint64_t>(components * componentBytes);
  if (voxels > MaximumVoxels || bytes > MaximumVoxelBytes)
  {
    throw InputError(path + ": too large (" + std::to_string(dimensions[0]) + " x " +
                     std::to_string(dimensions[1]) + " x " + std::to_string(dimensions[2]) +
                     " voxels, " + std::to_string(bytes) +
                     " bytes; PVG loads at most 2^30 voxels and 4 GiB)");
  }
  return bytes;
}

std::uint64_t FileSize(const std::string& path)
{
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  return ec ? 0 : static_cast<std::uint64_t>(size);
}

void CheckPayloadFits(const std::string& path, std::uint64_t bytes, std::uint64_t available,
                      double ratio, const std::string& what)
{
  if (static_cast<double>(bytes) > static_cast<double>(available) * ratio)
  {
    throw InputError(path + ": truncated file (the header claims " + std::to_string(bytes) +
                     " bytes of voxel data; " + what + " holds " + std::to_string(available) +
                     " bytes" +
                     (ratio > 1.0 ? " of compressed data, which cannot expand that far)" : ")"));
  }
}
}

using namespace volumeio;

namespace
{
Format FormatByExtension(const std::string& path)
{
  const std::string name = Lower(fs::path(path).filename().string());
  for (const auto& entry : Extensions)
  {
    if (EndsWith(name, entry.Extension))
    {
      return entry.Kind;
    }
  }
  return Format::Unknown;
}

// Spacing and origin as every later step needs them: a zero or negative spacing is the
// volume's fault, and said so here rather than as a problem of the stroke drawn over it.
void CheckGeometry(const std::string& path, vtkImageData* image)
{
  double spacing[3], origin[3];
  image->GetSpacing(spacing);
  image->GetOrigin(origin);
  for (int i = 0; i < 3; ++i)
  {
    if (!std::isfinite(spacing[i]) || !(spacing[i] > 0.0) || spacing[i] > 1e12)
    {
      throw InputError(path + ": bad voxel spacing " + std::to_string(spacing[0]) + " x " +
                       std::to_string(spacing[1]) + " x " + std::to_string(spacing[2]) +
                       " (each must be positive and finite)");
    }
    if (!std::isfinite(origin[i]) || std::fabs(origin[i]) > 1e15)
    {
      throw InputError(path + ": bad origin (not finite, or beyond 1e15)");
    }
  }
  for (double d : PatientDirection(image))
  {
    if (!std::isfinite(d))
    {
      throw InputError(path + ": bad orientation (its direction holds a value that is not finite)");
    }
  }
}

// Reads a file just written back and compares it with what was meant: not every writer
// checks its stream (ITK's NIfTI and VTK's XML writers commit a truncated file on a full
// disk), so the file itself is the proof.
void VerifyWritten(const std::string& path, const std::string& temporary, vtkImageData* image)
{
  vtkSmartPointer<vtkImageData> back;
  try
  {
    back = ReadVolume(temporary);
  }
  catch (const Error&)
  {
    throw Error(path + ": cannot write (the file written does not read back: disk full?)");
  }
  int written[3], expected[3];
  back->GetDimensions(written);
  image->GetDimensions(expected);
  if (!std::equal(written, written + 3, expected) ||
      back->GetNumberOfScalarComponents() != image->GetNumberOfScalarComponents())
  {
    throw Error(path + ": cannot write (the file written does not hold the volume)");
  }
}

std::string KnownExtensions()
{
  std::string list;
  for (const auto& entry : Extensions)
  {
    list += (list.empty() ? "" : ", ") + std::string(entry.Extension);
  }
  return list + " or a DICOM folder";
}

}

// --- public --------------------------------------------------------------------------------

vtkSmartPointer<vtkImageData> ReadVolume(const std::string& path)
{
  std::error_code ec;
  if (path.empty())
  {
    throw InputError("no volume file given");
  }
  if (!fs::exists(path, ec))
  {
    throw InputError(path + ": no such file");
  }
  if (fs::is_directory(path, ec))
  {
    vtkSmartPointer<vtkImageData> image;
    {
      QuietStderr quiet;
      image = ReadDicomSeries(path);
    }
    CheckGeometry(path, image);
    return image;
  }
  const Format format = FormatByExtension(path);
  if (format == Format::Unknown)
  {
    throw InputError(path + ": unknown volume format (expected " + KnownExtensions() + ")");
  }
  if (!fs::is_regular_file(path, ec))
  {
    throw InputError(path + ": not a regular file");
  }
  if (fs::file_size(path, ec) == 0)
  {
    throw InputError(path + ": empty file");
  }
  vtkSmartPointer<vtkImageData> image;
  {
    QuietStderr quiet;
    switch (format)
    {
      case Format::Vti:
        image = ReadVti(path);
        break;
      case Format::LegacyVtk:
        image = ReadLegacyVtk(path);
        break;
      case Format::Slc:
        image = ReadSlc(path);
        SetSourceFormat(image, FormatName(format));
        break;
      default:
        image = ReadWithITK(path, format);
        break;
    }
  }
  CheckGeometry(path, image);
  return image;
}

void WriteVolume(const std::string& path, vtkImageData* image, vtkImageData* header)
{
  if (!image || image->GetNumberOfPoints() == 0 || !image->GetPointData()->GetScalars())
  {
    throw Error(path + ": nothing to write (empty volume)");
  }
  std::error_code ec;
  if (fs::is_directory(path, ec))
  {
    throw Error(path + ": is a folder");
  }
  const std::string name = Lower(fs::path(path).filename().string());
  const Format format = FormatByExtension(path);
  if (EndsWith(name, ".mhd") || EndsWith(name, ".nhdr"))
  {
    // A detached header names its data file, which the temporary name would change.
    throw Error(path +
                ": writing detached headers (.mhd, .nhdr) is not supported; use .mha or .nrrd");
  }
  if (format == Format::Unknown || format == Format::Slc)
  {
    std::string list;
    for (const auto& extension : WritableVolumeExtensions())
    {
      list += (list.empty() ? "" : ", ") + extension;
    }
    throw Error(path + ": cannot write this format (use " + list + ")");
  }
  AtomicFile file(path);
  {
    QuietStderr quiet;
    if (format == Format::Vti || format == Format::LegacyVtk)
    {
      WriteWithVTK(path, file.TemporaryPath(), format, image, header);
    }
    else
    {
      WriteWithITK(path, file.TemporaryPath(), format, image, header);
    }
  }
  VerifyWritten(path, file.TemporaryPath(), image);
  file.Commit();
}

bool IsVolumePath(const std::string& path)
{
  std::error_code ec;
  return fs::is_directory(path, ec) || FormatByExtension(path) != Format::Unknown;
}

std::vector<std::string> WritableVolumeExtensions()
{
  return { ".nii", ".nii.gz", ".nrrd", ".mha", ".vti", ".vtk" };
}

std::array<double, 9> PatientDirection(vtkImageData* image)
{
  if (!image)
  {
    return Identity;
  }
  vtkDataArray* array = image->GetFieldData()->GetArray(DirectionArrayName);
  if (!array || array->GetNumberOfTuples() < 1 || array->GetNumberOfComponents() != 9)
  {
    return Identity;
  }
  std::array<double, 9> direction;
  array->GetTuple(0, direction.data());
  return direction;
}

void SetPatientDirection(vtkImageData* image, const std::array<double, 9>& direction)
{
  if (!image)
  {
    return;
  }
  vtkNew<vtkDoubleArray> array;
  array->SetName(DirectionArrayName);
  array->SetNumberOfComponents(9);
  array->InsertNextTuple(direction.data());
  image->GetFieldData()->AddArray(array);
}

void CopyVolumeHeader(vtkImageData* from, vtkImageData* to)
{
  if (!from || !to || from == to)
  {
    return;
  }
  for (const char* name : { DirectionArrayName, FormatArrayName })
  {
    vtkAbstractArray* source = from->GetFieldData()->GetAbstractArray(name);
    to->GetFieldData()->RemoveArray(name);
    if (source)
    {
      vtkSmartPointer<vtkAbstractArray> copy;
      copy.TakeReference(source->NewInstance());
      copy->DeepCopy(source);
      to->GetFieldData()->AddArray(copy);
    }
  }
}
}
