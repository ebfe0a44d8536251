// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// NIfTI, NRRD, MetaImage and DICOM through ITK: the only file with ITK's image IO, which is
// slow to compile. Headers are checked (pvgVolumeIOChecks.cxx) before ITK reads voxels.
#include "pvgAtomicFile.h"
#include "pvgError.h"
#include "pvgVTKErrorCatcher.h"
#include "pvgVolumeIO.h"
#include "pvgVolumeIOInternal.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>

#include <itkGDCMImageIO.h>
#include <itkGDCMImageIOFactory.h>
#include <itkGDCMSeriesFileNames.h>
#include <itkImage.h>
#include <itkImageIOBase.h>
#include <itkImageSeriesReader.h>
#include <itkMetaDataObject.h>
#include <itkMetaImageIO.h>
#include <itkMetaImageIOFactory.h>
#include <itkNiftiImageIO.h>
#include <itkNiftiImageIOFactory.h>
#include <itkNrrdImageIO.h>
#include <itkNrrdImageIOFactory.h>
#include <itkRGBPixel.h>
#include <nifti1_io.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>
#include <new>
#include <random>

namespace fs = std::filesystem;

namespace pvg
{
namespace volumeio
{
namespace
{
constexpr std::array<double, 9> Identity = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };

void InitializeITK()
{
  static std::once_flag once;
  std::call_once(once, [] {
    itk::NiftiImageIOFactory::RegisterOneFactory();
    itk::NrrdImageIOFactory::RegisterOneFactory();
    itk::MetaImageIOFactory::RegisterOneFactory();
    itk::GDCMImageIOFactory::RegisterOneFactory();
    // PVG reports a bad file as one line itself; the libraries would also print on stderr.
    nifti_set_debug_level(0);
    itk::Object::GlobalWarningDisplayOff();
  });
}

// The first line of an ITK exception's description, without ITK's location preamble.
std::string Reason(const itk::ExceptionObject& e)
{
  std::string text = e.GetDescription() ? e.GetDescription() : "";
  const auto newline = text.find('\n');
  if (newline != std::string::npos)
  {
    text = text.substr(0, newline);
  }
  text = OneLine(text);
  return text.empty() ? "unreadable" : text;
}

itk::ImageIOBase::Pointer CreateImageIO(Format format)
{
  switch (format)
  {
    case Format::Nifti:
      return itk::NiftiImageIO::New().GetPointer();
    case Format::Nrrd:
      return itk::NrrdImageIO::New().GetPointer();
    case Format::MetaImage:
      return itk::MetaImageIO::New().GetPointer();
    default:
      return nullptr;
  }
}

int VTKType(itk::IOComponentEnum type)
{
  switch (type)
  {
    case itk::IOComponentEnum::UCHAR:
      return VTK_UNSIGNED_CHAR;
    case itk::IOComponentEnum::CHAR:
      return VTK_SIGNED_CHAR;
    case itk::IOComponentEnum::USHORT:
      return VTK_UNSIGNED_SHORT;
    case itk::IOComponentEnum::SHORT:
      return VTK_SHORT;
    case itk::IOComponentEnum::UINT:
      return VTK_UNSIGNED_INT;
    case itk::IOComponentEnum::INT:
      return VTK_INT;
    case itk::IOComponentEnum::ULONG:
      return VTK_UNSIGNED_LONG;
    case itk::IOComponentEnum::LONG:
      return VTK_LONG;
    case itk::IOComponentEnum::ULONGLONG:
      return VTK_UNSIGNED_LONG_LONG;
    case itk::IOComponentEnum::LONGLONG:
      return VTK_LONG_LONG;
    case itk::IOComponentEnum::FLOAT:
      return VTK_FLOAT;
    case itk::IOComponentEnum::DOUBLE:
      return VTK_DOUBLE;
    default:
      return VTK_VOID;
  }
}

itk::IOComponentEnum ITKType(int type)
{
  switch (type)
  {
    case VTK_UNSIGNED_CHAR:
      return itk::IOComponentEnum::UCHAR;
    case VTK_CHAR: // char is signed on the platforms PVG runs on
    case VTK_SIGNED_CHAR:
      return itk::IOComponentEnum::CHAR;
    case VTK_UNSIGNED_SHORT:
      return itk::IOComponentEnum::USHORT;
    case VTK_SHORT:
      return itk::IOComponentEnum::SHORT;
    case VTK_UNSIGNED_INT:
      return itk::IOComponentEnum::UINT;
    case VTK_INT:
      return itk::IOComponentEnum::INT;
    case VTK_UNSIGNED_LONG:
      return itk::IOComponentEnum::ULONG;
    case VTK_LONG:
      return itk::IOComponentEnum::LONG;
    case VTK_UNSIGNED_LONG_LONG:
      return itk::IOComponentEnum::ULONGLONG;
    case VTK_LONG_LONG:
    case VTK_ID_TYPE:
      return itk::IOComponentEnum::LONGLONG;
    case VTK_FLOAT:
      return itk::IOComponentEnum::FLOAT;
    case VTK_DOUBLE:
      return itk::IOComponentEnum::DOUBLE;
    default:
      return itk::IOComponentEnum::UNKNOWNCOMPONENTTYPE;
  }
}

// A volume's geometry as ITK sees it: 3 axes, direction row-major.
struct Geometry
{
  std::array<int, 3> Dimensions{ 1, 1, 1 };
  std::array<double, 3> Origin{ 0, 0, 0 };
  std::array<double, 3> Spacing{ 1, 1, 1 };
  std::array<double, 9> Direction = Identity;
};

// Reads an ITK image header into a Geometry; throws for what PVG cannot hold.
Geometry ReadGeometry(const std::string& path, itk::ImageIOBase* io)
{
  Geometry g;
  const unsigned int n = io->GetNumberOfDimensions();
  if (n < 2)
  {
    throw InputError(path + ": has " + std::to_string(n) + " dimension(s); PVG reads volumes");
  }
  for (unsigned int i = 3; i < n; ++i)
  {
    if (io->GetDimensions(i) > 1)
    {
      throw InputError(path + ": has " + std::to_string(n) + " dimensions (axis " +
                       std::to_string(i + 1) + " has " + std::to_string(io->GetDimensions(i)) +
                       " samples); PVG reads 3D volumes");
    }
  }
  for (unsigned int i = 0; i < std::min(n, 3u); ++i)
  {
    g.Dimensions[i] = static_cast<int>(io->GetDimensions(i));
    g.Origin[i] = io->GetOrigin(i);
    g.Spacing[i] = io->GetSpacing(i);
    const std::vector<double> axis = io->GetDirection(i);
    for (unsigned int r = 0; r < std::min<std::size_t>(axis.size(), 3); ++r)
    {
      g.Direction[r * 3 + i] = axis[r];
    }
  }
  return g;
}

// A MetaImage header's detached data file that is missing: a clearer message than ITK's.
void CheckMetaImageDataFile(const std::string& path, itk::ImageIOBase* io, std::uint64_t bytes)
{
  auto* meta = dynamic_cast<itk::MetaImageIO*>(io);
  if (!meta || !meta->GetMetaImagePointer())
  {
    return;
  }
  const char* data = meta->GetMetaImagePointer()->ElementDataFileName();
  const std::string name = data ? data : "";
  const double ratio = meta->GetMetaImagePointer()->CompressedData() ? DeflateMaximumRatio : 1.0;
  if (name.empty())
  {
    // MetaIO keeps the name as a C string: "\0...LOCAL" is empty here, and MetaIO then asked
    // for an allocation of -1 bytes (fuzz-volume-mha).
    throw InputError(path + ": bad MetaImage header (ElementDataFile is empty or not text)");
  }
  if (name == "LOCAL")
  {
    CheckPayloadFits(path, bytes, FileSize(path), ratio, "the file");
    return;
  }
  // One data file only. A list (LIST) or a pattern ("slice%03d.raw 1 40 1") names several,
  // and MetaIO's own parsing of them reads past its word array on a malformed name
  // (fuzz-volume-mha: heap-buffer-overflow in MetaImage::ReadStream); a name is text.
  if (std::any_of(name.begin(), name.end(),
                  [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; }))
  {
    throw InputError(path + ": bad MetaImage header (ElementDataFile is not a file name)");
  }
  if (name.find('%') != std::string::npos || name.compare(0, 4, "LIST") == 0)
  {
    throw InputError(path + ": its data files (ElementDataFile " +
                     name.substr(0, std::min<std::size_t>(name.size(), 40)) +
                     ") are a list or pattern of files: PVG reads MetaImage data from one file");
  }
  const fs::path file =
    fs::path(name).is_absolute() ? fs::path(name) : fs::path(path).parent_path() / name;
  std::error_code ec;
  if (!fs::is_regular_file(file, ec))
  {
    throw InputError(path + ": its data file " + name + " is missing");
  }
  CheckPayloadFits(path, bytes, FileSize(file.string()), ratio, "its data file " + name);
}

// The geometry to write: the image's own, with the patient direction of `header` (or the
// image). A header of the same dimensions also gives origin and spacing: it is the volume
// the image was derived from, and its geometry is the one to overlay.
Geometry WriteGeometry(vtkImageData* image, vtkImageData* header)
{
  Geometry g;
  vtkImageData* source = header ? header : image;
  g.Direction = PatientDirection(source);
  int extent[6];
  image->GetExtent(extent);
  double origin[3], spacing[3];
  image->GetOrigin(origin);
  image->GetSpacing(spacing);
  int headerDims[3];
  if (header)
  {
    header->GetDimensions(headerDims);
  }
  const bool sameGrid = header && headerDims[0] == extent[1] - extent[0] + 1 &&
    headerDims[1] == extent[3] - extent[2] + 1 && headerDims[2] == extent[5] - extent[4] + 1;
  int start[3] = { extent[0], extent[2], extent[4] };
  if (sameGrid)
  {
    int headerExtent[6];
    header->GetExtent(headerExtent);
    header->GetOrigin(origin);
    header->GetSpacing(spacing);
    start[0] = headerExtent[0];
    start[1] = headerExtent[2];
    start[2] = headerExtent[4];
  }
  for (int i = 0; i < 3; ++i)
  {
    g.Dimensions[i] = extent[2 * i + 1] - extent[2 * i] + 1;
    g.Spacing[i] = spacing[i];
    g.Origin[i] = origin[i];
  }
  // The first voxel sits at origin + start x spacing in data coordinates; in patient space
  // that offset is turned by the direction.
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      g.Origin[r] += g.Direction[r * 3 + c] * start[c] * spacing[c];
    }
  }
  return g;
}

