// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Regression image and a measured criterion: the torus of Data/Sketch/torus.json (two nested
// circles, tube radius 0.2 about a circle of radius 0.5) drawn by vtkPVGSketchNPRScene from
// 18 degrees above its plane (issue 15: the inner silhouette was missing there). From that
// height the hole is not seen through (0.5 sin 18 < 0.2): the near tube's inner silhouette runs
// across the far tube's inner wall. Down the picture's middle column a correct drawing
// therefore crosses four solid dark lines: the outer silhouette at the top, the far tube's
// inner rim, the near tube's inner silhouette, the outer silhouette at the bottom.
#include "pvgSketchScript.h"
#include "pvgSketchStrokes.h"
#include "vtkPVGSketchModel.h"
#include "vtkPVGSketchNPRScene.h"

#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkRegressionTestImage.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>
#include <iostream>
#include <vector>

namespace
{
// Runs of dark pixels (all channels below 0.5 of full) down column x, each as its middle row.
std::vector<int> DarkRuns(vtkUnsignedCharArray* pixels, int width, int height, int x)
{
  std::vector<int> runs;
  int start = -1;
  for (int y = 0; y <= height; ++y)
  {
    bool dark = false;
    if (y < height)
    {
      const unsigned char* p = pixels->GetPointer(3 * (std::size_t(y) * width + x));
      dark = p[0] < 128 && p[1] < 128 && p[2] < 128;
    }
    if (dark && start < 0)
    {
      start = y;
    }
    else if (!dark && start >= 0)
    {
      runs.push_back((start + y - 1) / 2);
      start = -1;
    }
  }
  return runs;
}
}

int TestSketchNPRTorus(int argc, char* argv[])
{
  vtkNew<vtkPVGSketchModel> model;
  model->Initialize(128);
  pvg::RunSketchOperation(model->GetModel(), pvg::sketchtest::TorusScript(128).Operations[0]);

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);
  vtkNew<vtkRenderWindow> window;
  const int size = 300;
  window->SetSize(size, size);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  vtkNew<vtkPVGSketchNPRScene> scene;
  scene->SetModel(model);
  scene->SetRenderer(renderer);

  // The torus's axis is z (its circles were drawn looking along -z): the eye 18 degrees above
  // its plane, on the -y side, z up on the screen.
  const double elevation = 18.0 * M_PI / 180.0;
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(0.0, -5.0 * std::cos(elevation), 5.0 * std::sin(elevation));
  camera->SetViewUp(0, 0, 1);
  camera->SetViewAngle(20.0);
  renderer->ResetCameraClippingRange();
  window->Render();

  vtkNew<vtkUnsignedCharArray> pixels;
  window->GetPixelData(0, 0, size - 1, size - 1, 0, pixels);
  // Columns a little off the middle too, so that one gap in a line does not decide.
  int good = 0;
  for (int dx = -6; dx <= 6; dx += 3)
  {
    const std::vector<int> runs = DarkRuns(pixels, size, size, size / 2 + dx);
    std::cout << "column " << size / 2 + dx << ": " << runs.size() << " dark lines at rows";
    for (int r : runs)
    {
      std::cout << " " << r;
    }
    std::cout << "\n";
    good += runs.size() >= 4;
  }
  if (good < 4)
  {
    std::cerr << "the inner silhouettes are missing: " << good << " of 5 columns cross 4 lines\n";
    return EXIT_FAILURE;
  }
  const int result = vtkRegressionTestImage(window);
  return result == vtkTesting::FAILED ? EXIT_FAILURE : EXIT_SUCCESS;
}
