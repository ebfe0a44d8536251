// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Mesh IO on real scans: the bunny reads with its vertex count, every writable format keeps
// point and triangle counts, PVG's own OFF reader handles the format's variants and rejects
// malformed files with one-line InputErrors naming the file and line.
#include "pvgDataLocator.h"
#include "pvgError.h"
#include "pvgMeshIO.h"
#include "vtkPVGMeshReader.h"
#include "vtkPVGMeshWriter.h"

#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include "pvgCoreTestSupport.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>

namespace fs = std::filesystem;

namespace
{
using pvg::testing::ExpectOneLineNaming;
using pvg::testing::TestFolder;

std::string ReadError(const std::string& path)
{
  return pvg::testing::InputErrorOf([&] { pvg::ReadMesh(path); }, "reading " + path);
}

// Distinct positions of the points that cells use: what a format storing only triangle
// corners (STL) can give back.
vtkIdType DistinctUsedPoints(vtkPolyData* mesh)
{
  std::set<std::array<float, 3>> used;
  vtkIdType n;
  const vtkIdType* ids;
  auto* polys = mesh->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
  {
    for (vtkIdType k = 0; k < n; ++k)
    {
      double p[3];
      mesh->GetPoint(ids[k], p);
      used.insert({ static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2]) });
    }
  }
  return static_cast<vtkIdType>(used.size());
}

vtkIdType Triangles(vtkPolyData* mesh)
{
  vtkIdType count = 0;
  vtkIdType n;
  const vtkIdType* ids;
  auto* polys = mesh->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
  {
    count += n == 3;
  }
  return count;
}

std::string WriteText(const fs::path& folder, const std::string& name, const std::string& text)
{
  const std::string path = (folder / name).string();
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

const char* Cube = R"(OFF
# a unit cube with quads
8 6 12
0 0 0
1 0 0
1 1 0
0 1 0
0 0 1
1 0 1
1 1 1
0 1 1
4 0 3 2 1
4 4 5 6 7
4 0 1 5 4
4 2 3 7 6
4 1 2 6 5
4 0 4 7 3
)";
}

TEST(MeshIO, ReadsTheBunny)
{
  const std::string bunny = pvg::FindDataFile("bunny.ply");
  if (bunny.empty())
  {
    GTEST_SKIP() << "bunny.ply not found in ../shared/data";
  }
  auto mesh = pvg::ReadMesh(bunny);
  EXPECT_EQ(mesh->GetNumberOfPoints(), 35947);
  EXPECT_EQ(mesh->GetNumberOfPolys(), 69451);
  EXPECT_EQ(Triangles(mesh), 69451);
  double bounds[6];
  mesh->GetBounds(bounds);
  EXPECT_LT(bounds[1] - bounds[0], 1.0) << "the Stanford bunny is in metres";
  EXPECT_GT(bounds[1] - bounds[0], 0.1);
}

TEST(MeshIO, EveryWritableFormatKeepsPointsAndTriangles)
{
  int found = 0;
  for (const char* name : { "bunny.ply", "pepper.ply" })
  {
    const std::string path = pvg::FindDataFile(name);
    if (path.empty())
    {
      continue;
    }
    ++found;
    auto mesh = pvg::ReadMesh(path);
    const fs::path folder = TestFolder("MeshIORoundTrip");
    for (const std::string& extension : pvg::WritableMeshExtensions())
    {
      SCOPED_TRACE(std::string(name) + " as " + extension);
      const std::string out = (folder / ("mesh" + extension)).string();
      pvg::WriteMesh(out, mesh);
      auto back = pvg::ReadMesh(out);
      // STL stores triangles, not vertices: its reader merges the corners again, and
      // vertices no triangle uses are lost.
      EXPECT_EQ(back->GetNumberOfPoints(),
                extension == ".stl" ? DistinctUsedPoints(mesh) : mesh->GetNumberOfPoints());
      EXPECT_EQ(Triangles(back), Triangles(mesh));
      double a[6], b[6];
      mesh->GetBounds(a);
      back->GetBounds(b);
      for (int i = 0; i < 6; ++i)
      {
        EXPECT_NEAR(a[i], b[i], 1e-6);
      }
    }
    EXPECT_EQ(std::distance(fs::directory_iterator(folder), fs::directory_iterator()),
              static_cast<long>(pvg::WritableMeshExtensions().size()));
  }
  if (!found)
  {
    GTEST_SKIP() << "bunny.ply and pepper.ply not found in ../shared/data";
  }
}

