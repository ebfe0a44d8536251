#include "pvgVolumeIO.h"

#include "pvgAtomicFile.h"
#include "pvgError.h"
#include "pvgVTKErrorCatcher.h"

#include <vtkDataArray.h>
#include <vtkDataSetReader.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkSLCReader.h>
#include <vtkStringArray.h>
#include <vtkStructuredPoints.h>
#include <vtkStructuredPointsReader.h>
#include <vtkStructuredPointsWriter.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLImageDataWriter.h>

// ITK stays in this file: it is slow to compile.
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
#include <znzlib.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <new>
#include <random>

namespace fs = std::filesystem;

namespace pvg
{
namespace
{
constexpr const char* DirectionArrayName = "PVGDirection";
constexpr const char* FormatArrayName = "PVGSourceFormat";
constexpr std::array<double, 9> Identity = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };

enum class Format
{
  Unknown,
  Nifti,
  Nrrd,
  MetaImage,
  Vti,
  LegacyVtk,
  Slc,
  Dicom
};

struct FormatEntry
{
  const char* Extension;
  Format Kind;
};

// Longest extensions first, so ".nii.gz" wins over ".gz".
constexpr FormatEntry Extensions[] = { { ".nii.gz", Format::Nifti }, { ".nii", Format::Nifti },
  { ".nrrd", Format::Nrrd }, { ".nhdr", Format::Nrrd }, { ".mha", Format::MetaImage },
  { ".mhd", Format::MetaImage }, { ".vti", Format::Vti }, { ".vtk", Format::LegacyVtk },
  { ".slc", Format::Slc } };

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

std::string KnownExtensions()
{
  std::string list;
  for (const auto& entry : Extensions)
  {
    list += (list.empty() ? "" : ", ") + std::string(entry.Extension);
  }
  return list + " or a DICOM folder";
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

// --- ITK -----------------------------------------------------------------------------------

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
void CheckMetaImageDataFile(const std::string& path, itk::ImageIOBase* io)
{
  auto* meta = dynamic_cast<itk::MetaImageIO*>(io);
  if (!meta || !meta->GetMetaImagePointer())
  {
    return;
  }
  const char* data = meta->GetMetaImagePointer()->ElementDataFileName();
  const std::string name = data ? data : "";
  if (name.empty() || name == "LOCAL" || name.find(' ') != std::string::npos ||
    name.find('%') != std::string::npos || name.compare(0, 4, "LIST") == 0)
  {
    return;
  }
  const fs::path file = fs::path(name).is_absolute() ? fs::path(name)
                                                      : fs::path(path).parent_path() / name;
  std::error_code ec;
  if (!fs::is_regular_file(file, ec))
  {
    throw InputError(path + ": its data file " + name + " is missing");
  }
}

// Where a single-file NIfTI-1 keeps its voxels, from its header (either byte order).
struct NiftiLayout
{
  std::size_t DataStart = 0;
  std::size_t DataBytes = 0;
};

bool ParseNiftiHeader(const unsigned char* header, NiftiLayout& layout)
{
  auto bytes = [&](int offset, int size) {
    unsigned char value[8];
    std::memcpy(value, header + offset, size);
    return std::vector<unsigned char>(value, value + size);
  };
  int sizeofHeader;
  std::memcpy(&sizeofHeader, header, 4);
  const bool swap = sizeofHeader != 348;
  auto get = [&](int offset, int size, void* out) {
    std::vector<unsigned char> value = bytes(offset, size);
    if (swap)
    {
      std::reverse(value.begin(), value.end());
    }
    std::memcpy(out, value.data(), size);
  };
  get(0, 4, &sizeofHeader);
  if (sizeofHeader != 348)
  {
    return false;
  }
  short dim[8], bitpix;
  for (int i = 0; i < 8; ++i)
  {
    get(40 + 2 * i, 2, &dim[i]);
  }
  get(72, 2, &bitpix);
  float offset;
  get(108, 4, &offset);
  if (dim[0] < 1 || dim[0] > 7 || bitpix <= 0)
  {
    return false;
  }
  std::size_t count = 1;
  for (int i = 1; i <= dim[0]; ++i)
  {
    count *= static_cast<std::size_t>(std::max<short>(dim[i], 1));
  }
  layout.DataBytes = count * static_cast<std::size_t>(bitpix) / 8;
  layout.DataStart = static_cast<std::size_t>(std::max(offset, 348.0f));
  return true;
}

// nifti's own reader takes a truncated gzip stream for complete (znzread returns zlib's error
// as a huge byte count), so PVG measures the payload itself before ITK reads the voxels.
void CheckNiftiPayload(const std::string& path)
{
  znzFile file = znzopen(path.c_str(), "rb", EndsWith(Lower(path), ".gz") ? 1 : 0);
  if (znz_isnull(file))
  {
    throw InputError(path + ": cannot open the file");
  }
  std::vector<unsigned char> buffer(1 << 20);
  NiftiLayout layout;
  std::size_t available = znzread(buffer.data(), 1, 348, file);
  const bool parsed = available == 348 && ParseNiftiHeader(buffer.data(), layout);
  while (parsed && available < layout.DataStart + layout.DataBytes)
  {
    const std::size_t wanted =
      std::min(buffer.size(), layout.DataStart + layout.DataBytes - available);
    const std::size_t n = znzread(buffer.data(), 1, wanted, file);
    if (n == 0 || n > wanted)
    {
      break; // the end of the data, or a zlib error
    }
    available += n;
  }
  znzclose(file);
  if (parsed && available < layout.DataStart + layout.DataBytes)
  {
    throw InputError(path + ": truncated file (expected " + std::to_string(layout.DataBytes) +
      " bytes of voxel data, found " +
      std::to_string(available > layout.DataStart ? available - layout.DataStart : 0) + ")");
  }
}

vtkSmartPointer<vtkImageData> ReadWithITK(const std::string& path, Format format)
{
  InitializeITK();
  itk::ImageIOBase::Pointer io = CreateImageIO(format);
  const std::string title = FormatTitle(format);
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
  const Geometry g = ReadGeometry(path, io);
  const int type = VTKType(io->GetComponentType());
  const int components = static_cast<int>(io->GetNumberOfComponents());
  if (type == VTK_VOID || components < 1)
  {
    throw InputError(path + ": unsupported voxel type " +
      itk::ImageIOBase::GetComponentTypeAsString(io->GetComponentType()));
  }
  if (format == Format::MetaImage)
  {
    CheckMetaImageDataFile(path, io);
  }
  if (format == Format::Nifti)
  {
    CheckNiftiPayload(path);
  }

  const std::size_t voxels = static_cast<std::size_t>(g.Dimensions[0]) * g.Dimensions[1] *
    static_cast<std::size_t>(g.Dimensions[2]);
  const std::size_t bytes = voxels * components * io->GetComponentSize();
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

// --- DICOM ---------------------------------------------------------------------------------

template <typename TPixel, int VTKScalar, int Components>
vtkSmartPointer<vtkImageData> ReadSeriesAs(
  const std::vector<std::string>& files, itk::GDCMImageIO* io)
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
  image->SetSpacing(
    itkImage->GetSpacing()[0], itkImage->GetSpacing()[1], itkImage->GetSpacing()[2]);
  image->AllocateScalars(VTKScalar, Components);
  std::memcpy(image->GetScalarPointer(), itkImage->GetBufferPointer(),
    itkImage->GetLargestPossibleRegion().GetNumberOfPixels() * sizeof(TPixel));
  image->GetPointData()->GetScalars()->SetName("Scalars");
  SetPatientDirection(image, direction);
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

// --- VTK readers ---------------------------------------------------------------------------

// Checks a VTK reader's output and makes it PVG's volume: a fresh image with the header.
vtkSmartPointer<vtkImageData> AdoptVTKOutput(
  const std::string& path, vtkImageData* output, const ErrorCatcher& errors, Format format)
{
  if (errors.HasError())
  {
    throw InputError(path + ": " + errors.Message());
  }
  if (!output || output->GetNumberOfPoints() == 0 || !output->GetPointData()->GetScalars())
  {
    throw InputError(path + ": no voxel data in this " + FormatTitle(format) + " file");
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

vtkSmartPointer<vtkImageData> ReadVti(const std::string& path)
{
  vtkNew<vtkXMLImageDataReader> reader;
  ErrorCatcher errors(reader.GetPointer());
  if (!reader->CanReadFile(path.c_str()))
  {
    throw InputError(path + ": not a VTK XML image file (.vti)");
  }
  reader->SetFileName(path.c_str());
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
        (type == VTK_POLY_DATA ? std::string("mesh (polydata)") : std::string("non-image data set")) +
        ", not a volume (structured points)");
    }
  }
  vtkNew<vtkStructuredPointsReader> reader;
  ErrorCatcher errors(reader.GetPointer());
  reader->SetFileName(path.c_str());
  reader->Update();
  auto image = AdoptVTKOutput(path, reader->GetOutput(), errors, Format::LegacyVtk);
  // The legacy reader reports a short binary read only as a generic warning (not even that
  // when warnings are off) and keeps the array it allocated: compare sizes instead.
  if (reader->GetFileType() == VTK_BINARY)
  {
    std::uintmax_t needed = 0;
    vtkPointData* arrays = image->GetPointData();
    for (int i = 0; i < arrays->GetNumberOfArrays(); ++i)
    {
      if (vtkDataArray* array = arrays->GetArray(i))
      {
        needed += static_cast<std::uintmax_t>(array->GetNumberOfValues()) * array->GetDataTypeSize();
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

vtkSmartPointer<vtkImageData> ReadSlc(const std::string& path)
{
  vtkNew<vtkSLCReader> reader;
  ErrorCatcher errors(reader.GetPointer());
  if (!reader->CanReadFile(path.c_str()))
  {
    throw InputError(path + ": not an SLC file");
  }
  reader->SetFileName(path.c_str());
  reader->Update();
  return AdoptVTKOutput(path, reader->GetOutput(), errors, Format::Slc);
}

// --- writing -------------------------------------------------------------------------------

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
    io->SetDirection(i, std::vector<double>{ g.Direction[i], g.Direction[3 + i], g.Direction[6 + i] });
    region.SetIndex(i, 0);
    region.SetSize(i, g.Dimensions[i]);
  }
  io->SetComponentType(type);
  io->SetNumberOfComponents(components);
  const bool bytes = type == itk::IOComponentEnum::UCHAR;
  io->SetPixelType(components == 1 ? itk::IOPixelEnum::SCALAR
      : bytes && components == 3   ? itk::IOPixelEnum::RGB
      : bytes && components == 4   ? itk::IOPixelEnum::RGBA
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
    io->SetDirection(i, std::vector<double>{ g.Direction[i], g.Direction[3 + i], g.Direction[6 + i] });
    region.SetIndex(i, 0);
    region.SetSize(i, i == 2 ? 1 : g.Dimensions[i]);
  }
  io->SetComponentType(type);
  io->SetNumberOfComponents(1);
  io->SetPixelType(itk::IOPixelEnum::SCALAR);
  io->SetFileName(file);
  io->SetIORegion(region);
  const std::size_t sliceBytes = static_cast<std::size_t>(g.Dimensions[0]) * g.Dimensions[1] *
    image->GetScalarSize();
  io->Write(static_cast<const char*>(image->GetScalarPointer()) + k * sliceBytes);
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
    QuietStderr quiet;
    return ReadDicomSeries(path);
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
  QuietStderr quiet;
  switch (format)
  {
    case Format::Vti:
      return ReadVti(path);
    case Format::LegacyVtk:
      return ReadLegacyVtk(path);
    case Format::Slc:
      return ReadSlc(path);
    default:
      return ReadWithITK(path, format);
  }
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
    throw Error(path + ": writing detached headers (.mhd, .nhdr) is not supported; use .mha or .nrrd");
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
  QuietStderr quiet;
  if (format == Format::Vti || format == Format::LegacyVtk)
  {
    WriteWithVTK(path, file.TemporaryPath(), format, image, header);
  }
  else
  {
    WriteWithITK(path, file.TemporaryPath(), format, image, header);
  }
  file.Commit();
}

void WriteDicomSeries(const std::string& folder, vtkImageData* image, vtkImageData* header)
{
  if (!image || image->GetNumberOfPoints() == 0 || !image->GetPointData()->GetScalars())
  {
    throw Error(folder + ": nothing to write (empty volume)");
  }
  const int vtkType = image->GetScalarType();
  const itk::IOComponentEnum type = ITKType(vtkType);
  if (image->GetNumberOfScalarComponents() != 1 || vtkType == VTK_FLOAT ||
    vtkType == VTK_DOUBLE || image->GetScalarSize() > 4)
  {
    throw Error(folder + ": a DICOM series needs one integer component of at most 32 bits");
  }
  std::error_code ec;
  const fs::path target = fs::path(folder).lexically_normal();
  const fs::path name = target.filename().empty() ? target.parent_path().filename() : target.filename();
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
  const fs::path temporary = parent / ("." + name.string() + ".pvg-tmp-" + NewUID(random).substr(5, 12));
  fs::create_directory(temporary, ec);
  if (ec)
  {
    throw Error(folder + ": cannot create a folder (" + ec.message() + ")");
  }
  const Geometry g = WriteGeometry(image, header);
  QuietStderr quiet;
  std::map<std::string, std::string> tags = { { "0008|0060", "MR" },
    { "0008|0016", "1.2.840.10008.5.1.4.1.1.4" }, // MR Image Storage: it has a patient position
    { "0028|0004", "MONOCHROME2" },
    { "0020|000d", NewUID(random) }, { "0020|000e", NewUID(random) },
    { "0020|0052", NewUID(random) }, { "0008|103e", "PVG export" } };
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
    fs::remove_all(temporary, ec);
    throw Error(folder + ": cannot write the DICOM series (" + Reason(e) + ")");
  }
  fs::rename(temporary, target, ec);
  if (ec)
  {
    fs::remove_all(temporary, ec);
    throw Error(folder + ": cannot write (" + ec.message() + ")");
  }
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
