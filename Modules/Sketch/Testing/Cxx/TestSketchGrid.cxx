// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The voxel grid's diffs, undo and dirty bricks, and the brick-local surface.
#include "pvgError.h"
#include "pvgMeshTopology.h"
#include "pvgSketchGrid.h"
#include "pvgSketchSurface.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <algorithm>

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
  // One voxel on the low face of brick (1, 1, 1), in the middle of the face: that brick and its
  // low neighbour along x, whose piece the voxel reaches (pvg::SketchSurfaceReach).
  const int b = grid.BricksPerAxis();
  const auto dirtyAfterVoxelAt = [&](int i) {
    grid.Modify({ { i, 24, 24 }, { i, 24, 24 } },
                [](int, int, int, std::uint8_t old) -> std::uint8_t { return old ^ 1; });
    return grid.TakeDirtyBricks();
  };
  for (int local : { 0, pvg::SketchSurfaceReach })
  {
    const auto dirty = dirtyAfterVoxelAt(16 + local);
    EXPECT_EQ(dirty.size(), 2u) << "local " << local;
    EXPECT_NE(std::find(dirty.begin(), dirty.end(), (1 * b + 1) * b + 1), dirty.end());
    EXPECT_NE(std::find(dirty.begin(), dirty.end(), (1 * b + 1) * b + 0), dirty.end());
  }
  // Beyond the reach of both faces: the brick alone; within reach of the upper face: and the
  // upper neighbour.
  for (int local : { pvg::SketchSurfaceReach + 1, 15 - pvg::SketchSurfaceReach })
  {
    const auto dirty = dirtyAfterVoxelAt(16 + local);
    ASSERT_EQ(dirty.size(), 1u) << "local " << local;
    EXPECT_EQ(dirty[0], (1 * b + 1) * b + 1);
  }
  const auto upper = dirtyAfterVoxelAt(16 + 16 - pvg::SketchSurfaceReach);
  EXPECT_EQ(upper.size(), 2u);
  EXPECT_NE(std::find(upper.begin(), upper.end(), (1 * b + 1) * b + 2), upper.end());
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

namespace
{
double Area(vtkPolyData* mesh)
{
  double area = 0.0;
  vtkCellArray* polys = mesh->GetPolys();
  vtkIdType count;
  const vtkIdType* ids;
  for (polys->InitTraversal(); polys->GetNextCell(count, ids);)
  {
    double a[3], b[3], c[3];
    mesh->GetPoint(ids[0], a);
    mesh->GetPoint(ids[1], b);
    mesh->GetPoint(ids[2], c);
    const pvg::Vec3 u = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const pvg::Vec3 v = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    area += 0.5 * pvg::Norm(pvg::Cross(u, v));
  }
  return area;
}

// Every block of the display pieces, point for point and triangle for triangle.
void ExpectSamePieces(vtkMultiBlockDataSet* a, vtkMultiBlockDataSet* b)
{
  ASSERT_EQ(a->GetNumberOfBlocks(), b->GetNumberOfBlocks());
  std::size_t compared = 0;
  for (unsigned block = 0; block < a->GetNumberOfBlocks(); ++block)
  {
    auto* pa = vtkPolyData::SafeDownCast(a->GetBlock(block));
    auto* pb = vtkPolyData::SafeDownCast(b->GetBlock(block));
    ASSERT_EQ(pa == nullptr, pb == nullptr) << "block " << block;
    if (!pa)
    {
      continue;
    }
    ASSERT_EQ(pa->GetNumberOfPoints(), pb->GetNumberOfPoints()) << "block " << block;
    ASSERT_EQ(pa->GetNumberOfCells(), pb->GetNumberOfCells()) << "block " << block;
    for (vtkIdType p = 0; p < pa->GetNumberOfPoints(); ++p)
    {
      double x[3], y[3], nx[3], ny[3];
      pa->GetPoint(p, x);
      pb->GetPoint(p, y);
      pa->GetPointData()->GetNormals()->GetTuple(p, nx);
      pb->GetPointData()->GetNormals()->GetTuple(p, ny);
      for (int c = 0; c < 3; ++c)
      {
        ASSERT_EQ(x[c], y[c]) << "block " << block << " point " << p;
        ASSERT_EQ(nx[c], ny[c]) << "block " << block << " point " << p;
      }
    }
    ++compared;
  }
  EXPECT_GT(compared, 0u);
}
}

TEST(SketchSurface, IncrementalPiecesEqualAWholeGridExtraction)
{
  // Edits whose borders lie within a few voxels of brick faces, where a neighbour's piece
  // depends on them through the smoothing (SketchSurfaceReach): the bricks re-extracted after
  // each edit must give exactly what extracting every brick gives.
  pvg::SketchGrid grid(96);
  const double h = grid.Spacing();
  const pvg::Vec3 centre = { 0.05, -0.02, 0.01 };
  const double radius = 0.6;
  // The point of the ball's surface above (x, y) (index x along the grid, world y).
  const auto onBall = [&](double xIndex, double y) -> pvg::Vec3 {
    const double x = -1.0 + xIndex * h, dx = x - centre[0], dy = y - centre[1];
    return { x, y, centre[2] + std::sqrt(radius * radius - dx * dx - dy * dy) };
  };
  pvg::SketchSurface incremental;
  const auto edit = [&](const pvg::Vec3& c, double r, std::uint8_t state) {
    EXPECT_GT(Ball(grid, c, r, state), 0u);
    incremental.Update(grid, grid.TakeDirtyBricks());
    incremental.Pieces();
  };
  edit(centre, radius, pvg::VoxelActive);
  // A dent into the ball whose lowest voxels lie at x = 68, local 4 in brick 4, just within the
  // reach of brick 3's piece; and one whose highest lie at x = 43, local 11 in brick 2, just
  // within the reach of brick 3's from below.
  edit(onBall(74.0, 0.1), 6.2 * h, pvg::VoxelEmpty);
  edit(onBall(37.5, -0.3), 5.7 * h, pvg::VoxelEmpty);
  edit({ 0.3, 0.3, 0.3 }, 0.25, pvg::VoxelDeactivated);
  ASSERT_TRUE(grid.Undo());
  incremental.Update(grid, grid.TakeDirtyBricks());
  vtkMultiBlockDataSet* pieces = incremental.Pieces();

  pvg::SketchSurface full;
  grid.MarkAllDirty();
  full.Update(grid, grid.TakeDirtyBricks());
  ExpectSamePieces(pieces, full.Pieces());
  EXPECT_EQ(incremental.TriangleCount(), full.TriangleCount());
  const double area = Area(incremental.Mesh()), reference = Area(full.Mesh());
  EXPECT_NEAR(area, reference, 1e-6 * reference);
  EXPECT_TRUE(pvg::MeasureTopology(incremental.Mesh()).Closed);
}
