// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Regression image: vtkPVGSketchNPRScene on a sketch model. Data/Sketch/hollow-sphere.json
// replayed without its last reactivate: a sphere deactivated in half (lighter dashes only)
// with a loop extrusion dug into its cut face, seen obliquely; silhouettes solid, hidden
// parts dashed.
#include "pvgSketchScript.h"
#include "vtkPVGSketchModel.h"
#include "vtkPVGSketchNPRScene.h"

#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkRegressionTestImage.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <iostream>

int TestSketchNPRModel(int argc, char* argv[])
{
  vtkNew<vtkPVGSketchModel> model;
  try
  {
    const pvg::SketchScript script =
      pvg::ReadSketchScript(PVG_SOURCE_DIR "/Data/Sketch/hollow-sphere.json");
    model->Initialize(script.Size);
    for (const auto& operation : script.Operations)
    {
      if (operation.Op != "reactivate")
      {
        pvg::RunSketchOperation(model->GetModel(), operation);
      }
    }
  }
  catch (const std::exception& error)
  {
    std::cerr << error.what() << "\n";
    return EXIT_FAILURE;
  }
  if (model->GetNumberOfDeactivatedVoxels() == 0)
  {
    std::cerr << "the script left nothing deactivated\n";
    return EXIT_FAILURE;
  }

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(300, 300);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);

  vtkNew<vtkPVGSketchNPRScene> scene;
  scene->SetModel(model);
  scene->SetRenderer(renderer);

  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(4.0, 1.5, 2.5);
  camera->SetViewUp(0, 1, 0);
  renderer->ResetCamera();
  camera->Zoom(1.5);
  renderer->ResetCameraClippingRange();
  window->Render();
  if (scene->GetVisibleLines()->GetNumberOfCells() == 0 ||
      scene->GetDeactivatedLines()->GetNumberOfCells() == 0)
  {
    std::cerr << "no lines\n";
    return EXIT_FAILURE;
  }

  const int result = vtkRegressionTestImage(window);
  return result == vtkTesting::FAILED ? EXIT_FAILURE : EXIT_SUCCESS;
}
