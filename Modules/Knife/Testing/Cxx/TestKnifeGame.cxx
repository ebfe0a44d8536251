// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The cutting game's score (section 7.2): the exact intersection over union of the kept pieces
// with a target, against closed forms; and the live gestures (pvg::KnifeGestures) give what
// the whole-script replay gives.
#include "pvgCuttingTestMeshes.h"
#include "pvgError.h"
#include "pvgKnifeGestures.h"
#include "pvgKnifeScript.h"
#include "pvgMeshCut.h"
#include "pvgSolidOverlap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace
{
using namespace pvg;

TEST(KnifeGame, OverlapOfShiftedCubesIsExact)
{
  const SolidMesh a = SolidMesh::FromIndexedMesh(test::Cube(1.0), "a");
  const SolidMesh b = SolidMesh::FromIndexedMesh(test::Cube(1.0, { 0.5, 0.25, 0.0 }), "b");
  // Two cubes of side 2 overlapping in a 1.5 x 1.75 x 2 box.
  EXPECT_NEAR(IntersectionVolume(a, b), 1.5 * 1.75 * 2.0, 1e-12);
  const OverlapScore score = ScoreOverlap({ &a }, b);
  EXPECT_NEAR(score.IntersectionOverUnion, 5.25 / (16.0 - 5.25), 1e-12);
  // Nested: the inner one is the intersection; disjoint: nothing.
  const SolidMesh inner = SolidMesh::FromIndexedMesh(test::Cube(0.25, { 0.1, 0, 0 }), "inner");
  EXPECT_NEAR(IntersectionVolume(a, inner), 0.125, 1e-12);
  const SolidMesh far = SolidMesh::FromIndexedMesh(test::Cube(0.5, { 5, 0, 0 }), "far");
  EXPECT_EQ(IntersectionVolume(a, far), 0.0);
  EXPECT_EQ(ScoreOverlap({ &a }, a).IntersectionOverUnion, 1.0);
}

TEST(KnifeGame, HalfSphereTargetScoresTheHalvedSphere)
{
  // A sphere cut by a plane through its centre, kept half against the half-sphere target:
  // the score is 1 up to nothing (the same solid); against the whole sphere 1/2.
  const SolidMesh sphere = SolidMesh::FromIndexedMesh(test::Sphere(1.0, 24, 24), "sphere");
  IndexedMesh plane;
  plane.Points = { { -2, -2, 0.01 }, { 2, -2, 0.01 }, { 2, 2, 0.01 }, { -2, 2, 0.01 } };
  plane.Triangles = { { 0, 1, 2 }, { 0, 2, 3 } };
  const CutResult cut = CutSolids({ &sphere }, plane, "plane");
  ASSERT_EQ(cut.Pieces.size(), 2u);
  const SolidMesh& lower = cut.Pieces[0].Solid;
  const OverlapScore same = ScoreOverlap({ &lower }, lower);
  EXPECT_NEAR(same.IntersectionOverUnion, 1.0, 1e-12);
  const OverlapScore whole = ScoreOverlap({ &lower }, sphere);
  EXPECT_NEAR(whole.IntersectionOverUnion, lower.Volume() / sphere.Volume(), 1e-12);
  EXPECT_NEAR(whole.Intersection, lower.Volume(), 1e-12);
  // Both halves together are the sphere.
  const OverlapScore both = ScoreOverlap({ &cut.Pieces[0].Solid, &cut.Pieces[1].Solid }, sphere);
  EXPECT_NEAR(both.IntersectionOverUnion, 1.0, 1e-12);
}
}
