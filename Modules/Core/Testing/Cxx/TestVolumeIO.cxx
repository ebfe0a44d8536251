// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Volume IO on real data: every writable format round-trips the ITK head, a mask written from
// a NIfTI keeps its header, the shared data sets read with the right shape, bad files raise
// one-line InputErrors naming the file, and failed writes leave nothing behind.
#include "pvgDataLocator.h"
#include "pvgError.h"
#include "pvgVolumeIO.h"
#include "vtkPVGVolumeReader.h"
#include "vtkPVGVolumeWriter.h"

#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkStringArray.h>

#include "pvgCoreTestSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace fs = std::filesystem;

namespace
{
using pvg::testing::ExpectOneLineNaming;
using pvg::testing::TestFolder;

std::string ReadError(const std::string& path)
{
  return pvg::testing::InputErrorOf([&] { pvg::ReadVolume(path); }, "reading " + path);
}

const char* HeadName = "KmeansTest_T1UCharRaw.nii.gz";

std::size_t FileCount(const fs::path& folder)
{
  return static_cast<std::size_t>(
    std::distance(fs::directory_iterator(folder), fs::directory_iterator()));
}

// The message of the InputError that reading `path` raises; fails the test on anything else.
std::string SourceFormat(vtkImageData* image)
{
  auto* array =
    vtkStringArray::SafeDownCast(image->GetFieldData()->GetAbstractArray("PVGSourceFormat"));
  return array && array->GetNumberOfValues() ? array->GetValue(0) : "";
}

void ExpectSameGeometry(vtkImageData* a, vtkImageData* b, double tolerance)
{
  int da[3], db[3];
  a->GetDimensions(da);
  b->GetDimensions(db);
  for (int i = 0; i < 3; ++i)
  {
    EXPECT_EQ(da[i], db[i]) << "axis " << i;
    EXPECT_NEAR(a->GetSpacing()[i], b->GetSpacing()[i], tolerance) << "spacing " << i;
    EXPECT_NEAR(a->GetOrigin()[i], b->GetOrigin()[i], tolerance) << "origin " << i;
  }
  const auto ra = pvg::PatientDirection(a);
  const auto rb = pvg::PatientDirection(b);
  for (int i = 0; i < 9; ++i)
  {
    EXPECT_NEAR(ra[i], rb[i], tolerance) << "direction " << i;
  }
}

// Number of voxels (all components) whose values differ.
vtkIdType DifferentValues(vtkImageData* a, vtkImageData* b)
{
  vtkDataArray* sa = a->GetPointData()->GetScalars();
  vtkDataArray* sb = b->GetPointData()->GetScalars();
  if (!sa || !sb || sa->GetNumberOfValues() != sb->GetNumberOfValues())
  {
    return -1;
  }
  vtkIdType different = 0;
  for (vtkIdType i = 0; i < sa->GetNumberOfValues(); ++i)
  {
    different += sa->GetVariantValue(i) != sb->GetVariantValue(i);
  }
  return different;
}

#define PVG_REQUIRE_DATA(variable, name)                                                           \
  const std::string variable = pvg::FindDataFile(name);                                            \
  if (variable.empty())                                                                            \
  {                                                                                                \
    GTEST_SKIP() << name << " not found (install insighttoolkit5-examples or see ../shared/data)"; \
  }

// A uint8 mask of the head: voxels brighter than a threshold, with no header of its own.
vtkSmartPointer<vtkImageData> Mask(vtkImageData* head, double threshold)
{
  auto mask = vtkSmartPointer<vtkImageData>::New();
  mask->SetExtent(head->GetExtent());
  mask->SetOrigin(head->GetOrigin());
  mask->SetSpacing(head->GetSpacing());
  mask->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  vtkDataArray* in = head->GetPointData()->GetScalars();
  vtkDataArray* out = mask->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < in->GetNumberOfTuples(); ++i)
  {
    out->SetComponent(i, 0, in->GetComponent(i, 0) > threshold ? 1 : 0);
  }
  return mask;
}
}

