// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Knife sessions: the freeform stroke cut throws away the part on the left; the snick and
// deformation turn the flap's cross-section by the prescribed angle about the blade while the
// other part does not move; chained cuts; gestures that never cut are refused.
#include "pvgCuttingTestMeshes.h"
#include "pvgError.h"
#include "pvgKnifeSession.h"
#include "pvgKnifeTestSupport.h"
#include "pvgMeshCut.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
using namespace pvg;
const double Pi = std::acos(-1.0);

std::string ReplayError(const SolidMesh& model, const KnifeScript& script)
{
  try
  {
    ReplayKnifeScript(model, script, "knife.json");
  }
  catch (const InputError& e)
  {
    return e.what();
  }
  return "";
}

TEST(KnifeSession, StrokeCutThrowsAwayTheLeft)
{
  const SolidMesh sphere = SolidMesh::FromIndexedMesh(test::ScenarioSphere(), "sphere");
  const Camera camera = test::ScenarioCamera();
  // Upwards along world x = 0.3: the left of the stroke is x < 0.3.
  const KnifeOutcome outcome =
    StrokeKnifeCut(sphere, test::WorldLineStroke(camera, 0.3, -1.4, 0.3, 1.4), "stroke.json");
  ASSERT_EQ(outcome.Pieces.size(), 2u);
  EXPECT_EQ(outcome.Cuts[0].Mode, "stroke");
  double sum = 0.0;
  for (const KnifePiece& piece : outcome.Pieces)
  {
    EXPECT_TRUE(piece.Closed);
    sum += piece.Volume;
    double meanX = 0.0;
    for (const Vec3& p : piece.Mesh.Points)
    {
      meanX += p[0];
    }
    meanX /= piece.Mesh.Points.size();
    EXPECT_EQ(piece.Kept, meanX > 0.3) << "mean x " << meanX;
    EXPECT_EQ(piece.Kept, piece.Side == PositiveSide);
  }
  EXPECT_NEAR(sum, outcome.OriginalVolume, 1e-6 * outcome.OriginalVolume);
}

/// The signed turn of `after` against `before` about the line (point a, unit k).
double TurnAbout(const Vec3& before, const Vec3& after, const Vec3& a, const Vec3& k)
{
  const Vec3 u = Sub(before, a), v = Sub(after, a);
  const Vec3 pu = Sub(u, Scale(k, Dot(u, k))), pv = Sub(v, Scale(k, Dot(v, k)));
  return std::atan2(Dot(Cross(pu, pv), k), Dot(pu, pv));
}

