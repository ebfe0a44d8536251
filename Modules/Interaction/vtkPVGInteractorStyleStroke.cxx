// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPVGInteractorStyleStroke.h"

#include "vtkPVGStroke.h"
#include "vtkPVGStrokeRepresentation.h"

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkObjectFactory.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>

vtkStandardNewMacro(vtkPVGInteractorStyleStroke);

namespace
{
double SecondsNow()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}

vtkPVGInteractorStyleStroke::vtkPVGInteractorStyleStroke()
  : Stroke(vtkPVGStroke::New())
  , Representation(vtkPVGStrokeRepresentation::New())
{
}

vtkPVGInteractorStyleStroke::~vtkPVGInteractorStyleStroke()
{
  if (this->StrokeRenderer)
  {
    this->StrokeRenderer->RemoveViewProp(this->Representation);
  }
  this->Representation->Delete();
  this->Stroke->Delete();
}

vtkPVGStroke* vtkPVGInteractorStyleStroke::GetStroke()
{
  return this->Stroke;
}

vtkPVGStrokeRepresentation* vtkPVGInteractorStyleStroke::GetRepresentation()
{
  return this->Representation;
}

void vtkPVGInteractorStyleStroke::ClearStroke()
{
  if (this->Drawing)
  {
    this->Drawing = false;
    if (this->Interactor)
    {
      this->ReleaseFocus();
    }
    this->InvokeEvent(vtkCommand::EndInteractionEvent, nullptr);
  }
  if (this->StrokeRenderer)
  {
    this->StrokeRenderer->RemoveViewProp(this->Representation);
    this->StrokeRenderer = nullptr;
  }
  this->Representation->ClearStroke();
  this->Stroke->Initialize();
}

void vtkPVGInteractorStyleStroke::SetStrokeRenderer(vtkRenderer* renderer)
{
  if (this->ShowIn != renderer)
  {
    this->ShowIn = renderer;
    this->Modified();
  }
}

vtkRenderer* vtkPVGInteractorStyleStroke::GetStrokeRenderer()
{
  return this->ShowIn;
}

void vtkPVGInteractorStyleStroke::ShowStroke(vtkPVGStroke* stroke, vtkRenderer* renderer,
                                             bool subtract)
{
  this->ClearStroke();
  if (!stroke || !renderer)
  {
    return;
  }
  this->Stroke->SetStroke(stroke->GetStroke());
  this->Subtract = subtract;
  this->Representation->SetSubtract(subtract);
  this->Representation->SetCompleted(true);
  this->Representation->SetStroke(this->Stroke);
  renderer->AddViewProp(this->Representation);
  this->StrokeRenderer = renderer;
}

void vtkPVGInteractorStyleStroke::RenderNow()
{
  if (this->Interactor)
  {
    const double start = SecondsNow();
    this->Interactor->Render();
    this->LastRenderEnd = SecondsNow();
    this->LastRenderSeconds = this->LastRenderEnd - start;
  }
}

void vtkPVGInteractorStyleStroke::AddEventPoint()
{
  const int* position = this->Interactor->GetEventPosition();
  const double x = position[0], y = position[1];
  const int n = this->Stroke->GetNumberOfPoints();
  if (n > 0)
  {
    double last[2];
    this->Stroke->GetPoint(n - 1, last);
    if (std::hypot(x - last[0], y - last[1]) < std::max(this->MinimumPointDistance, 1e-9))
    {
      return;
    }
  }
  this->Stroke->AddPoint(x, y);
}

void vtkPVGInteractorStyleStroke::OnLeftButtonDown()
{
  if (!this->Interactor || this->State != VTKIS_NONE)
  {
    return; // another button is already moving the camera
  }
  const int* position = this->Interactor->GetEventPosition();
  this->FindPokedRenderer(position[0], position[1]);
  if (!this->CurrentRenderer)
  {
    return;
  }
  this->ClearStroke();
  vtkRenderWindow* window = this->Interactor->GetRenderWindow();
  const int* size = window ? window->GetSize() : this->Interactor->GetSize();
  this->Stroke->SetCamera(this->CurrentRenderer->GetActiveCamera(), size[0], size[1]);
  this->Stroke->SetClosedMode(-1);
  this->Subtract = this->Interactor->GetShiftKey() || this->Interactor->GetControlKey();
  this->AddEventPoint();

  this->Representation->SetSubtract(this->Subtract);
  this->Representation->SetCompleted(false);
  this->Representation->SetStroke(this->Stroke);
  vtkRenderer* showIn = this->ShowIn ? this->ShowIn.GetPointer() : this->CurrentRenderer;
  showIn->AddViewProp(this->Representation);
  this->StrokeRenderer = showIn;
  this->Drawing = true;
  this->GrabFocus(this->EventCallbackCommand);
  this->InvokeEvent(vtkCommand::StartInteractionEvent, nullptr);
}

