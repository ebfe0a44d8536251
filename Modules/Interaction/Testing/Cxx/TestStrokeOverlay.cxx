// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Regression image of the stroke overlay over a simple scene (a shaded sphere, 300x300):
//  - yellow: a closed stroke drawn clockwise through vtkPVGInteractorStyleStroke (recorded
//    events), hatched on the inside of the loop;
//  - cyan: an open subtract stroke loaded from JSON (drawn at 600x600, shown scaled by 1/2),
//    hatched on the right of its drawing direction (below: it runs left to right);
//  - yellow, top right: a closed loop drawn counter-clockwise, from JSON: hatched inside too.
#include "pvgStrokeEventLogs.h"
#include "pvgStrokeJSON.h"
#include "vtkPVGInteractorStyleStroke.h"
#include "vtkPVGStroke.h"
#include "vtkPVGStrokeRepresentation.h"

#include <vtkActor.h>
#include <vtkInteractorEventRecorder.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRegressionTestImage.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>

#include <iostream>

int TestStrokeOverlay(int argc, char* argv[])
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(32);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.75, 0.55, 0.45);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.11, 0.12, 0.15);
  renderer->AddActor(actor);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(300, 300);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);
  vtkNew<vtkPVGInteractorStyleStroke> style;
  interactor->SetInteractorStyle(style);
  interactor->Initialize();
  renderer->ResetCamera();
  window->Render();

  vtkNew<vtkInteractorEventRecorder> recorder;
  recorder->SetInteractor(interactor);
  recorder->ReadFromInputStringOn();
  recorder->SetInputString(StrokeCircleLog);
  recorder->Play();
  recorder->Off();

  vtkNew<vtkPVGStroke> open;
  vtkNew<vtkPVGStroke> loop;
  if (!open->SetFromJSON(OpenStrokeJSON) || !loop->SetFromJSON(CounterClockwiseLoopJSON))
  {
    std::cerr << "bad test stroke JSON" << std::endl;
    return EXIT_FAILURE;
  }
  if (loop->IsClockwise() || !loop->IsClosed() || open->IsClosed())
  {
    std::cerr << "the test strokes are not what they claim" << std::endl;
    return EXIT_FAILURE;
  }
  vtkNew<vtkPVGStrokeRepresentation> openShown;
  openShown->SetStroke(open);
  openShown->SubtractOn();
  openShown->CompletedOn();
  vtkNew<vtkPVGStrokeRepresentation> loopShown;
  loopShown->SetStroke(loop);
  loopShown->CompletedOn();
  renderer->AddViewProp(openShown);
  renderer->AddViewProp(loopShown);

  // Geometry checks that need no image: the ticks of the open stroke lie below its line (the
  // right of a left-to-right stroke), those of the counter-clockwise loop inside it.
  vtkNew<vtkPolyData> line, hatch;
  openShown->BuildGeometry(300, 300, line, hatch);
  double lineBounds[6], hatchBounds[6];
  line->GetBounds(lineBounds);
  hatch->GetBounds(hatchBounds);
  if (hatch->GetNumberOfCells() < 10 || hatchBounds[2] >= lineBounds[2] ||
      hatchBounds[3] >= lineBounds[3])
  {
    std::cerr << "the open stroke's ticks are not below it" << std::endl;
    return EXIT_FAILURE;
  }
  loopShown->BuildGeometry(300, 300, line, hatch);
  line->GetBounds(lineBounds);
  hatch->GetBounds(hatchBounds);
  if (hatch->GetNumberOfCells() < 10 || hatchBounds[0] <= lineBounds[0] ||
      hatchBounds[1] >= lineBounds[1] || hatchBounds[2] <= lineBounds[2] ||
      hatchBounds[3] >= lineBounds[3])
  {
    std::cerr << "the loop's ticks are not inside it" << std::endl;
    return EXIT_FAILURE;
  }

  window->Render();
  const int result = vtkRegressionTestImage(window);
  if (result == vtkRegressionTester::DO_INTERACTOR)
  {
    interactor->Start();
  }
  return result == vtkTesting::FAILED ? EXIT_FAILURE : EXIT_SUCCESS;
}