// A DICOM UID under the UUID-derived root 2.25 (ISO/IEC 9834-8): random, so series never clash.
std::string NewUID(std::mt19937_64& random)
{
  return "2.25." + std::to_string(random() >> 1) + std::to_string(random() % 1000000);
}

void WriteDicomSlice(const std::string& file, vtkImageData* image, const Geometry& g, int k,
                     itk::IOComponentEnum type, const std::map<std::string, std::string>& tags)
{
  auto io = itk::GDCMImageIO::New();
  io->KeepOriginalUIDOn();
  itk::MetaDataDictionary& dictionary = io->GetMetaDataDictionary();
  for (const auto& tag : tags)
  {
    itk::EncapsulateMetaData<std::string>(dictionary, tag.first, tag.second);
  }
  io->SetNumberOfDimensions(3);
  itk::ImageIORegion region(3);
  for (unsigned int i = 0; i < 3; ++i)
  {
    // Slice k lies k steps along the third axis of the patient direction.
    const double origin = g.Origin[i] + g.Direction[i * 3 + 2] * k * g.Spacing[2];
    io->SetDimensions(i, i == 2 ? 1 : g.Dimensions[i]);
    io->SetSpacing(i, g.Spacing[i]);
    io->SetOrigin(i, origin);
    io->SetDirection(i,
                     std::vector<double>{ g.Direction[i], g.Direction[3 + i], g.Direction[6 + i] });
    region.SetIndex(i, 0);
    region.SetSize(i, i == 2 ? 1 : g.Dimensions[i]);
  }
  io->SetComponentType(type);
  io->SetNumberOfComponents(1);
  io->SetPixelType(itk::IOPixelEnum::SCALAR);
  io->SetFileName(file);
  io->SetIORegion(region);
  const std::size_t sliceBytes =
    static_cast<std::size_t>(g.Dimensions[0]) * g.Dimensions[1] * image->GetScalarSize();
  io->Write(static_cast<const char*>(image->GetScalarPointer()) + k * sliceBytes);
}

