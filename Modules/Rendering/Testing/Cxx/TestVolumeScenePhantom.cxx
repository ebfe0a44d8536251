// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Regression image: vtkPVGVolumeScene renders an analytic phantom with a shipped preset.
// Needs no data; the phantom is made here (a shell with a dense core), seen from the left.
#include "vtkPVGTransferFunctionPreset.h"
#include "vtkPVGVolumeScene.h"

#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkRegressionTestImage.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>

#include <cmath>

int TestVolumeScenePhantom(int argc, char* argv[])
{
  const int n = 64;
  vtkNew<vtkImageData> phantom;
  phantom->SetDimensions(n, n, n);
  phantom->SetSpacing(2.0, 2.0, 3.0);
  phantom->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* voxels = static_cast<unsigned char*>(phantom->GetScalarPointer());
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const double x = (i - 31.5) / 28.0, y = (j - 31.5) / 24.0, z = (k - 31.5) / 20.0;
        const double r = std::sqrt(x * x + y * y + z * z);
        const double core = std::sqrt((x - 0.25) * (x - 0.25) * 9 + y * y * 16 + z * z * 9);
        double value = 0.0;
        if (r < 1.0 && r > 0.85)
        {
          value = 110.0; // the shell
        }
        if (core < 1.0)
        {
          value = 240.0; // a dense off-centre core
        }
        voxels[i + n * (j + n * k)] = static_cast<unsigned char>(value);
      }
    }
  }

  vtkNew<vtkPVGVolumeScene> scene;
  scene->SetInputData(phantom);
  if (!scene->LoadPreset("mri-head"))
  {
    return EXIT_FAILURE;
  }
  scene->Update();
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.08, 0.08, 0.1);
  renderer->AddVolume(scene->GetVolume());
  vtkNew<vtkRenderWindow> window;
  window->SetSize(300, 300);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  if (!scene->SetAnatomicalView(renderer->GetActiveCamera(), "anterior", 300, 300))
  {
    return EXIT_FAILURE;
  }
  // Tilt a little so shading and depth show.
  renderer->GetActiveCamera()->Azimuth(30.0);
  renderer->GetActiveCamera()->Elevation(20.0);
  renderer->GetActiveCamera()->OrthogonalizeViewUp();
  renderer->ResetCameraClippingRange();
  window->Render();

  const int result = vtkRegressionTestImage(window);
  return result == vtkTesting::FAILED ? EXIT_FAILURE : EXIT_SUCCESS;
}
