// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Saddles without folded flaps: the contour stacks of Data/Contours that join or split
// contours (handle.json joins two sections at both ends, vessel-branch.json splits one,
// ring-closing.json closes a hole, siblings-3-6.json joins three into six), meshed with the
// best stack candidate, have no edge whose two triangles' normals are more than 150 degrees
// apart (one folded back to within 30 degrees of the other), on the initial mesh and after
// Loop subdivision, and no self-intersection (CGAL). Edges in the planes of the first and last
// slices are left out: there the flat cones of the caps meet the tiles (a cap's shape, not a
// saddle's; Documentation/contour-topology.md). The meshing before this test (both loops
// lifted to the saddle as vertical walls, the joined loop split one level further) folded a
// flap at 154 degrees over vessel-branch.json's saddle and left the walls' creases on
// handle.json (56 edges over 120 degrees in the initial mesh, 9 now).
#include "pvgContourStack.h"
#include "pvgDataLocator.h"
#include "pvgMeshFolds.h"
#include "pvgMeshSelfIntersection.h"
#include "pvgStackMesher.h"
#include "pvgStackRanking.h"
#include "pvgStackSurface.h"

#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>

namespace
{
struct Measured
{
  pvg::MeshFolds Initial, Smoothed;
  std::string Where; ///< the initial mesh's folded edges
  std::size_t InitialPairs = 0, SmoothedPairs = 0;
  bool Checked = false;
};

Measured Measure(const pvg::ContourStack& stack, const std::vector<pvg::TopologyCandidate>& chosen)
{
  const pvg::StackMeshResult result = pvg::BuildStackSurface(stack, chosen);
  const double z0 = stack.Slices.front().Z, z1 = stack.Slices.back().Z;
  const double tolerance = 1e-9 * (1.0 + std::abs(z1 - z0));
  auto inEndPlanes = [&](const pvg::TriangleMesh& mesh) {
    return [&mesh, z0, z1, tolerance](int a, int b) {
      const double za = mesh.Points[std::size_t(a)][2], zb = mesh.Points[std::size_t(b)][2];
      return (std::abs(za - z0) < tolerance && std::abs(zb - z0) < tolerance) ||
        (std::abs(za - z1) < tolerance && std::abs(zb - z1) < tolerance);
    };
  };
  Measured m;
  m.Initial = pvg::CountFolds(result.Initial, pvg::DefaultFoldAngle, inEndPlanes(result.Initial));
  const pvg::TriangleMesh smoothed = pvg::PolyDataToTriangleMesh(result.Smoothed);
  m.Smoothed = pvg::CountFolds(smoothed, pvg::DefaultFoldAngle, inEndPlanes(smoothed));
  for (const auto& e : m.Initial.FoldedEdges)
  {
    for (int v : e)
    {
      const auto& p = result.Initial.Points[std::size_t(v)];
      m.Where += " (" + std::to_string(p[0]) + "," + std::to_string(p[1]) + "," +
        std::to_string(p[2]) + ")";
    }
  }
  const pvg::SelfIntersectionCheck initial = pvg::CheckSelfIntersection(result.Initial);
  m.InitialPairs = initial.IntersectingPairs;
  m.SmoothedPairs = result.Intersections.IntersectingPairs;
  m.Checked = initial.Checked && result.IntersectionsChecked && result.Intersections.Checked;
  return m;
}
}

TEST(SaddleFolds, FoldCounterSeesAFoldedFlap)
{
  // Two triangles sharing an edge, the second folded back onto the first (and a flat pair).
  pvg::TriangleMesh folded;
  folded.AddPoint(0, 0, 0);
  folded.AddPoint(1, 0, 0);
  folded.AddPoint(0, 1, 0);
  folded.AddPoint(0.3, 0.3, 0.05); // on the first triangle's side of the shared edge
  folded.Triangles = { { 0, 1, 2 }, { 1, 3, 2 } };
  pvg::TriangleMesh flat = folded;
  flat.Points[3] = { 1, 1, 0 };
  const auto f = pvg::CountFolds(folded);
  EXPECT_EQ(f.Edges, 1u);
  EXPECT_EQ(f.Folded, 1u);
  EXPECT_GT(f.LargestAngle, 160.0);
  EXPECT_EQ(pvg::CountFolds(folded, 150.0, [](int, int) { return true; }).Folded, 0u);
  const auto g = pvg::CountFolds(flat);
  EXPECT_EQ(g.Edges, 1u);
  EXPECT_EQ(g.Folded, 0u);
  EXPECT_LT(g.LargestAngle, 1e-6);
}

TEST(SaddleFolds, DataContoursMeshWithoutFoldsOrSelfIntersection)
{
  const std::string folder = pvg::ProjectDataDirectory() + "/Contours/";
  int saddles = 0;
  for (const char* name :
       { "handle.json", "vessel-branch.json", "ring-closing.json", "siblings-3-6.json" })
  {
    ASSERT_TRUE(std::ifstream(folder + name).good()) << folder + name;
    pvg::ContourStack stack = pvg::ReadContourStackFile(folder + name);
    pvg::ValidateContourStack(stack, name);
    const pvg::StackTopology topology = pvg::RankStack(stack, {});
    ASSERT_FALSE(topology.Candidates.empty()) << name;
    const auto chosen = pvg::ChosenCandidates(topology, 0);
    int here = 0;
    for (const auto& c : chosen)
    {
      for (const auto* t : { &c.Lower, &c.Upper })
      {
        for (const auto& op : t->Operators)
        {
          here += op.Type == pvg::MorseOperatorType::E0 ? 0 : 1;
        }
      }
    }
    EXPECT_GE(here, 1) << name << ": the best candidate has a saddle";
    saddles += here;
    const Measured m = Measure(stack, chosen);
    EXPECT_TRUE(m.Checked) << name;
    EXPECT_EQ(m.Initial.Folded, 0u)
      << name << ": initial mesh, largest angle " << m.Initial.LargestAngle << " at" << m.Where;
    EXPECT_EQ(m.Smoothed.Folded, 0u)
      << name << ": Loop mesh, largest angle " << m.Smoothed.LargestAngle;
    EXPECT_EQ(m.Initial.Degenerate, 0u) << name;
    EXPECT_EQ(m.InitialPairs, 0u) << name << ": initial mesh intersects itself";
    EXPECT_EQ(m.SmoothedPairs, 0u) << name << ": Loop mesh intersects itself";
    std::cout << name << ": " << here << " saddles, largest angle between normals "
              << m.Initial.LargestAngle << " (initial), " << m.Smoothed.LargestAngle
              << " (Loop)\n";
  }
  EXPECT_GE(saddles, 6);
}
