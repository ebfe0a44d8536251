// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgSolidOverlap.h
 * @brief How much two solids overlap: the volume of their intersection, exactly, and the
 *        intersection over union of a set of disjoint pieces with a target (the knife's game).
 *
 * Owada, "Practical Volume Graphics", section 7.2 ("a cutting game": a target shape, a timer,
 * the score the overlap between the result and the target). The intersection is CGAL's exact
 * corefinement (Polygon_mesh_processing::corefine_and_compute_intersection on the exact
 * kernel), its volume the divergence sum of its triangles; no voxel estimate, so no error
 * bound beyond the rounding of the final sum.
 */
#ifndef pvgSolidOverlap_h
#define pvgSolidOverlap_h

#include "PVGCuttingModule.h"
#include "pvgSolidMesh.h"

#include <vector>

namespace pvg
{
/// Volume of the intersection of two closed solids. Throws pvg::InputError when the
/// corefinement cannot be made (a solid that intersects itself).
PVGCUTTING_EXPORT double IntersectionVolume(const SolidMesh& a, const SolidMesh& b);

struct OverlapScore
{
  double Intersection = 0.0; ///< volume of (pieces ∩ target)
  double Pieces = 0.0;       ///< total volume of the pieces
  double Target = 0.0;
  double IntersectionOverUnion = 0.0; ///< Intersection / (Pieces + Target - Intersection)
};

/// The score of disjoint pieces (a knife's kept result) against a target solid.
PVGCUTTING_EXPORT OverlapScore ScoreOverlap(const std::vector<const SolidMesh*>& pieces,
                                            const SolidMesh& target);
}

#endif
