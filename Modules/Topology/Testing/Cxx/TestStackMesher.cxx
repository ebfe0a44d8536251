// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Meshes of enumerated candidates: closed, manifold, consistently oriented, with the Euler
// characteristic the topology implies, over many random stacks; the smoothers keep that.
#include "pvgRandomStacks.h"

#include "pvgContourTiling.h"
#include "pvgContourTree.h"
#include "pvgStackMesher.h"
#include "pvgStackTopology.h"

#include <vtkCellArray.h>
#include <vtkMassProperties.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#ifndef PVG_RANDOM_TRIALS
#define PVG_RANDOM_TRIALS 120
#endif

namespace
{
pvg::MeshCheck CheckPolyData(vtkPolyData* poly)
{
  pvg::TriangleMesh mesh;
  for (vtkIdType i = 0; i < poly->GetNumberOfPoints(); ++i)
  {
    double p[3];
    poly->GetPoint(i, p);
    mesh.AddPoint(p[0], p[1], p[2]);
  }
  vtkIdType npts;
  const vtkIdType* ids;
  for (poly->GetPolys()->InitTraversal(); poly->GetPolys()->GetNextCell(npts, ids);)
  {
    mesh.Triangles.push_back({ int(ids[0]), int(ids[1]), int(ids[2]) });
  }
  return pvg::CheckMesh(mesh);
}

double SignedVolume(const pvg::TriangleMesh& mesh)
{
  double volume = 0.0;
  for (const auto& t : mesh.Triangles)
  {
    const auto& a = mesh.Points[t[0]];
    const auto& b = mesh.Points[t[1]];
    const auto& c = mesh.Points[t[2]];
    volume += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
               a[2] * (b[0] * c[1] - b[1] * c[0])) /
      6.0;
  }
  return volume;
}
}

TEST(StackMesher, TubeIsASphere)
{
  std::mt19937 random(1);
  pvg::ContourStack stack;
  stack.Slices.push_back({ 0.0, { pvgtest::Blob(0, 0, 10, 20, random) } });
  stack.Slices.push_back({ 10.0, { pvgtest::Blob(1, 0, 9, 13, random) } });
  pvg::ValidateContourStack(stack, "tube");
  const auto results = pvg::EnumerateStack(stack, {});
  ASSERT_EQ(results.size(), 1u);
  EXPECT_EQ(results[0].Count, 1u);
  const auto mesh = pvg::MeshContourStack(stack, { results[0].Top[0] });
  const auto check = pvg::CheckMesh(mesh);
  EXPECT_TRUE(check.Closed && check.Manifold && check.Oriented);
  EXPECT_EQ(check.EulerCharacteristic, 2);
  EXPECT_GT(SignedVolume(mesh), 0.0); // outward normals
}

TEST(StackMesher, BranchAndHoleHaveTheirGenus)
{
  std::mt19937 random(2);
  // Two slices of one contour with two between, joined at both ends: a handle (genus 1).
  pvg::ContourStack stack;
  stack.Slices.push_back({ 0.0, { pvgtest::Blob(0, 0, 20, 40, random, false) } });
  stack.Slices.push_back({ 10.0,
                           { pvgtest::Blob(-10, 0, 7, 20, random, false),
                             pvgtest::Blob(10, 0, 7, 20, random, false) } });
  stack.Slices.push_back({ 20.0, { pvgtest::Blob(0, 0, 20, 40, random, false) } });
  pvg::ValidateContourStack(stack, "handle");
  const auto results = pvg::EnumerateStack(stack, {});
  ASSERT_EQ(results.size(), 2u);
  std::vector<pvg::TopologyCandidate> chosen{ results[0].Top[0], results[1].Top[0] };
  for (const auto& c : chosen)
  {
    ASSERT_EQ(c.SingularPoints, 1);
    EXPECT_NE(c.Lower.Operators.empty() ? c.Upper.Operators[0].Type : c.Lower.Operators[0].Type,
              pvg::MorseOperatorType::E0)
      << "the obvious candidate joins the two contours";
  }
  const auto mesh = pvg::MeshContourStack(stack, chosen);
  const auto check = pvg::CheckMesh(mesh);
  EXPECT_TRUE(check.Closed && check.Manifold && check.Oriented);
  EXPECT_EQ(check.EulerCharacteristic, 0);
  EXPECT_EQ(pvg::ExpectedEulerCharacteristic(stack, chosen), 0);
  EXPECT_EQ(check.Components, 1);
}

