// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgSolidRelations.h
 * @brief Whether the surfaces of two solids meet: how nested models (an egg's yolk inside its
 *        white) are checked before they are cut.
 *
 * Owada, "Practical Volume Graphics", chapter 4: a volumetric illustration is a set of closed
 * surfaces delimiting regions, one inside another. Two regions' surfaces must not cross or
 * touch, or "the inside of a region less the insides of the regions inside it" is not defined.
 * The test is CGAL's exact Polygon_mesh_processing::do_intersect on the solids' exact meshes
 * (triangles only: whether one solid lies inside the other is a question for a point test).
 */
#ifndef pvgSolidRelations_h
#define pvgSolidRelations_h

#include "PVGCuttingModule.h"
#include "pvgSolidMesh.h"

namespace pvg
{
/// True when a triangle of `a` meets a triangle of `b` (crossing or touching), decided exactly.
PVGCUTTING_EXPORT bool SurfacesIntersect(const SolidMesh& a, const SolidMesh& b);
}

#endif
