// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The binary data-array headers of VTK XML files checked before VTK's readers allocate from
// them (pvgXmlDataChecks): every layout VTK writes reads, and a damaged block count is one
// line instead of a 16 GB allocation (found by fuzz-mesh-vtp).
#include "pvgError.h"
#include "pvgMeshIO.h"
#include "pvgVolumeIO.h"

#include "pvgCoreTestSupport.h"

#include <vtkImageData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkXMLImageDataWriter.h>
#include <vtkXMLPolyDataWriter.h>

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace fs = std::filesystem;

namespace
{
std::string Bytes(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

vtkSmartPointer<vtkPolyData> Sphere()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(16);
  sphere->Update();
  return sphere->GetOutput();
}

enum class Layout
{
  AppendedBase64,
  AppendedRaw,
  Inline,
  Ascii
};

void WriteSphere(const std::string& path, Layout layout, bool compressed, bool header64)
{
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(Sphere());
  writer->SetFileName(path.c_str());
  if (!compressed)
  {
    writer->SetCompressorTypeToNone();
  }
  if (header64)
  {
    writer->SetHeaderTypeToUInt64();
  }
  switch (layout)
  {
    case Layout::AppendedBase64:
      writer->SetDataModeToAppended();
      writer->EncodeAppendedDataOn();
      break;
    case Layout::AppendedRaw:
      writer->SetDataModeToAppended();
      writer->EncodeAppendedDataOff();
      break;
    case Layout::Inline:
      writer->SetDataModeToBinary();
      break;
    case Layout::Ascii:
      writer->SetDataModeToAscii();
      break;
  }
  ASSERT_EQ(writer->Write(), 1);
}
}

TEST(XmlDataChecks, EveryLayoutVtkWritesReads)
{
  const fs::path folder = pvg::testing::TestFolder("XmlDataChecksLayouts");
  const vtkIdType polys = Sphere()->GetNumberOfPolys();
  int n = 0;
  for (const Layout layout :
       { Layout::AppendedBase64, Layout::AppendedRaw, Layout::Inline, Layout::Ascii })
  {
    for (const bool compressed : { true, false })
    {
      for (const bool header64 : { false, true })
      {
        const std::string path = (folder / ("sphere" + std::to_string(n++) + ".vtp")).string();
        WriteSphere(path, layout, compressed, header64);
        SCOPED_TRACE(path);
        EXPECT_EQ(pvg::ReadMesh(path)->GetNumberOfPolys(), polys);
      }
    }
  }
  // A volume in the writer's default layout (appended, base64, compressed).
  vtkNew<vtkImageData> image;
  image->SetDimensions(17, 13, 9);
  image->AllocateScalars(VTK_UNSIGNED_SHORT, 1);
  const std::string volume = (folder / "volume.vti").string();
  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName(volume.c_str());
  ASSERT_EQ(writer->Write(), 1);
  EXPECT_EQ(pvg::ReadVolume(volume)->GetNumberOfPoints(), 17 * 13 * 9);
}

