// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgStackSurface.h
 * @brief The one entry point from a chosen topology to the surface PVG shows and writes:
 * Owada's initial mesh (pvgStackMesher.h, dissertation section 5.4.1), its checks (closed,
 * manifold, oriented, components, Euler characteristic), the smoothing (section 5.4.2) and a
 * self-intersection check of the smoothed surface (CGAL). Used by `pvg topology` and
 * vtkPVGContourStackMesher.
 */
#ifndef pvgStackSurface_h
#define pvgStackSurface_h

#include "PVGTopologyModule.h"
#include "pvgMeshSelfIntersection.h"
#include "pvgStackMesher.h"

#include <vtkSmartPointer.h>

#include <string>

class vtkPolyData;

namespace pvg
{
struct StackSurfaceOptions
{
  StackSmoothing Smoothing = StackSmoothing::Loop;
  int Subdivisions = 2;
  StackMeshOptions Mesh;
  bool CheckSelfIntersection = true;
};

struct StackMeshResult
{
  TriangleMesh Initial;
  MeshCheck Check; ///< of the initial mesh
  int ExpectedEuler = 0;
  vtkSmartPointer<vtkPolyData> Smoothed;
  SelfIntersectionCheck Intersections; ///< of the smoothed mesh (when checked)
  bool IntersectionsChecked = false;
  bool SelfIntersecting = false;
};

/// Meshes, checks and smooths. Throws pvg::Error when the initial mesh is not a closed
/// manifold (a bug) and pvg::InputError for smoothing beyond the limits.
PVGTOPOLOGY_EXPORT StackMeshResult
BuildStackSurface(const ContourStack& stack, const std::vector<TopologyCandidate>& chosen,
                  const StackSurfaceOptions& options = StackSurfaceOptions());
/// For the CLI: as above with smoothing and levels.
PVGTOPOLOGY_EXPORT StackMeshResult BuildStackMesh(const ContourStack& stack,
                                                  const std::vector<TopologyCandidate>& chosen,
                                                  StackSmoothing smoothing, int subdivisions);
/// JSON object: triangles, initial_triangles, components, euler_characteristic,
/// expected_euler_characteristic, closed, manifold, self_intersecting, intersecting_pairs.
PVGTOPOLOGY_EXPORT std::string StackMeshReport(const StackMeshResult& result);
}

#endif
