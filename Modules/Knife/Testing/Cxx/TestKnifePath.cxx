// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Knife paths replayed from gestures: normal mode cuts a plane; skin peel on a sphere and on
// the shared pepper removes a layer whose thickness (seen along the knife's x, measured on the
// discarded piece itself) stays within 20 % of r, and the thinner part is the one thrown away;
// the finishing rule (straight ahead, or an arc of radius r); every piece closed and manifold
// with volumes adding up to 1e-6.
#include "pvgCuttingTestMeshes.h"
#include "pvgDataLocator.h"
#include "pvgKnifePreview.h"
#include "pvgKnifeSession.h"
#include "pvgKnifeTestSupport.h"
#include "pvgMeshCut.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

namespace
{
using namespace pvg;
const double Pi = std::acos(-1.0);

void ExpectClosedAndAddingUp(const KnifeOutcome& outcome)
{
  double sum = 0.0;
  for (const KnifePiece& piece : outcome.Pieces)
  {
    EXPECT_TRUE(piece.Closed);
    EXPECT_GT(piece.Volume, 0.0);
    EXPECT_NEAR(piece.Volume, MeshVolume(piece.Mesh), 1e-9 * piece.Volume);
    sum += piece.Volume;
  }
  EXPECT_NEAR(sum, outcome.OriginalVolume, 1e-6 * outcome.OriginalVolume);
}

/**
 * Thickness of the discarded layer along the part of the path where the blade follows the
 * eroded outline (points whose layer, seen along x, is measured from the discarded pieces),
 * relative to r: the worst deviation, and how many points were measured.
 */
std::pair<double, int> WorstThicknessError(const KnifeOutcome& outcome)
{
  const KnifeCutRecord& cut = outcome.Cuts.back();
  IndexedMesh discarded;
  for (const KnifePiece& piece : outcome.Pieces)
  {
    if (!piece.Kept)
    {
      const int offset = static_cast<int>(discarded.Points.size());
      discarded.Points.insert(discarded.Points.end(), piece.Mesh.Points.begin(),
                              piece.Mesh.Points.end());
      for (auto t : piece.Mesh.Triangles)
      {
        discarded.Triangles.push_back({ t[0] + offset, t[1] + offset, t[2] + offset });
      }
    }
  }
  // Samples every 2 % of the path, leaving out the first and last fifth (the blade entering
  // and the finishing rule, where the layer thins by design).
  const Polyline2& path = cut.Path;
  double length = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k)
  {
    length += std::hypot(path[k][0] - path[k - 1][0], path[k][1] - path[k - 1][1]);
  }
  double worst = 0.0;
  int measured = 0;
  for (double f = 0.2; f <= 0.8 + 1e-9; f += 0.02)
  {
    const Point2 p = KnifePath::PointAt(path, f * length);
    const Point2 q = KnifePath::PointAt(path, f * length + 1e-3 * length);
    const double tx = q[0] - p[0], ty = q[1] - p[1], tn = std::hypot(tx, ty);
    // Outwards: towards the discarded layer, the side of the cut's positive normal X × t
    // = (-t_z, t_y) in knife (y, z) when the layer lies on side +1.
    const int side = outcome.Pieces.back().Side;
    const Point2 n{ -side * ty / tn, side * tx / tn };
    const double thickness = test::LayerThickness(discarded, cut.Frame, p, n, 3.0 * cut.R);
    worst = std::max(worst, std::abs(thickness - cut.R) / cut.R);
    ++measured;
  }
  return { worst, measured };
}

double KeptOverArea(const KnifeOutcome& outcome, bool kept)
{
  double best = 0.0;
  for (const KnifePiece& piece : outcome.Pieces)
  {
    if (piece.Kept == kept)
    {
      best = std::max(best, test::VolumeOverArea(piece.Mesh));
    }
  }
  return best;
}

TEST(KnifePath, NormalModeCutsStraight)
{
  const SolidMesh sphere = SolidMesh::FromIndexedMesh(test::ScenarioSphere(), "sphere");
  const KnifeOutcome outcome = ReplayKnifeScript(sphere, test::SphereSliceScript(), "slice");
  ASSERT_EQ(outcome.Cuts.size(), 1u);
  const KnifeCutRecord& cut = outcome.Cuts[0];
  EXPECT_EQ(cut.Mode, "normal");
  ASSERT_EQ(outcome.Pieces.size(), 2u);
  ExpectClosedAndAddingUp(outcome);
  // The cap is planar: the knife's x-y plane through where it was put (world x = 0.4).
  for (const KnifePiece& piece : outcome.Pieces)
  {
    int caps = 0;
    for (std::size_t t = 0; t < piece.Mesh.Triangles.size(); ++t)
    {
      if (piece.Mesh.Patches[t] == CapPatch)
      {
        ++caps;
        for (int v : piece.Mesh.Triangles[t])
        {
          EXPECT_NEAR(cut.Frame.ToLocal(piece.Mesh.Points[v])[2], 0.0, 1e-12);
          EXPECT_NEAR(piece.Mesh.Points[v][0], 0.4, 1e-3);
        }
      }
    }
    EXPECT_GT(caps, 10);
  }
  // The smaller side, the cap of height 0.6 (pi h^2 (3 - h) / 3 on the unit sphere), is
  // thrown away.
  const KnifePiece& thrown = outcome.Pieces[1];
  EXPECT_FALSE(thrown.Kept);
  EXPECT_TRUE(outcome.Pieces[0].Kept);
  EXPECT_NEAR(thrown.Volume, Pi * 0.36 * 2.4 / 3.0, 0.01 * thrown.Volume);
}

