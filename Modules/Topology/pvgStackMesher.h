// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgStackMesher.h
 * @brief The initial mesh of a chosen topology (Owada, dissertation section 5.4.1).
 *
 * Each singular point is placed: an e0 at the centroid of the vanishing contour, an e1 at the
 * centre of the bridge between the closest pair of vertices of the two joining contours.
 * Singular points are spread evenly in height inside an interspace, keeping their order within
 * each connected component. At an e1 the two loops are joined where they lie: the joined loop
 * is both loops' vertices crossing the bridge twice through two neck vertices either side of
 * the saddle, a little further on, and the saddle's six triangles (its link winds once around
 * it in the plane, alternating up and down) close the crotch, so no triangle folds back. The
 * saddle rises 0.3 of its share of the height above its slice; an interspace whose triangles
 * then intersect (CGAL) is meshed again with flat crotches (the saddle a tenth of the bridge
 * above its slice), which the tiles to a contour far aside pass over. The
 * last pair of loops of each component is tiled by
 * the minimum-cost path through the toroidal graph (Fuchs, Kedem, Uselton 1977). The first and
 * last slices are capped by cones. The result is closed, manifold and consistently oriented
 * (outward normals) with Euler characteristic ExpectedEulerCharacteristic().
 */
#ifndef pvgStackMesher_h
#define pvgStackMesher_h

#include "PVGTopologyModule.h"
#include "pvgContourStack.h"
#include "pvgContourTiling.h"
#include "pvgContourTree.h"
#include "pvgTopologyEnumerator.h"

#include <array>
#include <vector>

class vtkPolyData;

namespace pvg
{
struct StackMeshOptions
{
  /// Height of the cones capping the first and last slices; <= 0: half the neighbouring
  /// interspace (a single slice: the largest contour's radius).
  double CapHeight = 0.0;
  /// Whether the first and last slices are capped (false: an open mesh, for local checks).
  bool Caps = true;
  /// Output, when given: per interspace 0 when its triangles were checked (CGAL) and do not
  /// intersect, 1 when they did and it was meshed again with flat crotches (not checked
  /// again), -1 when not checked (no saddle, or decided by FlatCrotches).
  std::vector<int>* InterspaceChecks = nullptr;
  /// Input, when given: per interspace 1 flat crotches, 0 not, -1 decide by the check; an
  /// earlier run's InterspaceChecks for the same candidates, so that the check is not repeated.
  const std::vector<int>* FlatCrotches = nullptr;
};

/// Meshes a validated stack with one chosen candidate per interspace (slices i and i+1).
PVGTOPOLOGY_EXPORT TriangleMesh
MeshContourStack(const ContourStack& stack, const std::vector<TopologyCandidate>& chosen,
                 const StackMeshOptions& options = StackMeshOptions());

/// The Euler characteristic the topology implies: the contours of the first and last slices
/// (each capped by a disk) plus, per interspace, e0 minus e1 singular points.
PVGTOPOLOGY_EXPORT int ExpectedEulerCharacteristic(const ContourStack& stack,
                                                   const std::vector<TopologyCandidate>& chosen);

/// Checks of a triangle mesh: every edge in exactly two triangles, used once each way, every
/// vertex's triangles one fan (a disk). Components and Euler characteristic V - E + F.
struct MeshCheck
{
  bool Closed = false;
  bool Manifold = false;
  bool Oriented = false;
  int Components = 0;
  int EulerCharacteristic = 0;
  int Vertices = 0, Edges = 0, Faces = 0;
};
PVGTOPOLOGY_EXPORT MeshCheck CheckMesh(const TriangleMesh& mesh);

/// Triangles as a vtkPolyData (points in double precision).
PVGTOPOLOGY_EXPORT void TriangleMeshToPolyData(const TriangleMesh& mesh, vtkPolyData* output);
/// The edges of the traced contours in MeshContourStack's numbering (its first vertices).
PVGTOPOLOGY_EXPORT std::vector<std::array<int, 2>> StackContourEdges(const ContourStack& stack);

enum class StackSmoothing
{
  None,         ///< the initial mesh
  Loop,         ///< Loop subdivision with the traced contours as creases: smooth, approximating
  Interpolating ///< modified butterfly subdivision with the traced contours kept on the surface
};
/// Subdivision levels accepted by SmoothStackMesh (each level makes four times the triangles),
/// and the most triangles a smoothing may make.
constexpr int MaximumSubdivisions = 6;
constexpr double MaximumSmoothedTriangles = 2e7;
/// Throws pvg::InputError when `subdivisions` levels are beyond the limits above.
PVGTOPOLOGY_EXPORT void CheckSubdivisions(int subdivisions, double triangles);
/// The triangles (polygons as fans) of a vtkPolyData.
PVGTOPOLOGY_EXPORT TriangleMesh PolyDataToTriangleMesh(vtkPolyData* input);
/// Smooths a closed triangle mesh (pvgMeshSubdivision.h); `contourEdges` are the traced
/// contours: Loop keeps them as creases in their slice planes (the surface passes through
/// their B-spline), Interpolating keeps them on the surface exactly.
PVGTOPOLOGY_EXPORT void SmoothStackMesh(vtkPolyData* mesh, StackSmoothing smoothing,
                                        int subdivisions,
                                        const std::vector<std::array<int, 2>>& contourEdges,
                                        vtkPolyData* output);
}

#endif