TEST(XmlDataChecks, DamagedBlockCountIsOneLineNotAnAllocation)
{
  const fs::path folder = pvg::testing::TestFolder("XmlDataChecksDamaged");
  const std::string good = (folder / "good.vtp").string();
  WriteSphere(good, Layout::AppendedBase64, true, false);
  std::string bytes = Bytes(good);
  // The last array's header (the polygons' offsets) gets a block count of about 4e9, as the
  // fuzzer's input had: base64 "////" decodes to 0xffffff.
  const std::size_t offsetTag = bytes.rfind("Name=\"offsets\"");
  ASSERT_NE(offsetTag, std::string::npos);
  const std::size_t offsetAt = bytes.find("offset=\"", offsetTag) + 8;
  const std::size_t offset = std::stoul(bytes.substr(offsetAt));
  const std::size_t data = bytes.find('_', bytes.find("<AppendedData")) + 1;
  bytes.replace(data + offset, 4, "////");
  const std::string damaged = (folder / "damaged.vtp").string();
  std::ofstream(damaged, std::ios::binary) << bytes;
  const auto start = std::chrono::steady_clock::now();
  const std::string message =
    pvg::testing::InputErrorOf([&] { pvg::ReadMesh(damaged); }, "reading " + damaged);
  pvg::testing::ExpectOneLineNaming(message, damaged);
  EXPECT_NE(message.find("'offsets'"), std::string::npos) << message;
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
  // Found by fuzz-volume-vti (2 GB, a timeout): VTK takes an array with an offset for appended
  // whatever its format says ("jappended" here), where PVG's check skipped it.
  std::string garbled = bytes;
  const std::size_t format = garbled.rfind("format=\"appended\"", offsetAt);
  ASSERT_NE(format, std::string::npos);
  garbled.replace(format, 17, "format=\"jappended\"");
  const std::string garbledPath = (folder / "format-garbled.vtp").string();
  std::ofstream(garbledPath, std::ios::binary) << garbled;
  const std::string garbledMessage =
    pvg::testing::InputErrorOf([&] { pvg::ReadMesh(garbledPath); }, "reading " + garbledPath);
  pvg::testing::ExpectOneLineNaming(garbledMessage, garbledPath);
  EXPECT_NE(garbledMessage.find("'offsets'"), std::string::npos) << garbledMessage;

  // Found by fuzz-volume-vti (out of memory): text before the '_' that opens the appended data
  // ("   enc_"); VTK skips one character after the white space, whatever it is, and read the
  // block count from the text.
  std::string shifted = Bytes(good);
  const std::size_t underscore = shifted.find('_', shifted.find("<AppendedData"));
  ASSERT_NE(underscore, std::string::npos);
  shifted.insert(underscore, "enc");
  const std::string shiftedPath = (folder / "text-before-underscore.vtp").string();
  std::ofstream(shiftedPath, std::ios::binary) << shifted;
  const std::string shiftedMessage =
    pvg::testing::InputErrorOf([&] { pvg::ReadMesh(shiftedPath); }, "reading " + shiftedPath);
  pvg::testing::ExpectOneLineNaming(shiftedMessage, shiftedPath);
  EXPECT_NE(shiftedMessage.find("does not start with '_'"), std::string::npos) << shiftedMessage;

  // Found by fuzz-volume-vti (UBSan, a float-to-integer conversion out of range): 64-bit block
  // sizes summing beyond 2^64, printed through a cast in the message. Raw appended data with a
  // UInt64 header; the first array's (offset 0) first compressed block size made 2^64 - 1.
  const std::string raw64 = (folder / "raw64.vtp").string();
  WriteSphere(raw64, Layout::AppendedRaw, true, true);
  std::string huge = Bytes(raw64);
  const std::size_t rawStart = huge.find('_', huge.find("<AppendedData")) + 1;
  huge.replace(rawStart + 24, 8, std::string(8, '\xff'));
  const std::string hugePath = (folder / "sizes-beyond-2-64.vtp").string();
  std::ofstream(hugePath, std::ios::binary) << huge;
  const std::string hugeMessage =
    pvg::testing::InputErrorOf([&] { pvg::ReadMesh(hugePath); }, "reading " + hugePath);
  pvg::testing::ExpectOneLineNaming(hugeMessage, hugePath);
  EXPECT_NE(hugeMessage.find("announces 18446744073709551616 compressed bytes"), std::string::npos)
    << hugeMessage;

  // Found by fuzz-mesh-vtp: an offset into the middle of another array's data read a header of
  // no blocks of size 0, and VTK divided by it (SIGFPE). Here the offsets array's header is
  // made (0 blocks, block size 0, last block 2): "AAAAAAAAAAACAAAA" in base64.
  std::string zero = Bytes(good);
  zero.replace(data + offset, 16, "AAAAAAAAAAACAAAA");
  const std::string zeroPath = (folder / "zero-block-size.vtp").string();
  std::ofstream(zeroPath, std::ios::binary) << zero;
  EXPECT_NE(pvg::testing::InputErrorOf([&] { pvg::ReadMesh(zeroPath); }, zeroPath)
              .find("inconsistent block sizes"),
            std::string::npos);

  // Found by fuzz-mesh-vtp (out of memory): a piece count garbled into "0941204071 3.06..."
  // is 941,204,071 lines to VTK, allocated before reading.
  std::string counts = Bytes(good);
  const std::size_t lines = counts.find("NumberOfLines=\"");
  ASSERT_NE(lines, std::string::npos);
  counts.replace(lines + 15, counts.find('"', lines + 15) - lines - 15, "0941204071 3.06");
  const std::string countsPath = (folder / "count.vtp").string();
  std::ofstream(countsPath, std::ios::binary) << counts;
  EXPECT_NE(pvg::testing::InputErrorOf([&] { pvg::ReadMesh(countsPath); }, countsPath)
              .find("NumberOfLines"),
            std::string::npos);

  // An offset beyond the appended data, and appended arrays with no appended data.
  std::string far = Bytes(good);
  far.replace(offsetAt, far.find('"', offsetAt) - offsetAt, "99999999");
  const std::string farPath = (folder / "far.vtp").string();
  std::ofstream(farPath, std::ios::binary) << far;
  EXPECT_NE(pvg::testing::InputErrorOf([&] { pvg::ReadMesh(farPath); }, farPath).find("offset"),
            std::string::npos);
}
