// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Brick-level shortcuts of the sketch operations (issue 15): create, deactivate and reactivate
// classify each brick before touching a voxel (wholly inside: a fill, a uniform diff; wholly
// outside: not read). They must give exactly the voxels of the per-voxel rule, which these
// tests evaluate independently for every voxel of the grid, and the marching cubes of the
// surface must give the triangles vtkFlyingEdges3D gives.
#include "pvgMeshTopology.h"
#include "pvgSketchCreate.h"
#include "pvgSketchCut.h"
#include "pvgSketchMarch.h"
#include "pvgSketchModel.h"
#include "pvgSketchProjection.h"
#include "pvgSketchStrokes.h"

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace pvg::sketchtest;

namespace
{
// Create's rule for one voxel, from the public pieces (InflateContours, the camera frame).
std::vector<std::uint8_t> CreateByVoxel(const pvg::SketchGrid& grid,
                                        const std::vector<pvg::Stroke>& contours)
{
  const pvg::InflatedRegion shape = pvg::InflateContours(contours);
  const pvg::CameraFrame frame(contours[0].Camera);
  const double focal = frame.Depth(contours[0].Camera.FocalPoint);
  const double scale = frame.WorldPerPixel(focal);
  const double maxHalf = shape.MaxHeight * scale;
  const pvg::VoxelCameraMap map(grid, frame);
  std::vector<std::uint8_t> out = grid.Data();
  const int n = grid.Size();
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        std::uint8_t& v = out[grid.Offset(i, j, k)];
        const pvg::Vec3 c = map.At(i, j, k);
        if (v != pvg::VoxelEmpty || c[2] <= 0.0)
        {
          continue;
        }
        const double dz = std::abs(c[2] - focal);
        if (dz >= maxHalf)
        {
          continue;
        }
        const auto s = frame.ProjectCameraCoordinates(c[0], c[1], c[2]);
        if (dz < shape.Height.Interpolate(s[0], s[1], 0.0) * scale)
        {
          v = pvg::VoxelActive;
        }
      }
  return out;
}

std::size_t Differences(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b)
{
  std::size_t d = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    d += a[i] != b[i];
  }
  return d;
}
}

TEST(SketchBricks, CreateGivesExactlyThePerVoxelRule)
{
  // A ball, a torus (nested contours), and an ellipse seen in perspective from an oblique
  // view over a grid already holding a ball (create adds only where the grid is empty).
  pvg::SketchGrid grid(96);
  const std::vector<std::vector<pvg::Stroke>> cases = {
    { Circle(Front(), { 0.1, -0.05, 0 }, 0.5) },
    { Circle(Side(), { 0, 0, 0 }, 0.7), Circle(Side(), { 0, 0, 0 }, 0.3) },
    { Ellipse(ViewFrom({ 1.0, 0.7, 0.8 }, { 0, 1, 0 }, true), { 0.3, 0.5, 0.2 }, 0.6, 0.3) }
  };
  for (const auto& contours : cases)
  {
    const std::vector<std::uint8_t> expected = CreateByVoxel(grid, contours);
    const std::vector<std::uint8_t> before = grid.Data();
    const std::size_t changed = pvg::ApplyCreate(grid, contours);
    EXPECT_GT(changed, 1000u);
    EXPECT_EQ(Differences(grid.Data(), expected), 0u);
    EXPECT_EQ(changed, Differences(before, expected));
  }
  // Undo goes back through the uniform diffs bit for bit.
  for (int i = 0; i < 3; ++i)
  {
    // The creates above ran outside an operation: each is its own history entry.
    ASSERT_TRUE(grid.Undo());
  }
  EXPECT_EQ(grid.Count(pvg::VoxelActive), 0u);
  ASSERT_TRUE(grid.Redo());
  EXPECT_GT(grid.Count(pvg::VoxelActive), 0u);
}

TEST(SketchBricks, UniformBricksKeepHistorySmallAndCountsExact)
{
  pvg::SketchModel model(128);
  const std::size_t changed = model.Create({ Circle(Front(), { 0, 0, 0 }, 0.8) });
  // Bricks wholly inside the ball are one record each, not 4096 two-byte words: at 128^3 a
  // third of the changed voxels lie in such bricks (1.17 bytes a voxel; 2.01 before).
  EXPECT_LT(model.Grid().HistoryBytes(), 3 * changed / 2);
  EXPECT_EQ(model.Grid().UndoHistory().back().ChangedVoxels(), changed);
  EXPECT_EQ(model.Grid().Count(pvg::VoxelActive), changed);
  std::size_t counted = 0;
  for (int b = 0; b < model.Grid().BrickCount(); ++b)
  {
    counted += std::size_t(model.Grid().BrickStateCount(b, pvg::VoxelActive));
  }
  EXPECT_EQ(counted, changed);
  // And the surface of a filled ball is still one closed sphere.
  const pvg::MeshTopology topology = pvg::MeasureTopology(model.Surface());
  EXPECT_EQ(topology.Components, 1u);
  EXPECT_TRUE(topology.Closed);
  EXPECT_EQ(topology.Euler, 2);
}

