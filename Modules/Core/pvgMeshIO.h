// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgMeshIO.h
 * @brief Read and write surface meshes: VTP, STL, OBJ, PLY, OFF (chosen by extension).
 *
 * WriteMesh writes the points as they are. A mesh in a patient frame (field data "SPACE", set by
 * pvg::MeshToSpace, pvgPatientSpace.h) gets its space in the header where the format has room,
 * as 3D Slicer writes it: "SPACE=LPS" in the STL header, a comment in OBJ, PLY and OFF, the
 * field data itself in VTP.
 */
#ifndef pvgMeshIO_h
#define pvgMeshIO_h

#include "PVGCoreModule.h"

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkPolyData;

namespace pvg
{
/// Reads a mesh. Throws pvg::InputError naming the file and the problem.
PVGCORE_EXPORT vtkSmartPointer<vtkPolyData> ReadMesh(const std::string& path);

/// Writes a mesh atomically (temporary name, then rename). Throws pvg::Error naming the file.
PVGCORE_EXPORT void WriteMesh(const std::string& path, vtkPolyData* mesh);

/// Whether a path has a mesh extension PVG reads.
PVGCORE_EXPORT bool IsMeshPath(const std::string& path);

/// Extensions WriteMesh accepts (and ReadMesh reads): the one list of PVG's mesh formats.
PVGCORE_EXPORT std::vector<std::string> WritableMeshExtensions();

/// WritableMeshExtensions() joined for messages and usage texts: ".vtp, .stl, .obj, .ply, .off".
PVGCORE_EXPORT std::string MeshExtensionList(const std::string& separator = ", ");
}

#endif
