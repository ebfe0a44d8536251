// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Sketch gestures as hands draw them (issue 15) and bounded work on wild strokes (issue 9).
#include "pvgError.h"
#include "pvgMeshTopology.h"
#include "pvgSketchCut.h"
#include "pvgSketchModel.h"
#include "pvgSketchScript.h"
#include "pvgSketchStrokes.h"

#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

using namespace pvg::sketchtest;

namespace
{
double Seconds(std::chrono::steady_clock::time_point since)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}
}

TEST(SketchGestures, RightAngleAndHookDeactivateTheSideOfTheTail)
{
  // The body is the same vertical line; an "L" (90), a wide "L" (60) and hooks (120, 160).
  for (double turn : { 60.0, 90.0, 120.0, 160.0 })
  {
    const pvg::SketchScript script = HollowSphereScript(64, 0.6, turn);
    const pvg::DeactivateGesture gesture = pvg::ReadDeactivateGesture(script.Operations[1].First);
    EXPECT_TRUE(gesture.LeftSide) << turn << " degrees: +x is left of the body going down";
    pvg::SketchModel model(64);
    pvg::RunSketchOperation(model, script.Operations[0]);
    pvg::RunSketchOperation(model, script.Operations[1]);
    EXPECT_EQ(model.Grid().AtWorld({ 0.3, 0.0, 0.0 }), pvg::VoxelDeactivated) << turn;
    EXPECT_EQ(model.Grid().AtWorld({ -0.3, 0.0, 0.0 }), pvg::VoxelActive) << turn;
  }
  // A plain line is a cut, and refused as a deactivation.
  pvg::Stroke line = HollowSphereScript(64).Operations[1].First;
  line.Points.resize(line.Points.size() - 8);
  EXPECT_FALSE(pvg::DetectEndCorner(line.Points).Found);
  pvg::SketchModel model(64);
  pvg::RunSketchOperation(model, HollowSphereScript(64).Operations[0]);
  EXPECT_THROW(model.Deactivate(line), pvg::InputError);
}

TEST(SketchGestures, HollowSphereFromARightAngleStrokeAtModellingSize)
{
  // The acceptance case at both sizes of issue 15: a ball from a circle of radius 0.8 (a
  // quarter of the grid and more), an "L" deactivation, a loop on the cut face, reactivate:
  // two closed surfaces, one inside the other. The surfaces are updated brick by brick after
  // every operation, as the display does, and merged at the end.
  for (int size : { 256, 400 })
  {
    SCOPED_TRACE(size);
    const pvg::SketchScript script = HollowSphereScript(size, 0.8, 90.0);
    pvg::SketchModel model(size);
    for (const pvg::SketchOperation& op : script.Operations)
    {
      pvg::RunSketchOperation(model, op);
      model.UpdateSurfaces();
    }
    const double filled = double(model.Grid().Count(pvg::VoxelActive)) / std::pow(size, 3.0);
    EXPECT_GT(filled, 0.2);
    EXPECT_EQ(model.Grid().AtWorld({ 0.0, 0.0, 0.0 }), pvg::VoxelEmpty);
    EXPECT_EQ(model.Grid().AtWorld({ 0.6, 0.0, 0.0 }), pvg::VoxelActive);
    EXPECT_EQ(model.Grid().AtWorld({ -0.6, 0.0, 0.0 }), pvg::VoxelActive);
    EXPECT_EQ(model.Grid().Count(pvg::VoxelDeactivated), 0u);
    vtkSmartPointer<vtkPolyData> surface = model.Surface();
    const pvg::MeshTopology topology = pvg::MeasureTopology(surface);
    EXPECT_EQ(topology.Components, 2u);
    EXPECT_TRUE(topology.Closed);
    ASSERT_EQ(topology.ComponentEuler.size(), 2u);
    EXPECT_EQ(topology.ComponentEuler[0], 2);
    EXPECT_EQ(topology.ComponentEuler[1], 2);
    // One inside the other: the cavity's surface lies within the ball's bounds.
    double bounds[6];
    surface->GetBounds(bounds);
    EXPECT_NEAR(bounds[1], 0.8, 0.02);
    EXPECT_NEAR(bounds[0], -0.8, 0.02);
  }
}

TEST(SketchGestures, SweepPathFarOffScreenIsBounded)
{
  // Issue 9: a sweep path with one point at (20000, 5000) in a 600 x 600 window ran over 120 s.
  // The path is cut where it leaves the disc that holds the cube, and the lateral field is
  // built segment by segment, so it takes about as long as a path inside the window.
  pvg::SketchScript script = TubeScript(128);
  pvg::SketchOperation sweep = script.Operations[1];
  sweep.First.Points.back() = { 20000.0, 5000.0 };
  pvg::SketchModel model(128);
  pvg::RunSketchOperation(model, script.Operations[0]);
  const auto start = std::chrono::steady_clock::now();
  const pvg::SketchOutcome outcome = pvg::RunSketchOperation(model, sweep);
  EXPECT_LT(Seconds(start), 20.0);
  EXPECT_GT(outcome.Changed, 1000u);
  const pvg::MeshTopology topology = pvg::MeasureTopology(model.Surface());
  EXPECT_TRUE(topology.Closed);

  // Far points everywhere, and a path that starts far outside the cube: refused or bounded.
  pvg::Stroke wild = script.Operations[1].First;
  for (pvg::Point2& p : wild.Points)
  {
    p = { p[0] * 1e6, p[1] * -1e6 };
  }
  sweep.First = wild;
  const auto second = std::chrono::steady_clock::now();
  EXPECT_THROW(pvg::RunSketchOperation(model, sweep), pvg::InputError);
  EXPECT_LT(Seconds(second), 20.0);
}

TEST(SketchGestures, SweepResultUnchangedForAPathInsideTheWindow)
{
  // The bounded lateral field gives the tube the old full search gave: hollow along the path,
  // walls where they were (TestSketchOperations checks the topology).
  pvg::SketchModel model(128);
  for (const pvg::SketchOperation& op : TubeScript(128).Operations)
  {
    pvg::RunSketchOperation(model, op);
  }
  EXPECT_EQ(model.Grid().AtWorld({ 0.0, 0.0, -0.8 }), pvg::VoxelEmpty);
  EXPECT_EQ(model.Grid().AtWorld({ 0.2, 0.0, -0.8 }), pvg::VoxelActive);
  EXPECT_EQ(model.Grid().AtWorld({ 0.0, 0.2, 0.3 }), pvg::VoxelActive);
  EXPECT_EQ(model.Grid().AtWorld({ 0.0, 0.1, 0.3 }), pvg::VoxelEmpty);
}