// --- DICOM ---------------------------------------------------------------------------------

template<typename TPixel, int VTKScalar, int Components>
vtkSmartPointer<vtkImageData> ReadSeriesAs(const std::vector<std::string>& files,
                                           itk::GDCMImageIO* io)
{
  using ImageType = itk::Image<TPixel, 3>;
  auto reader = itk::ImageSeriesReader<ImageType>::New();
  reader->SetImageIO(io);
  reader->SetFileNames(files);
  reader->Update();
  ImageType* itkImage = reader->GetOutput();
  const auto size = itkImage->GetLargestPossibleRegion().GetSize();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(static_cast<int>(size[0]), static_cast<int>(size[1]),
                       static_cast<int>(size[2]));
  std::array<double, 9> direction;
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      direction[i * 3 + j] = itkImage->GetDirection()[i][j];
    }
  }
  image->SetOrigin(itkImage->GetOrigin()[0], itkImage->GetOrigin()[1], itkImage->GetOrigin()[2]);
  image->SetSpacing(itkImage->GetSpacing()[0], itkImage->GetSpacing()[1],
                    itkImage->GetSpacing()[2]);
  image->AllocateScalars(VTKScalar, Components);
  std::memcpy(image->GetScalarPointer(), itkImage->GetBufferPointer(),
              itkImage->GetLargestPossibleRegion().GetNumberOfPixels() * sizeof(TPixel));
  image->GetPointData()->GetScalars()->SetName("Scalars");
  SetPatientDirection(image, direction);
  return image;
}
}