TEST(KnifePath, SkinPeelOnASphereKeepsTheLayerAtR)
{
  const SolidMesh sphere = SolidMesh::FromIndexedMesh(test::ScenarioSphere(), "sphere");
  const KnifeOutcome outcome = ReplayKnifeScript(sphere, test::SpherePeelScript(0.15, 1.2), "peel");
  const KnifeCutRecord& cut = outcome.Cuts.back();
  EXPECT_EQ(cut.Mode, "skin-peel");
  // r: the blade's depth under the outline seen along the view's up, 0.75 - 0.6 on the sphere.
  EXPECT_NEAR(cut.R, 0.15, 0.05 * 0.15);
  // On the unit sphere the tangent of the eroded circle leaves within 4r (sqrt(2r - r^2) < 4r).
  EXPECT_TRUE(cut.FinishedStraight);
  ExpectClosedAndAddingUp(outcome);
  const auto [worst, measured] = WorstThicknessError(outcome);
  EXPECT_GE(measured, 25);
  EXPECT_LT(worst, 0.2);
  // The thinner part (the layer) is the one thrown away.
  EXPECT_LT(KeptOverArea(outcome, false), 0.5 * KeptOverArea(outcome, true));
  // The path has a length: the blade followed the outline about 1.2 world units.
  EXPECT_GT(cut.PathLength, 1.2);
}

TEST(KnifePath, SkinPeelFinishesWithAnArcOfRadiusR)
{
  const SolidMesh sphere = SolidMesh::FromIndexedMesh(test::ScenarioSphere(), "sphere");
  // r = 0.08: the eroded circle's tangent would run sqrt(2r - r^2) = 0.39 > 4r inside.
  const KnifeOutcome outcome = ReplayKnifeScript(sphere, test::SpherePeelScript(0.08, 1.0), "peel");
  const KnifeCutRecord& cut = outcome.Cuts.back();
  EXPECT_EQ(cut.Mode, "skin-peel");
  EXPECT_NEAR(cut.R, 0.08, 0.05 * 0.08);
  EXPECT_FALSE(cut.FinishedStraight);
  ExpectClosedAndAddingUp(outcome);
  EXPECT_GE(outcome.Pieces.size(), 2u);
  // Smooth from the release on: no turn between consecutive resampled segments of the swept
  // path beyond 15 degrees (the arc of radius r turns 90 degrees over 0.5 pi r, about 17
  // segments of 4 pixels at r = 0.08 and 2 / 511 per pixel).
  const Polyline2& swept = cut.Swept;
  std::size_t from = 0;
  for (std::size_t k = 0; k < swept.size(); ++k)
  {
    if (std::hypot(swept[k][0] - cut.Release[0], swept[k][1] - cut.Release[1]) <
        std::hypot(swept[from][0] - cut.Release[0], swept[from][1] - cut.Release[1]))
    {
      from = k;
    }
  }
  ASSERT_GT(from, 2u);
  int turns = 0;
  double turned = 0.0;
  for (std::size_t k = from; k + 1 < swept.size(); ++k)
  {
    const double a = std::atan2(swept[k][1] - swept[k - 1][1], swept[k][0] - swept[k - 1][0]);
    const double b = std::atan2(swept[k + 1][1] - swept[k][1], swept[k + 1][0] - swept[k][0]);
    double turn = std::abs(b - a);
    turn = std::min(turn, 2 * Pi - turn);
    EXPECT_LT(turn, 15.0 * Pi / 180.0) << "at " << k;
    turned += turn;
    ++turns;
  }
  EXPECT_GE(turns, 5);
  // The arc turns the blade by up to a quarter turn (less when it leaves the model first).
  EXPECT_GT(turned, 20.0 * Pi / 180.0);
  EXPECT_LT(turned, 0.5 * Pi + 0.1);
  const auto [worst, measured] = WorstThicknessError(outcome);
  EXPECT_LT(worst, 0.2);
}