TEST(StackMesher, RandomStacksMeshClosedWithExpectedEuler)
{
  std::mt19937 random(20240612);
  int meshes = 0, nestedSlices = 0, e1 = 0, e0 = 0;
  for (int trial = 0; trial < PVG_RANDOM_TRIALS; ++trial)
  {
    const pvg::ContourStack stack = pvgtest::RandomStack(random, 2 + trial % 3, 1 + trial % 3);
    for (const auto& slice : stack.Slices)
    {
      const auto tree = pvg::ContourTree::FromContours(slice.Contours);
      for (int i = 0; i < tree.Size(); ++i)
      {
        if (tree.Parent[i] >= 0)
        {
          ++nestedSlices;
          break;
        }
      }
    }
    pvg::StackTopologyOptions options;
    options.Enumeration.TopK = 6;
    // Sometimes two singular points more than the least.
    if (trial % 4 == 3)
    {
      for (std::size_t s = 0; s + 1 < stack.Slices.size(); ++s)
      {
        const auto a = pvg::ContourTree::FromContours(stack.Slices[s].Contours);
        const auto b = pvg::ContourTree::FromContours(stack.Slices[s + 1].Contours);
        const int least = pvg::MinimumSingularPoints(a, b);
        options.SingularPoints.push_back(pvg::CountCandidates(a, b, least + 2) > 0 ? least + 2
                                                                                   : least);
      }
    }
    const auto results = pvg::EnumerateStack(stack, options);
    std::vector<pvg::TopologyCandidate> chosen;
    for (const auto& r : results)
    {
      ASSERT_FALSE(r.Top.empty());
      std::uniform_int_distribution<std::size_t> pick(0, r.Top.size() - 1);
      chosen.push_back(r.Top[pick(random)]);
      for (const auto* t : { &chosen.back().Lower, &chosen.back().Upper })
      {
        for (const auto& op : t->Operators)
        {
          (op.Type == pvg::MorseOperatorType::E0 ? e0 : e1) += 1;
        }
      }
    }
    const auto mesh = pvg::MeshContourStack(stack, chosen);
    const auto check = pvg::CheckMesh(mesh);
    if (mesh.Triangles.empty())
    {
      continue;
    }
    ++meshes;
    EXPECT_TRUE(check.Closed) << "trial " << trial;
    EXPECT_TRUE(check.Manifold) << "trial " << trial;
    EXPECT_TRUE(check.Oriented) << "trial " << trial;
    EXPECT_EQ(check.EulerCharacteristic, pvg::ExpectedEulerCharacteristic(stack, chosen))
      << "trial " << trial;
  }
  EXPECT_GT(meshes, 100);
  EXPECT_GT(nestedSlices, 30);
  EXPECT_GT(e1, 50);
  EXPECT_GT(e0, 50);
}

TEST(StackMesher, SmoothingKeepsTheSurfaceClosed)
{
  std::mt19937 random(3);
  pvg::ContourStack stack;
  stack.Slices.push_back({ 0.0, { pvgtest::Blob(0, 0, 20, 30, random) } });
  stack.Slices.push_back(
    { 10.0, { pvgtest::Blob(-12, 0, 8, 16, random), pvgtest::Blob(12, 0, 8, 16, random) } });
  pvg::ValidateContourStack(stack, "branch");
  const auto results = pvg::EnumerateStack(stack, {});
  const auto mesh = pvg::MeshContourStack(stack, { results[0].Top[0] });
  vtkNew<vtkPolyData> initial;
  pvg::TriangleMeshToPolyData(mesh, initial);
  for (auto mode : { pvg::StackSmoothing::Loop, pvg::StackSmoothing::Interpolating })
  {
    vtkNew<vtkPolyData> smooth;
    pvg::SmoothStackMesh(initial, mode, 2, pvg::StackContourEdges(stack), smooth);
    EXPECT_EQ(smooth->GetNumberOfPolys(), 16 * initial->GetNumberOfPolys());
    const auto check = CheckPolyData(smooth);
    EXPECT_TRUE(check.Closed && check.Manifold && check.Oriented);
    EXPECT_EQ(check.EulerCharacteristic, 2);
    if (mode == pvg::StackSmoothing::Interpolating)
    {
      // The traced vertices stay, and the edge midpoints lie on the traced polyline.
      for (vtkIdType i = 0; i < 30; ++i)
      {
        double p[3];
        smooth->GetPoint(i, p);
        EXPECT_NEAR(p[0], stack.Slices[0].Contours[0][std::size_t(i)][0], 1e-5);
        EXPECT_NEAR(p[2], 0.0, 1e-6);
      }
      int onSlice = 0;
      for (vtkIdType i = 0; i < smooth->GetNumberOfPoints(); ++i)
      {
        double p[3];
        smooth->GetPoint(i, p);
        onSlice += std::abs(p[2] - 10.0) < 1e-5 ? 1 : 0;
      }
      EXPECT_GE(onSlice, 4 * 32); // 32 traced vertices, 3 inserted per edge over two levels
    }
  }
}
