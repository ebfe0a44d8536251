// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgMeshIOChecks.h
 * @brief Internal to PVG::Core: checks of mesh files before and after VTK's readers (not
 * installed).
 *
 * VTK's PLY and OBJ readers trust their input: a header claiming more elements than the file
 * holds allocates them, a face naming a vertex that does not exist is kept and crashes
 * whoever draws it. These checks make each of those one pvg::InputError naming the file.
 */
#ifndef pvgMeshIOChecks_h
#define pvgMeshIOChecks_h

#include <vtkSmartPointer.h>

#include <cstdint>
#include <string>

class vtkPolyData;

namespace pvg
{
namespace meshio
{
/// Largest element count (vertices, faces) a mesh file may declare: VTK's PLY code counts in int.
constexpr std::int64_t MaximumElements = 2147483647;

/// A PLY header: known format and property types, and each element's count times its
/// smallest encoding within the bytes after the header. Returns the declared vertex and face
/// counts (-1 where absent).
void CheckPlyHeader(const std::string& path, std::int64_t& vertices, std::int64_t& faces);

/// An OBJ file: every face, line and point index names a vertex (and texture coordinate or
/// normal) that the file defines. Throws naming the line.
void CheckObjIndices(const std::string& path);

/// Who reads an STL file that CheckStlFile passed.
enum class StlReading
{
  ByVtk,     ///< vtkSTLReader: a binary STL, or an ASCII one VTK takes for text
  AsciiByPvg ///< ReadAsciiStl: a well-formed ASCII STL that vtkSTLReader would take for binary
};

/// An STL file as vtkSTLReader 9.1 will take it: a well-formed ASCII STL (pvgMeshIOStl.cxx has
/// the grammar), or a binary one whose triangle count (header bytes 80-83) fits the file (84 +
/// 50 bytes a triangle). Throws naming the file otherwise.
StlReading CheckStlFile(const std::string& path);

/// A well-formed ASCII STL read as vtkSTLReader reads ASCII (merged float points, triangles).
vtkSmartPointer<vtkPolyData> ReadAsciiStl(const std::string& path);

/// A mesh as read: finite point coordinates and every cell's point ids within the points.
void CheckMesh(const std::string& path, vtkPolyData* mesh);
}
}

#endif