TEST(SketchBricks, DeactivateAndReactivateGiveExactlyThePerVoxelRule)
{
  pvg::SketchModel model(96);
  model.Create({ Circle(Front(), { 0, 0, 0 }, 0.8) });
  const pvg::SketchScript script = HollowSphereScript(96, 0.8, 90.0);
  const pvg::Stroke& stroke = script.Operations[1].First;
  const pvg::DeactivateGesture gesture = pvg::ReadDeactivateGesture(stroke);
  const pvg::Mask2 region = pvg::LeftOfStroke(model.Grid(), gesture.Body);
  const pvg::CameraFrame frame(stroke.Camera);
  const pvg::VoxelCameraMap map(model.Grid(), frame);
  const std::uint8_t hit = gesture.LeftSide ? 1 : 0;
  std::vector<std::uint8_t> expected = model.Grid().Data();
  const int n = model.Grid().Size();
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        std::uint8_t& v = expected[model.Grid().Offset(i, j, k)];
        const pvg::Vec3 c = map.At(i, j, k);
        if (v != pvg::VoxelActive || c[2] <= 0.0)
        {
          continue;
        }
        const auto s = frame.ProjectCameraCoordinates(c[0], c[1], c[2]);
        if (region.Lookup(s[0], s[1], 1 - hit) == hit)
        {
          v = pvg::VoxelDeactivated;
        }
      }
  const std::vector<std::uint8_t> before = model.Grid().Data();
  model.Deactivate(stroke);
  EXPECT_EQ(Differences(model.Grid().Data(), expected), 0u);
  EXPECT_GT(model.Grid().Count(pvg::VoxelDeactivated), 100000u);
  model.Reactivate();
  EXPECT_EQ(Differences(model.Grid().Data(), before), 0u);
  model.Undo();
  EXPECT_EQ(Differences(model.Grid().Data(), expected), 0u);
  model.Undo();
  EXPECT_EQ(Differences(model.Grid().Data(), before), 0u);
}

TEST(SketchBricks, MarchingCubesMatchesFlyingEdges)
{
  // A random smooth-ish field over a brick-sized box (and a binary one, the ambiguous cases):
  // the same number of triangles and points as vtkFlyingEdges3D, and a closed surface where
  // the box's border is below the level.
  std::mt19937 random(7);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (int trial = 0; trial < 2; ++trial)
  {
    const int d[3] = { 19, 18, 17 };
    std::vector<float> values(std::size_t(d[0]) * d[1] * d[2], 0.0f);
    for (int k = 1; k + 1 < d[2]; ++k)
      for (int j = 1; j + 1 < d[1]; ++j)
        for (int i = 1; i + 1 < d[0]; ++i)
        {
          const float v = unit(random);
          values[(std::size_t(k) * d[1] + j) * d[0] + i] = trial == 0 ? v : (v > 0.5f ? 1.f : 0.f);
        }
    pvg::MarchedBox marched;
    pvg::MarchBox(values.data(), d, 0.49f, marched);

    vtkNew<vtkImageData> image;
    image->SetDimensions(d[0], d[1], d[2]);
    vtkNew<vtkFloatArray> scalars;
    scalars->SetNumberOfTuples(vtkIdType(values.size()));
    std::copy(values.begin(), values.end(), scalars->GetPointer(0));
    image->GetPointData()->SetScalars(scalars);
    vtkNew<vtkFlyingEdges3D> contour;
    contour->SetInputData(image);
    contour->SetValue(0, 0.49);
    contour->ComputeNormalsOff();
    contour->Update();
    EXPECT_EQ(vtkIdType(marched.Triangles.size() / 3), contour->GetOutput()->GetNumberOfPolys());
    EXPECT_EQ(vtkIdType(marched.Points.size() / 3), contour->GetOutput()->GetNumberOfPoints());

    vtkNew<vtkPolyData> mesh;
    vtkNew<vtkPoints> points;
    for (std::size_t p = 0; p < marched.Points.size(); p += 3)
    {
      points->InsertNextPoint(&marched.Points[p]);
    }
    vtkNew<vtkCellArray> cells;
    for (std::size_t t = 0; t < marched.Triangles.size(); t += 3)
    {
      const vtkIdType ids[3] = { marched.Triangles[t], marched.Triangles[t + 1],
                                 marched.Triangles[t + 2] };
      cells->InsertNextCell(3, ids);
    }
    mesh->SetPoints(points);
    mesh->SetPolys(cells);
    EXPECT_TRUE(pvg::MeasureTopology(mesh).Closed) << "trial " << trial;
  }
}
