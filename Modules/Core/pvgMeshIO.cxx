// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgMeshIO.h"

#include "pvgAtomicFile.h"
#include "pvgError.h"
#include "pvgMeshIOChecks.h"
#include "pvgPatientSpace.h"
#include "pvgVTKErrorCatcher.h"
#include "pvgXmlDataChecks.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkOBJWriter.h>
#include <vtkPLYReader.h>
#include <vtkPLYWriter.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>
#include <vtkSTLWriter.h>
#include <vtkTriangleFilter.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace pvg
{
namespace
{
enum class MeshFormat
{
  Unknown,
  Vtp,
  Stl,
  Obj,
  Ply,
  Off
};

std::string LowerExtension(const std::string& path)
{
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

MeshFormat FormatOf(const std::string& path)
{
  const std::string ext = LowerExtension(path);
  if (ext == ".vtp")
  {
    return MeshFormat::Vtp;
  }
  if (ext == ".stl")
  {
    return MeshFormat::Stl;
  }
  if (ext == ".obj")
  {
    return MeshFormat::Obj;
  }
  if (ext == ".ply")
  {
    return MeshFormat::Ply;
  }
  if (ext == ".off")
  {
    return MeshFormat::Off;
  }
  return MeshFormat::Unknown;
}

const char* FormatTitle(MeshFormat format)
{
  switch (format)
  {
    case MeshFormat::Vtp:
      return "VTK XML polydata (.vtp)";
    case MeshFormat::Stl:
      return "STL";
    case MeshFormat::Obj:
      return "Wavefront OBJ";
    case MeshFormat::Ply:
      return "PLY";
    case MeshFormat::Off:
      return "OFF";
    default:
      return "mesh";
  }
}

std::string ExtensionList()
{
  return MeshExtensionList();
}

// --- OFF -----------------------------------------------------------------------------------

// The lines of an OFF file without comments and blank lines, each with its line number.
struct OffLine
{
  int Number;
  std::vector<std::string> Tokens;
};

std::vector<OffLine> OffLines(const std::string& text)
{
  std::vector<OffLine> lines;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line))
  {
    ++number;
    const auto hash = line.find('#');
    if (hash != std::string::npos)
    {
      line.erase(hash);
    }
    std::istringstream words(line);
    OffLine parsed{ number, {} };
    std::string word;
    while (words >> word)
    {
      parsed.Tokens.push_back(word);
    }
    if (!parsed.Tokens.empty())
    {
      lines.push_back(std::move(parsed));
    }
  }
  return lines;
}

bool ParseInteger(const std::string& token, long long& value)
{
  errno = 0;
  char* end = nullptr;
  value = std::strtoll(token.c_str(), &end, 10);
  return errno == 0 && end != token.c_str() && *end == '\0';
}

bool ParseReal(const std::string& token, double& value)
{
  errno = 0;
  char* end = nullptr;
  value = std::strtod(token.c_str(), &end);
  return errno == 0 && end != token.c_str() && *end == '\0';
}

std::string At(const std::string& path, int line)
{
  return path + ": line " + std::to_string(line) + ": ";
}

vtkSmartPointer<vtkPolyData> ReadOff(const std::string& path)
{
  const std::vector<OffLine> lines = OffLines(ReadTextFile(path));
  std::size_t next = 0;
  if (lines.empty())
  {
    throw InputError(path + ": no OFF data (only comments or blank lines)");
  }

  // Header: "OFF" (or COFF, NOFF, STOFF, ... whose extra vertex values are ignored), optionally
  // followed by the counts on the same line. Some files leave the keyword out.
  std::vector<std::string> counts = lines[0].Tokens;
  const std::string keyword = counts.front();
  if (keyword.size() >= 3 && keyword.compare(keyword.size() - 3, 3, "OFF") == 0)
  {
    if (keyword.find('4') != std::string::npos || keyword.find('n') != std::string::npos)
    {
      throw InputError(path + ": " + keyword + " (not 3D) OFF files are not supported");
    }
    counts.erase(counts.begin());
    if (!counts.empty() && counts.front() == "BINARY")
    {
      throw InputError(path + ": binary OFF files are not supported");
    }
    ++next;
    if (counts.empty())
    {
      if (next >= lines.size())
      {
        throw InputError(path + ": truncated OFF file (no vertex and face counts)");
      }
      counts = lines[next++].Tokens;
    }
  }
  else
  {
    ++next;
  }
  const int countsLine = lines[next - 1].Number;
  long long nv = -1, nf = -1;
  if (counts.size() < 2 || !ParseInteger(counts[0], nv) || !ParseInteger(counts[1], nf))
  {
    throw InputError(At(path, countsLine) + "expected the vertex and face counts of an OFF file");
  }
  if (nv <= 0 || nf < 0 || nv > 1000000000LL || nf > 1000000000LL)
  {
    throw InputError(At(path, countsLine) + "bad OFF counts (" + std::to_string(nv) +
                     " vertices, " + std::to_string(nf) + " faces)");
  }
  if (lines.size() - next < static_cast<std::size_t>(nv + nf))
  {
    throw InputError(path + ": truncated OFF file (expected " + std::to_string(nv) +
                     " vertices and " + std::to_string(nf) + " faces, found " +
                     std::to_string(lines.size() - next) + " lines of data)");
  }

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(nv);
  for (vtkIdType i = 0; i < nv; ++i, ++next)
  {
    const OffLine& line = lines[next];
    double xyz[3];
    if (line.Tokens.size() < 3 || !ParseReal(line.Tokens[0], xyz[0]) ||
        !ParseReal(line.Tokens[1], xyz[1]) || !ParseReal(line.Tokens[2], xyz[2]))
    {
      throw InputError(At(path, line.Number) + "expected a vertex (x y z)");
    }
    points->SetPoint(i, xyz);
  }

  vtkNew<vtkCellArray> polys, lineCells, verts;
  std::vector<vtkIdType> ids;
  for (long long f = 0; f < nf; ++f, ++next)
  {
    const OffLine& line = lines[next];
    long long n = 0;
    if (!ParseInteger(line.Tokens[0], n) || n < 1 ||
        line.Tokens.size() < static_cast<std::size_t>(n + 1))
    {
      throw InputError(At(path, line.Number) + "expected a face (count, then that many indices)");
    }
    ids.resize(n);
    for (long long k = 0; k < n; ++k)
    {
      long long index = -1;
      if (!ParseInteger(line.Tokens[k + 1], index) || index < 0 || index >= nv)
      {
        throw InputError(At(path, line.Number) + "face refers to vertex " + line.Tokens[k + 1] +
                         " of " + std::to_string(nv));
      }
      ids[k] = static_cast<vtkIdType>(index);
    }
    vtkCellArray* cells = n >= 3 ? polys.GetPointer()
      : n == 2                   ? lineCells.GetPointer()
                                 : verts.GetPointer();
    cells->InsertNextCell(static_cast<vtkIdType>(n), ids.data());
  }

  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  if (lineCells->GetNumberOfCells())
  {
    mesh->SetLines(lineCells);
  }
  if (verts->GetNumberOfCells())
  {
    mesh->SetVerts(verts);
  }
  return mesh;
}

// "PREFIXPVG output. SPACE=LPS\n" for a mesh in a patient frame (field data "SPACE", as 3D
// Slicer writes it: Documentation/formats.md); "" for data coordinates.
std::string SpaceComment(vtkPolyData* mesh, const char* prefix)
{
  const std::optional<MeshSpace> space = MeshSpaceOf(mesh);
  return space
    ? std::string(prefix) + "PVG output. " + MeshSpaceTag + "=" + MeshSpaceName(*space) + "\n"
    : "";
}

// VTK's OBJ writer takes no comment: put the space's comment line first.
void PrependLine(const std::string& path, const std::string& temporary, const std::string& line)
{
  if (line.empty())
  {
    return;
  }
  std::ifstream in(temporary, std::ios::binary);
  std::ostringstream body;
  body << in.rdbuf();
  in.close();
  std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
  out << line << body.str();
  out.close();
  if (!out)
  {
    throw Error(path + ": cannot write (disk full?)");
  }
}

void WriteOff(const std::string& path, const std::string& temporary, vtkPolyData* mesh)
{
  std::ofstream out(temporary, std::ios::binary);
  if (!out)
  {
    throw Error(path + ": cannot write");
  }
  vtkPoints* points = mesh->GetPoints();
  vtkCellArray* polys = mesh->GetPolys();
  out << "OFF\n# written by PVG\n"
      << SpaceComment(mesh, "# ") << points->GetNumberOfPoints() << ' ' << polys->GetNumberOfCells()
      << " 0\n";
  // Enough digits to read back the same float or double.
  out.precision(points->GetDataType() == VTK_FLOAT ? 9 : 17);
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    out << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  }
  auto cells = vtk::TakeSmartPointer(polys->NewIterator());
  for (cells->GoToFirstCell(); !cells->IsDoneWithTraversal(); cells->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    cells->GetCurrentCell(n, ids);
    out << n;
    for (vtkIdType k = 0; k < n; ++k)
    {
      out << ' ' << ids[k];
    }
    out << '\n';
  }
  out.close();
  if (!out)
  {
    throw Error(path + ": cannot write (disk full?)");
  }
}