void vtkPVGInteractorStyleStroke::OnMouseMove()
{
  if (this->Drawing)
  {
    const int before = this->Stroke->GetNumberOfPoints();
    this->AddEventPoint();
    if (this->Stroke->GetNumberOfPoints() != before)
    {
      this->Representation->SetStroke(this->Stroke);
      this->InvokeEvent(vtkCommand::InteractionEvent, nullptr);
      const double waited = SecondsNow() - this->LastRenderEnd;
      if (this->RenderWhileDrawing &&
          waited >= std::max(this->MinimumRenderInterval, this->LastRenderSeconds))
      {
        this->RenderNow();
      }
    }
    return;
  }
  this->Superclass::OnMouseMove();
}

void vtkPVGInteractorStyleStroke::OnLeftButtonUp()
{
  if (!this->Drawing)
  {
    return;
  }
  this->AddEventPoint();
  this->Drawing = false;
  if (this->Interactor)
  {
    this->ReleaseFocus();
  }
  this->InvokeEvent(vtkCommand::EndInteractionEvent, nullptr);
  if (this->Stroke->GetNumberOfPoints() < 2)
  {
    this->ClearStroke(); // a click: no stroke
    this->RenderNow();
    return;
  }
  this->Representation->SetStroke(this->Stroke);
  this->Representation->SetCompleted(true);
  if (this->RenderWhileDrawing)
  {
    this->RenderNow();
  }
  this->InvokeEvent(StrokeCompletedEvent, this->Stroke);
}

void vtkPVGInteractorStyleStroke::OnRightButtonDown()
{
  if (!this->Interactor || this->Drawing || this->State != VTKIS_NONE)
  {
    return;
  }
  const int* position = this->Interactor->GetEventPosition();
  this->FindPokedRenderer(position[0], position[1]);
  if (!this->CurrentRenderer)
  {
    return;
  }
  this->GrabFocus(this->EventCallbackCommand);
  this->StartRotate();
}

void vtkPVGInteractorStyleStroke::OnRightButtonUp()
{
  if (this->State == VTKIS_ROTATE)
  {
    this->EndRotate();
    if (this->Interactor)
    {
      this->ReleaseFocus();
    }
  }
}

// The middle button and the wheel move the camera as in vtkInteractorStyleTrackballCamera,
// except while a stroke is being drawn.
void vtkPVGInteractorStyleStroke::OnMiddleButtonDown()
{
  if (!this->Drawing)
  {
    this->Superclass::OnMiddleButtonDown();
  }
}

void vtkPVGInteractorStyleStroke::OnMouseWheelForward()
{
  if (!this->Drawing)
  {
    this->Superclass::OnMouseWheelForward();
  }
}

void vtkPVGInteractorStyleStroke::OnMouseWheelBackward()
{
  if (!this->Drawing)
  {
    this->Superclass::OnMouseWheelBackward();
  }
}

void vtkPVGInteractorStyleStroke::OnKeyPress()
{
  if (!this->Interactor)
  {
    return;
  }
  const char* key = this->Interactor->GetKeySym();
  if (this->Drawing && key && std::strcmp(key, "Escape") == 0)
  {
    this->ClearStroke(); // ends the interaction
    this->RenderNow();
  }
}

void vtkPVGInteractorStyleStroke::OnChar()
{
  // Deliberately empty: vtkInteractorStyle's keys (e/q quit, w/s wireframe, p pick, 3 stereo)
  // do not belong in an application's view.
}

void vtkPVGInteractorStyleStroke::CameraWillMove()
{
  if (this->ClearStrokeOnCameraMove && this->StrokeRenderer)
  {
    this->ClearStroke();
  }
}

void vtkPVGInteractorStyleStroke::StartRotate()
{
  this->CameraWillMove();
  this->Superclass::StartRotate();
}

void vtkPVGInteractorStyleStroke::StartPan()
{
  this->CameraWillMove();
  this->Superclass::StartPan();
}

void vtkPVGInteractorStyleStroke::StartDolly()
{
  this->CameraWillMove();
  this->Superclass::StartDolly();
}

void vtkPVGInteractorStyleStroke::StartSpin()
{
  this->CameraWillMove();
  this->Superclass::StartSpin();
}

void vtkPVGInteractorStyleStroke::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Drawing: " << (this->Drawing ? "On" : "Off") << "\n";
  os << indent << "Subtract: " << (this->Subtract ? "On" : "Off") << "\n";
  os << indent << "ClearStrokeOnCameraMove: " << (this->ClearStrokeOnCameraMove ? "On" : "Off")
     << "\n";
  os << indent << "StrokeRenderer: " << this->ShowIn.GetPointer() << "\n";
  os << indent << "RenderWhileDrawing: " << (this->RenderWhileDrawing ? "On" : "Off") << "\n";
  os << indent << "MinimumPointDistance: " << this->MinimumPointDistance << "\n";
  os << indent << "MinimumRenderInterval: " << this->MinimumRenderInterval << "\n";
  os << indent << "Stroke: " << this->Stroke->GetNumberOfPoints() << " points\n";
  os << indent << "Representation:\n";
  this->Representation->PrintSelf(os, indent.GetNextIndent());
}
