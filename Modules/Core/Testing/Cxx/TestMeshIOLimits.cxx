// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Mesh files that lie (issue 9): truncated or byte-flipped PLY, OBJ faces naming vertices that
// do not exist, element counts beyond the file. Each is one InputError naming the file; a
// mesh that reads has only valid cells, so nothing downstream can crash on it.
#include "pvgError.h"
#include "pvgMeshIO.h"
#include "pvgVTKErrorCatcher.h"

#include "pvgCoreTestSupport.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>

namespace fs = std::filesystem;

namespace
{
using pvg::testing::ExpectOneLineNaming;
using pvg::testing::TestFolder;

std::string ReadError(const std::string& path)
{
  return pvg::testing::InputErrorOf([&] { pvg::ReadMesh(path); }, "reading " + path);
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

vtkSmartPointer<vtkPolyData> Sphere()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(16);
  sphere->SetPhiResolution(12);
  sphere->Update();
  return sphere->GetOutput();
}

// Every cell of a mesh names one of its points.
bool CellsValid(vtkPolyData* mesh)
{
  auto it = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    for (vtkIdType k = 0; k < n; ++k)
    {
      if (ids[k] < 0 || ids[k] >= mesh->GetNumberOfPoints())
      {
        return false;
      }
    }
  }
  return true;
}
}

