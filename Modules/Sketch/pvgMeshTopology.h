// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgMeshTopology.h
 * @brief Connected components, Euler characteristic and closedness of a triangle mesh.
 *
 * The sketch modeler's acceptance is topological (dissertation, chapter 3: a torus from two
 * nested contours, a hollow sphere from a loop extrusion); this measures it on the surface.
 */
#ifndef pvgMeshTopology_h
#define pvgMeshTopology_h

#include "PVGSketchModule.h"

#include <array>
#include <cstddef>
#include <vector>

class vtkPolyData;

namespace pvg
{
struct MeshTopology
{
  std::size_t Vertices = 0; ///< points used by triangles
  std::size_t Edges = 0;
  std::size_t Triangles = 0;
  long long Euler = 0;        ///< V - E + F
  std::size_t Components = 0; ///< connected through shared points
  bool Closed = false;        ///< every edge has exactly two triangles
  std::size_t BoundaryEdges = 0;
  std::size_t NonManifoldEdges = 0;
  /// Euler characteristic of each component, largest component first.
  std::vector<long long> ComponentEuler;
};

/// Measures the triangles of a mesh (other cells are ignored).
PVGSKETCH_EXPORT MeshTopology MeasureTopology(vtkPolyData* mesh);
}

#endif
