// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The sweep surface of a stroke (dissertation 6.3.1): lattice geometry, normals, bad input.
#include "pvgError.h"
#include "pvgSweepLattice.h"
#include "vtkPVGStroke.h"
#include "vtkPVGStrokeSweep.h"

#include <vtkCamera.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkStructuredGrid.h>

#include <gtest/gtest.h>

#include <cmath>

namespace
{
const double Pi = 3.14159265358979323846;
// A 100 x 80 x 60 box centred on the origin.
const double Bounds[6] = { -50, 50, -40, 40, -30, 30 };

pvg::Camera FrontCamera(bool parallel)
{
  pvg::Camera camera;
  camera.Position = { 0, 0, 400 };
  camera.FocalPoint = { 0, 0, 0 };
  camera.ViewUp = { 0, 1, 0 };
  camera.ViewAngle = 30;
  camera.ParallelProjection = parallel;
  camera.ParallelScale = 70;
  camera.ClippingRange = { 100, 800 };
  camera.WindowSize = { 400, 300 };
  return camera;
}

// A circle around the window centre, clockwise on screen when `clockwise`.
pvg::Stroke CircleStroke(bool parallel, bool clockwise, double radius = 60)
{
  pvg::Stroke stroke;
  stroke.Camera = FrontCamera(parallel);
  for (int i = 0; i < 90; ++i)
  {
    const double a = 2 * Pi * i / 90 * (clockwise ? -1 : 1);
    stroke.Points.push_back({ 200 + radius * std::cos(a), 150 + radius * std::sin(a) });
  }
  return stroke;
}

double Diameter()
{
  return std::sqrt(100.0 * 100.0 + 80.0 * 80.0 + 60.0 * 60.0);
}
}

TEST(SweepLattice, CoversTheVolumeInDepthWithTheDissertationsStep)
{
  for (bool parallel : { false, true })
  {
    const pvg::SweepLattice lattice = pvg::BuildSweepLattice(CircleStroke(parallel, true), Bounds);
    EXPECT_NEAR(lattice.Step, 0.003 * Diameter(), 1e-12);
    EXPECT_TRUE(lattice.Closed);
    // Depth runs from the box's nearest corner (z = 30, depth 370) to its farthest (430).
    EXPECT_NEAR(lattice.NearDepth, 370.0, 1e-9);
    EXPECT_GE(lattice.DepthOf(lattice.DepthSamples - 1), 430.0 - 1e-9);
    EXPECT_LT(lattice.DepthOf(lattice.DepthSamples - 2), 430.0);
    EXPECT_EQ(lattice.Points.size(),
              static_cast<std::size_t>(lattice.DepthSamples) * lattice.StrokeSamples);
    // Along the stroke, neighbouring columns are one step apart at the centre's depth (400).
    const pvg::CameraFrame frame(FrontCamera(parallel));
    const auto& d0 = lattice.DisplayPoints[0];
    const auto& d1 = lattice.DisplayPoints[1];
    const double apart = pvg::Norm(
      pvg::Sub(frame.PointAtDepth(d0[0], d0[1], 400), frame.PointAtDepth(d1[0], d1[1], 400)));
    EXPECT_NEAR(apart, lattice.Step, 0.02 * lattice.Step);
  }
}

TEST(SweepLattice, PointsLieOnTheRaysThroughTheStroke)
{
  for (bool parallel : { false, true })
  {
    const pvg::Stroke stroke = CircleStroke(parallel, false);
    const pvg::SweepLattice lattice = pvg::BuildSweepLattice(stroke, Bounds);
    const pvg::CameraFrame frame(stroke.Camera);
    for (int j = 0; j < lattice.StrokeSamples; j += 7)
    {
      for (int i = 0; i < lattice.DepthSamples; i += 5)
      {
        const auto projected = frame.Project(lattice.Point(i, j));
        EXPECT_NEAR(projected[0], lattice.DisplayPoints[j][0], 1e-6);
        EXPECT_NEAR(projected[1], lattice.DisplayPoints[j][1], 1e-6);
        EXPECT_NEAR(frame.Depth(lattice.Point(i, j)), lattice.DepthOf(i), 1e-6);
      }
    }
  }
}