TEST(KnifePath, SkinPeelOnThePepper)
{
  const IndexedMesh pepper = test::LoadPepper();
  const std::string scriptPath = FindDataFile("Knife/pepper-peel.json");
  if (pepper.Points.empty() || scriptPath.empty())
  {
    GTEST_SKIP() << "pepper.ply (../shared/data) or Data/Knife/pepper-peel.json is absent";
  }
  const SolidMesh solid = SolidMesh::FromIndexedMesh(pepper, "pepper.ply");
  const KnifeOutcome outcome =
    ReplayKnifeScript(solid, ReadKnifeScript(scriptPath), "pepper-peel.json");
  const KnifeCutRecord& cut = outcome.Cuts.back();
  EXPECT_EQ(cut.Mode, "skin-peel");
  ExpectClosedAndAddingUp(outcome);
  const auto [worst, measured] = WorstThicknessError(outcome);
  EXPECT_GE(measured, 25);
  EXPECT_LT(worst, 0.2);
  EXPECT_LT(KeptOverArea(outcome, false), 0.5 * KeptOverArea(outcome, true));
}

/// Total length of the edges of a mesh's cap triangles that only one cap triangle has: the
/// cap's border, where the cut met the surface.
double CapBorderLength(const IndexedMesh& mesh)
{
  std::map<std::pair<int, int>, int> count;
  for (std::size_t t = 0; t < mesh.Triangles.size(); ++t)
  {
    if (mesh.Patches[t] != CapPatch)
    {
      continue;
    }
    for (int e = 0; e < 3; ++e)
    {
      const int a = mesh.Triangles[t][e], b = mesh.Triangles[t][(e + 1) % 3];
      ++count[{ std::min(a, b), std::max(a, b) }];
    }
  }
  double length = 0.0;
  for (const auto& [edge, n] : count)
  {
    if (n == 1)
    {
      length += Norm(Sub(mesh.Points[edge.first], mesh.Points[edge.second]));
    }
  }
  return length;
}

TEST(KnifePath, PreviewIsTheCurveTheCutMakes)
{
  const IndexedMesh mesh = test::ScenarioSphere();
  const SolidMesh sphere = SolidMesh::FromIndexedMesh(mesh, "sphere");
  const KnifeOutcome outcome = ReplayKnifeScript(sphere, test::SphereSliceScript(), "slice");
  const KnifeCutRecord& cut = outcome.Cuts[0];
  const KnifePreview preview(mesh, cut.Frame);
  const auto section = preview.Section(cut.Swept);
  ASSERT_GT(section.size(), 50u);
  double length = 0.0;
  for (const auto& s : section)
  {
    length += Norm(Sub(s[1], s[0]));
    for (const Vec3& p : s)
    {
      EXPECT_NEAR(cut.Frame.ToLocal(p)[2], 0.0, 1e-12); // on the plane of the cut
      EXPECT_NEAR(Norm(p), 1.0, 2e-3);                  // on the sphere (its facets)
    }
  }
  // The circle of radius sqrt(1 - 0.4^2) on the unit sphere, to the facets' resolution, and
  // exactly the border of the cap the cut made (the same intersections, corefined).
  EXPECT_NEAR(length, 2 * Pi * std::sqrt(0.84), 0.01 * length);
  EXPECT_NEAR(length, CapBorderLength(outcome.Pieces[0].Mesh), 1e-9 * length);
}

TEST(KnifePath, ASliceThroughATorusGetsEveryCap)
{
  // A torus about z (tube 0.3 around a circle of 1), the knife put on the top of its tube at
  // (0, 1, 0.3) from above: its plane x = 0 crosses both arms, so each half has two caps.
  const SolidMesh torus = SolidMesh::FromIndexedMesh(test::Torus(1.0, 0.3, 96, 32), "torus");
  const Camera camera = test::ScenarioCamera();
  test::Gestures g(camera);
  const Vec3 top{ 0.0, 1.0, 0.3 };
  const Point2 click = test::Display(camera, top);
  g.Click(click[0], click[1]);
  g.Drag(KnifeButton::Right, 300, 300, 30, 300, 10.0);
  const Point2 start = test::Display(RotateView(camera, -270.0, 0.0), top);
  g.Drag(KnifeButton::Left, start[0], start[1], start[0] + 200, start[1]);
  const KnifeOutcome outcome = ReplayKnifeScript(torus, g.Script, "torus");
  EXPECT_EQ(outcome.Cuts.back().Mode, "normal");
  ASSERT_EQ(outcome.Pieces.size(), 2u);
  ExpectClosedAndAddingUp(outcome);
  for (const KnifePiece& piece : outcome.Pieces)
  {
    EXPECT_EQ(test::CapComponents(piece.Mesh), 2);
    // Two discs of radius 0.3 (to the polygon's resolution).
    EXPECT_NEAR(test::CapArea(piece.Mesh), 2 * Pi * 0.09, 0.01 * 2 * Pi * 0.09);
  }
}
}