// --- VTK readers and writers ---------------------------------------------------------------

vtkSmartPointer<vtkPolyData> Adopt(const std::string& path, vtkPolyData* output,
                                   const ErrorCatcher& errors, MeshFormat format)
{
  if (errors.HasError())
  {
    throw InputError(path + ": " + errors.Message());
  }
  if (!output || output->GetNumberOfPoints() == 0)
  {
    throw InputError(path + ": no points in this " + std::string(FormatTitle(format)) + " file");
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->ShallowCopy(output);
  return mesh;
}

template<typename Reader>
vtkSmartPointer<vtkPolyData> ReadWith(const std::string& path, MeshFormat format)
{
  vtkNew<Reader> reader;
  ErrorCatcher errors(reader.GetPointer());
  reader->SetFileName(path.c_str());
  reader->Update();
  return Adopt(path, reader->GetOutput(), errors, format);
}

vtkSmartPointer<vtkPolyData> ReadVtp(const std::string& path)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  ErrorCatcher errors(reader.GetPointer());
  if (!reader->CanReadFile(path.c_str()))
  {
    throw InputError(path + ": not a VTK XML polydata file (.vtp)");
  }
  xmlio::CheckDataArrayHeaders(path);
  reader->SetFileName(path.c_str());
  reader->Update();
  return Adopt(path, reader->GetOutput(), errors, MeshFormat::Vtp);
}

