// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The sketch operations on their acceptance scenarios (dissertation, chapter 3).
#include "pvgError.h"
#include "pvgMeshTopology.h"
#include "pvgSketchCreate.h"
#include "pvgSketchCut.h"
#include "pvgSketchModel.h"
#include "pvgSketchScript.h"
#include "pvgSketchStrokes.h"

#include <vtkPolyData.h>

#include <gtest/gtest.h>

using namespace pvg::sketchtest;

namespace
{
void Replay(pvg::SketchModel& model, const pvg::SketchScript& script)
{
  model.Reset(script.Size);
  for (const pvg::SketchOperation& op : script.Operations)
  {
    pvg::RunSketchOperation(model, op);
  }
}

std::uint8_t At(const pvg::SketchModel& model, double x, double y, double z)
{
  return model.Grid().AtWorld({ x, y, z });
}
}

TEST(SketchCreate, MedialAxisIsThinAndBallsFillTheRegion)
{
  const pvg::Stroke circle = Circle(Front(), { 0, 0, 0 }, 0.6);
  const pvg::InflatedRegion shape = pvg::InflateContours({ circle });
  std::size_t region = 0, axis = 0;
  for (std::size_t i = 0; i < shape.Region.Values.size(); ++i)
  {
    region += shape.Region.Values[i];
    axis += shape.Axis.Values[i];
  }
  EXPECT_GT(region, 60000u);     // pi * 150^2 pixels
  EXPECT_LT(axis * 100, region); // a few pixels about the centre
  // A disc's maximal ball is at its centre, radius 150 px: the height there is its radius.
  EXPECT_NEAR(shape.MaxHeight, 150.0, 2.0);
  EXPECT_NEAR(shape.Height(300, 300), 150.0, 2.0);
  EXPECT_NEAR(shape.Height(300 + 120, 300), 90.0, 3.0); // sqrt(150^2 - 120^2)
}

TEST(SketchCreate, SphereFromACircle)
{
  pvg::SketchModel model(128);
  model.Create({ Circle(Front(), { 0, 0, 0 }, 0.6) });
  EXPECT_EQ(At(model, 0, 0, 0), pvg::VoxelActive);
  EXPECT_EQ(At(model, 0, 0, 0.55), pvg::VoxelActive);
  EXPECT_EQ(At(model, 0, 0, 0.65), pvg::VoxelEmpty);
  EXPECT_EQ(At(model, 0.65, 0, 0), pvg::VoxelEmpty);
  const pvg::MeshTopology topology = pvg::MeasureTopology(model.Surface());
  EXPECT_EQ(topology.Components, 1u);
  EXPECT_TRUE(topology.Closed);
  EXPECT_EQ(topology.Euler, 2);
}

TEST(SketchCreate, TwoNestedCirclesGiveATorus)
{
  for (bool perspective : { false, true })
  {
    pvg::SketchModel model;
    Replay(model, TorusScript(256, perspective));
    const pvg::MeshTopology topology = pvg::MeasureTopology(model.Surface());
    EXPECT_EQ(topology.Components, 1u) << "perspective " << perspective;
    EXPECT_TRUE(topology.Closed);
    EXPECT_EQ(topology.Euler, 0);                      // genus 1
    EXPECT_EQ(At(model, 0, 0, 0), pvg::VoxelEmpty);    // the hole
    EXPECT_EQ(At(model, 0.5, 0, 0), pvg::VoxelActive); // the tube's centre
  }
}

TEST(SketchCreate, RejectsOpenAndSelfCrossingContours)
{
  pvg::SketchModel model(64);
  pvg::Stroke open = Circle(Front(), { 0, 0, 0 }, 0.5);
  open.Points.resize(open.Points.size() / 2);
  open.Closed = false;
  EXPECT_THROW(model.Create({ open }), pvg::InputError);
  const pvg::Stroke eight = Project(
    Front(), { { -0.5, -0.5, 0 }, { 0.5, 0.5, 0 }, { 0.5, -0.5, 0 }, { -0.5, 0.5, 0 } }, true);
  EXPECT_THROW(model.Create({ eight }), pvg::InputError);
  EXPECT_EQ(model.Grid().Count(pvg::VoxelActive), 0u);
  EXPECT_FALSE(model.Grid().CanUndo());
}

