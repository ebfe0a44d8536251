// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Well-formed mesh files that VTK 9.1's readers silently read as something else (issue 9, the
// last reader findings): an ASCII STL whose first bytes hold many bytes above 127 (a UTF-8
// solid name), which vtkSTLReader takes for binary; an OBJ whose faces differ in naming normals,
// whose faces without them vtkOBJReader drops. PVG reads the first as the text it is and refuses
// the second with one line; what VTK reads right still reads, every face of it.
#include "pvgError.h"
#include "pvgMeshIO.h"

#include "pvgCoreTestSupport.h"

#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkTriangleFilter.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace
{
using pvg::testing::ExpectOneLineNaming;
using pvg::testing::TestFolder;

void Write(const std::string& path, const std::string& bytes)
{
  std::ofstream(path, std::ios::binary) << bytes;
}

std::string ReadError(const std::string& path)
{
  return pvg::testing::InputErrorOf([&] { pvg::ReadMesh(path); }, "reading " + path);
}

vtkSmartPointer<vtkPolyData> Sphere()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(16);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(sphere->GetOutputPort());
  triangles->Update();
  return triangles->GetOutput();
}

/// The sphere as an ASCII STL named `name` (shortest round-trip decimal coordinates).
std::string AsciiStl(vtkPolyData* mesh, const std::string& name)
{
  std::ostringstream out;
  out.precision(9);
  out << "solid " << name << "\n";
  const vtkIdType n = mesh->GetNumberOfCells();
  for (vtkIdType c = 0; c < n; ++c)
  {
    vtkIdType size;
    const vtkIdType* ids;
    mesh->GetCellPoints(c, size, ids);
    out << " facet normal 0 0 1\n  outer loop\n";
    for (vtkIdType k = 0; k < size; ++k)
    {
      double p[3];
      mesh->GetPoint(ids[k], p);
      out << "   vertex " << p[0] << ' ' << p[1] << ' ' << p[2] << "\n";
    }
    out << "  endloop\n endfacet\n";
  }
  out << "endsolid " << name << "\n";
  return out.str();
}

vtkSmartPointer<vtkPolyData> VtkStl(const std::string& path)
{
  vtkNew<vtkSTLReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  return reader->GetOutput();
}

void ExpectSameMesh(vtkPolyData* a, vtkPolyData* b)
{
  ASSERT_EQ(a->GetNumberOfPoints(), b->GetNumberOfPoints());
  ASSERT_EQ(a->GetNumberOfPolys(), b->GetNumberOfPolys());
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    a->GetPoint(i, p);
    b->GetPoint(i, q);
    ASSERT_TRUE(p[0] == q[0] && p[1] == q[1] && p[2] == q[2]) << "point " << i;
  }
  vtkIdType na, nb;
  const vtkIdType *ia, *ib;
  for (vtkIdType c = 0; c < a->GetNumberOfPolys(); ++c)
  {
    a->GetPolys()->GetCellAtId(c, na, ia);
    b->GetPolys()->GetCellAtId(c, nb, ib);
    ASSERT_EQ(na, nb);
    for (vtkIdType k = 0; k < na; ++k)
    {
      ASSERT_EQ(ia[k], ib[k]) << "cell " << c;
    }
  }
}

// Faces of an OBJ file: lines starting "f ".
long long FacesInFile(const std::string& text)
{
  std::istringstream in(text);
  long long faces = 0;
  for (std::string line; std::getline(in, line);)
  {
    faces += line.compare(0, 2, "f ") == 0 ? 1 : 0;
  }
  return faces;
}
}

