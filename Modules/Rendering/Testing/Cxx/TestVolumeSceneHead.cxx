// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Regression image: the ITK example T1 head MRI (insighttoolkit5-examples) from the left with
// the mri-head preset, as `pvg render --view left` shows it. Skips (125) without the data.
#include "pvgDataLocator.h"
#include "pvgError.h"
#include "pvgVolumeIO.h"
#include "vtkPVGVolumeScene.h"

#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkRegressionTestImage.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>

#include <iostream>

int TestVolumeSceneHead(int argc, char* argv[])
{
  const std::string path = pvg::DefaultHeadVolume();
  if (path.empty())
  {
    std::cout << "skipped: KmeansTest_T1UCharRaw.nii.gz (insighttoolkit5-examples) not found\n";
    return 125;
  }
  vtkSmartPointer<vtkImageData> head;
  try
  {
    head = pvg::ReadVolume(path);
  }
  catch (const pvg::Error& e)
  {
    std::cerr << e.what() << "\n";
    return EXIT_FAILURE;
  }
  vtkNew<vtkPVGVolumeScene> scene;
  scene->SetInputData(head);
  if (!scene->LoadPreset("mri-head"))
  {
    return EXIT_FAILURE;
  }
  scene->Update();
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.08, 0.08, 0.1);
  renderer->AddVolume(scene->GetVolume());
  vtkNew<vtkRenderWindow> window;
  window->SetSize(400, 300);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  if (!scene->SetAnatomicalView(renderer->GetActiveCamera(), "left", 400, 300))
  {
    return EXIT_FAILURE;
  }
  window->Render();
  const int result = vtkRegressionTestImage(window);
  return result == vtkTesting::FAILED ? EXIT_FAILURE : EXIT_SUCCESS;
}
