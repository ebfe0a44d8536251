// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The voxel grid's diffs, undo and dirty bricks, and the brick-local surface.
#include "pvgError.h"
#include "pvgMeshTopology.h"
#include "pvgSketchGrid.h"
#include "pvgSketchSurface.h"

#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <cmath>

namespace
{
std::size_t Ball(pvg::SketchGrid& grid, const pvg::Vec3& c, double r,
                 std::uint8_t state = pvg::VoxelActive)
{
  return grid.Modify(grid.All(), [&](int i, int j, int k, std::uint8_t old) -> std::uint8_t {
    const pvg::Vec3 p = grid.World(i, j, k);
    return pvg::Norm(pvg::Sub(p, c)) < r ? state : old;
  });
}
}

TEST(SketchGrid, SpansTheCubeAtAnySize)
{
  for (int n : { 16, 100, 256 })
  {
    const pvg::SketchGrid grid(n);
    EXPECT_DOUBLE_EQ(grid.World(0, 0, 0)[0], -1.0);
    EXPECT_NEAR(grid.World(n - 1, n - 1, n - 1)[2], 1.0, 1e-12);
    EXPECT_EQ(grid.BricksPerAxis(), (n + 15) / 16);
  }
  EXPECT_THROW(pvg::SketchGrid(8), pvg::InputError);
  EXPECT_THROW(pvg::SketchGrid(513), pvg::InputError);
}

TEST(SketchGrid, UndoRestoresBitForBitAndRedoReplays)
{
  pvg::SketchGrid grid(64);
  const auto empty = grid.Data();
  grid.BeginOperation("ball");
  const std::size_t changed = Ball(grid, { 0.1, 0.0, -0.2 }, 0.5);
  EXPECT_EQ(grid.EndOperation(), changed);
  const auto one = grid.Data();
  grid.BeginOperation("hollow");
  Ball(grid, { 0.1, 0.0, -0.2 }, 0.3, pvg::VoxelDeactivated);
  Ball(grid, { 0.1, 0.0, -0.2 }, 0.2, pvg::VoxelEmpty);
  grid.EndOperation();
  const auto two = grid.Data();
  ASSERT_EQ(grid.UndoHistory().size(), 2u);
  ASSERT_TRUE(grid.Undo());
  EXPECT_EQ(grid.Data(), one);
  ASSERT_TRUE(grid.Undo());
  EXPECT_EQ(grid.Data(), empty);
  EXPECT_FALSE(grid.Undo());
  ASSERT_TRUE(grid.Redo());
  ASSERT_TRUE(grid.Redo());
  EXPECT_EQ(grid.Data(), two);
  EXPECT_FALSE(grid.Redo());
}

TEST(SketchGrid, HistoryMemoryIsProportionalToChangedVoxels)
{
  pvg::SketchGrid grid(128);
  grid.BeginOperation("small");
  const std::size_t small = Ball(grid, { 0, 0, 0 }, 0.1);
  grid.EndOperation();
  const std::size_t smallBytes = grid.HistoryBytes();
  grid.BeginOperation("large");
  const std::size_t large = Ball(grid, { 0, 0, 0 }, 0.6);
  grid.EndOperation();
  const std::size_t largeBytes = grid.HistoryBytes() - smallBytes;
  ASSERT_GT(small, 100u);
  // Two bytes a voxel, plus a small per-brick overhead.
  EXPECT_LT(smallBytes, 2 * small + 64 * (small / 100 + 10));
  EXPECT_GE(largeBytes, 2 * large);
  EXPECT_LT(largeBytes, 3 * large);
  EXPECT_LT(grid.HistoryBytes(), grid.Data().size() / 2); // far from a copy of the grid
}

