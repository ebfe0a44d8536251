// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgMeshCut.h
 * @brief Splits closed triangle meshes by a cutting surface into closed pieces with caps.
 *
 * Owada, "Practical Volume Graphics": chapter 4 (a volumetric illustration is cut by a stroke
 * swept along the view, section 4.3) and chapter 7 (the knife's path cuts the model; the part on
 * the left of a stroke is thrown away). The cut uses CGAL's Polygon_mesh_processing
 * corefinement (CGAL 5.5) with an exact-constructions kernel: the solid and the cutting surface
 * are corefined, so that their intersection curves become edges of both, and then each piece is
 * assembled from the solid's patches on one side of the surface and the cutting surface's
 * patches inside the solid (the caps), the latter reversed on the surface's positive side.
 *
 * Which side a patch lies on is decided exactly and locally at an intersection edge: the third
 * vertex of a solid's triangle against the wedge the two cutting-surface triangles form there
 * (and a cutting-surface triangle against the solid's wedge for inside/outside), with CGAL's
 * exact orientation predicate. Sections with several loops (a torus cut through its hole, a U
 * shape) and concave caps need no special case.
 *
 * The cutting surface is any triangle surface, open or closed, manifold, consistently oriented
 * and without self-intersections, whose border lies outside the solids (an open surface must
 * cut through). Its positive side is the side its triangles' normals point to; for a swept
 * stroke (pvg::SweptStrokeSurface) that is the right-hand side of the drawing direction on
 * screen, so the knife's "part on the left" is pvg::CutPiece::Side == -1.
 */
#ifndef pvgMeshCut_h
#define pvgMeshCut_h

#include "PVGCuttingModule.h"
#include "pvgSolidMesh.h"

#include <string>
#include <vector>

namespace pvg
{
/// Side of a piece: behind the cutting surface (left of a stroke), not reached, or in front.
enum CutSide : int
{
  NegativeSide = -1, ///< against the surface's normals: the left of a swept stroke
  Uncut = 0,         ///< a solid (or one of its shells) the surface does not reach
  PositiveSide = 1   ///< along the surface's normals: the right of a swept stroke
};

struct PVGCUTTING_EXPORT CutPiece
{
  SolidMesh Solid;        ///< closed and manifold; caps labelled pvg::CapPatch
  std::size_t Source = 0; ///< index of the solid it came from
  int Side = Uncut;       ///< pvg::CutSide
  double Volume = 0.0;
};

struct PVGCUTTING_EXPORT CutResult
{
  std::vector<CutPiece> Pieces;      ///< ordered by source, then side, then first triangle
  std::vector<double> SourceVolumes; ///< volume of each input solid
  std::size_t SectionEdges = 0;      ///< edges of the intersection curves, all solids
};

struct CutOptions
{
  /// Let corefinement check the triangles near the intersection for self-intersections
  /// (cheap; the whole solid was checked when it was made).
  bool CheckSelfIntersectionNearCut = true;
};

/**
 * Cuts every solid by the surface. A solid the surface does not reach comes back whole with
 * Side 0. Throws pvg::InputError (one line) when the surface is not a valid triangle surface
 * (`surfaceName` names it), when it reaches none of the solids ("misses the model"), when its
 * border ends inside a solid, when it runs tangent to a solid along an edge, or when
 * corefinement finds a self-intersection near the cut.
 */
PVGCUTTING_EXPORT CutResult CutSolids(const std::vector<const SolidMesh*>& solids,
                                      const IndexedMesh& surface,
                                      const std::string& surfaceName = "cutting surface",
                                      const CutOptions& options = CutOptions());

/// Volume of a closed triangle mesh by the divergence theorem, in doubles, about its centroid.
PVGCUTTING_EXPORT double MeshVolume(const IndexedMesh& mesh);
}

#endif