TEST(MeshIOReaderAgreement, AsciiStlWithUtf8NameReadsAsTheTextItIs)
{
  const fs::path folder = TestFolder("MeshIOReaderAgreementStl");
  const vtkSmartPointer<vtkPolyData> sphere = Sphere();
  // The same facets under an ASCII name (VTK reads it as text: the reference), under a name of
  // 12 bytes above 127 (4.7 % of the first 256: still text to VTK) and of 27 (binary to VTK).
  const std::string plain = (folder / "plain.stl").string();
  const std::string twelve = (folder / "twelve.stl").string();
  const std::string utf8 = (folder / "utf8.stl").string();
  Write(plain, AsciiStl(sphere, "skull surface"));
  Write(twelve, AsciiStl(sphere, "sk\xc3\xbcll \xc3\xa9\xc3\xa9\xc3\xa9\xc3\xa9\xc3\xa9"));
  Write(utf8, AsciiStl(sphere, "\xe9\xa0\xad\xe8\x93\x8b\xe9\xaa\xa8\xe3\x81\xae\xe8\xa1\xa8"
                               "\xe9\x9d\xa2\xe3\x83\xa2\xe3\x83\x87\xe3\x83\xab"));
  const vtkSmartPointer<vtkPolyData> reference = VtkStl(plain);
  ASSERT_EQ(reference->GetNumberOfPolys(), sphere->GetNumberOfPolys());
  // The premise: VTK's own reader takes the UTF-8 named file for binary and reads garbage.
  EXPECT_NE(VtkStl(utf8)->GetNumberOfPolys(), sphere->GetNumberOfPolys());
  ExpectSameMesh(pvg::ReadMesh(plain), reference);
  ExpectSameMesh(pvg::ReadMesh(twelve), reference);
  ExpectSameMesh(pvg::ReadMesh(utf8), reference);
  // PVG's ASCII reading drops degenerate triangles and keeps their points, as VTK's does.
  const std::string degenerate = (folder / "degenerate.stl").string();
  const std::string facets = " facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 "
                             "0\n   vertex 0 1 0\n  endloop\n endfacet\n facet normal 0 0 1\n  "
                             "outer loop\n   vertex 0 0 0\n   vertex 0 0 0\n   vertex 0 0 1\n  "
                             "endloop\n endfacet\n";
  Write(degenerate, "solid \xe9\xa0\xad\xe8\x93\x8b\xe9\xaa\xa8\xe3\x81\xae\xe8\xa1\xa8\n" +
                      facets + "endsolid\nsolid b\n" + facets + "endsolid b\n");
  const vtkSmartPointer<vtkPolyData> two = pvg::ReadMesh(degenerate);
  EXPECT_EQ(two->GetNumberOfPolys(), 2);
  EXPECT_EQ(two->GetNumberOfPoints(), 4);
  // Broken text under a UTF-8 name is checked as the binary file VTK would take it for.
  const std::string broken = (folder / "broken.stl").string();
  std::string text = AsciiStl(sphere, "\xe9\xa0\xad\xe8\x93\x8b\xe9\xaa\xa8\xe3\x81\xae");
  text.replace(text.find("endloop"), 7, "endlop");
  Write(broken, text);
  const std::string message = ReadError(broken);
  ExpectOneLineNaming(message, broken);
  EXPECT_NE(message.find("as ASCII STL, line"), std::string::npos) << message;
  // A facet of four vertices is no ASCII STL to VTK either.
  const std::string quad = (folder / "quad.stl").string();
  Write(quad, "solid q\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n"
              "   vertex 1 1 0\n   vertex 0 1 0\n  endloop\n endfacet\nendsolid q\n");
  ExpectOneLineNaming(ReadError(quad), quad);
}

