// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The evidence ranking (overlap, cap costs, components), the stack-wide entry point, the
// encoded choice the mesher reads from the topology filter, and the limits that keep bad or
// huge input from crashing or running away.
#include "pvgContourOverlap.h"
#include "pvgError.h"
#include "pvgMeshSelfIntersection.h"
#include "pvgMeshSubdivision.h"
#include "pvgRandomStacks.h"
#include "pvgStackRanking.h"
#include "pvgStackSurface.h"

#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>

namespace
{
pvg::Polygon2 Circle(double cx, double cy, double r, int n)
{
  pvg::Polygon2 p;
  for (int i = 0; i < n; ++i)
  {
    const double a = 2.0 * 3.141592653589793 * i / n;
    p.push_back({ cx + r * std::cos(a), cy + r * std::sin(a) });
  }
  return p;
}

pvg::Polygon2 Square(double x0, double y0, double side)
{
  return { { x0, y0 }, { x0 + side, y0 }, { x0 + side, y0 + side }, { x0, y0 + side } };
}

/// A large section and a small one that lies under the next slice's single contour, far
/// enough from the large one that Owada's objective prefers to let it end (a cap).
pvg::ContourStack LobeUnderTheNextSlice()
{
  pvg::ContourStack stack;
  stack.Slices.push_back({ 0.0, { Circle(0.0, 0.0, 10.0, 40), Circle(17.0, 0.0, 2.5, 24) } });
  stack.Slices.push_back({ 6.0, { Circle(3.0, 0.0, 17.0, 60) } });
  stack.Slices.push_back({ 12.0, { Circle(3.0, 0.0, 15.0, 60) } });
  pvg::ValidateContourStack(stack, "test");
  return stack;
}

pvg::TriangleMesh Octahedron(double cx)
{
  pvg::TriangleMesh m;
  m.AddPoint(cx + 1, 0, 0);
  m.AddPoint(cx - 1, 0, 0);
  m.AddPoint(cx, 1, 0);
  m.AddPoint(cx, -1, 0);
  m.AddPoint(cx, 0, 1);
  m.AddPoint(cx, 0, -1);
  m.Triangles = { { 0, 2, 4 }, { 2, 1, 4 }, { 1, 3, 4 }, { 3, 0, 4 },
                  { 2, 0, 5 }, { 1, 2, 5 }, { 3, 1, 5 }, { 0, 3, 5 } };
  return m;
}
}

TEST(ContourOverlap, SquaresAndNestedCircles)
{
  const auto o = pvg::ComputeOverlap({ Square(0, 0, 2) }, { Square(1, 0, 2), Square(10, 10, 1) });
  EXPECT_NEAR(o.LowerAreas[0], 4.0, 1e-12);
  EXPECT_NEAR(o.Overlap[0][0], 2.0, 0.01); // rows of 11/512 over the common extent
  EXPECT_EQ(o.Overlap[0][1], 0.0);
  const auto c = pvg::ComputeOverlap({ Circle(0, 0, 5, 200) }, { Circle(1, 0, 2, 100) });
  EXPECT_NEAR(c.Overlap[0][0], c.UpperAreas[0],
              1e-3 * c.UpperAreas[0]); // the small one lies inside
}

TEST(StackRanking, EvidenceJoinsWhatOverlapsWhereTheDissertationCaps)
{
  const pvg::ContourStack stack = LobeUnderTheNextSlice();
  pvg::StackRankingOptions options;
  options.Ranking = pvg::TopologyRanking::Dissertation;
  const pvg::StackTopology owada = pvg::RankStack(stack, options);
  ASSERT_FALSE(owada.Candidates.empty());
  const auto owadaChoice = pvg::ChosenCandidates(owada, 0);
  // Owada: the small section ends (E0), a second component.
  ASSERT_EQ(owadaChoice[0].Lower.Operators.size(), 1u);
  EXPECT_EQ(owadaChoice[0].Lower.Operators[0].Type, pvg::MorseOperatorType::E0);
  EXPECT_EQ(owada.Candidates[0].Components, 2);
  EXPECT_EQ(pvg::CountStackComponents(stack, owadaChoice), 2);

  options.Ranking = pvg::TopologyRanking::Evidence;
  const pvg::StackTopology evidence = pvg::RankStack(stack, options);
  const auto choice = pvg::ChosenCandidates(evidence, 0);
  ASSERT_EQ(choice[0].Lower.Operators.size(), 1u);
  EXPECT_EQ(choice[0].Lower.Operators[0].Type, pvg::MorseOperatorType::E1_SI);
  EXPECT_EQ(evidence.Candidates[0].Components, 1);
  EXPECT_EQ(pvg::CountStackComponents(stack, choice), 1);
  // The costs are ordered, and the cap costs what the formula says: h/2 x the area it caps
  // plus the symmetric difference of the rest.
  const auto& top = evidence.Interspaces[0].Top;
  for (std::size_t k = 1; k < top.size(); ++k)
  {
    EXPECT_LE(top[k - 1].Cost, top[k].Cost);
  }
  const auto o = pvg::ComputeOverlap(stack.Slices[0].Contours, stack.Slices[1].Contours);
  const double capSmall =
    3.0 * (o.LowerAreas[1] + o.LowerAreas[0] + o.UpperAreas[0] - 2.0 * o.Overlap[0][0]);
  bool found = false;
  for (const auto& c : top)
  {
    if (c.Lower.Removed == 2u && c.Upper.Removed == 0u)
    {
      EXPECT_NEAR(c.Cost, capSmall, 1e-9 * capSmall);
      found = true;
    }
  }
  EXPECT_TRUE(found);
  // The mesh agrees: one closed component.
  const auto mesh = pvg::BuildStackSurface(stack, choice);
  EXPECT_EQ(mesh.Check.Components, 1);
  EXPECT_FALSE(mesh.SelfIntersecting);
}

