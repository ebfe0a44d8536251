// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgContourTiling.h
 * @brief Triangle strips between two closed loops of mesh vertices: the minimum-area path
 * through the toroidal graph (Fuchs, Kedem and Uselton, "Optimal surface reconstruction from
 * planar contours", CACM 1977), aligned strips between copies of a loop, and cones.
 *
 * Loops run with the material on their left seen from +z; a strip between a lower and an upper
 * loop then faces outwards. A tiling is a cyclic path of steps: advancing the lower loop makes
 * the triangle (L_i, L_i+1, U_j), advancing the upper loop makes (U_j+1, U_j, L_i).
 */
#ifndef pvgContourTiling_h
#define pvgContourTiling_h

#include "PVGTopologyModule.h"

#include <array>
#include <vector>

namespace pvg
{
struct PVGTOPOLOGY_EXPORT TriangleMesh
{
  std::vector<std::array<double, 3>> Points;
  std::vector<std::array<int, 3>> Triangles;
  int AddPoint(double x, double y, double z);
};

using VertexLoop = std::vector<int>;

/// Triangles along `steps` (true: advance the lower loop) from the pair (lower[0], upper[0]).
PVGTOPOLOGY_EXPORT void TileSteps(TriangleMesh& mesh, const VertexLoop& lower,
                                  const VertexLoop& upper, const std::vector<bool>& steps);
/// The minimum-area tiling (Fuchs-Kedem-Uselton); every start on the upper loop is tried when
/// lower x upper^2 <= maxWork, else the starts nearest lower[0].
PVGTOPOLOGY_EXPORT void TileMinimumArea(TriangleMesh& mesh, const VertexLoop& lower,
                                        const VertexLoop& upper, double maxWork = 4e6);
/// Quads between two loops of one size, vertex i to vertex i.
PVGTOPOLOGY_EXPORT void TileAligned(TriangleMesh& mesh, const VertexLoop& lower,
                                    const VertexLoop& upper);
/// Strip between a loop of n vertices and its copy of n + 1 with one vertex inserted after
/// position `after`; `copyIsUpper` tells which of the two is the copy.
PVGTOPOLOGY_EXPORT void TileInserted(TriangleMesh& mesh, const VertexLoop& lower,
                                     const VertexLoop& upper, int after, bool copyIsUpper);
/// A fan from the loop to an apex above it (the loop is the lower one) or below it.
PVGTOPOLOGY_EXPORT void TileCone(TriangleMesh& mesh, const VertexLoop& loop, int apex,
                                 bool apexAbove);
/// Closes a planar loop towards `apex` (x, y, z): a cone when the loop is star-shaped from the
/// apex's projection (every fan triangle has the loop's orientation), else a height field over
/// an ear-clipping triangulation of the loop (each triangle split at its centroid, lifted
/// towards the apex height with the distance from the outline), which is embedded however
/// non-convex the contour is (a cone on a non-star-shaped contour folds through itself).
/// Returns whether it made a cone.
PVGTOPOLOGY_EXPORT bool TileCap(TriangleMesh& mesh, const VertexLoop& loop,
                                const std::array<double, 3>& apex, bool apexAbove);
}

#endif
