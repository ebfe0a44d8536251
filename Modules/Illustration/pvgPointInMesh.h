// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgPointInMesh.h
 * @brief Whether a point lies inside a closed triangle mesh, by the parity of a ray's crossings.
 *
 * The ray leaves the point along a fixed direction chosen off every axis and diagonal; a
 * crossing is counted with a watertight test (the edge functions of the triangle seen along
 * the ray, ties broken by a consistent rule, Woop, Benthin and Wald, "Watertight ray/triangle
 * intersection", JCGT 2013), so a ray through a shared edge or vertex counts once. Used to
 * check that nested regions of an illustration model lie in one another and, with
 * pvg::RayDepthCrossings, to find the region of every section pixel.
 */
#ifndef pvgPointInMesh_h
#define pvgPointInMesh_h

#include "PVGIllustrationModule.h"
#include "pvgSolidMesh.h"

#include <vector>

namespace pvg
{
/// True when `point` lies inside the closed mesh (parity of crossings). Points on the surface
/// may go either way.
PVGILLUSTRATION_EXPORT bool PointInsideMesh(const IndexedMesh& mesh, const Vec3& point);

/**
 * The parameters t > 0 at which the ray origin + t * direction crosses the mesh, sorted, each
 * crossing of a closed mesh counted once (watertight). `direction` need not be unit length.
 */
PVGILLUSTRATION_EXPORT std::vector<double> RayCrossings(const IndexedMesh& mesh, const Vec3& origin,
                                                        const Vec3& direction);

/// The same over some of the mesh's triangles only (indices into mesh.Triangles): those a
/// caller's spatial index says the ray may meet.
PVGILLUSTRATION_EXPORT std::vector<double> RayCrossings(const IndexedMesh& mesh, const Vec3& origin,
                                                        const Vec3& direction,
                                                        const std::vector<int>& triangles);
}

#endif