vtkSmartPointer<vtkImageData> ReadWithITK(const std::string& path, Format format)
{
  InitializeITK();
  itk::ImageIOBase::Pointer io = CreateImageIO(format);
  const std::string title = FormatTitle(format);
  if (format == Format::Nifti)
  {
    // Before ITK sees the header: a NaN in the sform aborts the process inside vnl, and a
    // gzip stream with a bad CRC would be read as voxels (or said to be no NIfTI at all).
    CheckNiftiFile(path);
  }
  if (format == Format::MetaImage)
  {
    // Before ITK: MetaIO reads a negative NDims's worth of values without end.
    CheckMetaImageHeader(path);
  }
  if (format == Format::Nrrd)
  {
    // Before ITK: NrrdIO takes seconds over a header claiming hundreds of megabytes.
    CheckNrrdFile(path);
  }
  if (!io->CanReadFile(path.c_str()))
  {
    throw InputError(path + ": not a " + title + " file");
  }
  io->SetFileName(path);
  try
  {
    io->ReadImageInformation();
  }
  catch (const itk::ExceptionObject& e)
  {
    throw InputError(path + ": cannot read the " + title + " header (" + Reason(e) + ")");
  }
  const int type = VTKType(io->GetComponentType());
  const int components = static_cast<int>(io->GetNumberOfComponents());
  if (type == VTK_VOID || components < 1)
  {
    throw InputError(path + ": unsupported voxel type " +
                     itk::ImageIOBase::GetComponentTypeAsString(io->GetComponentType()));
  }
  // Sizes first, as the header claims them (ITK holds them unsigned: -5 is huge), then
  // against what the file holds, all before anything is allocated.
  std::array<std::int64_t, 3> dims{ 1, 1, 1 };
  for (unsigned int i = 0; i < std::min(io->GetNumberOfDimensions(), 3u); ++i)
  {
    const auto d = io->GetDimensions(i);
    dims[i] = d > static_cast<itk::SizeValueType>(MaximumDimension) ? MaximumDimension + 1
                                                                    : static_cast<std::int64_t>(d);
  }
  const std::uint64_t bytes =
    CheckVolumeSize(path, dims, components, static_cast<std::int64_t>(io->GetComponentSize()));
  const Geometry g = ReadGeometry(path, io);
  if (format == Format::MetaImage)
  {
    CheckMetaImageDataFile(path, io, bytes);
  }
  if (format == Format::Nifti)
  {
    // Again after ITK read the header: CheckNiftiFile leaves headers it cannot decode
    // (sizeof_hdr not 348) to ITK, which still took a 379-byte file claiming 6 x 24576 x 64
    // voxels (fuzz-volume-nii; up to 4 GiB allocated before "truncated"). A .nii or .nii.gz
    // holds its voxels: raw 1:1, deflate at most 1032:1.
    CheckPayloadFits(path, bytes, FileSize(path),
                     EndsWith(Lower(path), ".gz") ? DeflateMaximumRatio : 1.0, "the file");
  }
  const std::size_t voxels = static_cast<std::size_t>(g.Dimensions[0]) * g.Dimensions[1] *
    static_cast<std::size_t>(g.Dimensions[2]);
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(g.Dimensions.data());
  image->SetOrigin(g.Origin.data());
  image->SetSpacing(g.Spacing.data());
  try
  {
    image->AllocateScalars(type, components);
  }
  catch (const std::bad_alloc&)
  {
    throw InputError(path + ": too large to load (" + std::to_string(bytes) + " bytes)");
  }
  if (!image->GetPointData()->GetScalars() ||
      image->GetPointData()->GetScalars()->GetNumberOfValues() !=
        static_cast<vtkIdType>(voxels * components))
  {
    throw InputError(path + ": too large to load (" + std::to_string(bytes) + " bytes)");
  }

  itk::ImageIORegion region(io->GetNumberOfDimensions());
  for (unsigned int i = 0; i < io->GetNumberOfDimensions(); ++i)
  {
    region.SetIndex(i, 0);
    region.SetSize(i, io->GetDimensions(i));
  }
  io->SetIORegion(region);
  QuietStderr quiet;
  try
  {
    io->Read(image->GetScalarPointer());
  }
  catch (const itk::ExceptionObject&)
  {
    throw InputError(path + ": truncated or corrupt file (expected " + std::to_string(bytes) +
                     " bytes of voxel data)");
  }
  // MetaIO says so only on stderr when it reads less than the header promised.
  if (format == Format::MetaImage && quiet.Text().find("not read completely") != std::string::npos)
  {
    throw InputError(path + ": truncated file (expected " + std::to_string(bytes) +
                     " bytes of voxel data)");
  }
  image->GetPointData()->GetScalars()->SetName("Scalars");
  SetPatientDirection(image, g.Direction);
  SetSourceFormat(image, FormatName(format));
  return image;
}