TEST(VolumeIO, ReadsTheITKHead)
{
  PVG_REQUIRE_DATA(path, HeadName);
  auto head = pvg::ReadVolume(path);
  int dims[3];
  head->GetDimensions(dims);
  EXPECT_EQ(dims[0], 128);
  EXPECT_EQ(dims[1], 128);
  EXPECT_EQ(dims[2], 62);
  EXPECT_NEAR(head->GetSpacing()[0], 2.0, 1e-6);
  EXPECT_NEAR(head->GetSpacing()[1], 2.0, 1e-6);
  EXPECT_NEAR(head->GetSpacing()[2], 3.0, 1e-6);
  EXPECT_EQ(head->GetScalarType(), VTK_SHORT);
  EXPECT_EQ(head->GetNumberOfScalarComponents(), 1);
  double range[2];
  head->GetPointData()->GetScalars()->GetRange(range);
  EXPECT_GE(range[0], 0);
  EXPECT_LE(range[1], 255);
  EXPECT_GT(range[1], 100) << "a T1 head has bright voxels";
  EXPECT_EQ(SourceFormat(head), "nifti");
  // A direction of unit rows.
  const auto d = pvg::PatientDirection(head);
  for (int r = 0; r < 3; ++r)
  {
    EXPECT_NEAR(d[r * 3] * d[r * 3] + d[r * 3 + 1] * d[r * 3 + 1] + d[r * 3 + 2] * d[r * 3 + 2], 1,
                1e-6);
  }
}

TEST(VolumeIO, EveryWritableFormatRoundTripsTheHead)
{
  PVG_REQUIRE_DATA(path, HeadName);
  auto head = pvg::ReadVolume(path);
  // A direction that is not the identity, so that a format dropping it is noticed.
  const std::array<double, 9> tilted = { 0, -1, 0, 1, 0, 0, 0, 0, 1 };
  pvg::SetPatientDirection(head, tilted);
  const fs::path folder = TestFolder("VolumeIORoundTrip");
  for (const std::string& extension : pvg::WritableVolumeExtensions())
  {
    SCOPED_TRACE(extension);
    const std::string out = (folder / ("head" + extension)).string();
    pvg::WriteVolume(out, head);
    auto back = pvg::ReadVolume(out);
    ExpectSameGeometry(head, back, 1e-5);
    EXPECT_EQ(back->GetScalarType(), VTK_SHORT);
    EXPECT_EQ(DifferentValues(head, back), 0);
  }
  EXPECT_EQ(FileCount(folder), pvg::WritableVolumeExtensions().size())
    << "no temporary files are left";
}

TEST(VolumeIO, MaskKeepsTheHeaderOfItsSource)
{
  PVG_REQUIRE_DATA(path, HeadName);
  auto head = pvg::ReadVolume(path);
  const fs::path folder = TestFolder("VolumeIOMask");
  // The mask carries no header arrays: it gets them from the head it was derived from.
  auto mask = Mask(head, 60);
  ASSERT_EQ(mask->GetFieldData()->GetNumberOfArrays(), 0);
  for (const char* extension : { ".nii.gz", ".nrrd", ".mha", ".vti", ".vtk" })
  {
    SCOPED_TRACE(extension);
    const std::string out = (folder / (std::string("mask") + extension)).string();
    pvg::WriteVolume(out, mask, head);
    auto back = pvg::ReadVolume(out);
    ExpectSameGeometry(head, back, 1e-5);
    EXPECT_EQ(back->GetScalarType(), VTK_UNSIGNED_CHAR);
    EXPECT_EQ(DifferentValues(mask, back), 0);
    double range[2];
    back->GetPointData()->GetScalars()->GetRange(range);
    EXPECT_EQ(range[0], 0);
    EXPECT_EQ(range[1], 1);
  }
}

