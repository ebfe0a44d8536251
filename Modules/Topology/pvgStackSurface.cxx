// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgStackSurface.h"

#include "pvgError.h"

#include <vtkNew.h>
#include <vtkPolyData.h>

#include <nlohmann/json.hpp>

namespace pvg
{
StackMeshResult BuildStackSurface(const ContourStack& stack,
                                  const std::vector<TopologyCandidate>& chosen,
                                  const StackSurfaceOptions& options)
{
  StackMeshResult result;
  result.Initial = MeshContourStack(stack, chosen, options.Mesh);
  result.Check = CheckMesh(result.Initial);
  if (!(result.Check.Closed && result.Check.Manifold && result.Check.Oriented))
  {
    throw Error("the initial mesh is not a closed manifold (a bug; please report the stack)");
  }
  result.ExpectedEuler = ExpectedEulerCharacteristic(stack, chosen);
  vtkNew<vtkPolyData> initial;
  TriangleMeshToPolyData(result.Initial, initial);
  result.Smoothed = vtkSmartPointer<vtkPolyData>::New();
  SmoothStackMesh(initial, options.Smoothing, options.Subdivisions, StackContourEdges(stack),
                  result.Smoothed);
  if (options.CheckSelfIntersection)
  {
    result.Intersections = CheckSelfIntersection(PolyDataToTriangleMesh(result.Smoothed));
    result.IntersectionsChecked = true;
    result.SelfIntersecting = result.Intersections.SelfIntersecting();
  }
  return result;
}

StackMeshResult BuildStackMesh(const ContourStack& stack,
                               const std::vector<TopologyCandidate>& chosen,
                               StackSmoothing smoothing, int subdivisions)
{
  StackSurfaceOptions options;
  options.Smoothing = smoothing;
  options.Subdivisions = subdivisions;
  return BuildStackSurface(stack, chosen, options);
}

std::string StackMeshReport(const StackMeshResult& result)
{
  nlohmann::json report = { { "triangles",
                              result.Smoothed ? result.Smoothed->GetNumberOfPolys() : 0 },
                            { "initial_triangles", result.Check.Faces },
                            { "components", result.Check.Components },
                            { "euler_characteristic", result.Check.EulerCharacteristic },
                            { "expected_euler_characteristic", result.ExpectedEuler },
                            { "closed", result.Check.Closed },
                            { "manifold", result.Check.Manifold } };
  if (result.IntersectionsChecked)
  {
    report["self_intersecting"] = result.SelfIntersecting;
    report["intersecting_pairs"] = result.Intersections.IntersectingPairs;
  }
  return report.dump();
}
}