vtkSmartPointer<vtkImageData> ReadDicomSeries(const std::string& path)
{
  InitializeITK();
  std::vector<std::string> files;
  try
  {
    auto names = itk::GDCMSeriesFileNames::New();
    names->SetUseSeriesDetails(true);
    names->SetDirectory(path);
    // A folder may hold several series: take the one with the most slices.
    for (const std::string& uid : names->GetSeriesUIDs())
    {
      const auto series = names->GetFileNames(uid);
      if (series.size() > files.size())
      {
        files = series;
      }
    }
  }
  catch (const itk::ExceptionObject& e)
  {
    throw InputError(path + ": cannot scan the DICOM folder (" + Reason(e) + ")");
  }
  if (files.empty())
  {
    throw InputError(path + ": no DICOM series in this folder");
  }

  auto io = itk::GDCMImageIO::New();
  try
  {
    io->SetFileName(files.front());
    io->ReadImageInformation();
    const int components = static_cast<int>(io->GetNumberOfComponents());
    vtkSmartPointer<vtkImageData> image;
    if (components == 3)
    {
      image = ReadSeriesAs<itk::RGBPixel<unsigned char>, VTK_UNSIGNED_CHAR, 3>(files, io);
    }
    else if (components != 1)
    {
      throw InputError(path + ": DICOM series with " + std::to_string(components) +
                       " components per pixel are not supported");
    }
    else
    {
      switch (io->GetComponentType())
      {
        case itk::IOComponentEnum::UCHAR:
          image = ReadSeriesAs<unsigned char, VTK_UNSIGNED_CHAR, 1>(files, io);
          break;
        case itk::IOComponentEnum::CHAR:
          image = ReadSeriesAs<signed char, VTK_SIGNED_CHAR, 1>(files, io);
          break;
        case itk::IOComponentEnum::USHORT:
          image = ReadSeriesAs<unsigned short, VTK_UNSIGNED_SHORT, 1>(files, io);
          break;
        case itk::IOComponentEnum::SHORT:
          image = ReadSeriesAs<short, VTK_SHORT, 1>(files, io);
          break;
        case itk::IOComponentEnum::UINT:
          image = ReadSeriesAs<unsigned int, VTK_UNSIGNED_INT, 1>(files, io);
          break;
        case itk::IOComponentEnum::INT:
          image = ReadSeriesAs<int, VTK_INT, 1>(files, io);
          break;
        case itk::IOComponentEnum::FLOAT:
          image = ReadSeriesAs<float, VTK_FLOAT, 1>(files, io);
          break;
        default: // rescaled or wide types
          image = ReadSeriesAs<double, VTK_DOUBLE, 1>(files, io);
          break;
      }
    }
    SetSourceFormat(image, "dicom");
    return image;
  }
  catch (const itk::ExceptionObject& e)
  {
    throw InputError(path + ": cannot read the DICOM series (" + Reason(e) + ")");
  }
  catch (const std::bad_alloc&)
  {
    throw InputError(path + ": DICOM series too large to load");
  }
}