TEST(VolumeIO, CroppedVolumeKeepsItsPlaceInPatientSpace)
{
  PVG_REQUIRE_DATA(path, HeadName);
  auto head = pvg::ReadVolume(path);
  // A sub-extent starting at voxel (10, 20, 5) of the head, written and read back, must start
  // at the same place in data coordinates.
  vtkNew<vtkImageData> part;
  part->SetExtent(10, 40, 20, 60, 5, 30);
  part->SetOrigin(head->GetOrigin());
  part->SetSpacing(head->GetSpacing());
  part->AllocateScalars(VTK_SHORT, 1);
  for (int k = 5; k <= 30; ++k)
    for (int j = 20; j <= 60; ++j)
      for (int i = 10; i <= 40; ++i)
      {
        *static_cast<short*>(part->GetScalarPointer(i, j, k)) =
          *static_cast<short*>(head->GetScalarPointer(i, j, k));
      }
  pvg::CopyVolumeHeader(head, part);
  const fs::path folder = TestFolder("VolumeIOCropped");
  for (const char* extension : { ".nii.gz", ".vti" })
  {
    SCOPED_TRACE(extension);
    const std::string out = (folder / (std::string("part") + extension)).string();
    pvg::WriteVolume(out, part);
    auto back = pvg::ReadVolume(out);
    int dims[3];
    back->GetDimensions(dims);
    EXPECT_EQ(dims[0], 31);
    EXPECT_EQ(dims[1], 41);
    EXPECT_EQ(dims[2], 26);
    // Through ITK the crop's first voxel goes where it lies in patient space (origin + D x
    // offset), so that the part overlays the head in ITK-SNAP; .vti keeps data coordinates.
    double first[3], expected[3];
    back->GetPoint(0, first);
    const auto d = pvg::PatientDirection(head);
    const double offset[3] = { 10 * head->GetSpacing()[0], 20 * head->GetSpacing()[1],
                               5 * head->GetSpacing()[2] };
    const bool patient = std::string(extension) == ".nii.gz";
    for (int i = 0; i < 3; ++i)
    {
      expected[i] = head->GetOrigin()[i] +
        (patient ? d[i * 3] * offset[0] + d[i * 3 + 1] * offset[1] + d[i * 3 + 2] * offset[2]
                 : offset[i]);
      EXPECT_NEAR(first[i], expected[i], 1e-4) << "axis " << i;
    }
    EXPECT_EQ(*static_cast<short*>(back->GetScalarPointer(
                back->GetExtent()[0] + 5, back->GetExtent()[2] + 7, back->GetExtent()[4] + 3)),
              *static_cast<short*>(head->GetScalarPointer(15, 27, 8)));
  }
}

TEST(VolumeIO, RGBNiftiStaysThreeComponents)
{
  PVG_REQUIRE_DATA(path, "ct_perfusion.nii.gz");
  auto rgb = pvg::ReadVolume(path);
  int dims[3];
  rgb->GetDimensions(dims);
  EXPECT_EQ(dims[0], 256);
  EXPECT_EQ(dims[1], 286);
  EXPECT_EQ(dims[2], 15);
  EXPECT_EQ(rgb->GetScalarType(), VTK_UNSIGNED_CHAR);
  ASSERT_EQ(rgb->GetNumberOfScalarComponents(), 3);
  // Colour-mapped data: some voxels have channels that differ.
  vtkDataArray* s = rgb->GetPointData()->GetScalars();
  vtkIdType coloured = 0;
  for (vtkIdType i = 0; i < s->GetNumberOfTuples(); ++i)
  {
    coloured += s->GetComponent(i, 0) != s->GetComponent(i, 1) ||
      s->GetComponent(i, 1) != s->GetComponent(i, 2);
  }
  EXPECT_GT(coloured, 1000);
  // And it writes back as RGB.
  const fs::path folder = TestFolder("VolumeIORGB");
  for (const char* extension : { ".nii.gz", ".mha", ".vti" })
  {
    SCOPED_TRACE(extension);
    const std::string out = (folder / (std::string("rgb") + extension)).string();
    pvg::WriteVolume(out, rgb);
    auto back = pvg::ReadVolume(out);
    EXPECT_EQ(back->GetNumberOfScalarComponents(), 3);
    EXPECT_EQ(DifferentValues(rgb, back), 0);
  }
}