TEST(SweepLattice, NormalsPointRightOfTheDrawingDirection)
{
  // A clockwise circle has its inside on the right: normals point towards the view axis.
  // Counter-clockwise, they point away from it.
  for (bool parallel : { false, true })
  {
    for (bool clockwise : { true, false })
    {
      const pvg::SweepLattice lattice =
        pvg::BuildSweepLattice(CircleStroke(parallel, clockwise), Bounds);
      for (int j = 0; j < lattice.StrokeSamples; ++j)
      {
        const int i = lattice.DepthSamples / 2;
        const pvg::Vec3& p = lattice.Point(i, j);
        const pvg::Vec3& n = lattice.Normal(i, j);
        EXPECT_NEAR(pvg::Norm(n), 1.0, 1e-9);
        const pvg::Vec3 towardAxis = pvg::Normalized({ -p[0], -p[1], 0.0 });
        const double c = pvg::Dot(n, towardAxis);
        if (clockwise)
        {
          EXPECT_GT(c, 0.95) << "column " << j;
        }
        else
        {
          EXPECT_LT(c, -0.95) << "column " << j;
        }
        // The normal is perpendicular to the ray through the column.
        const pvg::Vec3 ray =
          pvg::Normalized(pvg::Sub(lattice.Point(i + 1, j), lattice.Point(i, j)));
        EXPECT_NEAR(pvg::Dot(n, ray), 0.0, 1e-6);
      }
    }
  }
}

TEST(SweepLattice, BadInputIsRefusedWithAReason)
{
  pvg::Stroke stroke = CircleStroke(false, true);
  stroke.Points.resize(1);
  EXPECT_THROW(pvg::BuildSweepLattice(stroke, Bounds), pvg::InputError);

  stroke = CircleStroke(false, true);
  stroke.Camera.Position = { 0, 0, 10 }; // inside the box
  try
  {
    pvg::BuildSweepLattice(stroke, Bounds);
    FAIL() << "camera inside the volume accepted";
  }
  catch (const pvg::InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("inside the volume"), std::string::npos);
  }

  stroke = CircleStroke(false, true);
  for (auto& p : stroke.Points)
  {
    p[0] += 5000; // far off to the side of the window: every ray misses the box
  }
  try
  {
    pvg::BuildSweepLattice(stroke, Bounds);
    FAIL() << "a stroke that misses the volume was accepted";
  }
  catch (const pvg::InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("misses the volume"), std::string::npos);
  }

  const double empty[6] = { 1, -1, 1, -1, 1, -1 };
  EXPECT_THROW(pvg::BuildSweepLattice(CircleStroke(false, true), empty), pvg::InputError);
}

TEST(StrokeSweepFilter, ProducesTheLatticeAsAStructuredGrid)
{
  vtkNew<vtkImageData> volume;
  volume->SetDimensions(101, 81, 61);
  volume->SetOrigin(-50, -40, -30);
  volume->AllocateScalars(VTK_UNSIGNED_CHAR, 1);

  vtkNew<vtkPVGStroke> stroke;
  stroke->SetStroke(CircleStroke(true, true));
  vtkNew<vtkPVGStrokeSweep> sweep;
  sweep->SetInputData(volume);
  sweep->SetStroke(stroke);
  sweep->Update();
  vtkStructuredGrid* grid = sweep->GetOutput();
  EXPECT_STREQ(sweep->GetErrorMessage(), "");
  const pvg::SweepLattice expected = pvg::BuildSweepLattice(stroke->GetStroke(), Bounds);
  int dims[3];
  grid->GetDimensions(dims);
  EXPECT_EQ(dims[0], expected.DepthSamples);
  EXPECT_EQ(dims[1], expected.StrokeSamples);
  EXPECT_EQ(dims[2], 1);
  ASSERT_NE(grid->GetPointData()->GetNormals(), nullptr);
  ASSERT_NE(grid->GetPointData()->GetArray("Depth"), nullptr);
  EXPECT_NEAR(grid->GetFieldData()->GetArray("LatticeStep")->GetTuple1(0), expected.Step, 1e-12);
  EXPECT_EQ(grid->GetFieldData()->GetArray("Closed")->GetTuple1(0), 1.0);
  double p[3];
  grid->GetPoint(expected.Index(3, 5), p);
  EXPECT_NEAR(p[0], expected.Point(3, 5)[0], 1e-9);

  // Changing the stroke re-executes the filter; a bad stroke empties the output.
  stroke->Initialize();
  stroke->AddPoint(10, 10);
  sweep->Update();
  EXPECT_EQ(sweep->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_NE(std::string(sweep->GetErrorMessage()).find("at least 2"), std::string::npos);
}
