// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgMeshFolds.h
 * @brief Folded flaps of a triangle mesh: edges whose two triangles' normals oppose each other
 * beyond a threshold, so that one triangle folds back over the other (a dihedral angle near
 * 0 between the faces). Owada's saddle meshing (dissertation section 5.4.1) must produce none;
 * the test of pvgStackMesher counts them on the saddle stacks of Data/Contours.
 */
#ifndef pvgMeshFolds_h
#define pvgMeshFolds_h

#include "PVGTopologyModule.h"
#include "pvgContourTiling.h"

#include <array>
#include <cstddef>
#include <functional>
#include <vector>

namespace pvg
{
/// Folds with the angle between the two normals above this (degrees): 180 is a flap folded
/// flat onto its neighbour, 90 a right-angled crease (which smooth surfaces of a contour
/// stack do not have either, but the initial mesh's cones and walls do).
constexpr double DefaultFoldAngle = 150.0;

struct MeshFolds
{
  std::size_t Edges = 0;       ///< edges with two triangles
  std::size_t Folded = 0;      ///< of them, with normals more than the angle apart
  double LargestAngle = 0.0;   ///< degrees between normals, largest over the edges
  std::size_t Degenerate = 0;  ///< triangles of (near) zero area, not counted in folds
  std::vector<std::array<int, 2>> FoldedEdges; ///< the first 64 folded edges (vertex indices)
};

/// Folds of a mesh (edges used by exactly two non-degenerate triangles); `skip` (when given)
/// leaves out the edges (vertex indices) it returns true for.
PVGTOPOLOGY_EXPORT MeshFolds CountFolds(const TriangleMesh& mesh,
                                        double angleDegrees = DefaultFoldAngle,
                                        const std::function<bool(int, int)>& skip = nullptr);
}

#endif