TEST(MeshIOReaderAgreement, ObjFacesThatVtkWouldDropAreRefused)
{
  const fs::path folder = TestFolder("MeshIOReaderAgreementObj");
  const vtkSmartPointer<vtkPolyData> sphere = Sphere();
  const vtkIdType points = sphere->GetNumberOfPoints();
  const vtkIdType cells = sphere->GetNumberOfCells();
  std::ostringstream head;
  head.precision(9);
  for (vtkIdType i = 0; i < points; ++i)
  {
    double p[3];
    sphere->GetPoint(i, p);
    head << "v " << p[0] << ' ' << p[1] << ' ' << p[2] << "\n";
  }
  for (vtkIdType i = 0; i < points; ++i)
  {
    head << "vt " << (i % 7) / 7.0 << ' ' << (i % 5) / 5.0 << "\n";
  }
  for (vtkIdType i = 0; i < points; ++i)
  {
    double p[3];
    sphere->GetPoint(points - 1 - i, p); // listed backwards: normal index != vertex index
    head << "vn " << p[0] << ' ' << p[1] << ' ' << p[2] << "\n";
  }
  // Faces in one of four forms each: v, v/vt with vt == v, v//vn with vn listed backwards
  // (indices differ), v/vt/vn; `form(c)` picks one a face.
  auto obj = [&](auto form) {
    std::ostringstream out;
    out << head.str();
    for (vtkIdType c = 0; c < cells; ++c)
    {
      vtkIdType size;
      const vtkIdType* ids;
      sphere->GetCellPoints(c, size, ids);
      out << "f";
      for (vtkIdType k = 0; k < size; ++k)
      {
        const vtkIdType v = ids[k] + 1, n = points - ids[k];
        switch (form(c))
        {
          case 0: out << ' ' << v; break;
          case 1: out << ' ' << v << '/' << v; break;
          case 2: out << ' ' << v << "//" << n; break;
          default: out << ' ' << v << '/' << v << '/' << n; break;
        }
      }
      out << "\n";
    }
    return out.str();
  };
  // Faces with and without normals whose indices differ: VTK drops those without; refused at
  // the first of them, with its line.
  const std::string mixed = (folder / "mixed-normals.obj").string();
  Write(mixed, obj([](vtkIdType c) { return c < 5 ? 2 : 0; }));
  const std::string message = ReadError(mixed);
  ExpectOneLineNaming(message, mixed);
  EXPECT_NE(message.find(":" + std::to_string(3 * points + 6) + ": a face without normals"),
            std::string::npos)
    << message;
  // The same the other way round, and with texture coordinates on the faces that lack normals.
  const std::string first = (folder / "without-first.obj").string();
  Write(first, obj([&](vtkIdType c) { return c < cells - 1 ? 1 : 3; }));
  EXPECT_NE(ReadError(first).find(":" + std::to_string(3 * points + 1) + ":"), std::string::npos)
    << ReadError(first);
  // A line element in a file VTK re-indexes is dropped too: refused.
  const std::string line = (folder / "with-line.obj").string();
  Write(line, obj([](vtkIdType) { return 2; }) + "l 1 2\n");
  EXPECT_NE(ReadError(line).find("'l' (a line element)"), std::string::npos) << ReadError(line);
  // Found by fuzz-mesh-obj (a SEGV in vtkOBJReader::RequestData): "v t\"0 \nf 1/ 1", reduced
  // here to a corner ending in '/' in a file without texture coordinates.
  for (const char* corners : { "f 1/ 2 3\n", "f 1// 2// 3//\n", "f 1 2 3/\n", "l 1/ 2\n" })
  {
    const std::string path = (folder / "corner-ending-in-slash.obj").string();
    Write(path, std::string("v 0 0 0\nv 1 0 0\nv 0 1 0\n") + corners);
    const std::string slash = ReadError(path);
    ExpectOneLineNaming(slash, path);
    EXPECT_NE(slash.find("ending in '/'"), std::string::npos) << slash;
  }
  // What VTK reads whole reads whole: every face the file holds.
  const struct
  {
    const char* name;
    int (*form)(vtkIdType);
  } whole[] = {
    { "all-normals.obj", [](vtkIdType) { return 2; } },
    { "all-both.obj", [](vtkIdType) { return 3; } },
    { "tcoords-and-none.obj", [](vtkIdType c) { return static_cast<int>(c % 2); } }, // f 1 2 3, f 1/1 2/2 3/3
    { "normals-and-tcoords.obj", [](vtkIdType c) { return c % 2 ? 2 : 3; } },
  };
  for (const auto& file : whole)
  {
    const std::string path = (folder / file.name).string();
    const std::string text = obj(file.form);
    Write(path, text);
    EXPECT_EQ(pvg::ReadMesh(path)->GetNumberOfPolys(), FacesInFile(text)) << file.name;
  }
  // Normal indices equal to vertex indices: VTK keeps one point a vertex and every face.
  std::string same = head.str();
  for (vtkIdType c = 0; c < cells; ++c)
  {
    vtkIdType size;
    const vtkIdType* ids;
    sphere->GetCellPoints(c, size, ids);
    same += "f";
    for (vtkIdType k = 0; k < size; ++k)
    {
      const std::string v = std::to_string(ids[k] + 1);
      same += " " + v + (c % 2 ? "//" + v : std::string());
    }
    same += "\n";
  }
  const std::string samePath = (folder / "same-indices.obj").string();
  Write(samePath, same);
  EXPECT_EQ(pvg::ReadMesh(samePath)->GetNumberOfPolys(), cells);
}
