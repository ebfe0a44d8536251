// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Regression image: vtkPVGSketchNPRScene on plain geometry. A torus seen at an angle (its
// inner silhouette partly hidden behind the tube: dashed there) with a box in front of it
// (creases), and a sphere as the deactivated surface behind them (lighter dashes only).
#include "vtkPVGSketchNPRScene.h"

#include <vtkAppendPolyData.h>
#include <vtkCamera.h>
#include <vtkCleanPolyData.h>
#include <vtkCubeSource.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkRegressionTestImage.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkSuperquadricSource.h>

int TestSketchNPRGeometry(int argc, char* argv[])
{
  vtkNew<vtkSuperquadricSource> torus;
  torus->ToroidalOn();
  torus->SetThickness(0.35);
  torus->SetScale(1.0, 1.0, 1.0);
  torus->SetSize(1.0);
  torus->SetThetaResolution(96);
  torus->SetPhiResolution(48);
  torus->SetPhiRoundness(1.0);
  torus->SetThetaRoundness(1.0);
  vtkNew<vtkCubeSource> box;
  box->SetCenter(0.75, 0.1, 0.95);
  box->SetXLength(0.5);
  box->SetYLength(0.5);
  box->SetZLength(0.5);
  vtkNew<vtkAppendPolyData> active;
  active->AddInputConnection(torus->GetOutputPort());
  active->AddInputConnection(box->GetOutputPort());
  // The superquadric repeats the points on its seams: weld them, or the seams are boundaries.
  vtkNew<vtkCleanPolyData> weld;
  weld->SetInputConnection(active->GetOutputPort());
  weld->Update();
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(-0.8, 0.1, -1.3);
  sphere->SetRadius(0.55);
  sphere->SetThetaResolution(64);
  sphere->SetPhiResolution(32);
  sphere->Update();

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(300, 300);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);

  vtkNew<vtkPVGSketchNPRScene> scene;
  scene->SetActiveSurface(weld->GetOutput());
  scene->SetDeactivatedSurface(sphere->GetOutput());
  scene->SetSmoothingIterations(0); // analytic shapes: nothing to smooth
  scene->SetRenderer(renderer);

  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(0, 2.4, 4.0); // the torus's axis is y: seen from 31 degrees above
  camera->SetViewUp(0, 1, 0);
  renderer->ResetCamera();
  camera->Zoom(0.95);
  renderer->ResetCameraClippingRange();
  window->Render();

  // The lines follow the camera: turning it changes the silhouette.
  const vtkIdType before = scene->GetVisibleLines()->GetNumberOfPoints();
  camera->Azimuth(20.0);
  camera->Elevation(10.0);
  camera->OrthogonalizeViewUp();
  renderer->ResetCameraClippingRange();
  window->Render();
  if (scene->GetVisibleLines()->GetNumberOfCells() == 0 ||
      scene->GetHiddenLines()->GetNumberOfCells() == 0 ||
      scene->GetDeactivatedLines()->GetNumberOfCells() == 0 ||
      scene->GetVisibleLines()->GetNumberOfPoints() == before)
  {
    std::cerr << "lines did not follow the camera\n";
    return EXIT_FAILURE;
  }

  const int result = vtkRegressionTestImage(window);
  return result == vtkTesting::FAILED ? EXIT_FAILURE : EXIT_SUCCESS;
}
