// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// pvg::CameraFrame agrees with VTK's own display/world mapping, for both projections.
#include "pvgCamera.h"
#include "pvgError.h"

#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <gtest/gtest.h>

namespace
{
pvg::Camera TiltedCamera(bool parallel)
{
  pvg::Camera camera;
  camera.Position = { 120.0, -80.0, 300.0 };
  camera.FocalPoint = { 10.0, 20.0, -5.0 };
  camera.ViewUp = { 0.1, 1.0, 0.2 }; // not orthogonal: VTK orthogonalises, so must we
  camera.ViewAngle = 35.0;
  camera.ParallelProjection = parallel;
  camera.ParallelScale = 90.0;
  camera.ClippingRange = { 10.0, 1000.0 };
  camera.WindowSize = { 640, 480 };
  return camera;
}

void ExpectMatchesVTK(bool parallel)
{
  const pvg::Camera camera = TiltedCamera(parallel);
  const pvg::CameraFrame frame(camera);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(camera.WindowSize[0], camera.WindowSize[1]);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  pvg::ApplyCamera(camera, renderer->GetActiveCamera());

  const double displays[][2] = { { 320, 240 }, { 0, 0 }, { 640, 480 }, { 100.5, 377.25 } };
  for (const auto& d : displays)
  {
    // A world point VTK puts at this display position (depth 0.5 in its z-buffer)...
    renderer->SetDisplayPoint(d[0], d[1], 0.5);
    renderer->DisplayToWorld();
    double w[4];
    renderer->GetWorldPoint(w);
    const pvg::Vec3 world{ w[0] / w[3], w[1] / w[3], w[2] / w[3] };
    // ...projects to the same display position, and lies on our ray through it.
    const auto projected = frame.Project(world);
    EXPECT_NEAR(projected[0], d[0], 1e-6);
    EXPECT_NEAR(projected[1], d[1], 1e-6);
    const pvg::Vec3 onRay = frame.PointAtDepth(d[0], d[1], frame.Depth(world));
    EXPECT_NEAR(pvg::Norm(pvg::Sub(onRay, world)), 0.0, 1e-6 * pvg::Norm(world));
  }
}
}

TEST(Camera, PerspectiveMatchesVTK)
{
  ExpectMatchesVTK(false);
}

TEST(Camera, ParallelMatchesVTK)
{
  ExpectMatchesVTK(true);
}

TEST(Camera, FrameIsOrthonormalAndRightHanded)
{
  const pvg::CameraFrame frame(TiltedCamera(false));
  EXPECT_NEAR(pvg::Norm(frame.Right()), 1.0, 1e-12);
  EXPECT_NEAR(pvg::Norm(frame.Up()), 1.0, 1e-12);
  EXPECT_NEAR(pvg::Dot(frame.Right(), frame.Up()), 0.0, 1e-12);
  EXPECT_NEAR(pvg::Dot(frame.ViewDirection(), frame.Up()), 0.0, 1e-12);
  const pvg::Vec3 c = pvg::Cross(frame.Right(), frame.Up());
  EXPECT_NEAR(pvg::Dot(c, frame.ViewDirection()), -1.0, 1e-12)
    << "right x up points back at the eye";
}

TEST(Camera, VTKRoundTrip)
{
  const pvg::Camera camera = TiltedCamera(true);
  vtkNew<vtkCamera> vtk;
  pvg::ApplyCamera(camera, vtk);
  const pvg::Camera back = pvg::CameraFromVTK(vtk, 640, 480);
  EXPECT_EQ(back.Position, camera.Position);
  EXPECT_EQ(back.FocalPoint, camera.FocalPoint);
  EXPECT_TRUE(back.ParallelProjection);
  EXPECT_DOUBLE_EQ(back.ParallelScale, camera.ParallelScale);
}

TEST(Camera, InvalidCamerasAreRefused)
{
  pvg::Camera camera = TiltedCamera(false);
  camera.FocalPoint = camera.Position;
  EXPECT_THROW(pvg::CameraFrame{ camera }, pvg::InputError);
  camera = TiltedCamera(false);
  camera.ViewUp = pvg::Sub(camera.FocalPoint, camera.Position);
  EXPECT_THROW(pvg::CameraFrame{ camera }, pvg::InputError);
  camera = TiltedCamera(false);
  camera.WindowSize = { 0, 10 };
  EXPECT_THROW(camera.Validate(), pvg::InputError);
  camera = TiltedCamera(false);
  camera.ViewAngle = 180.0;
  EXPECT_THROW(camera.Validate(), pvg::InputError);
}
