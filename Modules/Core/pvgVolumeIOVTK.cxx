// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// VTK XML image (.vti) and legacy VTK structured points (.vtk) through VTK's readers and
// writers, with the checks those readers leave out: extents and sizes before allocation, and
// arrays as long as the grid after reading.
#include "pvgError.h"
#include "pvgVTKErrorCatcher.h"
#include "pvgVolumeIO.h"
#include "pvgVolumeIOInternal.h"
#include "pvgXmlDataChecks.h"

#include <vtkDataArray.h>
#include <vtkDataSetReader.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkStructuredPoints.h>
#include <vtkStructuredPointsReader.h>
#include <vtkStructuredPointsWriter.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLImageDataWriter.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace pvg
{
namespace volumeio
{
namespace
{
// Checks a VTK reader's output and makes it PVG's volume: a fresh image with the header.
vtkSmartPointer<vtkImageData> AdoptVTKOutput(const std::string& path, vtkImageData* output,
                                             const ErrorCatcher& errors, Format format)
{
  if (errors.HasError())
  {
    throw InputError(path + ": " + errors.Message());
  }
  if (!output || output->GetNumberOfPoints() == 0 || !output->GetPointData()->GetScalars())
  {
    throw InputError(path + ": no voxel data in this " + FormatTitle(format) + " file");
  }
  // Every point array must cover the grid: the legacy reader keeps an array of 3 values for
  // a 4 x 4 x 4 grid, and whoever reads voxel 63 reads memory that was never written.
  vtkPointData* arrays = output->GetPointData();
  for (int i = 0; i < arrays->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* array = arrays->GetAbstractArray(i);
    if (array && array->GetNumberOfTuples() != output->GetNumberOfPoints())
    {
      throw InputError(path + ": truncated or inconsistent file (array '" +
                       std::string(array->GetName() ? array->GetName() : "") + "' holds " +
                       std::to_string(array->GetNumberOfTuples()) + " values for " +
                       std::to_string(output->GetNumberOfPoints()) + " voxels)");
    }
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->ShallowCopy(output);
  vtkNew<vtkFieldData> fields;
  fields->DeepCopy(output->GetFieldData());
  image->SetFieldData(fields);
  TakeImageDirection(image);
  SetSourceFormat(image, FormatName(format));
  return image;
}

// The grid an extent describes, checked before any reader allocates it: inverted extents
// (max < min) gave negative voxel counts, huge ones std::bad_alloc. Each voxel takes at least
// one byte of the file, or 1/1032 of one when deflated.
void CheckExtent(const std::string& path, const int extent[6], double ratio)
{
  for (int i = 0; i < 3; ++i)
  {
    if (extent[2 * i + 1] < extent[2 * i])
    {
      throw InputError(path + ": bad extent (" + std::to_string(extent[2 * i]) + " to " +
                       std::to_string(extent[2 * i + 1]) + " along axis " + std::to_string(i) +
                       ")");
    }
  }
  const std::array<std::int64_t, 3> dims{ static_cast<std::int64_t>(extent[1]) - extent[0] + 1,
                                          static_cast<std::int64_t>(extent[3]) - extent[2] + 1,
                                          static_cast<std::int64_t>(extent[5]) - extent[4] + 1 };
  const std::uint64_t voxels = CheckVolumeSize(path, dims, 1, 1);
  CheckPayloadFits(path, voxels, FileSize(path), ratio, "the file");
}

// The values on the data lines of an ASCII legacy VTK file after its POINT_DATA line: lines
// that start like a number (keyword lines start with a letter).
std::uintmax_t AsciiDataValues(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::string line;
  bool data = false;
  std::uintmax_t values = 0;
  while (std::getline(in, line))
  {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos)
    {
      continue;
    }
    const char c = line[first];
    const bool numeric =
      std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '+' || c == '.';
    if (!numeric)
    {
      data = data || line.compare(first, 10, "POINT_DATA") == 0;
      continue;
    }
    if (data)
    {
      std::istringstream words(line);
      std::string word;
      while (words >> word)
      {
        ++values;
      }
    }
  }
  return values;
}

// The component counts of a legacy VTK file's SCALARS (4th word, 1 when absent) and
// COLOR_SCALARS (3rd word) lines must be whole numbers from 1 to 4, as the format defines them:
// VTK reads as many values a point as they say before anything checks them (fuzz-volume-vtk:
// "COLOR_SCALARS ImageS0.784314 08784314" read 8,784,314 values a point past the 20 s bound).
void CheckLegacyComponents(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::string line;
  for (long long number = 1; std::getline(in, line); ++number)
  {
    std::istringstream words(line);
    std::string keyword, name, third, fourth;
    words >> keyword;
    // VTK matches keywords by their first letters, in any case ("COLOR_SCALARS%" is one).
    std::transform(keyword.begin(), keyword.end(), keyword.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    const bool color = keyword.compare(0, 13, "color_scalars") == 0;
    if (!color && keyword.compare(0, 7, "scalars") != 0)
    {
      continue;
    }
    words >> name >> third >> fourth;
    const std::string count = color ? third : fourth;
    if (!color && count.empty())
    {
      continue; // SCALARS name type: one component
    }
    char* end = nullptr;
    const long n = std::strtol(count.c_str(), &end, 10);
    if (count.empty() || *end != '\0' || n < 1 || n > 4)
    {
      throw InputError(path + ":" + std::to_string(number) + ": " +
                       (color ? "COLOR_SCALARS" : "SCALARS") + " has a component count ('" + count.substr(0, 20) +
                       "') that is not a whole number from 1 to 4");
    }
  }
}

// DIMENSIONS of a legacy VTK structured points file, read from its header (-1 when absent).
std::array<std::int64_t, 3> LegacyDimensions(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::string line;
  for (int i = 0; i < 32 && std::getline(in, line); ++i)
  {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (Lower(keyword) == "dimensions")
    {
      std::array<std::int64_t, 3> dims{ -1, -1, -1 };
      words >> dims[0] >> dims[1] >> dims[2];
      return words ? dims : std::array<std::int64_t, 3>{ 0, 0, 0 };
    }
  }
  return { -1, -1, -1 };
}
}

vtkSmartPointer<vtkImageData> ReadVti(const std::string& path)
{
  vtkNew<vtkXMLImageDataReader> reader;
  ErrorCatcher errors(reader.GetPointer());
  if (!reader->CanReadFile(path.c_str()))
  {
    throw InputError(path + ": not a VTK XML image file (.vti)");
  }
  xmlio::CheckDataArrayHeaders(path);
  reader->SetFileName(path.c_str());
  reader->UpdateInformation();
  if (errors.HasError())
  {
    throw InputError(path + ": " + errors.Message());
  }
  int extent[6];
  reader->GetOutputInformation(0)->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
  CheckExtent(path, extent, DeflateMaximumRatio);
  reader->Update();
  return AdoptVTKOutput(path, reader->GetOutput(), errors, Format::Vti);
}

vtkSmartPointer<vtkImageData> ReadLegacyVtk(const std::string& path)
{
  {
    vtkNew<vtkDataSetReader> probe;
    ErrorCatcher errors(probe.GetPointer());
    probe->SetFileName(path.c_str());
    const int type = probe->ReadOutputType();
    if (type < 0)
    {
      throw InputError(path + ": not a legacy VTK file");
    }
    if (type != VTK_STRUCTURED_POINTS && type != VTK_IMAGE_DATA)
    {
      throw InputError(path + ": this legacy VTK file holds a " +
                       (type == VTK_POLY_DATA ? std::string("mesh (polydata)")
                                              : std::string("non-image data set")) +
                       ", not a volume (structured points)");
    }
  }
  CheckLegacyComponents(path);
  const std::array<std::int64_t, 3> dims = LegacyDimensions(path);
  if (dims[0] != -1)
  {
    // ASCII or binary, every voxel takes at least one byte of the file.
    const int extent[6] = {
      0, static_cast<int>(std::clamp<std::int64_t>(dims[0], -1, 1 << 30)) - 1,
      0, static_cast<int>(std::clamp<std::int64_t>(dims[1], -1, 1 << 30)) - 1,
      0, static_cast<int>(std::clamp<std::int64_t>(dims[2], -1, 1 << 30)) - 1
    };
    CheckExtent(path, extent, 1.0);
  }
  vtkNew<vtkStructuredPointsReader> reader;
  ErrorCatcher errors(reader.GetPointer());
  reader->SetFileName(path.c_str());
  reader->Update();
  auto image = AdoptVTKOutput(path, reader->GetOutput(), errors, Format::LegacyVtk);
  // The legacy reader reports a short read only as a generic warning (not even that when
  // warnings are off) and keeps the array it allocated, partly uninitialised: compare what
  // the arrays need with what the file holds instead.
  if (reader->GetFileType() == VTK_ASCII)
  {
    std::uintmax_t needed = 0;
    vtkPointData* arrays = image->GetPointData();
    for (int i = 0; i < arrays->GetNumberOfArrays(); ++i)
    {
      if (vtkDataArray* array = arrays->GetArray(i))
      {
        needed += static_cast<std::uintmax_t>(array->GetNumberOfValues());
      }
    }
    const std::uintmax_t values = AsciiDataValues(path);
    if (values < needed)
    {
      throw InputError(path + ": truncated file (its arrays need " + std::to_string(needed) +
                       " values, the file holds " + std::to_string(values) + ")");
    }
  }
  if (reader->GetFileType() == VTK_BINARY)
  {
    std::uintmax_t needed = 0;
    vtkPointData* arrays = image->GetPointData();
    for (int i = 0; i < arrays->GetNumberOfArrays(); ++i)
    {
      if (vtkDataArray* array = arrays->GetArray(i))
      {
        needed +=
          static_cast<std::uintmax_t>(array->GetNumberOfValues()) * array->GetDataTypeSize();
      }
    }
    std::error_code ec;
    const std::uintmax_t size = fs::file_size(path, ec);
    if (!ec && size < needed)
    {
      throw InputError(path + ": truncated file (expected at least " + std::to_string(needed) +
                       " bytes of voxel data, the file has " + std::to_string(size) + ")");
    }
  }
  return image;
}

void WriteWithVTK(const std::string& path, const std::string& temporary, Format format,
                  vtkImageData* image, vtkImageData* header)
{
  // A copy carries the header without touching the caller's image.
  vtkNew<vtkImageData> copy;
  copy->ShallowCopy(image);
  vtkNew<vtkFieldData> fields;
  fields->DeepCopy(image->GetFieldData());
  copy->SetFieldData(fields);
  if (header)
  {
    CopyVolumeHeader(header, copy);
    // As through ITK: a header on the same grid gives the geometry too.
    int dims[3], headerDims[3];
    image->GetDimensions(dims);
    header->GetDimensions(headerDims);
    if (std::equal(dims, dims + 3, headerDims))
    {
      copy->SetExtent(header->GetExtent());
      copy->SetOrigin(header->GetOrigin());
      copy->SetSpacing(header->GetSpacing());
    }
  }
  int ok = 0;
  std::string message;
  if (format == Format::Vti)
  {
    vtkNew<vtkXMLImageDataWriter> writer;
    ErrorCatcher errors(writer.GetPointer());
    writer->SetInputData(copy);
    writer->SetFileName(temporary.c_str());
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    ok = writer->Write() && !errors.HasError();
    message = errors.Message();
  }
  else
  {
    vtkNew<vtkStructuredPointsWriter> writer;
    ErrorCatcher errors(writer.GetPointer());
    writer->SetInputData(copy);
    writer->SetFileName(temporary.c_str());
    writer->SetFileTypeToBinary();
    ok = writer->Write() && !errors.HasError();
    message = errors.Message();
  }
  if (!ok)
  {
    throw Error(path + ": cannot write" + (message.empty() ? "" : " (" + message + ")"));
  }
}

}
}
