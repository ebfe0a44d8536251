// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The section's parameterisation: its size follows the dissertation's rule (model scaled to
// size 1, pixel 1/300), every pixel's region agrees with point-in-mesh tests of the regions (our
// own and VTK's vtkSelectEnclosedPoints), areas match the analytic section, a torus cut through
// its hole gives two loops, and pixel <-> point round trips.
#include "pvgCuttingTestMeshes.h"
#include "pvgError.h"
#include "pvgIllustrationModel.h"
#include "pvgIllustrationTestModels.h"
#include "pvgPointInMesh.h"
#include "pvgPolyDataMesh.h"
#include "pvgSectionGrid.h"

#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSelectEnclosedPoints.h>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace
{
pvg::IllustrationModel InMemory(const std::vector<std::pair<pvg::IndexedMesh, int>>& meshes)
{
  pvg::IllustrationModel model;
  for (const auto& [mesh, parent] : meshes)
  {
    pvg::IllustrationRegion r;
    r.Name = "r" + std::to_string(model.Regions.size());
    r.Solid = pvg::SolidMesh::FromIndexedMesh(mesh, r.Name);
    r.Surface = r.Solid.ToIndexedMesh();
    r.Parent = parent;
    r.Depth = parent < 0 ? 0 : model.Regions[parent].Depth + 1;
    model.Regions.push_back(std::move(r));
  }
  return model;
}

// 4-connected components of the pixels of `region`.
int Components(const pvg::SectionGrid& grid, int region)
{
  const int w = grid.Width(), h = grid.Height();
  std::vector<int> seen(static_cast<std::size_t>(w) * h, 0);
  int components = 0;
  for (int start = 0; start < w * h; ++start)
  {
    if (seen[start] || grid.Regions()[start] != region)
    {
      continue;
    }
    ++components;
    std::vector<int> stack{ start };
    seen[start] = 1;
    while (!stack.empty())
    {
      const int i = stack.back();
      stack.pop_back();
      const int x = i % w, y = i / w;
      const int next[4][2] = { { x + 1, y }, { x - 1, y }, { x, y + 1 }, { x, y - 1 } };
      for (const auto& q : next)
      {
        if (q[0] >= 0 && q[1] >= 0 && q[0] < w && q[1] < h)
        {
          const int j = q[1] * w + q[0];
          if (!seen[j] && grid.Regions()[j] == region)
          {
            seen[j] = 1;
            stack.push_back(j);
          }
        }
      }
    }
  }
  return components;
}

TEST(SectionGrid, SizeFollowsTheModelAndTheStroke)
{
  const auto model =
    InMemory({ { pvg::test::Sphere(1.0, 24, 48), -1 }, { pvg::test::Sphere(0.5, 16, 32), 0 } });
  const pvg::SectionGrid grid(model, pvg::test::EggStroke());
  // The box has size 2 (its largest side): a pixel is 2/300; x spans the box's depth (2), y the
  // stroke (2.8 world units).
  EXPECT_NEAR(grid.PixelWorld(), 2.0 / 300.0, 1e-12);
  EXPECT_EQ(grid.Width(), 300);
  EXPECT_NEAR(grid.Height(), 420, 1);
  EXPECT_NEAR(grid.NearDepth(), pvg::CameraFrame(pvg::test::EggStroke().Camera).Depth({ 0, 0, 1 }),
              1e-9);
  // x = 0 is nearest the screen (z = 1 for a camera looking down -z); y = 0 the stroke's start.
  const pvg::Vec3 first = grid.PointAt(0.0, 0.0);
  EXPECT_NEAR(first[2], 1.0, 1e-9);
  EXPECT_NEAR(first[0], -1.4, 0.01);
  for (double x : { 0.5, 17.25, 299.0 })
  {
    for (double y : { 3.5, 200.0, 401.75 })
    {
      const auto back = grid.ParameterOf(grid.PointAt(x, y));
      EXPECT_NEAR(back[0], x, 1e-6);
      EXPECT_NEAR(back[1], y, 1e-6);
    }
  }
  pvg::SectionOptions fine;
  fine.PixelSize = 1.0 / 5000.0;
  EXPECT_THROW(pvg::SectionGrid(model, pvg::test::EggStroke(), fine), pvg::InputError);
}

TEST(SectionGrid, RegionsAgreeWithPointInMeshTests)
{
  // An off-centre yolk and a second inner region inside it: three levels of nesting.
  const auto model = InMemory({ { pvg::test::Sphere(1.0, 24, 48), -1 },
                                { pvg::test::Sphere(0.5, 16, 32, { 0.2, 0.05, -0.1 }), 0 },
                                { pvg::test::Sphere(0.15, 12, 24, { 0.3, 0.0, -0.1 }), 1 } });
  const pvg::SectionGrid grid(model, pvg::test::EggStroke(0.03));
  vtkNew<vtkPoints> points;
  std::vector<int> expected;
  std::size_t disagreements = 0, checked = 0;
  for (int y = 0; y < grid.Height(); y += 3)
  {
    for (int x = 0; x < grid.Width(); x += 3)
    {
      const pvg::Vec3 p = grid.PointAt(x + 0.5, y + 0.5);
      int innermost = -1;
      for (int r = 0; r < 3; ++r)
      {
        if (pvg::PointInsideMesh(model.Regions[r].Surface, p))
        {
          innermost = r; // regions are listed outermost first
        }
      }
      disagreements += innermost != grid.Regions()[static_cast<std::size_t>(y) * grid.Width() + x];
      ++checked;
      points->InsertNextPoint(p.data());
      expected.push_back(grid.Regions()[static_cast<std::size_t>(y) * grid.Width() + x]);
    }
  }
  EXPECT_EQ(disagreements, 0u) << "of " << checked;
  // VTK's independent test, region by region: inside region r's mesh iff the grid says r or a
  // region nested in it.
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(points);
  for (int r = 0; r < 3; ++r)
  {
    vtkNew<vtkPolyData> surface;
    pvg::IndexedMeshToPolyData(model.Regions[r].Surface, surface);
    vtkNew<vtkSelectEnclosedPoints> select;
    select->SetInputData(cloud);
    select->SetSurfaceData(surface);
    select->SetTolerance(1e-9);
    select->Update();
    vtkDataArray* inside = select->GetOutput()->GetPointData()->GetArray("SelectedPoints");
    std::size_t differ = 0;
    for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
    {
      const bool grid = expected[i] >= r;
      differ += grid != (inside->GetTuple1(i) != 0);
    }
    EXPECT_EQ(differ, 0u) << "region " << r;
  }
  // Areas against the analytic section of the plane y = 0.03 through the spheres (within the
  // facets' few per cent).
  const auto pixels = grid.RegionPixels(3);
  const double px = grid.PixelWorld() * grid.PixelWorld();
  const double pi = std::acos(-1.0);
  const double outer = pi * (1.0 - 0.03 * 0.03), yolk = pi * (0.25 - 0.02 * 0.02),
               inner = pi * (0.0225 - 0.03 * 0.03);
  EXPECT_NEAR(pixels[2] * px, inner, 0.04 * inner);
  EXPECT_NEAR(pixels[1] * px, yolk - inner, 0.03 * yolk);
  EXPECT_NEAR(pixels[0] * px, outer - yolk, 0.02 * outer);
}

TEST(SectionGrid, TorusThroughItsHoleHasTwoLoops)
{
  const auto model = InMemory({ { pvg::test::Torus(1.0, 0.35, 48, 24), -1 } });
  // The top camera looks down the torus's axis: a stroke along y = 0 cuts through the hole.
  const pvg::Camera camera = pvg::test::TopCamera({ 0, 0, 0 }, 1.6);
  const pvg::SectionGrid grid(model, pvg::test::WorldLineStroke(camera, -1.5, 0.0, 1.5, 0.0));
  EXPECT_EQ(Components(grid, 0), 2);
  const double pi = std::acos(-1.0);
  const double area = 2 * pi * 0.35 * 0.35; // two discs of the tube
  const double px = grid.PixelWorld() * grid.PixelWorld();
  EXPECT_NEAR(grid.RegionPixels(1)[0] * px, area, 0.03 * area);
  // A U prism cut across both arms: two loops; along its base: one.
  const auto u = InMemory({ { pvg::test::UPrism(), -1 } });
  const pvg::Camera side = pvg::test::TopCamera({ 1.5, 1.5, 0.5 }, 2.5);
  EXPECT_EQ(
    Components(pvg::SectionGrid(u, pvg::test::WorldLineStroke(side, -0.5, 2.0, 3.5, 2.0)), 0), 2);
  EXPECT_EQ(
    Components(pvg::SectionGrid(u, pvg::test::WorldLineStroke(side, -0.5, 0.5, 3.5, 0.5)), 0), 1);
}
}