TEST(StackRanking, ComponentsMatchTheMeshOnRandomStacks)
{
  std::mt19937 random(15);
  for (int trial = 0; trial < 10; ++trial)
  {
    const pvg::ContourStack stack = pvgtest::RandomStack(random, 4, 3);
    pvg::StackRankingOptions options;
    options.Topology.Enumeration.TopK = 5;
    options.StackTopK = 5;
    const pvg::StackTopology topology = pvg::RankStack(stack, options);
    ASSERT_FALSE(topology.Candidates.empty());
    for (std::size_t k = 0; k < topology.Candidates.size(); ++k)
    {
      const auto chosen = pvg::ChosenCandidates(topology, k);
      const pvg::TriangleMesh mesh = pvg::MeshContourStack(stack, chosen);
      const int components = pvg::CheckMesh(mesh).Components;
      EXPECT_EQ(topology.Candidates[k].Components, components)
        << "trial " << trial << " candidate " << k;
      if (k > 0)
      {
        EXPECT_LE(topology.Candidates[k - 1].Components, topology.Candidates[k].Components);
      }
      // The encoded choice decodes to the same surface.
      const auto decoded = pvg::DecodeChoice(stack, pvg::EncodeChoice(stack, chosen));
      const pvg::MeshCheck again = pvg::CheckMesh(pvg::MeshContourStack(stack, decoded));
      EXPECT_EQ(again.EulerCharacteristic, pvg::CheckMesh(mesh).EulerCharacteristic);
      EXPECT_EQ(again.Faces, int(mesh.Triangles.size()));
      EXPECT_EQ(pvg::ExpectedEulerCharacteristic(stack, decoded),
                pvg::ExpectedEulerCharacteristic(stack, chosen));
    }
  }
}

TEST(StackRanking, DissertationRankingKeepsOwadasOrder)
{
  std::mt19937 random(4);
  const pvg::ContourStack stack = pvgtest::RandomStack(random, 3, 3);
  pvg::StackRankingOptions options;
  options.Ranking = pvg::TopologyRanking::Dissertation;
  const auto topology = pvg::RankStack(stack, options);
  const auto plain = pvg::EnumerateStack(stack, options.Topology);
  ASSERT_EQ(topology.Interspaces.size(), plain.size());
  for (std::size_t s = 0; s < plain.size(); ++s)
  {
    ASSERT_EQ(topology.Interspaces[s].Top.size(), plain[s].Top.size());
    EXPECT_EQ(topology.Candidates[0].Ranks[s], 0);
  }
  EXPECT_THROW(pvg::ParseTopologyRanking("owada"), pvg::InputError);
}

TEST(LoopSubdivision, OctahedronWeights)
{
  const pvg::TriangleMesh once = pvg::LoopSubdivide(Octahedron(0.0), 1);
  ASSERT_EQ(once.Triangles.size(), 32u);
  ASSERT_EQ(once.Points.size(), 18u); // V + E
  // Valence 4: beta = (5/8 - (3/8)^2) / 4; the neighbours sum to zero.
  const double beta = (0.625 - 0.375 * 0.375) / 4.0;
  EXPECT_NEAR(once.Points[0][0], 1.0 - 4.0 * beta, 1e-12);
  // Edge (0, 2) with opposite vertices 4 and 5: 3/8 (a + b) + 1/8 (c + d).
  bool found = false;
  for (std::size_t i = 6; i < once.Points.size(); ++i)
  {
    const auto& p = once.Points[i];
    if (std::abs(p[0] - 0.375) < 1e-12 && std::abs(p[1] - 0.375) < 1e-12 && std::abs(p[2]) < 1e-12)
    {
      found = true;
    }
  }
  EXPECT_TRUE(found);
  EXPECT_TRUE(pvg::CheckMesh(once).Closed);
  EXPECT_TRUE(pvg::CheckMesh(once).Oriented);
}

