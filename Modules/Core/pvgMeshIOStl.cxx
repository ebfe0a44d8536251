// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// STL before VTK's reader: which of ASCII and binary vtkSTLReader will take a file for, whether
// it holds what that reading needs, and PVG's own reading of the ASCII STL files VTK would take
// for binary (issue 9).
#include "pvgMeshIOChecks.h"

#include "pvgError.h"

#include <vtkCellArray.h>
#include <vtkMergePoints.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace pvg
{
namespace meshio
{
namespace
{
/// The ASCII STL grammar VTK 9.1's reader accepts: one or more solids, each "solid NAME" on a
/// line, facets of "facet normal x y z", "outer loop", exactly three "vertex x y z", "endloop",
/// "endfacet", then "endsolid NAME" on a line. Empty when `path` is one with at least one facet,
/// its vertices' coordinates (as VTK parses them: strtof) appended to `corners` when given;
/// otherwise why not, with its line.
std::string ParseAsciiStl(const std::string& path, std::vector<float>* corners)
{
  std::ifstream in(path, std::ios::binary);
  std::string line;
  if (!std::getline(in, line) || line.compare(0, 5, "solid") != 0)
  {
    return "it does not start with 'solid'";
  }
  long long number = 1;
  std::istringstream words;
  auto next = [&](std::string& word) {
    while (!(words >> word))
    {
      if (!std::getline(in, line))
      {
        return false;
      }
      ++number;
      words.clear();
      words.str(line);
    }
    return true;
  };
  auto at = [&](const std::string& what) { return "line " + std::to_string(number) + ": " + what; };
  auto expect = [&](const char* keyword) {
    std::string word;
    return next(word) && word == keyword;
  };
  auto numbers = [&](bool keep) {
    for (int k = 0; k < 3; ++k)
    {
      std::string word;
      char* end = nullptr;
      if (!next(word))
      {
        return false;
      }
      const float value = std::strtof(word.c_str(), &end);
      if (*end != '\0')
      {
        return false;
      }
      if (keep && corners)
      {
        corners->push_back(value);
      }
    }
    return true;
  };
  std::string word;
  long long facets = 0;
  while (next(word))
  {
    if (word == "endsolid")
    {
      // The rest of the line is the solid's name; after it, another solid or the end.
      words.clear();
      words.str(std::string());
      while (std::getline(in, line))
      {
        ++number;
        std::istringstream rest(line);
        std::string first;
        if (!(rest >> first))
        {
          continue; // a blank line
        }
        if (line.compare(0, 5, "solid") != 0)
        {
          return at("expected 'solid' or the end of the file after 'endsolid'");
        }
        break;
      }
      if (!in)
      {
        return facets > 0 ? std::string() : at("no facet in the file");
      }
      continue; // the new solid's name line is read whole: its facets follow
    }
    if (word != "facet" || !expect("normal") || !numbers(false) || !expect("outer") ||
        !expect("loop"))
    {
      return at("expected a facet with its normal and outer loop");
    }
    for (int k = 0; k < 3; ++k)
    {
      if (!expect("vertex") || !numbers(true))
      {
        return at("expected three vertices of three numbers each");
      }
    }
    if (!expect("endloop") || !expect("endfacet"))
    {
      return at("expected 'endloop' and 'endfacet' after three vertices");
    }
    ++facets;
  }
  return at("no 'endsolid'");
}

/// Whether vtkSTLReader 9.1 reads `path` as binary: it asks kwsys's DetectFileType, which
/// takes the first 256 bytes (fewer for a shorter file) for binary when 5 % or more of them
/// are neither printable ASCII (0x20-0x7F) nor tab, line feed or carriage return. A UTF-8 solid
/// name of 13 or more bytes above 127 is enough.
bool VtkTakesStlForBinary(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  char head[256];
  in.read(head, sizeof head);
  const std::streamsize length = in.gcount();
  if (length <= 0)
  {
    return true; // FileTypeUnknown, which vtkSTLReader reads as binary
  }
  std::streamsize text = 0;
  for (std::streamsize k = 0; k < length; ++k)
  {
    const unsigned char c = static_cast<unsigned char>(head[k]);
    text += ((c >= 0x20 && c <= 0x7F) || c == '\n' || c == '\r' || c == '\t') ? 1 : 0;
  }
  return static_cast<double>(length - text) / static_cast<double>(length) >= 0.05;
}
}

StlReading CheckStlFile(const std::string& path)
{
  // VTK's reader chooses ASCII or binary by DetectFileType and falls back to binary when text
  // does not parse; as binary it allocates the triangle count of bytes 80-83 before reading
  // (fuzz-mesh-stl: text bytes read as 825,372,206 triangles, twice). A well-formed ASCII STL
  // that VTK takes for text goes to VTK; one it takes for binary (a UTF-8 solid name) would be
  // read as garbage triangles, so PVG reads it (ReadAsciiStl); anything else must be a binary
  // STL whose triangle count fits the file.
  const std::string problem = ParseAsciiStl(path, nullptr);
  if (problem.empty())
  {
    return VtkTakesStlForBinary(path) ? StlReading::AsciiByPvg : StlReading::ByVtk;
  }
  std::ifstream in(path, std::ios::binary);
  std::string head(84, '\0');
  in.read(&head[0], static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  const std::string asText =
    head.compare(0, 5, "solid") == 0 ? "; as ASCII STL, " + problem : std::string();
  std::error_code ec;
  const std::uint64_t size = std::filesystem::file_size(path, ec);
  if (ec || size < 84)
  {
    throw InputError(path + ": truncated STL file (shorter than a binary STL header" + asText +
                     ")");
  }
  std::uint32_t triangles = 0;
  std::memcpy(&triangles, head.data() + 80, 4); // little-endian, as binary STL is
  if (84 + 50 * static_cast<std::uint64_t>(triangles) > size)
  {
    throw InputError(path + ": truncated STL file (its header declares " +
                     std::to_string(triangles) + " triangles, which need " +
                     std::to_string(84 + 50 * static_cast<std::uint64_t>(triangles)) +
                     " bytes; the file has " + std::to_string(size) + asText + ")");
  }
  return StlReading::ByVtk;
}

vtkSmartPointer<vtkPolyData> ReadAsciiStl(const std::string& path)
{
  // What vtkSTLReader makes of an ASCII STL with its defaults (Merging on, no scalar tags):
  // float points merged where exactly equal (vtkMergePoints, in the order met), triangles whose
  // merged corners are not distinct dropped; Core.MeshIOLimits compares the two readings.
  std::vector<float> corners;
  const std::string problem = ParseAsciiStl(path, &corners);
  if (!problem.empty())
  {
    throw InputError(path + ": not an ASCII STL file (" + problem + ")");
  }
  const vtkIdType n = static_cast<vtkIdType>(corners.size() / 3);
  vtkNew<vtkPoints> raw;
  raw->SetDataTypeToFloat();
  raw->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    raw->SetPoint(i, corners[3 * i], corners[3 * i + 1], corners[3 * i + 2]);
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  vtkNew<vtkMergePoints> locator;
  locator->InitPointInsertion(points, raw->GetBounds());
  vtkNew<vtkCellArray> triangles;
  for (vtkIdType t = 0; t + 2 < n; t += 3)
  {
    vtkIdType ids[3];
    for (int k = 0; k < 3; ++k)
    {
      double x[3];
      raw->GetPoint(t + k, x);
      locator->InsertUniquePoint(x, ids[k]);
    }
    if (ids[0] != ids[1] && ids[0] != ids[2] && ids[1] != ids[2])
    {
      triangles->InsertNextCell(3, ids);
    }
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(triangles);
  return mesh;
}
}
}