TEST(MeshIO, OffReadsPolygonsCommentsAndVariants)
{
  const fs::path folder = TestFolder("MeshIOOff");
  auto cube = pvg::ReadMesh(WriteText(folder, "cube.off", Cube));
  EXPECT_EQ(cube->GetNumberOfPoints(), 8);
  EXPECT_EQ(cube->GetNumberOfPolys(), 6);
  EXPECT_EQ(cube->GetPolys()->GetMaxCellSize(), 4);
  // Counts on the header line, CRLF line ends, a coloured face, comments after values.
  auto one = pvg::ReadMesh(WriteText(
    folder, "one.off",
    "OFF 4 2 0\r\n0 0 0 # corner\r\n1 0 0\r\n0 1 0\r\n0 0 1\r\n3 0 1 2 255 0 0\r\n3 0 1 3\r\n"));
  EXPECT_EQ(one->GetNumberOfPoints(), 4);
  EXPECT_EQ(one->GetNumberOfPolys(), 2);
  // COFF: vertices with colours; a pentagon.
  auto coff = pvg::ReadMesh(WriteText(
    folder, "c.off",
    "COFF\n5 1 0\n0 0 0 1 1 1 1\n1 0 0 1 1 1 1\n1 1 0 1 1 1 1\n0.5 1.5 0 1 1 1 1\n0 1 0 1 1 1 1\n"
    "5 0 1 2 3 4\n"));
  EXPECT_EQ(coff->GetNumberOfPolys(), 1);
  EXPECT_EQ(coff->GetPolys()->GetMaxCellSize(), 5);
  double p[3];
  coff->GetPoint(3, p);
  EXPECT_DOUBLE_EQ(p[1], 1.5);

  // Polygons survive an OFF round trip; STL triangulates them.
  pvg::WriteMesh((folder / "cube-out.off").string(), cube);
  auto back = pvg::ReadMesh((folder / "cube-out.off").string());
  EXPECT_EQ(back->GetNumberOfPolys(), 6);
  EXPECT_EQ(back->GetPolys()->GetMaxCellSize(), 4);
  pvg::WriteMesh((folder / "cube.stl").string(), cube);
  EXPECT_EQ(Triangles(pvg::ReadMesh((folder / "cube.stl").string())), 12);
}

