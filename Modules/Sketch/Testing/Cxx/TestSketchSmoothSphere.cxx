// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Regression image: the sphere created from a circle at the default 256^3, drawn from the
// model's display pieces (one block per brick, vtkCompositePolyDataMapper2) with the normals of
// its smoothed field, under a light from the upper left: no voxel terraces (issue 15).
#include "pvgSketchModel.h"
#include "pvgSketchStrokes.h"
#include "vtkPVGSketchModel.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCompositePolyDataMapper2.h>
#include <vtkLight.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkProperty.h>
#include <vtkRegressionTestImage.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <iostream>

int TestSketchSmoothSphere(int argc, char* argv[])
{
  vtkNew<vtkPVGSketchModel> model;
  model->Initialize(256);
  model->GetModel().Create(
    { pvg::sketchtest::Circle(pvg::sketchtest::Front(), { 0, 0, 0 }, 0.8, 192) });
  vtkMultiBlockDataSet* pieces = model->GetSurfacePieces();
  if (!pieces || pieces->GetNumberOfBlocks() == 0)
  {
    std::cerr << "no surface pieces\n";
    return EXIT_FAILURE;
  }

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(300, 300);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  vtkNew<vtkCompositePolyDataMapper2> mapper;
  mapper->SetInputDataObject(pieces);
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.93, 0.86, 0.72);
  actor->GetProperty()->SetSpecular(0.4);
  actor->GetProperty()->SetSpecularPower(30.0);
  renderer->AddActor(actor);
  renderer->AutomaticLightCreationOff();
  vtkNew<vtkLight> light;
  light->SetLightTypeToCameraLight();
  light->SetPosition(-1.0, 1.0, 1.0);
  light->SetFocalPoint(0.0, 0.0, 0.0);
  renderer->AddLight(light);

  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(0.0, 0.0, 5.0);
  camera->SetViewUp(0, 1, 0);
  renderer->ResetCamera();
  renderer->ResetCameraClippingRange();
  window->Render();

  const int result = vtkRegressionTestImage(window);
  return result == vtkTesting::FAILED ? EXIT_FAILURE : EXIT_SUCCESS;
}