TEST(SketchGrid, CancelRollsBackAndDirtyBricksIncludeNeighbours)
{
  pvg::SketchGrid grid(64);
  grid.TakeDirtyBricks();
  const auto before = grid.Data();
  grid.BeginOperation("x");
  Ball(grid, { 0, 0, 0 }, 0.4);
  grid.CancelOperation();
  EXPECT_EQ(grid.Data(), before);
  EXPECT_FALSE(grid.CanUndo());
  grid.TakeDirtyBricks();
  // One voxel on the low face of brick (1, 1, 1): that brick and its low neighbours.
  grid.Modify({ { 16, 20, 20 }, { 16, 20, 20 } },
              [](int, int, int, std::uint8_t) -> std::uint8_t { return 1; });
  const auto dirty = grid.TakeDirtyBricks();
  const int b = grid.BricksPerAxis();
  EXPECT_EQ(dirty.size(), 2u);
  EXPECT_NE(std::find(dirty.begin(), dirty.end(), (1 * b + 1) * b + 1), dirty.end());
  EXPECT_NE(std::find(dirty.begin(), dirty.end(), (1 * b + 1) * b + 0), dirty.end());
  EXPECT_TRUE(grid.TakeDirtyBricks().empty());
}

TEST(SketchSurface, BallIsOneClosedSphereAcrossBricks)
{
  pvg::SketchGrid grid(96);
  Ball(grid, { 0.05, -0.1, 0.02 }, 0.55);
  pvg::SketchSurface surface;
  surface.Update(grid, grid.TakeDirtyBricks());
  const pvg::MeshTopology topology = pvg::MeasureTopology(surface.Mesh());
  EXPECT_EQ(topology.Components, 1u);
  EXPECT_TRUE(topology.Closed);
  EXPECT_EQ(topology.Euler, 2);
  // Its radius: points lie within a voxel of the sphere.
  vtkPolyData* mesh = surface.Mesh();
  double worst = 0.0;
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
  {
    double x[3];
    mesh->GetPoint(p, x);
    const double r = std::sqrt((x[0] - 0.05) * (x[0] - 0.05) + (x[1] + 0.1) * (x[1] + 0.1) +
                               (x[2] - 0.02) * (x[2] - 0.02));
    worst = std::max(worst, std::abs(r - 0.55));
  }
  EXPECT_LT(worst, grid.Spacing());
}

TEST(SketchSurface, TouchesTheGridBorderAndStaysClosed)
{
  pvg::SketchGrid grid(40);
  grid.Modify(grid.All(),
              [](int i, int, int, std::uint8_t) -> std::uint8_t { return i < 20 ? 1 : 0; });
  pvg::SketchSurface surface;
  surface.Update(grid, grid.TakeDirtyBricks());
  const pvg::MeshTopology topology = pvg::MeasureTopology(surface.Mesh());
  EXPECT_TRUE(topology.Closed);
  EXPECT_EQ(topology.Components, 1u);
  EXPECT_EQ(topology.Euler, 2);
}

TEST(SketchSurface, LocalEditReextractsOnlyNearbyBricksAndMatchesAFullExtraction)
{
  pvg::SketchGrid grid(128);
  Ball(grid, { 0, 0, 0 }, 0.6);
  pvg::SketchSurface incremental;
  incremental.Update(grid, grid.TakeDirtyBricks());
  incremental.Mesh();
  // A small dent.
  Ball(grid, { 0.0, 0.0, 0.6 }, 0.08, pvg::VoxelEmpty);
  const auto dirty = grid.TakeDirtyBricks();
  EXPECT_LT(dirty.size(), 30u);
  incremental.Update(grid, dirty);
  grid.MarkAllDirty();
  pvg::SketchSurface full;
  full.Update(grid, grid.TakeDirtyBricks());
  EXPECT_EQ(incremental.TriangleCount(), full.TriangleCount());
  EXPECT_EQ(incremental.Mesh()->GetNumberOfPoints(), full.Mesh()->GetNumberOfPoints());
  const pvg::MeshTopology topology = pvg::MeasureTopology(incremental.Mesh());
  EXPECT_TRUE(topology.Closed);
  EXPECT_EQ(topology.Euler, 2);
}
