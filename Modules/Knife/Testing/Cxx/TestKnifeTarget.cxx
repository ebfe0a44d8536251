// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The cutting game's preset targets (section 7.2): their volumes on the sphere against its
// symmetry, a cut that makes the target scoring 1, another scoring what the closed forms of
// the spherical caps give, unknown names refused.
#include "pvgCuttingTestMeshes.h"
#include "pvgError.h"
#include "pvgKnifeSession.h"
#include "pvgKnifeTarget.h"
#include "pvgKnifeTestSupport.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
using namespace pvg;

double Sum(const std::vector<SolidMesh>& solids)
{
  double v = 0.0;
  for (const SolidMesh& s : solids)
  {
    v += s.Volume();
  }
  return v;
}

std::vector<SolidMesh> KeptSolids(const KnifeOutcome& outcome)
{
  std::vector<SolidMesh> kept;
  for (const KnifePiece& piece : outcome.Pieces)
  {
    if (piece.Kept)
    {
      kept.push_back(KnifePieceSolid(piece));
    }
  }
  return kept;
}

std::vector<const SolidMesh*> Pointers(const std::vector<SolidMesh>& solids)
{
  std::vector<const SolidMesh*> p;
  for (const SolidMesh& s : solids)
  {
    p.push_back(&s);
  }
  return p;
}

TEST(KnifeTarget, PresetVolumesFollowTheSpheresSymmetry)
{
  // 96 segments: the sphere is symmetric under x -> -x, y -> -y and turns by 60 degrees.
  const SolidMesh sphere = SolidMesh::FromIndexedMesh(test::ScenarioSphere(), "sphere");
  const double v = sphere.Volume();
  const auto b = sphere.Bounds();
  EXPECT_NEAR(Sum(KnifeTargetSolids(sphere, KnifeTargetPreset("half", b))), v / 2, 1e-9 * v);
  EXPECT_NEAR(Sum(KnifeTargetSolids(sphere, KnifeTargetPreset("quarter", b))), v / 4, 1e-9 * v);
  EXPECT_NEAR(Sum(KnifeTargetSolids(sphere, KnifeTargetPreset("wedge", b))), v / 6, 1e-9 * v);
  // The middle third along x: the sphere less two caps of height 2/3 (the polyhedron's
  // volume is within 0.3 % of the sphere's).
  const double cap = M_PI * (2.0 / 3) * (2.0 / 3) * (3 - 2.0 / 3) / 3;
  const double slab = Sum(KnifeTargetSolids(sphere, KnifeTargetPreset("slab", b)));
  EXPECT_NEAR(slab, 4 * M_PI / 3 - 2 * cap, 0.01 * slab);
  for (const std::string& name : KnifeTargetPresetNames())
  {
    for (const SolidMesh& part : KnifeTargetSolids(sphere, KnifeTargetPreset(name, b)))
    {
      EXPECT_TRUE(part.IsClosedManifold()) << name;
    }
  }
}

TEST(KnifeTarget, ACutThatMakesTheTargetScoresOne)
{
  // A stroke up the sphere's middle throws away its left (x < 0): what is kept is "half".
  const SolidMesh sphere = SolidMesh::FromIndexedMesh(test::ScenarioSphere(), "sphere");
  const Stroke stroke = test::WorldLineStroke(test::ScenarioCamera(), 0.0, -1.4, 0.0, 1.4);
  const KnifeOutcome outcome = StrokeKnifeCut(sphere, stroke);
  const std::vector<SolidMesh> kept = KeptSolids(outcome);
  const KnifeTarget half = KnifeTargetPreset("half", sphere.Bounds());
  const OverlapScore score = ScoreKnifeTarget(Pointers(kept), sphere, half);
  EXPECT_NEAR(score.IntersectionOverUnion, 1.0, 1e-9);
  EXPECT_NEAR(score.Target, sphere.Volume() / 2, 1e-9);
  // Against the quarter: the quarter is inside what is kept, so Q / H = 1/2.
  const OverlapScore quarter =
    ScoreKnifeTarget(Pointers(kept), sphere, KnifeTargetPreset("quarter", sphere.Bounds()));
  EXPECT_NEAR(quarter.IntersectionOverUnion, 0.5, 1e-9);
}

TEST(KnifeTarget, AnotherCutScoresLess)
{
  // The slice at x = 0.4 keeps x <= 0.4; against "half" (x >= 0) the score is
  // V(0 <= x <= 0.4) / (V(x <= 0.4) + V / 2 - V(0 <= x <= 0.4)), spherical caps of height 0.6.
  const SolidMesh sphere = SolidMesh::FromIndexedMesh(test::ScenarioSphere(), "sphere");
  const KnifeOutcome outcome = ReplayKnifeScript(sphere, test::SphereSliceScript(), "slice");
  const std::vector<SolidMesh> kept = KeptSolids(outcome);
  const OverlapScore score =
    ScoreKnifeTarget(Pointers(kept), sphere, KnifeTargetPreset("half", sphere.Bounds()));
  const double cap = M_PI * 0.36 * (3 - 0.6) / 3;
  const double ball = 4 * M_PI / 3;
  const double between = ball / 2 - cap, below = ball - cap;
  EXPECT_NEAR(score.IntersectionOverUnion, between / (below + ball / 2 - between), 0.01);
  EXPECT_LT(score.IntersectionOverUnion, 0.9);
  EXPECT_NEAR(score.Pieces, Sum(kept), 1e-12);
}

TEST(KnifeTarget, UnknownNamesAreRefused)
{
  const std::array<double, 6> box{ -1, 1, -1, 1, -1, 1 };
  EXPECT_FALSE(IsKnifeTargetPreset("third"));
  try
  {
    KnifeTargetPreset("third", box);
    FAIL() << "no error";
  }
  catch (const InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("half, quarter, wedge, slab"), std::string::npos);
  }
}
}
