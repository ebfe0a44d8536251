// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkPVGInteractorStyleStroke driven by recorded events (vtkInteractorEventRecorder) in a
// 300x300 window: a left drag around a circle fires StrokeCompletedEvent once with the stroke,
// closed and clockwise, with the renderer's camera and the window's size; a right drag rotates
// the camera and fires nothing; a Shift drag is a subtract stroke; a click fires nothing.
#include "pvgStrokeEventLogs.h"
#include "vtkPVGInteractorStyleStroke.h"
#include "vtkPVGStroke.h"
#include "vtkPVGStrokeRepresentation.h"

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkInteractorEventRecorder.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>

#include <cmath>
#include <iostream>

namespace
{
struct Fired
{
  int Count = 0;
  int Points = 0;
  bool Closed = false;
  bool Clockwise = false;
  bool Subtract = false;
  bool CallDataIsStroke = false;
  double Position[3] = { 0, 0, 0 };
  int WindowSize[2] = { 0, 0 };
};

void OnStroke(vtkObject* caller, unsigned long, void* clientData, void* callData)
{
  auto* fired = static_cast<Fired*>(clientData);
  auto* style = static_cast<vtkPVGInteractorStyleStroke*>(caller);
  vtkPVGStroke* stroke = style->GetStroke();
  fired->Count++;
  fired->CallDataIsStroke = callData == stroke;
  fired->Points = stroke->GetNumberOfPoints();
  fired->Closed = stroke->IsClosed();
  fired->Clockwise = stroke->IsClockwise();
  fired->Subtract = style->GetSubtract();
  vtkNew<vtkCamera> camera;
  stroke->GetCamera(camera);
  camera->GetPosition(fired->Position);
  stroke->GetWindowSize(fired->WindowSize);
}

void Play(vtkRenderWindowInteractor* interactor, const char* log)
{
  vtkNew<vtkInteractorEventRecorder> recorder;
  recorder->SetInteractor(interactor);
  recorder->ReadFromInputStringOn();
  recorder->SetInputString(log);
  recorder->Play();
  recorder->Off();
}

int failures = 0;
void Check(bool ok, const char* what)
{
  if (!ok)
  {
    std::cerr << "FAILED: " << what << std::endl;
    ++failures;
  }
}

double Distance(const double a[3], const double b[3])
{
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}
}

