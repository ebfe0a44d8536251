// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgMeshSelfIntersection.h
 * @brief Whether a triangle mesh intersects itself: CGAL's
 * Polygon_mesh_processing::self_intersections (box intersection, exact predicates) on the mesh
 * as a CGAL::Surface_mesh. The only file of PVG::Topology that includes CGAL.
 *
 * Owada's initial mesh (dissertation section 5.4.1) is closed and manifold by construction but
 * not necessarily embedded: cones on strongly non-convex contours, folded strips around
 * saddles. The meshes PVG writes are checked with this.
 */
#ifndef pvgMeshSelfIntersection_h
#define pvgMeshSelfIntersection_h

#include "PVGTopologyModule.h"
#include "pvgContourTiling.h"

#include <array>
#include <cstddef>
#include <vector>

namespace pvg
{
struct SelfIntersectionCheck
{
  bool Checked = false; ///< false: the triangles do not form a manifold surface CGAL accepts
  std::size_t IntersectingPairs =
    0; ///< pairs of triangles that intersect (not counting shared edges)
  std::vector<std::array<int, 2>> Pairs; ///< the first pairs found (triangle indices), at most 64
  bool SelfIntersecting() const { return !this->Checked || this->IntersectingPairs > 0; }
};

/// Whether any two triangles intersect (not counting shared edges and vertices); stops at the
/// first pair found (CGAL does_self_intersect), so an intersecting mesh costs less than
/// CheckSelfIntersection. False as well when the triangles are no manifold surface CGAL
/// accepts: `checked` (when given) tells.
PVGTOPOLOGY_EXPORT bool DoesSelfIntersect(const TriangleMesh& mesh, bool* checked = nullptr);

/// Counts intersecting pairs of triangles (reported up to `limit`).
PVGTOPOLOGY_EXPORT SelfIntersectionCheck CheckSelfIntersection(const TriangleMesh& mesh,
                                                               std::size_t limit = 100000);
}

#endif
