// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgMeshIOChecks.h"

#include "pvgError.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

namespace pvg
{
namespace meshio
{
namespace
{
// Bytes of a PLY scalar type (the PLY 1.0 names and their sized aliases); 0 if unknown.
int PlyTypeSize(const std::string& type)
{
  static const std::map<std::string, int> sizes = {
    { "char", 1 },  { "uchar", 1 },   { "int8", 1 },   { "uint8", 1 },
    { "short", 2 }, { "ushort", 2 },  { "int16", 2 },  { "uint16", 2 },
    { "int", 4 },   { "uint", 4 },    { "int32", 4 },  { "uint32", 4 },
    { "float", 4 }, { "float32", 4 }, { "double", 8 }, { "float64", 8 }
  };
  const auto it = sizes.find(type);
  return it == sizes.end() ? 0 : it->second;
}

std::string At(const std::string& path, long long line)
{
  return path + ":" + std::to_string(line) + ": ";
}
}

namespace
{
/// True when all of `word` is one finite number, its value in `value`. VTK splits an ASCII PLY
/// line into words at white space and reads each with atof: "0.43.06e-17" is one word (and a
/// value missing from the line) to it, where a stream reads two numbers (fuzz-mesh-ply: VTK then
/// read a word past the line's last, a SEGV in strtod).
bool WholeNumber(const std::string& word, double& value)
{
  char* end = nullptr;
  const double parsed = std::strtod(word.c_str(), &end);
  if (word.empty() || *end != '\0' || !std::isfinite(parsed))
  {
    return false;
  }
  value = parsed;
  return true;
}

/// True when `word` is a whole decimal integer (an optional sign, then digits), as atoi reads
/// all of it; its value in `value`.
bool WholeInteger(const std::string& word, double& value)
{
  char* end = nullptr;
  errno = 0;
  const long long parsed = std::strtoll(word.c_str(), &end, 10);
  if (word.empty() || *end != '\0' || errno == ERANGE)
  {
    return false;
  }
  value = static_cast<double>(parsed);
  return true;
}
}

void CheckPlyHeader(const std::string& path, std::int64_t& vertices, std::int64_t& faces)
{
  vertices = faces = -1;
  std::ifstream in(path, std::ios::binary);
  std::string line;
  if (!std::getline(in, line) || line.substr(0, 3) != "ply")
  {
    throw InputError(path + ": not a PLY file");
  }
  std::uint64_t headerBytes = line.size() + 1;
  bool ascii = false, ended = false, haveFormat = false;
  std::string format;
  struct Property
  {
    bool List = false;
    int Size = 0;      ///< bytes of the value, or of each list item
    int CountSize = 0; ///< bytes of a list's count
    bool CountSigned = false;
    bool ItemSigned = false;
    bool Indices = false; ///< a face's vertex_indices: each must name a vertex
  };
  struct Element
  {
    std::string Name;
    std::int64_t Count = 0;
    std::uint64_t MinimumBytes = 0;
    std::vector<Property> Properties;
    int Coordinates = 0; ///< bits 1, 2, 4 for properties x, y, z
  };
  std::vector<Element> elements;
  for (long long number = 2; number < 10000 && std::getline(in, line); ++number)
  {
    headerBytes += line.size() + 1;
    if (!line.empty() && line.back() == '\r')
    {
      line.pop_back();
    }
    // A PLY header is text. VTK's PLY code reads it with C strings, so a NUL or other control
    // byte inside a line makes it see another header than this check does (fuzz-mesh-ply:
    // "element fac\0..." made vtkPLY::ply_close free memory it never allocated).
    if (std::any_of(line.begin(), line.end(), [](char c) {
          const auto u = static_cast<unsigned char>(c);
          return (u < 0x20 && c != '\t') || u == 0x7f;
        }))
    {
      throw InputError(path + ": bad PLY header (line " + std::to_string(number) +
                       " holds a byte that is not text)");
    }
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    // VTK's header parser takes the first word of every line without checking that there is
    // one: a blank line made vtkPLY::find_element read through a bad pointer (fuzz-mesh-ply).
    if (keyword.empty())
    {
      throw InputError(path + ": bad PLY header (line " + std::to_string(number) +
                       " is blank)");
    }
    if (keyword == "end_header")
    {
      ended = true;
      break;
    }
    if (keyword == "format")
    {
      words >> format;
      if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
      {
        throw InputError(At(path, number) + "unknown PLY format '" + format + "'");
      }
      ascii = format == "ascii";
      haveFormat = true;
    }
    else if (keyword == "element")
    {
      Element element;
      std::string count;
      words >> element.Name >> count;
      char* end = nullptr;
      errno = 0;
      const long long value = std::strtoll(count.c_str(), &end, 10);
      if (count.empty() || *end != '\0' || errno == ERANGE || value < 0 || value > MaximumElements)
      {
        throw InputError(At(path, number) + "bad PLY element count '" + count + "' (at most " +
                         std::to_string(MaximumElements) + ")");
      }
      element.Count = value;
      elements.push_back(element);
      if (element.Name == "vertex")
      {
        vertices = value;
      }
      else if (element.Name == "face")
      {
        faces = value;
      }
    }
    else if (keyword == "property")
    {
      if (elements.empty())
      {
        throw InputError(At(path, number) + "PLY property before any element");
      }
      std::string type;
      words >> type;
      int bytes = 0;
      Property property;
      if (type == "list")
      {
        std::string countType, itemType;
        words >> countType >> itemType;
        bytes = PlyTypeSize(countType); // an empty list holds its count only
        if (bytes == 0 || PlyTypeSize(itemType) == 0 ||
            countType.find("float") != std::string::npos || countType == "double")
        {
          throw InputError(At(path, number) + "unknown PLY list types '" + countType + " " +
                           itemType + "'");
        }
        std::string name;
        words >> name;
        property.List = true;
        property.CountSize = bytes;
        property.CountSigned = countType[0] != 'u';
        property.Size = PlyTypeSize(itemType);
        property.ItemSigned = itemType[0] != 'u';
        // VTK's reader builds cells from these at once, so a bad index crashes it there.
        property.Indices =
          elements.back().Name == "face" && (name == "vertex_indices" || name == "vertex_index");
        if (property.Indices &&
            (itemType.find("float") != std::string::npos || itemType == "double"))
        {
          throw InputError(At(path, number) + "PLY face indices must be integers, not " + itemType);
        }
      }
      else if ((bytes = PlyTypeSize(type)) == 0)
      {
        throw InputError(At(path, number) + "unknown PLY property type '" + type + "'");
      }
      else
      {
        property.Size = bytes;
        std::string name;
        words >> name;
        elements.back().Coordinates |= name == "x" ? 1 : name == "y" ? 2 : name == "z" ? 4 : 0;
      }
      elements.back().Properties.push_back(property);
      // In ASCII every value takes at least a digit and a separator.
      elements.back().MinimumBytes += ascii ? 2 : static_cast<std::uint64_t>(bytes);
    }
    else if (!keyword.empty() && keyword != "comment" && keyword != "obj_info")
    {
      // The header has these keywords only. VTK's code skips other lines, so a garbled
      // "property" line left an element without properties (below).
      throw InputError(At(path, number) + "unknown PLY header line '" + keyword.substr(0, 32) +
                       "'");
    }
  }
  // An element without properties made vtkPLY::ply_close free memory it never allocated
  // (fuzz-mesh-ply: "element fac\\ 36" followed by no property line).
  for (const Element& element : elements)
  {
    if (element.Properties.empty())
    {
      throw InputError(path + ": bad PLY header (element '" + element.Name.substr(0, 32) +
                       "' has no properties)");
    }
  }
  // VTK's reader needs a vertex element (without one it dereferences null), x, y, z on
  // vertices and vertex_indices on faces (without them it frees memory it never allocated).
  if (vertices < 1)
  {
    throw InputError(path + ": bad PLY header (no 'element vertex' with at least one vertex)");
  }
  for (const Element& element : elements)
  {
    const bool hasIndices = std::any_of(element.Properties.begin(), element.Properties.end(),
                                        [](const Property& p) { return p.Indices; });
    if (element.Name == "face" && element.Count > 0 && !hasIndices)
    {
      throw InputError(path + ": bad PLY header (element 'face' has no vertex_indices list)");
    }
    if (element.Name == "vertex" && element.Count > 0 && element.Coordinates != 7)
    {
      throw InputError(path + ": bad PLY header (element 'vertex' lacks an x, y or z property)");
    }
  }
  if (!haveFormat || !ended)
  {
    throw InputError(path + ": bad PLY header (" +
                     std::string(haveFormat ? "no end_header" : "no format line") + ")");
  }
  std::error_code ec;
  const std::uint64_t size = std::filesystem::file_size(path, ec);
  const std::uint64_t available = !ec && size > headerBytes ? size - headerBytes : 0;
  double needed = 0.0;
  for (const Element& element : elements)
  {
    needed += static_cast<double>(element.Count) * static_cast<double>(element.MinimumBytes);
  }
  // ASCII: the last value of the file needs no separator.
  if (needed > static_cast<double>(available) + (ascii ? 1.0 : 0.0))
  {
    throw InputError(
      path + ": truncated PLY file (its header declares " + std::to_string(vertices) +
      " vertices and " + std::to_string(std::max<std::int64_t>(faces, 0)) +
      " faces, which need at least " + std::to_string(static_cast<std::uint64_t>(needed)) +
      " bytes; " + std::to_string(available) + " follow the header)");
  }
  // Walk every element as VTK's reader will, which checks none of its reads: a list count
  // that runs past the file, or an ASCII line short of its values, ends here instead.
  in.clear();
  in.seekg(static_cast<std::streamoff>(headerBytes));
  const bool bigEndian = !ascii && format == "binary_big_endian";
  std::vector<char> value(8);
  std::string text;
  for (const Element& element : elements)
  {
    for (std::int64_t n = 0; n < element.Count; ++n)
    {
      if (ascii)
      {
        if (!std::getline(in, text))
        {
          throw InputError(path + ": truncated PLY file (element '" + element.Name + "' " +
                           std::to_string(n) + " of " + std::to_string(element.Count) +
                           " is missing)");
        }
        // VTK reads each line as a C string: a NUL byte ends it there (fuzz-mesh-ply: a face
        // line "\0 7 1 10" had no words to VTK, and its reader freed memory twice).
        if (text.find('\0') != std::string::npos)
        {
          throw InputError(path + ": bad PLY data (element '" + element.Name + "' " +
                           std::to_string(n) + " holds a NUL byte)");
        }
        std::istringstream words(text);
        for (const Property& property : element.Properties)
        {
          // VTK reads a list's count and integer items with atoi: "52629258393e-17" is a huge
          // vertex index to it, not 5e-7 (fuzz-mesh-ply: a SEGV in vtkCell::Initialize). So
          // those must be whole integers here; other values are read as numbers.
          double x = 0;
          std::string word;
          if (property.List && !(words >> word && WholeInteger(word, x)))
          {
            throw InputError(path + ": bad PLY data (element '" + element.Name + "' " +
                             std::to_string(n) + " has a list count that is not an integer)");
          }
          if (!property.List && !(words >> word && WholeNumber(word, x)))
          {
            throw InputError(path + ": bad PLY data (element '" + element.Name + "' " +
                             std::to_string(n) +
                             " has too few values or one that is not a number)");
          }
          for (long long k = 0; property.List && k < static_cast<long long>(x); ++k)
          {
            double item = 0;
            if (x < 0 || x > 1e6 || !(words >> word))
            {
              throw InputError(path + ": bad PLY data (element '" + element.Name + "' " +
                               std::to_string(n) + " has a list shorter than its count)");
            }
            if (property.Indices ? !WholeInteger(word, item) : !WholeNumber(word, item))
            {
              throw InputError(path + ": bad PLY data (element '" + element.Name + "' " +
                               std::to_string(n) + " has a list item that is not " +
                               (property.Indices ? "a whole number" : "a number") + ": '" +
                               word.substr(0, 40) + "')");
            }
            if (property.Indices && !(item >= 0 && item < static_cast<double>(vertices)))
            {
              throw InputError(path + ": face " + std::to_string(n) + " refers to vertex " +
                               std::to_string(item) + ", but the file has " +
                               std::to_string(vertices) + " vertices");
            }
          }
        }
        continue;
      }
      for (const Property& property : element.Properties)
      {
        if (!property.List)
        {
          in.seekg(property.Size, std::ios::cur);
          continue;
        }
        if (!in.read(value.data(), property.CountSize))
        {
          break;
        }
        if (bigEndian)
        {
          std::reverse(value.begin(), value.begin() + property.CountSize);
        }
        long long count = 0;
        switch (property.CountSize)
        {
          case 1:
            count = property.CountSigned ? static_cast<signed char>(value[0])
                                         : static_cast<unsigned char>(value[0]);
            break;
          case 2:
          {
            std::uint16_t u;
            std::memcpy(&u, value.data(), 2);
            count = property.CountSigned ? static_cast<std::int16_t>(u) : u;
            break;
          }
          default:
          {
            std::uint32_t u;
            std::memcpy(&u, value.data(), 4);
            count = property.CountSigned ? static_cast<std::int32_t>(u) : u;
            break;
          }
        }
        if (count < 0)
        {
          throw InputError(path + ": bad PLY data (element '" + element.Name + "' " +
                           std::to_string(n) + " has a list of " + std::to_string(count) +
                           " items)");
        }
        if (!property.Indices)
        {
          in.seekg(static_cast<std::streamoff>(count) * property.Size, std::ios::cur);
          continue;
        }
        for (long long k = 0; k < count; ++k)
        {
          if (!in.read(value.data(), property.Size))
          {
            break;
          }
          if (bigEndian)
          {
            std::reverse(value.begin(), value.begin() + property.Size);
          }
          long long index = 0;
          if (property.Size == 1)
          {
            index = property.ItemSigned ? static_cast<signed char>(value[0])
                                        : static_cast<unsigned char>(value[0]);
          }
          else if (property.Size == 2)
          {
            std::uint16_t u;
            std::memcpy(&u, value.data(), 2);
            index = property.ItemSigned ? static_cast<std::int16_t>(u) : u;
          }
          else
          {
            std::uint32_t u;
            std::memcpy(&u, value.data(), 4);
            index = property.ItemSigned ? static_cast<std::int32_t>(u) : u;
          }
          if (index < 0 || index >= vertices)
          {
            throw InputError(path + ": face " + std::to_string(n) + " refers to vertex " +
                             std::to_string(index) + ", but the file has " +
                             std::to_string(std::max<std::int64_t>(vertices, 0)) + " vertices");
          }
        }
      }
      if (!in || static_cast<std::uint64_t>(in.tellg()) > size)
      {
        throw InputError(path + ": truncated PLY file (element '" + element.Name + "' " +
                         std::to_string(n) + " of " + std::to_string(element.Count) +
                         " runs past the end of the file)");
      }
    }
  }
}

void CheckObjIndices(const std::string& path)
{
  // Positive indices may name any element the file defines; negative ones count back from
  // the latest definition, so the first pass counts and the second checks.
  std::int64_t totals[3] = { 0, 0, 0 };
  {
    std::ifstream in(path, std::ios::binary);
    std::string line;
    while (std::getline(in, line))
    {
      // The keyword is the whole first word, as VTK's reader takes it: "vt\xe0" is no "vt"
      // (a face naming a texture coordinate that does not exist crashed vtkOBJReader).
      std::istringstream words(line);
      std::string keyword;
      words >> keyword;
      totals[0] += keyword == "v" ? 1 : 0;
      totals[1] += keyword == "vt" ? 1 : 0;
      totals[2] += keyword == "vn" ? 1 : 0;
    }
  }
  std::ifstream in(path, std::ios::binary);
  std::string line;
  std::int64_t counts[3] = { 0, 0, 0 }; // v, vt, vn so far
  // VTK 9.1's reader keeps one point per vertex while every texture coordinate and normal
  // index equals its corner's vertex index; otherwise ("needs a fix" there) it makes a point
  // per face corner and keeps only faces: it drops every line and point element, and, where the
  // file defines any normal, every face whose corners name none, with a warning only (a file
  // mixing `f 1 2 3` and `f 1//2 2//3 3//1` lost faces silently). Such a file is refused at the
  // first element VTK would drop.
  bool indicesDiffer = false;
  long long firstDropped = 0;
  std::string droppedWhat;
  for (long long number = 1; std::getline(in, line); ++number)
  {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "v")
    {
      ++counts[0];
    }
    else if (keyword == "vt")
    {
      ++counts[1];
    }
    else if (keyword == "vn")
    {
      ++counts[2];
    }
    else if (keyword == "f" || keyword == "l" || keyword == "p")
    {
      std::string token;
      int corners = 0;
      int firstForm = -1; // which of vt and vn the face's first corner names (bits 1 and 2)
      while (words >> token)
      {
        int form = 0;
        std::int64_t indices[3] = { -1, -1, -1 };
        // v, v/vt, v//vn or v/vt/vn: each present index must name a defined element; OBJ
        // indices are 1-based, negative ones count back from the latest definition.
        std::size_t start = 0;
        for (int part = 0; part < 3 && start <= token.size(); ++part)
        {
          const std::size_t slash = token.find('/', start);
          const std::string piece =
            token.substr(start, slash == std::string::npos ? std::string::npos : slash - start);
          if (!piece.empty())
          {
            char* end = nullptr;
            errno = 0;
            const long long index = std::strtoll(piece.c_str(), &end, 10);
            const std::int64_t defined = index < 0 ? counts[part] : totals[part];
            if (*end != '\0' || errno == ERANGE || index == 0 || index > defined ||
                index < -defined)
            {
              static const char* kinds[] = { "vertex", "texture coordinate", "normal" };
              throw InputError(At(path, number) + "'" + keyword + "' refers to " + kinds[part] +
                               " " + piece + ", but the file defines " + std::to_string(defined) +
                               (index < 0 ? " before it" : ""));
            }
          }
          else if (part == 0)
          {
            throw InputError(At(path, number) + "'" + keyword +
                             "' has a corner without a vertex index");
          }
          form |= piece.empty() ? 0 : (1 << part);
          if (!piece.empty())
          {
            const long long index = std::strtoll(piece.c_str(), nullptr, 10);
            indices[part] = index < 0 ? counts[part] + index : index - 1; // 0-based, as VTK
          }
          if (slash == std::string::npos)
          {
            break;
          }
          start = slash + 1;
        }
        // Found by fuzz-mesh-obj: VTK 9.1's reader indexes out of bounds when one face's corners
        // differ in naming texture coordinates or normals ("1/1 2/ 3/1"); OBJ asks them alike.
        if (keyword == "f" && firstForm >= 0 && (form & 6) != (firstForm & 6))
        {
          throw InputError(At(path, number) +
                           "'f' mixes corners with and without texture coordinates or normals ('" +
                           token + "')");
        }
        // Found by fuzz-mesh-obj (session 5): a corner ending in '/' ("f 1/ 2 3", "1//", "1/1/")
        // made vtkOBJReader 9.1 dereference null (a file without texture coordinates) or fail;
        // OBJ's corner forms are v, v/vt, v//vn and v/vt/vn.
        if (token.back() == '/')
        {
          throw InputError(At(path, number) + "'" + keyword + "' has a corner ('" + token +
                           "') ending in '/' (corners are v, v/vt, v//vn or v/vt/vn)");
        }
        firstForm = firstForm < 0 ? form : firstForm;
        ++corners;
        for (int part = 1; part < 3 && keyword == "f"; ++part)
        {
          indicesDiffer = indicesDiffer || (indices[part] >= 0 && indices[part] != indices[0]);
        }
      }
      if (corners == 0)
      {
        throw InputError(At(path, number) + "'" + keyword + "' without indices");
      }
      const bool faceWithoutNormals = keyword == "f" && (firstForm & 4) == 0 && totals[2] > 0;
      if (firstDropped == 0 && (keyword != "f" || faceWithoutNormals))
      {
        firstDropped = number;
        droppedWhat = keyword == "f" ? "a face without normals in a file that defines normals"
                                     : "'" + keyword + "' (a " +
                                       (keyword == "l" ? "line" : "point") + " element)";
      }
    }
  }
  if (indicesDiffer && firstDropped > 0)
  {
    throw InputError(At(path, firstDropped) + droppedWhat +
                     ", which VTK's OBJ reader drops from a file whose texture coordinate or "
                     "normal indices differ from its vertex indices (give every face normals, or "
                     "none, and no lines or points)");
  }
}

void CheckMesh(const std::string& path, vtkPolyData* mesh)
{
  const vtkIdType n = mesh->GetNumberOfPoints();
  vtkPoints* points = mesh->GetPoints();
  for (vtkIdType i = 0; points && i < n; ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      throw InputError(path + ": vertex " + std::to_string(i) +
                       " has a coordinate that is not finite");
    }
  }
  for (vtkCellArray* cells :
       { mesh->GetVerts(), mesh->GetLines(), mesh->GetPolys(), mesh->GetStrips() })
  {
    if (!cells)
    {
      continue;
    }
    auto it = vtk::TakeSmartPointer(cells->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      vtkIdType size;
      const vtkIdType* ids;
      it->GetCurrentCell(size, ids);
      for (vtkIdType k = 0; k < size; ++k)
      {
        if (ids[k] < 0 || ids[k] >= n)
        {
          throw InputError(path + ": cell " + std::to_string(it->GetCurrentCellId()) +
                           " refers to vertex " + std::to_string(ids[k]) + ", but the file has " +
                           std::to_string(n) + " vertices");
        }
      }
    }
  }
}
}
}
