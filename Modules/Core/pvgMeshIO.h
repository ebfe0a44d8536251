/**
 * @file pvgMeshIO.h
 * @brief Read and write surface meshes: VTP, STL, OBJ, PLY, OFF (chosen by extension).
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

/// Extensions WriteMesh accepts.
PVGCORE_EXPORT std::vector<std::string> WritableMeshExtensions();
}

#endif