TEST(SketchCut, RemovesTheLeftOfTheStroke)
{
  pvg::SketchModel model;
  Replay(model, CutScript(128));
  EXPECT_EQ(At(model, -0.3, 0, 0), pvg::VoxelEmpty);
  EXPECT_EQ(At(model, 0.15, 0.3, 0), pvg::VoxelEmpty);
  EXPECT_EQ(At(model, 0.3, 0, 0), pvg::VoxelActive);
  const pvg::MeshTopology topology = pvg::MeasureTopology(model.Surface());
  EXPECT_EQ(topology.Components, 1u);
  EXPECT_TRUE(topology.Closed);
  // The facing camera looks at the cut face from the removed side (-x).
  const pvg::Camera facing = pvg::CameraFacingCut(CutScript(128).Operations[1].First);
  EXPECT_LT(facing.Position[0], -4.0);
}

TEST(SketchCut, MissingTheModelThrowsAndChangesNothing)
{
  pvg::SketchModel model;
  Replay(model, CutScript(64));
  model.Undo();
  const auto before = model.Grid().Data();
  // A stroke far left of the sphere, going down: its left (+x... the sphere) -- going up
  // instead keeps the sphere on the right.
  const pvg::Stroke miss = Project(Front(), { { -0.9, -1.0, 0 }, { -0.9, 1.0, 0 } }, false);
  EXPECT_THROW(model.Cut(miss), pvg::InputError);
  EXPECT_EQ(model.Grid().Data(), before);
  EXPECT_EQ(model.Grid().UndoHistory().size(), 1u);
}

TEST(SketchDeactivate, HidesTheSideTheTailPointsToUntilReactivated)
{
  pvg::SketchModel model;
  pvg::SketchScript script = HollowSphereScript(128);
  model.Reset(128);
  pvg::RunSketchOperation(model, script.Operations[0]);
  pvg::RunSketchOperation(model, script.Operations[1]);
  EXPECT_EQ(At(model, 0.3, 0, 0), pvg::VoxelDeactivated);
  EXPECT_EQ(At(model, -0.3, 0, 0), pvg::VoxelActive);
  EXPECT_GT(pvg::MeasureTopology(model.DeactivatedSurface()).Triangles, 0u);
  pvg::Stroke straight = script.Operations[1].First;
  straight.Points.resize(straight.Points.size() - 8);
  EXPECT_THROW(model.Deactivate(straight), pvg::InputError); // no corner
  model.Reactivate();
  EXPECT_EQ(At(model, 0.3, 0, 0), pvg::VoxelActive);
  EXPECT_EQ(model.Grid().Count(pvg::VoxelDeactivated), 0u);
  EXPECT_THROW(model.Reactivate(), pvg::InputError);
}

TEST(SketchExtrude, OutwardAddsAndInwardDigs)
{
  pvg::SketchModel model;
  Replay(model, ExtrudeScript(128, false));
  EXPECT_EQ(model.Grid().UndoHistory().size(), 2u);
  EXPECT_EQ(At(model, 0, 0, 0.7), pvg::VoxelActive);
  EXPECT_EQ(At(model, 0, 0.25, 0.6), pvg::VoxelEmpty);
  pvg::MeshTopology topology = pvg::MeasureTopology(model.Surface());
  EXPECT_EQ(topology.Components, 1u);
  EXPECT_TRUE(topology.Closed);
  EXPECT_EQ(topology.Euler, 2);
  const std::size_t added = model.Grid().UndoHistory().back().ChangedVoxels();

  Replay(model,
         ExtrudeScript(256, true)); // at 256 the cap above the contour is thicker than 2 voxels
  EXPECT_EQ(At(model, 0, 0, 0.3), pvg::VoxelEmpty);
  EXPECT_EQ(At(model, 0, 0.3, 0.3), pvg::VoxelActive);
  topology = pvg::MeasureTopology(model.Surface());
  EXPECT_EQ(topology.Components, 1u);
  EXPECT_EQ(topology.Euler, 2);
  EXPECT_GT(added, 1000u);
}