TEST(VolumeIO, ReadsTheSharedVTKDataSets)
{
  struct Case
  {
    const char* Name;
    int Dims[3];
    int Type;
    const char* Format;
  };
  const Case cases[] = { { "neghip.slc", { 66, 66, 66 }, VTK_UNSIGNED_CHAR, "slc" },
                         { "ironProt.vtk", { 68, 68, 68 }, VTK_UNSIGNED_CHAR, "vtk" },
                         { "carotid.vtk", { 76, 49, 45 }, VTK_FLOAT, "vtk" },
                         { "HeadMRVolume.mhd", { 48, 62, 42 }, VTK_UNSIGNED_CHAR, "metaimage" } };
  int found = 0;
  for (const Case& c : cases)
  {
    SCOPED_TRACE(c.Name);
    const std::string path = pvg::FindDataFile(c.Name);
    if (path.empty())
    {
      continue;
    }
    ++found;
    auto image = pvg::ReadVolume(path);
    int dims[3];
    image->GetDimensions(dims);
    EXPECT_EQ(dims[0], c.Dims[0]);
    EXPECT_EQ(dims[1], c.Dims[1]);
    EXPECT_EQ(dims[2], c.Dims[2]);
    EXPECT_EQ(image->GetScalarType(), c.Type);
    EXPECT_EQ(SourceFormat(image), c.Format);
    double range[2];
    image->GetPointData()->GetScalars()->GetRange(range);
    EXPECT_LT(range[0], range[1]) << "not constant";
  }
  if (found == 0)
  {
    GTEST_SKIP() << "../shared/data not found";
  }
  // Geometry the files state.
  if (const std::string carotid = pvg::FindDataFile("carotid.vtk"); !carotid.empty())
  {
    auto image = pvg::ReadVolume(carotid);
    EXPECT_DOUBLE_EQ(image->GetOrigin()[0], 100);
    EXPECT_DOUBLE_EQ(image->GetOrigin()[1], 80);
    EXPECT_DOUBLE_EQ(image->GetOrigin()[2], 1);
  }
  if (const std::string mr = pvg::FindDataFile("HeadMRVolume.mhd"); !mr.empty())
  {
    EXPECT_DOUBLE_EQ(pvg::ReadVolume(mr)->GetSpacing()[2], 4.0);
  }
}

TEST(VolumeIO, DicomSeriesWrittenFromTheHeadReadsBack)
{
  PVG_REQUIRE_DATA(path, HeadName);
  auto head = pvg::ReadVolume(path);
  const fs::path folder = TestFolder("VolumeIODicom");
  const std::string series = (folder / "head-dicom").string();
  pvg::WriteDicomSeries(series, head);
  EXPECT_EQ(FileCount(series), 62u) << "one file per slice";
  EXPECT_EQ(FileCount(folder), 1u) << "no temporary folder is left";
  EXPECT_TRUE(pvg::IsVolumePath(series));
  auto back = pvg::ReadVolume(series);
  EXPECT_EQ(SourceFormat(back), "dicom");
  // DICOM stores positions as decimal strings: allow their rounding.
  ExpectSameGeometry(head, back, 1e-3);
  EXPECT_EQ(back->GetScalarType(), VTK_SHORT);
  EXPECT_EQ(DifferentValues(head, back), 0);
  // The folder exists now: writing it again is refused rather than mixing two series.
  EXPECT_THROW(pvg::WriteDicomSeries(series, head), pvg::Error);
}

