// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Volume files that claim more than they hold, or hold what PVG must not trust (issue 9): each
// is one InputError naming the file, raised before anything of the claimed size is allocated,
// and never a crash, a std::bad_alloc, or garbage read as voxels.
#include "pvgError.h"
#include "pvgVolumeIO.h"

#include "pvgCoreTestSupport.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>

namespace fs = std::filesystem;

namespace
{
using pvg::testing::ExpectOneLineNaming;
using pvg::testing::TestFolder;

std::string ReadError(const std::string& path)
{
  return pvg::testing::InputErrorOf([&] { pvg::ReadVolume(path); }, "reading " + path);
}

// A small ramp volume: 7 x 6 x 5 unsigned char.
vtkSmartPointer<vtkImageData> Ramp()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(7, 6, 5);
  image->SetSpacing(1.5, 2.0, 3.0);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* v = static_cast<unsigned char*>(image->GetScalarPointer());
  for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
  {
    v[i] = static_cast<unsigned char>(i % 251);
  }
  return image;
}

std::string Bytes(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void Write(const std::string& path, const std::string& bytes)
{
  std::ofstream(path, std::ios::binary) << bytes;
}

// Reading must end quickly: the claimed sizes are refused before allocation.
template<typename Action>
double Seconds(Action&& action)
{
  const auto start = std::chrono::steady_clock::now();
  action();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
}

TEST(VolumeIOLimits, NiftiSformWithNaNIsRefusedBeforeITK)
{
  // ITK's vnl asserted on this and aborted the process (every subcommand, and Python).
  const fs::path folder = TestFolder("VolumeIOLimitsSform");
  const std::string good = (folder / "good.nii").string();
  pvg::WriteVolume(good, Ramp());
  std::string bytes = Bytes(good);
  const short sformCode = 1;
  std::memcpy(&bytes[254], &sformCode, 2);
  for (float bad :
       { std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity() })
  {
    std::string patched = bytes;
    std::memcpy(&patched[280 + 4], &bad, 4); // srow_x[1]
    const std::string path = (folder / (std::isnan(bad) ? "nan.nii" : "inf.nii")).string();
    Write(path, patched);
    const std::string message = ReadError(path);
    ExpectOneLineNaming(message, path);
    EXPECT_NE(message.find("sform"), std::string::npos) << message;
  }
  EXPECT_NO_THROW(pvg::ReadVolume(good));
}

TEST(VolumeIOLimits, GzipWithBadCrcIsNotReadAsVoxels)
{
  const fs::path folder = TestFolder("VolumeIOLimitsCrc");
  const std::string good = (folder / "good.nii.gz").string();
  pvg::WriteVolume(good, Ramp());
  std::string bytes = Bytes(good);
  bytes[bytes.size() - 6] ^= 0x5a; // in the CRC-32 of the gzip trailer
  const std::string path = (folder / "crc.nii.gz").string();
  Write(path, bytes);
  const std::string message = ReadError(path);
  ExpectOneLineNaming(message, path);
  EXPECT_NE(message.find("gzip"), std::string::npos) << message;
}

TEST(VolumeIOLimits, SlcReadsAndRefusesWhatItCannotHold)
{
  const fs::path folder = TestFolder("VolumeIOLimitsSlc");
  // 4 x 3 x 2, raw, no icon; voxel value = index.
  auto header = [](int x, int y, int z, int compression) {
    return "11111\n" + std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(z) +
      " 8\n1.0 2.0 0.5\n1 6 0 " + std::to_string(compression) + "\n0 0 X";
  };
  std::string voxels;
  for (int i = 0; i < 24; ++i)
  {
    voxels += static_cast<char>(i);
  }
  const std::string raw = (folder / "raw.slc").string();
  Write(raw, header(4, 3, 2, 0) + voxels);
  auto image = pvg::ReadVolume(raw);
  ASSERT_EQ(image->GetNumberOfPoints(), 24);
  EXPECT_EQ(image->GetPointData()->GetScalars()->GetComponent(23, 0), 23);
  EXPECT_DOUBLE_EQ(image->GetSpacing()[1], 2.0);

  // Run-length encoded: per slice "N X" then runs (a run of 5 sevens, then 7 literals; end).
  std::string slice;
  slice += static_cast<char>(5);
  slice += static_cast<char>(7);
  slice += static_cast<char>(0x80 | 7);
  for (int i = 0; i < 7; ++i)
  {
    slice += static_cast<char>(100 + i);
  }
  slice += static_cast<char>(0);
  std::string rle = header(4, 3, 2, 1);
  for (int z = 0; z < 2; ++z)
  {
    rle += std::to_string(slice.size()) + " X" + slice;
  }
  const std::string encoded = (folder / "rle.slc").string();
  Write(encoded, rle);
  auto decoded = pvg::ReadVolume(encoded);
  vtkDataArray* scalars = decoded->GetPointData()->GetScalars();
  EXPECT_EQ(scalars->GetComponent(0, 0), 7);
  EXPECT_EQ(scalars->GetComponent(4, 0), 7);
  EXPECT_EQ(scalars->GetComponent(5, 0), 100);
  EXPECT_EQ(scalars->GetComponent(12 + 11, 0), 106);

  // Truncated: vtkSLCReader returned zeros for the missing slices.
  const std::string truncated = (folder / "truncated.slc").string();
  Write(truncated, header(4, 3, 2, 0) + voxels.substr(0, 13));
  EXPECT_NE(ReadError(truncated).find("truncated"), std::string::npos);
  // A slice whose runs overflow it, and one that ends short.
  std::string overflow = header(4, 3, 1, 1) + "2 X";
  overflow += static_cast<char>(127);
  overflow += static_cast<char>(1);
  const std::string runs = (folder / "overflow.slc").string();
  Write(runs, overflow);
  EXPECT_NE(ReadError(runs).find("overflow"), std::string::npos);
  // A header claiming 1000^3 over a few bytes: refused without allocating a gigabyte.
  const std::string huge = (folder / "huge.slc").string();
  Write(huge, header(1000, 1000, 1000, 1) + "3 X" + std::string(3, '\0'));
  std::string message;
  EXPECT_LT(Seconds([&] { message = ReadError(huge); }), 2.0);
  ExpectOneLineNaming(message, huge);
  EXPECT_NE(message.find("truncated"), std::string::npos) << message;
  // Negative dimensions.
  const std::string negative = (folder / "negative.slc").string();
  Write(negative, header(-4, 3, 2, 0) + voxels);
  EXPECT_NE(ReadError(negative).find("bad dimensions"), std::string::npos);
}

TEST(VolumeIOLimits, MetaImageNDimsIsAWholeNumberBeforeMetaIO)
{
  // Found by fuzz-volume-mha (a timeout): MetaIO read "NDims =-2pa= 1 0 1" as -2 and then its
  // array fields as that many values, without end.
  const fs::path folder = TestFolder("VolumeIOLimitsMetaNDims");
  auto mha = [&](const std::string& name, const std::string& ndims) {
    const std::string path = (folder / name).string();
    Write(path, "ObjectType = Image\nNDims =" + ndims +
                  "\nDimSize = 4 3 2\nElementSpacing = 1 1 1\nElementType = MET_UCHAR\n"
                  "ElementDataFile = LOCAL\n" + std::string(24, '\x07'));
    return path;
  };
  for (const auto& path : { mha("fuzz.mha", "-2pa= 1 0 1"), mha("negative.mha", " -2"),
                            mha("zero.mha", " 0"), mha("eleven.mha", " 11"),
                            mha("text.mha", " three") })
  {
    const auto start = std::chrono::steady_clock::now();
    const std::string message = ReadError(path);
    ExpectOneLineNaming(message, path);
    EXPECT_NE(message.find("NDims"), std::string::npos) << message;
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
  }
  EXPECT_EQ(pvg::ReadVolume(mha("good.mha", " 3"))->GetNumberOfPoints(), 24);
  // Found by fuzz-volume-mha (an abort in a fortified strcpy under MET_InitReadField): a key
  // longer than MetaIO's 255-byte field name.
  for (const std::string& key : { "ElementTy" + std::string(300, '\x8a') + " = 1",
                                  std::string(260, 'K') })
  {
    const std::string path = (folder / "long-key.mha").string();
    Write(path, "ObjectType = Image\nNDims = 3\n" + key + "\nDimSize = 4 3 2\n"
                "ElementType = MET_UCHAR\nElementDataFile = LOCAL\n" + std::string(24, '\x07'));
    const std::string message = ReadError(path);
    ExpectOneLineNaming(message, path);
    EXPECT_NE(message.find("line 3 has a key of 255 bytes or more"), std::string::npos) << message;
  }
}

TEST(VolumeIOLimits, LegacyVtkComponentCountsAreOneToFour)
{
  // Found by fuzz-volume-vtk (a timeout): VTK read "COLOR_SCALARS ImageS0.784314 08784314" as
  // 8,784,314 values a point before anything checked them.
  const fs::path folder = TestFolder("VolumeIOLimitsLegacyComponents");
  auto vtk = [&](const std::string& name, const std::string& attribute) {
    const std::string path = (folder / name).string();
    std::string values;
    for (int i = 0; i < 24; ++i)
    {
      values += std::to_string(i) + (i % 6 == 5 ? "\n" : " ");
    }
    Write(path, "# vtk DataFile Version 3.0\nramp\nASCII\nDATASET STRUCTURED_POINTS\n"
                "DIMENSIONS 4 3 2\nSPACING 1 1 1\nORIGIN 0 0 0\nPOINT_DATA 24\n" + attribute +
                "\n" + values);
    return path;
  };
  for (const auto& path : { vtk("fuzz.vtk", "COLOR_SCALARS ImageS0.784314 08784314"),
                            vtk("zero.vtk", "COLOR_SCALARS c 0"),
                            vtk("prefix.vtk", "COLOR_SCALARS% ImageS0.784314 08784314"),
                            vtk("lower.vtk", "scalars s float 9\nLOOKUP_TABLE default"),
                            vtk("scalars.vtk", "SCALARS s float 9\nLOOKUP_TABLE default") })
  {
    const auto start = std::chrono::steady_clock::now();
    const std::string message = ReadError(path);
    ExpectOneLineNaming(message, path);
    EXPECT_NE(message.find("component count"), std::string::npos) << message;
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
  }
  EXPECT_EQ(pvg::ReadVolume(vtk("good.vtk", "SCALARS s float 1\nLOOKUP_TABLE default"))
              ->GetNumberOfPoints(),
            24);
  EXPECT_EQ(pvg::ReadVolume(vtk("plain.vtk", "SCALARS s float\nLOOKUP_TABLE default"))
              ->GetNumberOfPoints(),
            24);
}

TEST(VolumeIOLimits, MetaImageDimensionsAndDataFile)
{
  const fs::path folder = TestFolder("VolumeIOLimitsMeta");
  auto mha = [&](const std::string& name, const std::string& dims, const std::string& spacing,
                 std::size_t bytes) {
    const std::string path = (folder / name).string();
    Write(path,
          "ObjectType = Image\nNDims = 3\nDimSize = " + dims + "\nElementSpacing = " + spacing +
            "\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n" + std::string(bytes, '\x01'));
    return path;
  };
  for (const auto& path : { mha("negative.mha", "-5 10 10", "1 1 1", 500),
                            mha("huge.mha", "100000 100000 100000", "1 1 1", 500),
                            mha("claims.mha", "1000 1000 1000", "1 1 1", 500) })
  {
    SCOPED_TRACE(path);
    std::string message;
    EXPECT_LT(Seconds([&] { message = ReadError(path); }), 2.0);
    ExpectOneLineNaming(message, path);
  }
  // Zero spacing is the volume's fault, said with the volume's name (it used to surface as a
  // problem of the stroke drawn over it).
  const std::string flat = mha("flat.mha", "10 10 5", "0 1 1", 500);
  const std::string message = ReadError(flat);
  ExpectOneLineNaming(message, flat);
  EXPECT_NE(message.find("spacing"), std::string::npos) << message;
  EXPECT_NO_THROW(pvg::ReadVolume(mha("fine.mha", "10 10 5", "1 1 1", 500)));
  // A detached header whose data file is shorter than it claims.
  const std::string mhd = (folder / "short.mhd").string();
  Write(mhd,
        "ObjectType = Image\nNDims = 3\nDimSize = 64 64 64\nElementType = "
        "MET_SHORT\nElementDataFile = short.raw\n");
  Write((folder / "short.raw").string(), std::string(1000, '\0'));
  EXPECT_NE(ReadError(mhd).find("truncated"), std::string::npos);
  // Found by fuzz-volume-mha: a garbled "%" pattern as ElementDataFile made MetaIO read past
  // its word array (heap-buffer-overflow). Only one data file is read; a name is text.
  const auto header = [&](const std::string& name, const std::string& dataFile) {
    const std::string path = (folder / name).string();
    Write(path,
          "ObjectType = Image\nNDims = 3\nDimSize = 6 5 4\nElementType = MET_UCHAR\n"
          "ElementDataFile = " +
            dataFile + "\n");
    return path;
  };
  for (const auto& [path, needle] :
       { std::make_pair(header("pattern.mhd", "slice%03d.raw 1 4 1"), "one file"),
         std::make_pair(header("list.mhd", "LIST"), "one file"),
         std::make_pair(header("nul.mhd", std::string(8, '\0') + "LOCAL"), "not text"),
         std::make_pair(header("garbled.mhd", "LPosi\x06\x06\x06itone%\x1c"), "not a file name") })
  {
    const std::string error = ReadError(path);
    ExpectOneLineNaming(error, path);
    EXPECT_NE(error.find(needle), std::string::npos) << error;
  }
}

TEST(VolumeIOLimits, NrrdClaimingMoreThanItHolds)
{
  // 1500^3 over 2 MB used to allocate 6.5 GB before saying it was truncated; it is beyond
  // PVG's size limit now, so 700^3 (686 MB, within it) shows the check against the file.
  const fs::path folder = TestFolder("VolumeIOLimitsNrrd");
  for (const char* encoding : { "raw", "gzip" })
  {
    const std::string path = (folder / (std::string(encoding) + ".nrrd")).string();
    Write(path,
          std::string(
            "NRRD0004\ntype: short\nendian: little\ndimension: 3\nsizes: 700 700 700\nencoding: ") +
            encoding + "\n\n" + std::string(2 << 20, '\0'));
    std::string message;
    EXPECT_LT(Seconds([&] { message = ReadError(path); }), 2.0);
    ExpectOneLineNaming(message, path);
    EXPECT_NE(message.find("truncated"), std::string::npos) << message;
  }
  const std::string huge = (folder / "huge.nrrd").string();
  Write(huge,
        "NRRD0004\ntype: short\nendian: little\ndimension: 3\nsizes: 1500 1500 1500\nencoding: "
        "raw\n\n" +
          std::string(2 << 20, '\0'));
  EXPECT_NE(ReadError(huge).find("too large"), std::string::npos) << ReadError(huge);
  const std::string good = (folder / "good.nrrd").string();
  pvg::WriteVolume(good, Ramp());
  EXPECT_EQ(pvg::ReadVolume(good)->GetNumberOfPoints(), 210);
}

TEST(VolumeIOLimits, VtkFormatsExtentsAndShortArrays)
{
  const fs::path folder = TestFolder("VolumeIOLimitsVtk");
  // Inverted extents gave -2744 voxels.
  const std::string good = (folder / "good.vti").string();
  pvg::WriteVolume(good, Ramp());
  std::string text = Bytes(good);
  for (std::size_t at = 0; (at = text.find("0 6 0 5 0 4", at)) != std::string::npos;)
  {
    text.replace(at, 11, "0 -14 0 5 0 4");
    at += 13;
  }
  const std::string inverted = (folder / "inverted.vti").string();
  Write(inverted, text);
  EXPECT_NE(ReadError(inverted).find("extent"), std::string::npos) << ReadError(inverted);
  // A legacy file with 3 of 64 values read uninitialised memory.
  const std::string shortAscii = (folder / "short.vtk").string();
  Write(shortAscii,
        "# vtk DataFile Version 3.0\nshort\nASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 4 4 4\n"
        "SPACING 1 1 1\nORIGIN 0 0 0\nPOINT_DATA 64\nSCALARS s unsigned_char 1\nLOOKUP_TABLE "
        "default\n1 2 3\n");
  ExpectOneLineNaming(ReadError(shortAscii), shortAscii);
  // Huge DIMENSIONS over a tiny file: refused before the reader allocates them.
  const std::string huge = (folder / "huge.vtk").string();
  Write(huge,
        "# vtk DataFile Version 3.0\nhuge\nBINARY\nDATASET STRUCTURED_POINTS\nDIMENSIONS 60000 "
        "60000 60000\n"
        "SPACING 1 1 1\nORIGIN 0 0 0\nPOINT_DATA 1\nSCALARS s unsigned_char 1\nLOOKUP_TABLE "
        "default\n\x01\n");
  std::string message;
  EXPECT_LT(Seconds([&] { message = ReadError(huge); }), 2.0);
  ExpectOneLineNaming(message, huge);
}

TEST(VolumeIOLimits, NiftiHeaderPvgCannotDecodeIsCheckedAfterITK)
{
  // Found by fuzz-volume-nii: sizeof_hdr 0xff00015c (not 348), so CheckNiftiFile left the
  // header to ITK, which read 6 x 24576 x 64 voxels from a 379-byte file; PVG allocated 38 MB
  // (up to 4 GiB for other dimensions) before ITK said the data was short. The claim must be
  // refused against the file before anything of its size exists.
  const fs::path folder = TestFolder("VolumeIOLimitsUndecoded");
  std::string bytes(379, '\0');
  const std::pair<std::size_t, const char*> runs[] = {
    { 0, "\x5c\x01" },
    { 3, "\xff\xff" },
    { 40, "\x03" },
    { 42, "\x06" },
    { 45, "\x60\x40" },
    { 48, "\x15\x1c\x50" },
    { 52, "\x01" },
    { 54, "\x01" },
    { 70, "\x02" },
    { 72, "\x08" },
    { 82, "\x80\x3f" },
    { 86, "\x80\x3f" },
    { 90, "\x80\x3f" },
    { 94, "\x80\x3f" },
    { 98, "\x80\x3f" },
    { 102, "\x80\x3f" },
    { 106, "\x80\x85" },
    { 110, "\xb0\x43\x01" },
    { 114, "\x80\xc0" },
    { 148, "\x56\x54\x4b\x39\x2e\x31\x2e\x30" },
    { 278, "\x3f" },
    { 342, "\xff" },
    { 344, "\x6e\x2b\x31" },
    { 352,
      "\x05\x05\x05\x05\x05\x05\xc8\xc8\x05\x05\x05\xc8\xc8\xc8\x05\x05\x05\xc8\xc8\xc8\x05\x05\x05"
      "\x05\x05\x05\x05" },
  };
  for (const auto& run : runs)
  {
    bytes.replace(run.first, std::strlen(run.second), run.second);
  }
  const std::string path = (folder / "undecoded.nii").string();
  Write(path, bytes);
  const std::string message = ReadError(path);
  ExpectOneLineNaming(message, path);
  // Its magic is "n+1" and its dim[0] 3, so PVG now decodes it as the NIfTI library does and
  // refuses it before ITK: 6 x 24576 x 64 one-byte voxels claimed.
  EXPECT_NE(message.find("truncated file (expected 9437184 bytes of voxel data"),
            std::string::npos)
    << message;
}

TEST(VolumeIOLimits, NiftiHeaderWithGarbledSizeIsDecodedAsTheNiftiLibraryDoes)
{
  // Found by fuzz-volume-nii (an abort in vnl_svd under itk::NiftiImageIO): sizeof_hdr
  // 0x03ef015c, sform_code 1285 and a NaN in srow_x. PVG decoded a header only where sizeof_hdr
  // was 348 (or its swap) and left this one to ITK, which reads it by its magic and dim[0].
  const fs::path folder = TestFolder("VolumeIOLimitsGarbledSize");
  const std::string good = (folder / "good.nii").string();
  pvg::WriteVolume(good, Ramp());
  const std::string bytes = Bytes(good);
  const int garbled = 0x03ef015c;
  const short sformCode = 1285;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::string patched = bytes;
  std::memcpy(&patched[0], &garbled, 4);
  std::memcpy(&patched[254], &sformCode, 2);
  std::memcpy(&patched[280], &nan, 4); // srow_x[0]
  const std::string path = (folder / "garbled-size-nan-sform.nii").string();
  Write(path, patched);
  const std::string message = ReadError(path);
  ExpectOneLineNaming(message, path);
  EXPECT_NE(message.find("the sform holds a value that is not finite"), std::string::npos)
    << message;
  // The same garbled size with a finite sform reads as ITK reads it: the volume written.
  std::string finite = bytes;
  std::memcpy(&finite[0], &garbled, 4);
  const std::string readable = (folder / "garbled-size.nii").string();
  Write(readable, finite);
  EXPECT_EQ(pvg::ReadVolume(readable)->GetNumberOfPoints(), Ramp()->GetNumberOfPoints());
}
