// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkPVGSketchPendingStrokes: strokes drawn but not yet used stay where they were drawn.
#include "pvgSketchModel.h"
#include "pvgSketchStrokes.h"
#include "vtkPVGSketchModel.h"
#include "vtkPVGSketchPendingStrokes.h"
#include "vtkPVGStroke.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace pvg::sketchtest;

TEST(SketchPending, StrokesLieOnTheModelOrTheFocalPlane)
{
  vtkNew<vtkPVGSketchModel> model;
  model->Initialize(64);
  model->GetModel().Create({ Circle(Front(), { 0, 0, 0 }, 0.6) });
  vtkNew<vtkPVGStroke> contour, path;
  contour->SetStroke(Circle(Front(), { 0, 0, 0 }, 0.3, 48)); // a contour on the ball's front
  path->SetStroke(
    Project(Side(), { { 0, 0, 0.9 }, { 0, 0.2, 0.9 }, { 0, 0.4, 0.9 } }, false)); // beside it

  vtkNew<vtkPVGSketchPendingStrokes> pending;
  EXPECT_EQ(pending->GetOutput()->GetNumberOfCells(), 0);
  pending->AddStroke(contour);
  pending->AddStroke(nullptr); // ignored
  EXPECT_EQ(pending->GetNumberOfStrokes(), 1);

  // Without a model: on the plane through the focal point (z = 0 for the front view).
  vtkPolyData* lines = pending->GetOutput();
  ASSERT_EQ(lines->GetNumberOfLines(), 1);
  EXPECT_EQ(lines->GetNumberOfPoints(), 48);
  vtkIdType count;
  const vtkIdType* ids;
  lines->GetLines()->InitTraversal();
  lines->GetLines()->GetNextCell(count, ids);
  EXPECT_EQ(count, 49) << "a closed contour ends on its first point";
  EXPECT_EQ(ids[0], ids[48]);
  for (vtkIdType i = 0; i < lines->GetNumberOfPoints(); ++i)
  {
    double p[3];
    lines->GetPoint(i, p);
    EXPECT_NEAR(p[2], 0.0, 1e-9);
    EXPECT_NEAR(std::hypot(p[0], p[1]), 0.3, 0.01);
  }

  // With the model: on the ball's front surface, within two voxels of the sphere.
  pending->SetModel(model);
  lines = pending->GetOutput();
  const double voxel = 2.0 / 63.0;
  for (vtkIdType i = 0; i < lines->GetNumberOfPoints(); ++i)
  {
    double p[3];
    lines->GetPoint(i, p);
    EXPECT_GT(p[2], 0.4);
    EXPECT_NEAR(std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]), 0.6, 2.0 * voxel);
  }

  // An open stroke off the model stays open, on its own camera's focal plane (x = 0).
  pending->AddStroke(path);
  lines = pending->GetOutput();
  EXPECT_EQ(lines->GetNumberOfLines(), 2);
  EXPECT_EQ(lines->GetNumberOfPoints(), 48 + 3);
  double q[3];
  lines->GetPoint(48 + 2, q);
  EXPECT_NEAR(q[0], 0.0, 1e-9);
  EXPECT_NEAR(q[1], 0.4, 0.01);
  EXPECT_NEAR(q[2], 0.9, 0.01);

  // The actor draws them; once used, they go.
  EXPECT_EQ(pending->GetActor()->GetProperty()->GetLineWidth(), 2.0f);
  pending->RemoveAllStrokes();
  EXPECT_EQ(pending->GetOutput()->GetNumberOfCells(), 0);
}