TEST(VolumeIO, BadFilesRaiseOneLineInputErrors)
{
  const fs::path folder = TestFolder("VolumeIOBad");
  std::vector<std::string> paths;

  // The first half of the real gzip NIfTI: its header reads, its voxels do not.
  if (const std::string head = pvg::FindDataFile(HeadName); !head.empty())
  {
    std::ifstream in(head, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string truncated = (folder / "truncated.nii.gz").string();
    std::ofstream(truncated, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
    const std::string message = ReadError(truncated);
    ExpectOneLineNaming(message, truncated);
    EXPECT_NE(message.find("truncated"), std::string::npos) << message;
  }
  // Compressed NRRD and MetaImage cut in half.
  if (const std::string head = pvg::FindDataFile(HeadName); !head.empty())
  {
    auto volume = pvg::ReadVolume(head);
    for (const char* name : { "half.nrrd", "half.mha", "half.vti", "half.vtk", "half.nii" })
    {
      const std::string whole = (folder / (std::string("whole-") + name)).string();
      pvg::WriteVolume(whole, volume);
      std::ifstream in(whole, std::ios::binary);
      const std::string bytes((std::istreambuf_iterator<char>(in)),
                              std::istreambuf_iterator<char>());
      const std::string half = (folder / name).string();
      std::ofstream(half, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
      paths.push_back(half);
    }
  }
  const std::string text = (folder / "notes.nii").string();
  std::ofstream(text) << "these are my notes, not a NIfTI volume\n";
  paths.push_back(text);
  const std::string empty = (folder / "empty.nrrd").string();
  std::ofstream(empty).close();
  paths.push_back(empty);
  const std::string unknown = (folder / "volume.xyz").string();
  std::ofstream(unknown) << "x";
  paths.push_back(unknown);
  paths.push_back((folder / "missing.nii.gz").string());
  const std::string noDicom = (folder / "no-dicom").string();
  fs::create_directories(noDicom);
  std::ofstream(noDicom + "/readme.txt") << "no images here\n";
  paths.push_back(noDicom);
  // A PNG renamed .mha, a text file as .vti, .vtk, .slc and .mhd, a mesh as legacy VTK.
  if (const std::string png = pvg::FindDataFile("VisibleWomanHeadSlice.png"); !png.empty())
  {
    const std::string renamed = (folder / "slice.mha").string();
    fs::copy_file(png, renamed);
    paths.push_back(renamed);
  }
  for (const char* name : { "text.vti", "text.vtk", "text.slc", "text.mhd", "text.nrrd" })
  {
    const std::string p = (folder / name).string();
    std::ofstream(p) << "NDims = 3\nnot really\n";
    paths.push_back(p);
  }
  const std::string polydata = (folder / "mesh.vtk").string();
  std::ofstream(polydata) << "# vtk DataFile Version 3.0\nmesh\nASCII\nDATASET POLYDATA\n"
                             "POINTS 3 float\n0 0 0 1 0 0 0 1 0\nPOLYGONS 1 4\n3 0 1 2\n";
  paths.push_back(polydata);
  const std::string missingRaw = (folder / "lonely.mhd").string();
  std::ofstream(missingRaw) << "NDims = 3\nDimSize = 4 4 4\nElementType = MET_UCHAR\n"
                               "ElementDataFile = lonely.raw\n";
  paths.push_back(missingRaw);

  for (const std::string& p : paths)
  {
    SCOPED_TRACE(p);
    ExpectOneLineNaming(ReadError(p), p);
  }
  EXPECT_NE(ReadError(missingRaw).find("lonely.raw"), std::string::npos);
  EXPECT_NE(ReadError(polydata).find("not a volume"), std::string::npos);
}

TEST(VolumeIO, FailedWritesLeaveNothingBehind)
{
  PVG_REQUIRE_DATA(path, HeadName);
  auto head = pvg::ReadVolume(path);
  const fs::path folder = TestFolder("VolumeIOFailedWrite");
  // A folder that does not exist.
  const std::string nowhere = (folder / "no-such-folder" / "mask.nii.gz").string();
  try
  {
    pvg::WriteVolume(nowhere, head);
    ADD_FAILURE() << "writing into a missing folder succeeded";
  }
  catch (const pvg::Error& e)
  {
    ExpectOneLineNaming(e.what(), nowhere);
  }
  EXPECT_EQ(FileCount(folder), 0u);

  // An existing file and a write that fails: the old content stays.
  for (const char* name : { "precious.xyz", "precious.slc", "precious.mhd" })
  {
    SCOPED_TRACE(name);
    const std::string existing = (folder / name).string();
    std::ofstream(existing) << "precious";
    EXPECT_THROW(pvg::WriteVolume(existing, head), pvg::Error);
    std::ifstream in(existing);
    std::string content;
    in >> content;
    EXPECT_EQ(content, "precious");
  }
  // An empty image is refused before anything is written.
  vtkNew<vtkImageData> emptyImage;
  EXPECT_THROW(pvg::WriteVolume((folder / "empty.nii").string(), emptyImage), pvg::Error);
  EXPECT_EQ(FileCount(folder), 3u) << "only the three precious files";
}

TEST(VolumeIO, HeaderHelpers)
{
  vtkNew<vtkImageData> a, b;
  EXPECT_EQ(pvg::PatientDirection(a)[0], 1);
  EXPECT_EQ(pvg::PatientDirection(a)[1], 0);
  const std::array<double, 9> d = { 0, 0, 1, 1, 0, 0, 0, 1, 0 };
  pvg::SetPatientDirection(a, d);
  pvg::SetPatientDirection(a, d); // replaces, does not add a second array
  EXPECT_EQ(a->GetFieldData()->GetNumberOfArrays(), 1);
  pvg::CopyVolumeHeader(a, b);
  EXPECT_EQ(pvg::PatientDirection(b), d);
  EXPECT_TRUE(pvg::IsVolumePath("x.NII.GZ"));
  EXPECT_TRUE(pvg::IsVolumePath("x.nhdr"));
  EXPECT_FALSE(pvg::IsVolumePath("x.gz"));
  EXPECT_FALSE(pvg::IsVolumePath("x.ply"));
}

namespace
{
// Absorbs vtkErrorMacro output of the filters under test and counts it.
class ErrorCounter : public vtkCommand
{
public:
  static ErrorCounter* New() { return new ErrorCounter; }
  void Execute(vtkObject*, unsigned long, void*) override { ++this->Count; }
  int Count = 0;
};
}

TEST(VolumeIO, ReaderAndWriterFilters)
{
  PVG_REQUIRE_DATA(path, HeadName);
  vtkNew<vtkPVGVolumeReader> reader;
  vtkNew<ErrorCounter> errors;
  reader->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->SetFileName(path.c_str());
  reader->Update();
  EXPECT_EQ(errors->Count, 0);
  EXPECT_STREQ(reader->GetErrorMessage(), "");
  int dims[3];
  reader->GetOutput()->GetDimensions(dims);
  EXPECT_EQ(dims[2], 62);
  EXPECT_EQ(reader->GetOutput()->GetFieldData()->GetNumberOfArrays(), 2);

  const fs::path folder = TestFolder("VolumeIOFilters");
  auto mask = Mask(reader->GetOutput(), 60);
  vtkNew<vtkPVGVolumeWriter> writer;
  writer->SetInputData(mask);
  writer->SetHeaderImage(reader->GetOutput());
  writer->SetFileName((folder / "mask.nrrd").string().c_str());
  EXPECT_TRUE(writer->Write()) << writer->GetErrorMessage();
  auto back = pvg::ReadVolume((folder / "mask.nrrd").string());
  ExpectSameGeometry(reader->GetOutput(), back, 1e-5);

  // A bad file: an error, a message naming it, an empty output; then a good file again.
  const std::string bad = (folder / "bad.nii").string();
  std::ofstream(bad) << "not a volume";
  reader->SetFileName(bad.c_str());
  reader->Update();
  EXPECT_EQ(errors->Count, 1);
  EXPECT_EQ(std::string(reader->GetErrorMessage()).rfind(bad, 0), 0u) << reader->GetErrorMessage();
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0);
  reader->SetFileName(path.c_str());
  reader->Update();
  EXPECT_STREQ(reader->GetErrorMessage(), "");
  EXPECT_GT(reader->GetOutput()->GetNumberOfPoints(), 0);

  vtkNew<ErrorCounter> writeErrors;
  writer->AddObserver(vtkCommand::ErrorEvent, writeErrors);
  writer->SetFileName((folder / "no-folder" / "mask.nrrd").string().c_str());
  EXPECT_FALSE(writer->Write());
  EXPECT_EQ(writeErrors->Count, 1);
  EXPECT_NE(std::string(writer->GetErrorMessage()).find("no-folder"), std::string::npos);
}