TEST(StackSurface, LongContoursSmoothWithoutCrashing)
{
  // A cone cap on a contour of 300 points has an apex of valence 300; VTK's Loop filter
  // overran its stencil there (stack smashing) from about 256.
  for (int n : { 260, 300 })
  {
    pvg::ContourStack stack;
    stack.Slices.push_back({ 0.0, { Circle(0, 0, 10, n) } });
    stack.Slices.push_back({ 5.0, { Circle(0, 0, 9, n / 2) } });
    pvg::ValidateContourStack(stack, "test");
    const auto topology = pvg::RankStack(stack, {});
    for (auto smoothing : { pvg::StackSmoothing::Loop, pvg::StackSmoothing::Interpolating })
    {
      pvg::StackSurfaceOptions options;
      options.Smoothing = smoothing;
      const auto mesh = pvg::BuildStackSurface(stack, pvg::ChosenCandidates(topology, 0), options);
      const pvg::MeshCheck smooth = pvg::CheckMesh(pvg::PolyDataToTriangleMesh(mesh.Smoothed));
      EXPECT_TRUE(smooth.Closed) << n;
      EXPECT_EQ(smooth.EulerCharacteristic, 2) << n;
      EXPECT_EQ(smooth.Faces, 16 * mesh.Check.Faces) << n;
    }
  }
}

TEST(StackSurface, SubdivisionLimits)
{
  EXPECT_NO_THROW(pvg::CheckSubdivisions(6, 100.0));
  EXPECT_THROW(pvg::CheckSubdivisions(7, 1.0), pvg::InputError);
  EXPECT_THROW(pvg::CheckSubdivisions(8, 0.0), pvg::InputError);
  EXPECT_THROW(pvg::CheckSubdivisions(6, 1e4), pvg::InputError); // 41 million triangles
}

TEST(SelfIntersection, OctahedraApartAndInterpenetrating)
{
  EXPECT_FALSE(pvg::CheckSelfIntersection(Octahedron(0.0)).SelfIntersecting());
  pvg::TriangleMesh two = Octahedron(0.0);
  const pvg::TriangleMesh other = Octahedron(0.5);
  for (const auto& t : other.Triangles)
  {
    two.Triangles.push_back({ t[0] + 6, t[1] + 6, t[2] + 6 });
  }
  two.Points.insert(two.Points.end(), other.Points.begin(), other.Points.end());
  const auto check = pvg::CheckSelfIntersection(two);
  EXPECT_TRUE(check.Checked);
  EXPECT_GT(check.IntersectingPairs, 0u);
  pvg::TriangleMesh apart = Octahedron(0.0);
  const pvg::TriangleMesh far = Octahedron(5.0);
  for (const auto& t : far.Triangles)
  {
    apart.Triangles.push_back({ t[0] + 6, t[1] + 6, t[2] + 6 });
  }
  apart.Points.insert(apart.Points.end(), far.Points.begin(), far.Points.end());
  EXPECT_FALSE(pvg::CheckSelfIntersection(apart).SelfIntersecting());
}

TEST(ContourStackLimits, DevicesAndHugeContoursAreRefusedQuickly)
{
  const auto start = std::chrono::steady_clock::now();
  try
  {
    pvg::ReadContourStackFile("/dev/urandom");
    FAIL() << "read /dev/urandom";
  }
  catch (const pvg::InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("MiB"), std::string::npos) << e.what();
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 20.0);
  pvg::ContourStack big;
  big.Slices.push_back({ 0.0, { Circle(0, 0, 100, 3000) } });
  try
  {
    pvg::ValidateContourStack(big, "big");
    FAIL() << "accepted 3000 points";
  }
  catch (const pvg::InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("at most 2000 per contour"), std::string::npos)
      << e.what();
  }
  pvg::ContourStack many;
  many.Slices.push_back({ 0.0, {} });
  for (int i = 0; i < 11; ++i)
  {
    many.Slices[0].Contours.push_back(Circle(30.0 * i, 0, 10, 1900));
  }
  EXPECT_THROW(pvg::ValidateContourStack(many, "many"), pvg::InputError);
}