TEST(MeshIO, MalformedOffFilesRaiseOneLineErrors)
{
  const fs::path folder = TestFolder("MeshIOBadOff");
  struct Case
  {
    const char* Name;
    const char* Text;
    const char* Says;
  };
  const Case cases[] = {
    { "counts.off", "OFF\nthree two\n", "counts" },
    { "negative.off", "OFF\n-3 1 0\n", "counts" },
    { "few-vertices.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n", "truncated" },
    { "few-faces.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "truncated" },
    { "bad-vertex.off", "OFF\n3 1 0\n0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n", "line 4" },
    { "short-vertex.off", "OFF\n3 1 0\n0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "vertex" },
    { "index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n", "vertex 7 of 3" },
    { "face-count.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n", "face" },
    { "comments.off", "# nothing\n\n# at all\n", "no OFF data" },
    { "binary.off", "OFF BINARY\n", "binary" },
    { "4d.off", "4OFF\n1 0 0\n0 0 0 0\n", "not 3D" },
  };
  for (const Case& c : cases)
  {
    SCOPED_TRACE(c.Name);
    const std::string path = WriteText(folder, c.Name, c.Text);
    const std::string message = ReadError(path);
    ExpectOneLineNaming(message, path);
    EXPECT_NE(message.find(c.Says), std::string::npos) << message;
  }
}

TEST(MeshIO, BadFilesRaiseOneLineInputErrors)
{
  const fs::path folder = TestFolder("MeshIOBad");
  std::vector<std::string> paths = {
    (folder / "missing.ply").string(),
    WriteText(folder, "empty.stl", ""),
    WriteText(folder, "mesh.xyz", "x"),
    WriteText(folder, "text.ply", "this is not a ply file\n"),
    WriteText(folder, "text.vtp", "<not xml"),
    WriteText(folder, "text.obj", "hello\nworld\n"),
    WriteText(folder, "truncated.ply",
              "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
              "property float y\nproperty float z\nend_header\n0 0 0\n"),
  };
  fs::create_directories(folder / "folder.ply");
  paths.push_back((folder / "folder.ply").string());
  for (const std::string& p : paths)
  {
    SCOPED_TRACE(p);
    ExpectOneLineNaming(ReadError(p), p);
  }
  // Writing: a missing folder, an unknown extension, an empty mesh.
  vtkNew<vtkPolyData> empty;
  EXPECT_THROW(pvg::WriteMesh((folder / "out.ply").string(), empty), pvg::Error);
  auto cube = pvg::ReadMesh(WriteText(folder, "cube.off", Cube));
  EXPECT_THROW(pvg::WriteMesh((folder / "nowhere" / "out.ply").string(), cube), pvg::Error);
  const std::string precious = WriteText(folder, "precious.xyz", "precious");
  EXPECT_THROW(pvg::WriteMesh(precious, cube), pvg::Error);
  std::ifstream in(precious);
  std::string content;
  in >> content;
  EXPECT_EQ(content, "precious");
  EXPECT_FALSE(fs::exists(folder / "out.ply"));
}

namespace
{
class ErrorCounter : public vtkCommand
{
public:
  static ErrorCounter* New() { return new ErrorCounter; }
  void Execute(vtkObject*, unsigned long, void*) override { ++this->Count; }
  int Count = 0;
};
}

TEST(MeshIO, ReaderAndWriterFilters)
{
  const fs::path folder = TestFolder("MeshIOFilters");
  const std::string cubePath = WriteText(folder, "cube.off", Cube);
  vtkNew<vtkPVGMeshReader> reader;
  vtkNew<ErrorCounter> errors;
  reader->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->SetFileName(cubePath.c_str());
  reader->Update();
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 8);
  EXPECT_STREQ(reader->GetErrorMessage(), "");

  vtkNew<vtkPVGMeshWriter> writer;
  writer->SetInputConnection(reader->GetOutputPort());
  writer->SetFileName((folder / "cube.vtp").string().c_str());
  EXPECT_TRUE(writer->Write()) << writer->GetErrorMessage();
  EXPECT_EQ(pvg::ReadMesh((folder / "cube.vtp").string())->GetNumberOfPolys(), 6);

  const std::string bad = WriteText(folder, "bad.off", "OFF\n1 1\n");
  reader->SetFileName(bad.c_str());
  reader->Update();
  EXPECT_EQ(errors->Count, 1);
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(std::string(reader->GetErrorMessage()).rfind(bad, 0), 0u);

  vtkNew<ErrorCounter> writeErrors;
  writer->AddObserver(vtkCommand::ErrorEvent, writeErrors);
  reader->SetFileName(cubePath.c_str());
  writer->SetFileName((folder / "cube.unknown").string().c_str());
  EXPECT_FALSE(writer->Write());
  EXPECT_EQ(writeErrors->Count, 1);
  EXPECT_FALSE(fs::exists(folder / "cube.unknown"));
}
