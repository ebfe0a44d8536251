// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgMeshSubdivision.h
 * @brief Subdivision of closed triangle meshes without a limit on vertex valence, for the
 * smoothing of Owada's initial mesh (dissertation section 5.4.2, which uses Loop's scheme and
 * names interpolating schemes for surfaces that must pass through the contours).
 *
 * VTK's vtkLoopSubdivisionFilter and vtkButterflySubdivisionFilter keep a vertex's stencil in
 * fixed arrays and overrun them at a vertex of valence 256 or more, which the apex of a cone
 * cap on a contour of ~260 points is (stack smashing). These implementations have no limit.
 *
 * Loop (C. Loop, MS thesis, University of Utah, 1987), with crease edges after Hoppe et al.,
 * "Piecewise smooth surface reconstruction", SIGGRAPH 1994: an edge (a, b) with opposite
 * vertices c, d gets 3/8 (a + b) + 1/8 (c + d); a vertex of valence n moves to
 * (1 - n beta) v + beta sum(neighbours), beta = (5/8 - (3/8 + cos(2 pi / n) / 4)^2) / n.
 * A crease edge (the traced contours) gets its midpoint; a vertex on exactly two crease edges
 * moves to 3/4 v + 1/8 (its two crease neighbours), so the contours stay in their slice planes
 * and the surface passes through their cubic B-spline; other crease vertices stay.
 *
 * Modified butterfly (Zorin, Schroeder and Sweldens, SIGGRAPH 1996), interpolating: old
 * vertices stay; an edge between two vertices of valence 6 gets 1/2 (a + b) + 1/8 (c + d)
 * - 1/16 (e1 + e2 + e3 + e4); at an extraordinary end of valence K the edge point is
 * 3/4 v + sum_j s_j r_j over its ring from the other end (K = 3: 5/12, -1/12, -1/12; K = 4:
 * 3/8, 0, -1/8, 0; K >= 5: s_j = (1/4 + cos(2 pi j / K) + cos(4 pi j / K) / 2) / K), averaged
 * when both ends are extraordinary. A kept edge (the traced contours) gets its midpoint, so
 * the traced polylines stay on the surface.
 *
 * Both split every triangle into four, keeping orientation; kept/crease edges are passed on to
 * their halves.
 */
#ifndef pvgMeshSubdivision_h
#define pvgMeshSubdivision_h

#include "PVGTopologyModule.h"
#include "pvgContourTiling.h"

#include <array>
#include <vector>

namespace pvg
{
using MeshEdges = std::vector<std::array<int, 2>>;

/// Refined mesh after `levels` Loop subdivisions (levels <= 0: a copy); `creases` are kept as
/// creases (their vertex ids refer to `mesh`).
PVGTOPOLOGY_EXPORT TriangleMesh LoopSubdivide(const TriangleMesh& mesh, int levels,
                                              const MeshEdges& creases = {});
/// Refined mesh after `levels` modified butterfly subdivisions; `kept` edges stay straight.
PVGTOPOLOGY_EXPORT TriangleMesh ButterflySubdivide(const TriangleMesh& mesh, int levels,
                                                   const MeshEdges& kept = {});
}

#endif