void WriteWithITK(const std::string& path, const std::string& temporary, Format format,
                  vtkImageData* image, vtkImageData* header)
{
  InitializeITK();
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  const itk::IOComponentEnum type = ITKType(scalars->GetDataType());
  if (type == itk::IOComponentEnum::UNKNOWNCOMPONENTTYPE)
  {
    throw Error(path + ": cannot write voxels of type " + scalars->GetDataTypeAsString());
  }
  const int components = scalars->GetNumberOfComponents();
  const Geometry g = WriteGeometry(image, header);

  itk::ImageIOBase::Pointer io = CreateImageIO(format);
  io->SetNumberOfDimensions(3);
  itk::ImageIORegion region(3);
  for (unsigned int i = 0; i < 3; ++i)
  {
    io->SetDimensions(i, g.Dimensions[i]);
    io->SetSpacing(i, g.Spacing[i]);
    io->SetOrigin(i, g.Origin[i]);
    io->SetDirection(i,
                     std::vector<double>{ g.Direction[i], g.Direction[3 + i], g.Direction[6 + i] });
    region.SetIndex(i, 0);
    region.SetSize(i, g.Dimensions[i]);
  }
  io->SetComponentType(type);
  io->SetNumberOfComponents(components);
  const bool bytes = type == itk::IOComponentEnum::UCHAR;
  io->SetPixelType(components == 1              ? itk::IOPixelEnum::SCALAR
                     : bytes && components == 3 ? itk::IOPixelEnum::RGB
                     : bytes && components == 4 ? itk::IOPixelEnum::RGBA
                                                : itk::IOPixelEnum::VECTOR);
  io->SetUseCompression(true); // NIfTI compresses by ".gz" in the name alone
  io->SetFileName(temporary);
  io->SetIORegion(region);
  try
  {
    io->Write(image->GetScalarPointer());
  }
  catch (const itk::ExceptionObject& e)
  {
    throw Error(path + ": cannot write (" + Reason(e) + ")");
  }
}
}