vtkSmartPointer<vtkPolyData> ReadPly(const std::string& path)
{
  if (!vtkPLYReader::CanReadFile(path.c_str()))
  {
    throw InputError(path + ": not a PLY file");
  }
  // Before VTK's reader allocates what the header declares: the counts must fit the file.
  std::pair<std::int64_t, std::int64_t> counts;
  meshio::CheckPlyHeader(path, counts.first, counts.second);
  QuietStderr quiet;
  auto mesh = ReadWith<vtkPLYReader>(path, MeshFormat::Ply);
  // VTK's PLY reader keeps what it read of a truncated file, saying so only on stderr.
  const vtkIdType faces = mesh->GetNumberOfCells();
  if ((counts.first >= 0 && mesh->GetNumberOfPoints() < counts.first) ||
      (counts.second >= 0 && faces < counts.second) ||
      quiet.Text().find("unexpected end of file") != std::string::npos)
  {
    throw InputError(path + ": truncated PLY file (expected " + std::to_string(counts.first) +
                     " vertices and " + std::to_string(std::max<std::int64_t>(0, counts.second)) +
                     " faces, read " + std::to_string(mesh->GetNumberOfPoints()) + " and " +
                     std::to_string(faces) + ")");
  }
  return mesh;
}

bool OnlyTriangles(vtkPolyData* mesh)
{
  if (mesh->GetNumberOfStrips() > 0)
  {
    return false;
  }
  auto cells = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (cells->GoToFirstCell(); !cells->IsDoneWithTraversal(); cells->GoToNextCell())
  {
    if (cells->GetCurrentCell()->GetNumberOfIds() != 3)
    {
      return false;
    }
  }
  return true;
}

// STL holds triangles only; OFF and the others hold polygons but not strips.
vtkSmartPointer<vtkPolyData> Triangulated(vtkPolyData* mesh, bool polygonsToo)
{
  if (polygonsToo ? OnlyTriangles(mesh) : mesh->GetNumberOfStrips() == 0)
  {
    return mesh;
  }
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputData(mesh);
  triangles->Update();
  return triangles->GetOutput();
}

template<typename Writer>
void WriteWith(const std::string& path, Writer* writer, const std::string& temporary,
               vtkPolyData* mesh)
{
  ErrorCatcher errors(static_cast<vtkObject*>(writer));
  writer->SetInputData(mesh);
  writer->SetFileName(temporary.c_str());
  if (!writer->Write() || errors.HasError())
  {
    throw Error(path + ": cannot write" + (errors.HasError() ? " (" + errors.Message() + ")" : ""));
  }
}

