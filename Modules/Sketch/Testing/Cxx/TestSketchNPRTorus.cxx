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
bool Dark(vtkUnsignedCharArray* pixels, int width, int x, int y)
{
  const unsigned char* p = pixels->GetPointer(3 * (std::size_t(y) * width + x));
  return p[0] < 128 && p[1] < 128 && p[2] < 128;
}

// Runs of dark pixels (all channels below half of full) up column x, each as its middle row.
std::vector<int> DarkRuns(vtkUnsignedCharArray* pixels, int width, int height, int x)
{
  std::vector<int> runs;
  int start = -1;
  for (int y = 0; y <= height; ++y)
  {
    const bool dark = y < height && Dark(pixels, width, x, y);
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

// How many columns a dark line starting at (x, y) runs on unbroken in direction dx, moving at
// most two rows a column: a solid line runs on, a dashed one (5 px gaps) stops within a dash.
int Unbroken(vtkUnsignedCharArray* pixels, int width, int height, int x, int y, int dx, int most)
{
  int run = 0;
  for (int c = x + dx; run < most && c >= 0 && c < width; c += dx)
  {
    int found = -1;
    for (int d : { 0, -1, 1, -2, 2 })
    {
      if (y + d >= 0 && y + d < height && Dark(pixels, width, c, y + d))
      {
        found = y + d;
        break;
      }
    }
    if (found < 0)
    {
      break;
    }
    y = found;
    ++run;
  }
  return run;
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
  // Down the middle column: the outer silhouette at the top and the bottom, and between them
  // the near tube's inner silhouette, which must be solid (visible) for 30 px either side of
  // the middle. The hidden lines between them are dashed and stop within a few pixels.
  const int middle = size / 2, span = 30;
  const std::vector<int> runs = DarkRuns(pixels, size, size, middle);
  std::cout << runs.size() << " dark lines down the middle column, at rows";
  int solid = 0;
  for (std::size_t r = 0; r < runs.size(); ++r)
  {
    const int left = Unbroken(pixels, size, size, middle, runs[r], -1, span);
    const int right = Unbroken(pixels, size, size, middle, runs[r], 1, span);
    std::cout << " " << runs[r] << " (unbroken " << left << " | " << right << ")";
    const bool inner = r > 0 && r + 1 < runs.size();
    solid += inner && left == span && right == span;
  }
  std::cout << "\n";
  if (runs.size() < 3 || solid != 1)
  {
    std::cerr << "the near tube's inner silhouette is not drawn as one solid line across the "
                 "hole (" << solid << " solid inner lines)\n";
    return EXIT_FAILURE;
  }
  const int result = vtkRegressionTestImage(window);
  return result == vtkTesting::FAILED ? EXIT_FAILURE : EXIT_SUCCESS;
}