TEST(SketchExtrude, DepthControlStopsBeforeTheFarWallUnlessPiercing)
{
  pvg::SketchModel model;
  Replay(model, ExtrudeScript(128, true, 1.2, false));
  EXPECT_EQ(At(model, 0, 0, 0), pvg::VoxelEmpty);
  EXPECT_EQ(At(model, 0, 0, -0.47), pvg::VoxelActive); // the far wall stays
  pvg::MeshTopology topology = pvg::MeasureTopology(model.Surface());
  EXPECT_EQ(topology.Euler, 2);
  Replay(model, ExtrudeScript(128, true, 1.2, true));
  EXPECT_EQ(At(model, 0, 0, -0.47), pvg::VoxelEmpty);
  topology = pvg::MeasureTopology(model.Surface());
  EXPECT_EQ(topology.Components, 1u);
  EXPECT_EQ(topology.Euler, 0); // pierced: a hole through
}

TEST(SketchExtrude, NoSurfaceUnderTheContourThrows)
{
  pvg::SketchModel model;
  Replay(model, ExtrudeScript(64, false));
  model.Undo();
  const auto before = model.Grid().Data();
  pvg::SketchOperation op = ExtrudeScript(64, false).Operations[1];
  op.First = Circle(Front(), { 0.8, 0.8, 0 }, 0.1); // beside the sphere
  EXPECT_THROW(pvg::RunSketchOperation(model, op), pvg::InputError);
  op = ExtrudeScript(64, false).Operations[1];
  op.Second = op.First; // a silhouette drawn in the contour's own view
  EXPECT_THROW(pvg::RunSketchOperation(model, op), pvg::InputError);
  EXPECT_EQ(model.Grid().Data(), before);
}

TEST(SketchExtrude, LoopOnACutFaceMakesAHollowSphere)
{
  pvg::SketchModel model;
  Replay(model, HollowSphereScript(128));
  EXPECT_EQ(At(model, 0, 0, 0), pvg::VoxelEmpty);
  EXPECT_EQ(At(model, 0.2, 0, 0), pvg::VoxelEmpty); // the cavity reaches into the deactivated half
  EXPECT_EQ(At(model, 0.5, 0, 0), pvg::VoxelActive);
  EXPECT_EQ(At(model, -0.5, 0, 0), pvg::VoxelActive);
  const pvg::MeshTopology topology = pvg::MeasureTopology(model.Surface());
  EXPECT_EQ(topology.Components, 2u);
  EXPECT_TRUE(topology.Closed);
  ASSERT_EQ(topology.ComponentEuler.size(), 2u);
  EXPECT_EQ(topology.ComponentEuler[0], 2);
  EXPECT_EQ(topology.ComponentEuler[1], 2);
}

TEST(SketchSweep, DoubleContourAlongAPathGivesATube)
{
  pvg::SketchModel model;
  Replay(model, TubeScript(128));
  EXPECT_EQ(At(model, 0, 0, 0), pvg::VoxelEmpty);       // hollow along the path
  EXPECT_EQ(At(model, 0, 0, -0.8), pvg::VoxelEmpty);    // still hollow beyond the sphere
  EXPECT_EQ(At(model, 0.2, 0, -0.8), pvg::VoxelActive); // the tube's wall out there
  EXPECT_EQ(At(model, 0.4, 0, 0), pvg::VoxelActive);    // the sphere
  const pvg::MeshTopology topology = pvg::MeasureTopology(model.Surface());
  EXPECT_EQ(topology.Components, 1u);
  EXPECT_TRUE(topology.Closed);
  EXPECT_EQ(topology.Euler, 0); // a tube through the ball
}

TEST(SketchHistory, UndoRestoresEveryStepBitForBit)
{
  pvg::SketchModel model;
  const pvg::SketchScript script = HollowSphereScript(96);
  model.Reset(96);
  std::vector<std::vector<std::uint8_t>> states{ model.Grid().Data() };
  for (const auto& op : script.Operations)
  {
    pvg::RunSketchOperation(model, op);
    states.push_back(model.Grid().Data());
  }
  model.Surface();
  for (std::size_t s = states.size() - 1; s-- > 0;)
  {
    ASSERT_TRUE(model.Undo());
    EXPECT_EQ(model.Grid().Data(), states[s]) << "after undoing step " << s + 1;
  }
  EXPECT_EQ(pvg::MeasureTopology(model.Surface()).Triangles, 0u);
  for (std::size_t s = 1; s < states.size(); ++s)
  {
    ASSERT_TRUE(model.Redo());
    EXPECT_EQ(model.Grid().Data(), states[s]);
  }
  EXPECT_EQ(pvg::MeasureTopology(model.Surface()).Components, 2u);
}