TEST(KnifeSession, DeformationTurnsTheFlapByThePrescribedAngle)
{
  const SolidMesh sphere = SolidMesh::FromIndexedMesh(test::ScenarioSphere(), "sphere");
  const double motion = 0.3; // world units along +y after the pause
  const KnifeOutcome flap = ReplayKnifeScript(sphere, test::SphereFlapScript(0.8, motion), "flap");
  // The same gestures without the pause and the motion after it: the same cut, undeformed.
  const KnifeOutcome plain = ReplayKnifeScript(sphere, test::SphereFlapScript(0.0, 0.0), "plain");
  ASSERT_EQ(flap.Pieces.size(), 2u);
  ASSERT_EQ(plain.Pieces.size(), 2u);
  const KnifeCutRecord& cut = flap.Cuts.back();
  EXPECT_TRUE(cut.Deformed);
  EXPECT_EQ(cut.Mode, "normal");

  // +y deforms the part nearer the viewer: the camera was turned round to +x, so the cap
  // x > 0.4 (the cut's side -1) turns and both parts are kept.
  const KnifePiece* turned = nullptr;
  const KnifePiece* still = nullptr;
  for (const KnifePiece& piece : flap.Pieces)
  {
    EXPECT_TRUE(piece.Kept);
    (piece.Deformed ? turned : still) = &piece;
  }
  ASSERT_TRUE(turned && still);
  EXPECT_EQ(turned->Side, NegativeSide);
  auto same = [&](int side) -> const KnifePiece& {
    return plain.Pieces[0].Side == side ? plain.Pieces[0] : plain.Pieces[1];
  };
  // The other part does not move, to the last bit.
  const KnifePiece& stillBefore = same(still->Side);
  ASSERT_EQ(still->Mesh.Points.size(), stillBefore.Mesh.Points.size());
  for (std::size_t v = 0; v < still->Mesh.Points.size(); ++v)
  {
    ASSERT_EQ(still->Mesh.Points[v], stillBefore.Mesh.Points[v]);
  }

  // Cross-section vertices behind the blade turn about it by kappa * distance, the farthest by
  // motion / its distance; every other vertex by the angle of its nearest cross-section vertex.
  const KnifePiece& before = same(turned->Side);
  ASSERT_EQ(turned->Mesh.Points.size(), before.Mesh.Points.size());
  const KnifeFrame& frame = cut.Frame;
  const double bladeY = 0.8; // the blade stopped 0.8 along the knife's y
  std::vector<char> cap(before.Mesh.Points.size(), 0);
  for (std::size_t t = 0; t < before.Mesh.Triangles.size(); ++t)
  {
    if (before.Mesh.Patches[t] == CapPatch)
    {
      for (int v : before.Mesh.Triangles[t])
      {
        cap[v] = 1;
      }
    }
  }
  std::vector<int> section;
  double reach = 0.0;
  auto distance = [&](const Vec3& p) {
    const Vec3 l = frame.ToLocal(p);
    return std::hypot(l[1] - bladeY, l[2]);
  };
  for (std::size_t v = 0; v < cap.size(); ++v)
  {
    if (cap[v] && frame.ToLocal(before.Mesh.Points[v])[1] <= bladeY + 1e-9)
    {
      section.push_back(static_cast<int>(v));
      reach = std::max(reach, distance(before.Mesh.Points[v]));
    }
  }
  ASSERT_GT(section.size(), 10u);
  const double kappa = std::min(motion / reach, Pi / 2) / reach;
  EXPECT_NEAR(cut.Kappa, kappa, 1e-9 * kappa);
  EXPECT_NEAR(cut.DeformationAngle, motion / reach, 1e-9);
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_NEAR(std::abs(cut.Axis[k]), std::abs(frame.X[k]), 1e-12);
  }
  const Vec3 axisPoint = frame.ToWorld(0.0, bladeY, 0.0);
  for (int v : section)
  {
    const Vec3& p0 = before.Mesh.Points[v];
    const Vec3& p1 = turned->Mesh.Points[v];
    EXPECT_NEAR(TurnAbout(p0, p1, axisPoint, cut.Axis), kappa * distance(p0), 1e-9);
    EXPECT_NEAR(distance(p1), distance(p0), 1e-9);
    // It opens: the flap (the cut's -1 side, knife z < 0) moves further towards -z.
    EXPECT_LE(frame.ToLocal(p1)[2], frame.ToLocal(p0)[2] + 1e-12);
  }
  for (std::size_t v = 0; v < before.Mesh.Points.size(); ++v)
  {
    int nearest = section[0];
    for (int s : section)
    {
      if (Norm(Sub(before.Mesh.Points[s], before.Mesh.Points[v])) <
          Norm(Sub(before.Mesh.Points[nearest], before.Mesh.Points[v])))
      {
        nearest = s;
      }
    }
    EXPECT_NEAR(TurnAbout(before.Mesh.Points[v], turned->Mesh.Points[v], axisPoint, cut.Axis),
                kappa * distance(before.Mesh.Points[nearest]), 1e-9)
      << "vertex " << v;
  }
}