TEST(MeshIOLimits, ObjFaceNamingAMissingVertex)
{
  // Passed `info` and crashed `render --surface`.
  const fs::path folder = TestFolder("MeshIOLimitsObj");
  const std::string path = (folder / "missing.obj").string();
  Write(path, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 9\n");
  const std::string message = ReadError(path);
  ExpectOneLineNaming(message, path);
  EXPECT_NE(message.find(":5:"), std::string::npos) << "names the line: " << message;
  const std::string negative = (folder / "negative.obj").string();
  Write(negative, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n");
  ExpectOneLineNaming(ReadError(negative), negative);
  // Found by fuzz-mesh-obj: a garbled "vt" line is no texture coordinate, and a face naming
  // one crashed vtkOBJReader.
  const std::string garbled = (folder / "garbled.obj").string();
  Write(garbled, "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt\xe0\xd7 0\nvn 0 0 1\nf 1/1//1/1\n");
  ExpectOneLineNaming(ReadError(garbled), garbled);
  // Found by fuzz-mesh-obj (Testing/Fuzz/open-findings, reduced): one face whose corners differ
  // in naming texture coordinates or normals made vtkOBJReader read and write out of bounds.
  const std::string mixedTcoords = (folder / "mixed-tcoords.obj").string();
  Write(mixedTcoords, "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 5\nf 1/1 2/ 3/1\n");
  EXPECT_NE(ReadError(mixedTcoords).find(":5: 'f' mixes corners"), std::string::npos)
    << ReadError(mixedTcoords);
  const std::string mixedNormals = (folder / "mixed-normals.obj").string();
  Write(mixedNormals,
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvt 0 5\nvn 0 0 1\nf 1//1 2/ 3//1 4//1\n");
  ExpectOneLineNaming(ReadError(mixedNormals), mixedNormals);
  const std::string alike = (folder / "alike.obj").string();
  Write(alike, "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvt 0 5\nvn 0 0 1\nf 1//1 2//1 3//1 4//1\n");
  EXPECT_EQ(pvg::ReadMesh(alike)->GetNumberOfPolys(), 1);
  const std::string good = (folder / "good.obj").string();
  Write(good, "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 -1/1\n");
  EXPECT_EQ(pvg::ReadMesh(good)->GetNumberOfPolys(), 1);
}

TEST(MeshIOLimits, PlyCountsBeyondTheFile)
{
  const fs::path folder = TestFolder("MeshIOLimitsPlyCounts");
  const std::string path = (folder / "huge.ply").string();
  Write(path,
        "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty float x\n"
        "property float y\nproperty float z\nend_header\n" +
          std::string(120, '\0'));
  ExpectOneLineNaming(ReadError(path), path);
  const std::string claims = (folder / "claims.ply").string();
  Write(claims,
        "ply\nformat binary_little_endian 1.0\nelement vertex 1000000\nproperty float x\n"
        "property float y\nproperty float z\nelement face 2000000\nproperty list uchar int "
        "vertex_indices\n"
        "end_header\n" +
          std::string(1200, '\0'));
  EXPECT_NE(ReadError(claims).find("truncated"), std::string::npos) << ReadError(claims);
  // Found by fuzz-mesh-ply: a face element without vertex_indices made vtkPLYReader free
  // memory it never allocated.
  const std::string noIndices = (folder / "no-indices.ply").string();
  Write(noIndices,
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty "
        "float z\n"
        "element face 1\nprope\nrty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 "
        "0\n\n");
  // Refused at the broken line now (unknown header lines are), before VTK's reader.
  EXPECT_NE(ReadError(noIndices).find(":8: unknown PLY header line 'prope'"), std::string::npos)
    << ReadError(noIndices);
  const std::string noIndexList = (folder / "no-index-list.ply").string();
  Write(noIndexList,
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty "
        "float z\nelement face 1\nproperty uchar flags\nend_header\n0 0 0\n1 0 0\n0 1 0\n1\n");
  EXPECT_NE(ReadError(noIndexList).find("vertex_indices"), std::string::npos)
    << ReadError(noIndexList);
  // Also found by fuzz-mesh-ply: no vertex element at all (a null dereference in vtkPLY).
  const std::string noVertex = (folder / "no-vertex.ply").string();
  Write(noVertex, "ply\nformat ascii 1.0\nelement vertmx 1\nproperty float x\nend_header\n0\n");
  EXPECT_NE(ReadError(noVertex).find("element vertex"), std::string::npos) << ReadError(noVertex);
  const std::string unknown = (folder / "unknown.ply").string();
  Write(
    unknown,
    "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty quaternion x\nend_header\n");
  ExpectOneLineNaming(ReadError(unknown), unknown);
}

TEST(MeshIOLimits, TruncatedAndByteFlippedFilesNeverCrash)
{
  // Truncated and byte-flipped PLY and OBJ crashed `info` and `render --surface`.
  const fs::path folder = TestFolder("MeshIOLimitsFlipped");
  auto sphere = Sphere();
  std::mt19937 random(9);
  for (const char* name : { "sphere.ply", "sphere.obj", "sphere.vtp", "sphere.stl", "sphere.off" })
  {
    SCOPED_TRACE(name);
    const std::string whole = (folder / name).string();
    pvg::WriteMesh(whole, sphere);
    const std::string bytes = Bytes(whole);
    const std::string half = (folder / (std::string("half-") + name)).string();
    Write(half, bytes.substr(0, bytes.size() / 2));
    if (std::string(name) != "sphere.obj")
    {
      ExpectOneLineNaming(ReadError(half), half);
    }
    else
    {
      // OBJ declares no counts: cut between lines it is a smaller mesh, which must be valid.
      try
      {
        EXPECT_TRUE(CellsValid(pvg::ReadMesh(half)));
      }
      catch (const pvg::InputError& e)
      {
        ExpectOneLineNaming(e.what(), half);
      }
    }
    // Flipped bytes after the first 64 (past the headers): either refused, or a mesh whose
    // every cell is valid.
    for (int trial = 0; trial < 20; ++trial)
    {
      std::string flipped = bytes;
      for (int k = 0; k < 8; ++k)
      {
        const std::size_t at = 64 + random() % (flipped.size() - 64);
        flipped[at] = static_cast<char>(flipped[at] ^ (1 << (random() % 8)));
      }
      const std::string path = (folder / (std::string("flipped-") + name)).string();
      Write(path, flipped);
      try
      {
        auto mesh = pvg::ReadMesh(path);
        EXPECT_TRUE(CellsValid(mesh)) << "trial " << trial;
      }
      catch (const pvg::InputError& e)
      {
        ExpectOneLineNaming(e.what(), path);
      }
    }
  }
}

TEST(MeshIOLimits, PlyAsciiIndicesAreWholeNumbers)
{
  // Found by fuzz-mesh-ply (a SEGV in vtkCell::Initialize): VTK reads an ASCII index with atoi,
  // so "52629258393e-17" named vertex 52629258393 to it while PVG's check read 5e-7.
  const fs::path folder = TestFolder("MeshIOLimitsPlyAscii");
  const std::string header = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                             "property float y\nproperty float z\nelement face 1\nproperty list "
                             "uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n";
  const std::string exponent = (folder / "exponent.ply").string();
  Write(exponent, header + "3 0 1 52629258393e-17\n");
  const std::string message = ReadError(exponent);
  ExpectOneLineNaming(message, exponent);
  EXPECT_NE(message.find("not a whole number"), std::string::npos) << message;
  const std::string count = (folder / "count.ply").string();
  Write(count, header + "3.7 0 1 2 0\n");
  EXPECT_NE(ReadError(count).find("list count that is not an integer"), std::string::npos)
    << ReadError(count);
  // Found by fuzz-mesh-ply (a SEGV in strtod under vtkPLY::get_ascii_item): "0.43.06e-17" is
  // one word, so this vertex has two values to VTK's reader where a stream reads three.
  const std::string words = (folder / "words.ply").string();
  Write(words,
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
        "property float z\nend_header\n0 0 0\n-0.25 0.4330126941.0616e-17\n0 1 0\n");
  EXPECT_NE(ReadError(words).find("not a number"), std::string::npos) << ReadError(words);
  // Found by fuzz-mesh-ply (a double free in vtkPLYReader): a NUL byte opening a face line.
  const std::string nul = (folder / "nul.ply").string();
  Write(nul, header + std::string(1, '\0') + " 0 1 2\n");
  EXPECT_NE(ReadError(nul).find("holds a NUL byte"), std::string::npos) << ReadError(nul);
  const std::string good = (folder / "good.ply").string();
  Write(good, header + "3 0 1 2\n");
  EXPECT_EQ(pvg::ReadMesh(good)->GetNumberOfPolys(), 1);
}

TEST(MeshIOLimits, PlyHeaderLineWithANulByte)
{
  // Found by fuzz-mesh-ply: VTK's PLY code reads the header as C strings, so a NUL inside
  // "element fac..." made it see another header than PVG's check, and vtkPLY::ply_close freed
  // memory it never allocated (SEGV). A header is text: a control byte in it is refused.
  const fs::path folder = TestFolder("MeshIOLimitsPlyNul");
  const std::string path = (folder / "nul.ply").string();
  const std::string garbled(
    "\x00\x00\x00\x00\x00\x03\x08\x00\x00\x00\x0b\x00\x00\x00\x00\x00\x00\x00\x03\x0b\x00\x00\x00"
    "\x0e\x00\x00\x00\x00\x00\x00\x00\x03\x0e\x00\x00\x00\x11\x00\x00\x00\x00\x00\x00\x00\x03\x11"
    "\x00\x00\x00\x02\x65\x70",
    52);
  Write(path,
        std::string("ply\nformat binary_little_endian 1.0\ncomment VTK generated PLY "
                    "File\nobj_info vtkPolyData points and polygons: vtk4.0\nelement vertex "
                    "20\nproperty float x\nproperty float y\nproperty float z\nelement fac") +
          garbled + "\n6 3roperty list uchar int vertex_indices\nend_header\n" +
          std::string(540, '\0'));
  const std::string message = ReadError(path);
  ExpectOneLineNaming(message, path);
  EXPECT_NE(message.find("not text"), std::string::npos) << message;
}

TEST(MeshIOLimits, PlyHeaderWithABlankLine)
{
  // Found by fuzz-mesh-ply: blank lines among the properties of a binary PLY; VTK's header
  // parser reads the first word of every line without checking there is one (SEGV in
  // vtkPLY::find_element). A header line must hold a keyword.
  const fs::path folder = TestFolder("MeshIOLimitsPlyBlank");
  const std::string path = (folder / "blank.ply").string();
  Write(path, std::string("ply\nformat binary_little_endian 1.0\nelement vertex 3\n"
                          "property float x\n\n  \nproperty float y\nproperty float z\n"
                          "element face 1\nproperty list uchar int vertex_indices\n"
                          "end_header\n") +
                std::string(3 * 12 + 1 + 3 * 4, '\0'));
  const std::string message = ReadError(path);
  ExpectOneLineNaming(message, path);
  EXPECT_NE(message.find("line 5 is blank"), std::string::npos) << message;
}

TEST(MeshIOLimits, PlyElementWithoutPropertiesAndUnknownLines)
{
  // Found by fuzz-mesh-ply: "element fac\\ 36" followed by a garbled property line (which VTK's
  // code skips) left an element without properties, and vtkPLY::ply_close freed memory it
  // never allocated (SEGV). Unknown header lines and elements without properties are refused.
  const fs::path folder = TestFolder("MeshIOLimitsPlyElement");
  const std::string head = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                           "property float y\nproperty float z\n";
  const std::string body = "end_header\n0 0 0\n1 0 0\n0 1 0\n";
  const std::string garbled = (folder / "garbled.ply").string();
  Write(garbled, head + "element fac\\ 36\nforperty list uchar int vertex_ply\n" + body);
  const std::string message = ReadError(garbled);
  ExpectOneLineNaming(message, garbled);
  EXPECT_NE(message.find("unknown PLY header line 'forperty'"), std::string::npos) << message;
  const std::string bare = (folder / "bare.ply").string();
  Write(bare, head + "element fac\\ 36\n" + body);
  EXPECT_NE(ReadError(bare).find("has no properties"), std::string::npos) << ReadError(bare);
  const std::string fine = (folder / "fine.ply").string();
  Write(fine, head + "comment fine\nobj_info ok\n" + body);
  EXPECT_EQ(pvg::ReadMesh(fine)->GetNumberOfPoints(), 3);
}

TEST(MeshIOLimits, StlThatVtkReadsAsBinaryIsCheckedAsBinary)
{
  // Found by fuzz-mesh-stl (a timeout): "solid ... facet" text with a byte above 127 in its
  // first 256 bytes is binary to VTK, which allocated the triangle count bytes 80-83 spell
  // ("0.21" here: 825372206 triangles) before reading; PVG's check had taken it as ASCII.
  const fs::path folder = TestFolder("MeshIOLimitsStl");
  const std::string path = (folder / "solid-binary.stl").string();
  std::string text = "solid Visualization Toolkit generated SLA File\n facet normal 0.3736716 "
                     "0.21573940 0.9\n  outer loop\n   vertex 0 0 0\n";
  text[60] = static_cast<char>(0xe9);
  Write(path, text + "   vertex 1 0 0\n   vertex 0 1 0\n  endloop\n endfacet\nendsolid\n");
  const std::string message = ReadError(path);
  ExpectOneLineNaming(message, path);
  EXPECT_NE(message.find("truncated STL file"), std::string::npos) << message;
  // Found by fuzz-mesh-stl (out of memory): text VTK takes as ASCII but cannot parse (NUL
  // bytes in a facet) falls back to binary, with the same triangle count.
  const std::string nul = (folder / "solid-nul.stl").string();
  std::string broken = "solid Visualization Toolkit generated SLA File\n facet normal 0.3736716 "
                       "0.21573940 0.9\n  outer loop\n   vertex 0 0 0\n";
  broken +=
    std::string(30, '\0') + "   vertex 1 0 0\n   vertex 0 1 0\n  endloop\n endfacet\nendsolid\n";
  Write(nul, broken);
  const std::string nulMessage = ReadError(nul);
  ExpectOneLineNaming(nulMessage, nul);
  EXPECT_NE(nulMessage.find("as ASCII STL, line 5"), std::string::npos) << nulMessage;
  // A well-formed ASCII STL whose name holds a byte above 127 reads (PVG refused it before).
  const std::string named = (folder / "cafe.stl").string();
  Write(named,
        "solid caf\xe9\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 "
        "0\n   vertex 0 1 0\n  endloop\n endfacet\nendsolid caf\xe9\n");
  EXPECT_EQ(pvg::ReadMesh(named)->GetNumberOfPolys(), 1);
}

#if defined(__SANITIZE_ADDRESS__)
#define PVG_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define PVG_TEST_ASAN 1
#endif
#endif

TEST(MeshIOLimitsDeathTest, SanitizerReportsAreNotSwallowedByQuietStderr)
{
  // The first sanitized run halted inside PlyCountsBeyondTheFile with no report: the readers'
  // stderr capture (QuietStderr) had taken the sanitizer's report with it. AddressSanitizer's
  // reports made while stderr is quiet must reach the real stderr. (GCC's UBSan writes to the
  // log_path Utilities/test.sh --sanitize gives it.)
#ifndef PVG_TEST_ASAN
  GTEST_SKIP() << "only meaningful in the sanitized build (Utilities/test.sh --sanitize)";
#else
  EXPECT_DEATH(
    {
      pvg::QuietStderr quiet;
      char* bytes = new char[4];
      volatile std::size_t n = 5;
      std::memset(bytes, 1, n); // one past the end, through ASan's memset interceptor
      delete[] bytes;
    },
    "heap-buffer-overflow");
#endif
}