using namespace volumeio;

void WriteDicomSeries(const std::string& folder, vtkImageData* image, vtkImageData* header)
{
  if (!image || image->GetNumberOfPoints() == 0 || !image->GetPointData()->GetScalars())
  {
    throw Error(folder + ": nothing to write (empty volume)");
  }
  const int vtkType = image->GetScalarType();
  const itk::IOComponentEnum type = ITKType(vtkType);
  if (image->GetNumberOfScalarComponents() != 1 || vtkType == VTK_FLOAT || vtkType == VTK_DOUBLE ||
      image->GetScalarSize() > 4)
  {
    throw Error(folder + ": a DICOM series needs one integer component of at most 32 bits");
  }
  std::error_code ec;
  const fs::path target = fs::path(folder).lexically_normal();
  const fs::path name =
    target.filename().empty() ? target.parent_path().filename() : target.filename();
  const fs::path parent = fs::absolute(target, ec).parent_path();
  if (fs::exists(target, ec))
  {
    throw Error(folder + ": already exists (a DICOM series is written into a new folder)");
  }
  if (!fs::is_directory(parent, ec))
  {
    throw Error(folder + ": folder " + parent.string() + " does not exist");
  }
  InitializeITK();
  std::random_device seed;
  std::mt19937_64 random(seed());
  // The series is written into a temporary folder beside its destination and committed like
  // any other output (pvgAtomicFile.h): renamed at once, or, inside a command's
  // OutputTransaction, only when every output of the command was written.
  AtomicFile staged((parent / name).string());
  const fs::path temporary = staged.TemporaryPath();
  fs::create_directory(temporary, ec);
  if (ec)
  {
    throw Error(folder + ": cannot create a folder (" + ec.message() + ")");
  }
  const Geometry g = WriteGeometry(image, header);
  QuietStderr quiet;
  std::map<std::string, std::string> tags = {
    { "0008|0060", "MR" },
    { "0008|0016", "1.2.840.10008.5.1.4.1.1.4" }, // MR Image Storage: it has a patient position
    { "0028|0004", "MONOCHROME2" },
    { "0020|000d", NewUID(random) },
    { "0020|000e", NewUID(random) },
    { "0020|0052", NewUID(random) },
    { "0008|103e", "PVG export" }
  };
  try
  {
    for (int k = 0; k < g.Dimensions[2]; ++k)
    {
      char file[32];
      std::snprintf(file, sizeof(file), "IM%04d.dcm", k + 1);
      tags["0020|0013"] = std::to_string(k + 1);
      tags["0008|0018"] = NewUID(random);
      WriteDicomSlice((temporary / file).string(), image, g, k, type, tags);
    }
  }
  catch (const itk::ExceptionObject& e)
  {
    throw Error(folder + ": cannot write the DICOM series (" + Reason(e) + ")");
  }
  staged.Commit();
}

}