TEST(KnifeSession, DraggingBackDeformsTheFartherPart)
{
  const SolidMesh sphere = SolidMesh::FromIndexedMesh(test::ScenarioSphere(), "sphere");
  const KnifeOutcome flap = ReplayKnifeScript(sphere, test::SphereFlapScript(0.8, -0.3), "flap");
  int deformed = 0;
  for (const KnifePiece& piece : flap.Pieces)
  {
    if (piece.Deformed)
    {
      ++deformed;
      EXPECT_EQ(piece.Side, PositiveSide); // the big part, away from the viewer
    }
  }
  EXPECT_EQ(deformed, 1);
}

TEST(KnifeSession, ChainedCutsCutWhatWasKept)
{
  const SolidMesh sphere = SolidMesh::FromIndexedMesh(test::ScenarioSphere(), "sphere");
  KnifeScript script = test::SphereSliceScript();
  // The same slice again, mirrored: a click at (-0.4, 0.6) in the first view.
  test::Gestures g(test::ScenarioCamera());
  g.Time = script.Events.back().T + 0.5;
  const Camera turned = RotateView(test::ScenarioCamera(), -270.0, 0.0);
  // Back to the first view, then click, turn and slice as before.
  g.Drag(KnifeButton::Right, 30, 300, 300, 300, 10.0);
  const Vec3 front{ -0.4, 0.6, std::sqrt(1 - 0.16 - 0.36) };
  const Point2 click = test::Display(test::ScenarioCamera(), front);
  g.Click(click[0], click[1]);
  g.Drag(KnifeButton::Right, 300, 300, 30, 300, 10.0);
  const Point2 start = test::Display(turned, front);
  g.Drag(KnifeButton::Left, start[0], start[1], start[0] + 500, start[1]);
  script.Events.insert(script.Events.end(), g.Script.Events.begin(), g.Script.Events.end());
  const KnifeOutcome outcome = ReplayKnifeScript(sphere, script, "two slices");
  ASSERT_EQ(outcome.Cuts.size(), 2u);
  double kept = 0.0, sum = 0.0;
  int discarded = 0;
  for (const KnifePiece& piece : outcome.Pieces)
  {
    EXPECT_TRUE(piece.Closed);
    sum += piece.Volume;
    kept += piece.Kept ? piece.Volume : 0.0;
    discarded += piece.Kept ? 0 : 1;
  }
  EXPECT_EQ(discarded, 2);
  EXPECT_NEAR(sum, outcome.OriginalVolume, 1e-6 * outcome.OriginalVolume);
  // Two caps of height 0.6 off the unit sphere.
  EXPECT_NEAR(kept, 4.0 / 3.0 * Pi - 2 * Pi * 0.36 * 2.4 / 3.0, 0.01 * kept);
}

TEST(KnifeSession, GesturesThatNeverCutAreRefused)
{
  const SolidMesh sphere = SolidMesh::FromIndexedMesh(test::ScenarioSphere(), "sphere");
  test::Gestures miss(test::ScenarioCamera());
  miss.Drag(KnifeButton::Left, 10, 10, 100, 10);
  EXPECT_EQ(ReplayError(sphere, miss.Script),
            "knife.json: the gestures never touch the model (no left press on it)");

  test::Gestures put(test::ScenarioCamera());
  put.Click(300, 300);
  put.Drag(KnifeButton::Right, 300, 300, 100, 300);
  EXPECT_EQ(ReplayError(sphere, put.Script),
            "knife.json: the knife was put on the model but never moved through it");

  test::Gestures empty(test::ScenarioCamera());
  EXPECT_NE(ReplayError(sphere, empty.Script).find("never touch"), std::string::npos);

  // After a deformation no further cut.
  KnifeScript twice = test::SphereFlapScript(0.8, 0.2);
  test::Gestures again(test::ScenarioCamera());
  again.Time = twice.Events.back().T + 1.0;
  again.Click(300, 300);
  twice.Events.insert(twice.Events.end(), again.Script.Events.begin(), again.Script.Events.end());
  EXPECT_EQ(ReplayError(sphere, twice), "knife.json: a cut after a deformation is not supported");
}
}