int TestInteractorStyleStroke(int, char*[])
{
  vtkNew<vtkSphereSource> sphere;
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(300, 300);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);
  vtkNew<vtkPVGInteractorStyleStroke> style;
  interactor->SetInteractorStyle(style);
  Fired fired;
  vtkNew<vtkCallbackCommand> callback;
  callback->SetCallback(OnStroke);
  callback->SetClientData(&fired);
  style->AddObserver(vtkPVGInteractorStyleStroke::StrokeCompletedEvent, callback);
  interactor->Initialize();
  renderer->ResetCamera();
  window->Render();

  double before[3];
  renderer->GetActiveCamera()->GetPosition(before);
  int renders = 0, interactions = 0;
  vtkNew<vtkCallbackCommand> countRenders;
  auto count = [](vtkObject*, unsigned long, void* counter, void*) { ++*static_cast<int*>(counter); };
  countRenders->SetCallback(count);
  countRenders->SetClientData(&renders);
  window->AddObserver(vtkCommand::StartEvent, countRenders);
  vtkNew<vtkCallbackCommand> countInteractions;
  countInteractions->SetCallback(count);
  countInteractions->SetClientData(&interactions);
  style->AddObserver(vtkCommand::InteractionEvent, countInteractions);

  // 1. The circle.
  Play(interactor, StrokeCircleLog);
  Check(renders > 1, "by default the view renders while a stroke is drawn");
  Check(interactions == 70, "InteractionEvent for each of the 70 points after the press");
  Check(fired.Count == 1, "the circle fires StrokeCompletedEvent once");
  Check(fired.CallDataIsStroke, "the call data is the style's stroke");
  Check(fired.Points == 71, "the stroke has the 71 recorded points");
  Check(fired.Closed, "ends 14 px apart: closed");
  Check(fired.Clockwise, "drawn clockwise on screen");
  Check(!fired.Subtract, "a plain drag is not a subtract stroke");
  Check(fired.WindowSize[0] == 300 && fired.WindowSize[1] == 300, "window size 300x300");
  Check(Distance(fired.Position, before) < 1e-9, "the stroke holds the renderer's camera");
  Check(!style->IsDrawing(), "drawing ended at release");
  Check(renderer->HasViewProp(style->GetRepresentation()), "the stroke is shown");
  Check(style->GetRepresentation()->IsHatched(), "a completed stroke is hatched");
  double first[2];
  style->GetStroke()->GetPoint(0, first);
  Check(first[0] == 150 && first[1] == 230, "points are display pixels, origin bottom-left");
  std::cout << "circle: " << fired.Points << " points, closed " << fired.Closed << std::endl;

  // 2. A right drag rotates and fires nothing; the stroke overlay goes away.
  Play(interactor, RightDragLog);
  double after[3];
  renderer->GetActiveCamera()->GetPosition(after);
  Check(fired.Count == 1, "a right drag fires nothing");
  Check(Distance(after, before) > 1e-3, "a right drag rotates the camera");
  Check(!renderer->HasViewProp(style->GetRepresentation()), "moving the camera clears the stroke");
  const double radiusBefore =
    std::sqrt(before[0] * before[0] + before[1] * before[1] + before[2] * before[2]);
  const double radiusAfter =
    std::sqrt(after[0] * after[0] + after[1] * after[1] + after[2] * after[2]);
  Check(std::abs(radiusBefore - radiusAfter) < 1e-6 * radiusBefore, "rotation keeps the distance");

  // 3. A Shift drag: a subtract stroke, open, with the rotated camera.
  Play(interactor, ShiftDragLog);
  Check(fired.Count == 2, "the Shift drag fires once");
  Check(fired.Subtract, "a Shift drag is a subtract stroke");
  Check(fired.Points == 19, "the Shift drag has its 19 points");
  Check(!fired.Closed, "the Shift drag is open");
  Check(Distance(fired.Position, after) < 1e-9, "the stroke holds the rotated camera");
  Check(style->GetRepresentation()->GetSubtract(), "the overlay shows a subtract stroke");

  // 4. A click fires nothing and shows nothing.
  Play(interactor, ClickLog);
  Check(fired.Count == 2, "a click fires nothing");
  Check(!renderer->HasViewProp(style->GetRepresentation()), "a click shows no stroke");

  // 5. The wheel zooms (dolly): the camera moves toward the focal point.
  renderer->GetActiveCamera()->GetPosition(before);
  Play(interactor, "# StreamVersion 1.1\nMouseWheelForwardEvent 150 150 0 0 0 0\n");
  renderer->GetActiveCamera()->GetPosition(after);
  double focus[3];
  renderer->GetActiveCamera()->GetFocalPoint(focus);
  Check(Distance(after, focus) < Distance(before, focus), "the wheel dollies in");
  Check(fired.Count == 2, "the wheel fires nothing");

  // 6. RenderWhileDrawing off (the studio draws the stroke itself): the circle again renders
  // nothing from the press to the release, and still keeps and reports every point.
  style->RenderWhileDrawingOff();
  renders = 0;
  interactions = 0;
  Play(interactor, StrokeCircleLog);
  Check(renders == 0, "RenderWhileDrawing off: no render while drawing nor at the release");
  Check(interactions == 70, "RenderWhileDrawing off: every point still fires InteractionEvent");
  Check(fired.Count == 3 && fired.Points == 71, "RenderWhileDrawing off: the stroke completes");
  Check(renderer->HasViewProp(style->GetRepresentation()) &&
          style->GetRepresentation()->IsHatched(),
        "RenderWhileDrawing off: the completed stroke is in the scene for the next render");

  // 7. SetStrokeRenderer: the stroke is shown in a renderer of a higher layer (above what that
  // layer draws), while it still takes the camera of the renderer under the mouse.
  vtkNew<vtkRenderer> above;
  above->SetLayer(1);
  above->InteractiveOff();
  above->SetActiveCamera(renderer->GetActiveCamera());
  window->SetNumberOfLayers(2);
  window->AddRenderer(above);
  style->SetStrokeRenderer(above);
  Play(interactor, StrokeCircleLog);
  Check(fired.Count == 4, "the circle completes with a stroke renderer");
  Check(above->HasViewProp(style->GetRepresentation()), "shown in the stroke renderer");
  Check(!renderer->HasViewProp(style->GetRepresentation()), "not in the renderer below");
  renderer->GetActiveCamera()->GetPosition(before);
  Check(Distance(fired.Position, before) < 1e-9, "the stroke holds the poked renderer's camera");
  style->ClearStroke();
  Check(!above->HasViewProp(style->GetRepresentation()), "ClearStroke removes it from there");
  style->SetStrokeRenderer(nullptr);

  style->ClearStroke();
  Check(style->GetStroke()->GetNumberOfPoints() == 0, "ClearStroke empties the stroke");
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