void WriteWithVTK(const std::string& path, const std::string& temporary, MeshFormat format,
                  vtkPolyData* mesh)
{
  switch (format)
  {
    case MeshFormat::Vtp:
    {
      vtkNew<vtkXMLPolyDataWriter> writer;
      writer->SetDataModeToAppended();
      writer->EncodeAppendedDataOff();
      WriteWith(path, writer.GetPointer(), temporary, mesh);
      break;
    }
    case MeshFormat::Stl:
    {
      vtkNew<vtkSTLWriter> writer;
      writer->SetFileTypeToBinary();
      const std::string header = SpaceComment(mesh, "");
      if (!header.empty())
      {
        writer->SetHeader(header.substr(0, header.size() - 1).c_str()); // the 80-byte header
      }
      WriteWith(path, writer.GetPointer(), temporary, Triangulated(mesh, true));
      break;
    }
    case MeshFormat::Obj:
    {
      vtkNew<vtkOBJWriter> writer;
      WriteWith(path, writer.GetPointer(), temporary, Triangulated(mesh, false));
      PrependLine(path, temporary, SpaceComment(mesh, "# "));
      break;
    }
    case MeshFormat::Ply:
    {
      vtkNew<vtkPLYWriter> writer;
      writer->SetFileTypeToBinary();
      if (const std::optional<MeshSpace> space = MeshSpaceOf(mesh))
      {
        writer->AddComment(std::string(MeshSpaceTag) + "=" + MeshSpaceName(*space));
      }
      WriteWith(path, writer.GetPointer(), temporary, Triangulated(mesh, false));
      break;
    }
    default:
      WriteOff(path, temporary, Triangulated(mesh, false));
      break;
  }
}
}

// --- public --------------------------------------------------------------------------------

vtkSmartPointer<vtkPolyData> ReadMesh(const std::string& path)
{
  std::error_code ec;
  if (path.empty())
  {
    throw InputError("no mesh file given");
  }
  if (!fs::exists(path, ec))
  {
    throw InputError(path + ": no such file");
  }
  if (fs::is_directory(path, ec))
  {
    throw InputError(path + ": is a folder, not a mesh file");
  }
  const MeshFormat format = FormatOf(path);
  if (format == MeshFormat::Unknown)
  {
    throw InputError(path + ": unknown mesh format (expected " + ExtensionList() + ")");
  }
  if (fs::file_size(path, ec) == 0)
  {
    throw InputError(path + ": empty file");
  }
  vtkSmartPointer<vtkPolyData> mesh;
  {
    QuietStderr quiet;
    switch (format)
    {
      case MeshFormat::Vtp:
        mesh = ReadVtp(path);
        break;
      case MeshFormat::Stl:
        mesh = meshio::CheckStlFile(path) == meshio::StlReading::AsciiByPvg
          ? meshio::ReadAsciiStl(path)
          : ReadWith<vtkSTLReader>(path, format);
        break;
      case MeshFormat::Obj:
        meshio::CheckObjIndices(path);
        mesh = ReadWith<vtkOBJReader>(path, format);
        break;
      case MeshFormat::Ply:
        mesh = ReadPly(path);
        break;
      default:
        mesh = ReadOff(path);
        break;
    }
  }
  // Whatever the format: no vertex at NaN and no cell naming a vertex that is not there.
  meshio::CheckMesh(path, mesh);
  return mesh;
}

void WriteMesh(const std::string& path, vtkPolyData* mesh)
{
  if (!mesh || mesh->GetNumberOfPoints() == 0)
  {
    throw Error(path + ": nothing to write (empty mesh)");
  }
  std::error_code ec;
  if (fs::is_directory(path, ec))
  {
    throw Error(path + ": is a folder");
  }
  const MeshFormat format = FormatOf(path);
  if (format == MeshFormat::Unknown)
  {
    throw Error(path + ": cannot write this format (use " + ExtensionList() + ")");
  }
  AtomicFile file(path);
  {
    QuietStderr quiet;
    WriteWithVTK(path, file.TemporaryPath(), format, mesh);
  }
  // Read back: VTK's XML, PLY and OBJ writers commit a truncated file on a full disk.
  vtkSmartPointer<vtkPolyData> back;
  try
  {
    back = ReadMesh(file.TemporaryPath());
  }
  catch (const Error&)
  {
    throw Error(path + ": cannot write (the file written does not read back: disk full?)");
  }
  if (back->GetNumberOfPoints() != mesh->GetNumberOfPoints() && format != MeshFormat::Stl)
  {
    throw Error(path + ": cannot write (the file written holds " +
                std::to_string(back->GetNumberOfPoints()) + " of " +
                std::to_string(mesh->GetNumberOfPoints()) + " vertices)");
  }
  file.Commit();
}

bool IsMeshPath(const std::string& path)
{
  return FormatOf(path) != MeshFormat::Unknown;
}

std::vector<std::string> WritableMeshExtensions()
{
  return { ".vtp", ".stl", ".obj", ".ply", ".off" };
}

std::string MeshExtensionList(const std::string& separator)
{
  std::string list;
  for (const std::string& ext : WritableMeshExtensions())
  {
    list += (list.empty() ? "" : separator) + ext;
  }
  return list;
}
}
