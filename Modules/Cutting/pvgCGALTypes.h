// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgCGALTypes.h
 * @brief Private to PVG::Cutting: the CGAL kernel and mesh type the cutting cores share.
 *
 * Included only by the module's .cxx files (CGAL is header-only and slow to compile). The
 * kernel has exact constructions (Exact_predicates_exact_constructions_kernel): the points
 * corefinement creates on intersection curves are kept exactly, so a piece can be cut again
 * without the rounding that makes outputs of an inexact kernel self-intersect (PLATFORM.md).
 */
#ifndef pvgCGALTypes_h
#define pvgCGALTypes_h

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include "pvgSolidMesh.h"

#include <string>

namespace pvg
{
namespace cgal
{
using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Vertex = Mesh::Vertex_index;
using Face = Mesh::Face_index;
using Edge = Mesh::Edge_index;
using Halfedge = Mesh::Halfedge_index;

/// Name of the per-face int property holding a face's patch (pvg::SurfacePatch, pvg::CapPatch).
constexpr const char* PatchProperty = "f:pvg_patch";

/// The patch map of a mesh, added (default: the original surface) when it is missing.
Mesh::Property_map<Face, int> PatchMap(Mesh& mesh);

/**
 * Builds a CGAL mesh from an indexed mesh: identical points merged, unused points dropped,
 * and checked to be a manifold, consistently oriented triangle surface without degenerate
 * triangles; `closed` also requires every edge to have two triangles. Throws pvg::InputError
 * naming `name`. Self-intersection is not checked here.
 */
Mesh BuildMesh(const IndexedMesh& input, const std::string& name, bool closed);

/// True when the mesh self-intersects (CGAL's exact test).
bool SelfIntersects(const Mesh& mesh);
}

struct SolidMesh::Impl
{
  cgal::Mesh Mesh;
  std::string Name;
};
}

#endif
