// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPVGInteractorStyleKnife.h"

#include "pvgCamera.h"
#include "pvgKnifeFrame.h"
#include "pvgKnifeScript.h"
#include "pvgJsonFormats.h"
#include "pvgStrokeGeometry.h"

#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkObjectFactory.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"

vtkStandardNewMacro(vtkPVGInteractorStyleKnife);

struct vtkPVGInteractorStyleKnife::Recording
{
  pvg::KnifeScript Script;
  bool Started = false;
  std::chrono::steady_clock::time_point Start;
  pvg::Camera View; ///< the view now (turned by right drags exactly as the replay turns it)
  bool RightDown = false;
  int Last[2] = { 0, 0 };
  pvg::Stroke Freeform; ///< the last freeform stroke
  bool Drawing = false; ///< a freeform stroke is being drawn
  bool HasStroke = false;
};

vtkPVGInteractorStyleKnife::vtkPVGInteractorStyleKnife()
  : Data(new Recording)
{
}

vtkPVGInteractorStyleKnife::~vtkPVGInteractorStyleKnife() = default;

void vtkPVGInteractorStyleKnife::Record(int type, int button)
{
  if (!this->Interactor)
  {
    return;
  }
  const int* position = this->Interactor->GetEventPosition();
  this->FindPokedRenderer(position[0], position[1]);
  Recording& r = *this->Data;
  if (!r.Started)
  {
    if (!this->CurrentRenderer || !this->Interactor->GetRenderWindow())
    {
      return;
    }
    const int* size = this->Interactor->GetRenderWindow()->GetSize();
    r.View = pvg::CameraFromVTK(this->CurrentRenderer->GetActiveCamera(), size[0], size[1]);
    r.Script.Camera = r.View;
    r.Start = std::chrono::steady_clock::now();
    r.Started = true;
  }
  pvg::KnifeEvent e;
  e.T = this->EventTime >= 0.0
    ? this->EventTime
    : std::chrono::duration<double>(std::chrono::steady_clock::now() - r.Start).count();
  if (!r.Script.Events.empty())
  {
    e.T = std::max(e.T, r.Script.Events.back().T);
  }
  e.Type = static_cast<pvg::KnifeEventType>(type);
  e.Button = static_cast<pvg::KnifeButton>(button);
  e.X = position[0];
  e.Y = position[1];
  e.Shift = this->Interactor->GetShiftKey() != 0;
  e.Ctrl = this->Interactor->GetControlKey() != 0;
  r.Script.Events.push_back(e);
  this->InvokeEvent(RecordedEvent);
}

void vtkPVGInteractorStyleKnife::AddStrokePoint()
{
  const int* position = this->Interactor->GetEventPosition();
  pvg::Polyline2& points = this->Data->Freeform.Points;
  const pvg::Point2 p{ static_cast<double>(position[0]), static_cast<double>(position[1]) };
  if (points.empty() || points.back() != p)
  {
    points.push_back(p);
    this->InvokeEvent(StrokeChangedEvent);
  }
}

void vtkPVGInteractorStyleKnife::OnLeftButtonDown()
{
  if (this->Interactor && (this->StrokeMode || this->Interactor->GetShiftKey()))
  {
    // A freeform stroke: the view's camera and window now, the points as they come.
    const int* position = this->Interactor->GetEventPosition();
    this->FindPokedRenderer(position[0], position[1]);
    if (!this->CurrentRenderer || !this->Interactor->GetRenderWindow())
    {
      return;
    }
    const int* size = this->Interactor->GetRenderWindow()->GetSize();
    Recording& r = *this->Data;
    r.Freeform = pvg::Stroke();
    r.Freeform.Camera = pvg::CameraFromVTK(this->CurrentRenderer->GetActiveCamera(), size[0], size[1]);
    r.Freeform.Closed = false; // a cut, never a closed outline
    r.Drawing = true;
    r.HasStroke = true;
    this->AddStrokePoint();
    return;
  }
  this->Record(static_cast<int>(pvg::KnifeEventType::Press),
               static_cast<int>(pvg::KnifeButton::Left));
}

void vtkPVGInteractorStyleKnife::OnLeftButtonUp()
{
  if (this->Data->Drawing)
  {
    this->AddStrokePoint();
    this->Data->Drawing = false;
    if (this->Data->Freeform.Points.size() >= 2)
    {
      this->InvokeEvent(StrokeEvent);
    }
    return;
  }
  this->Record(static_cast<int>(pvg::KnifeEventType::Release),
               static_cast<int>(pvg::KnifeButton::Left));
}

void vtkPVGInteractorStyleKnife::OnRightButtonDown()
{
  this->Record(static_cast<int>(pvg::KnifeEventType::Press),
               static_cast<int>(pvg::KnifeButton::Right));
  this->Data->RightDown = true;
  const int* position = this->Interactor->GetEventPosition();
  this->Data->Last[0] = position[0];
  this->Data->Last[1] = position[1];
}

void vtkPVGInteractorStyleKnife::OnRightButtonUp()
{
  this->Record(static_cast<int>(pvg::KnifeEventType::Release),
               static_cast<int>(pvg::KnifeButton::Right));
  this->Data->RightDown = false;
}

void vtkPVGInteractorStyleKnife::OnMouseMove()
{
  if (this->Data->Drawing)
  {
    this->AddStrokePoint();
    return;
  }
  this->Record(static_cast<int>(pvg::KnifeEventType::Move),
               static_cast<int>(pvg::KnifeButton::None));
  Recording& r = *this->Data;
  if (r.RightDown && r.Started && this->CurrentRenderer)
  {
    const int* position = this->Interactor->GetEventPosition();
    // The replay's rotation, so that the view shown is the view replayed.
    r.View = pvg::RotateView(r.View, position[0] - r.Last[0], position[1] - r.Last[1]);
    r.Last[0] = position[0];
    r.Last[1] = position[1];
    pvg::ApplyCamera(r.View, this->CurrentRenderer->GetActiveCamera());
    this->CurrentRenderer->ResetCameraClippingRange();
    this->Interactor->Render();
  }
}

std::string vtkPVGInteractorStyleKnife::GetScriptText()
{
  return this->Data->Started ? pvg::FormatKnifeScript(this->Data->Script) : std::string();
}

int vtkPVGInteractorStyleKnife::GetNumberOfEvents()
{
  return static_cast<int>(this->Data->Script.Events.size());
}

void vtkPVGInteractorStyleKnife::ClearScript()
{
  this->Data.reset(new Recording);
}

void vtkPVGInteractorStyleKnife::TruncateScript(int numberOfEvents)
{
  auto& events = this->Data->Script.Events;
  if (numberOfEvents >= 0 && static_cast<std::size_t>(numberOfEvents) < events.size())
  {
    events.resize(static_cast<std::size_t>(numberOfEvents));
  }
}

const pvg::KnifeScript& vtkPVGInteractorStyleKnife::GetScript() const
{
  return this->Data->Script;
}

void vtkPVGInteractorStyleKnife::SetScript(const pvg::KnifeScript& script, const pvg::Camera& view)
{
  Recording& r = *this->Data;
  r.Script = script;
  r.View = view;
  r.RightDown = false;
  if (!r.Started && !script.Events.empty())
  {
    // A script continued in this process: its clock goes on after its last event.
    r.Start = std::chrono::steady_clock::now() -
      std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(script.Events.back().T + 1.0));
    r.Started = true;
  }
}

bool vtkPVGInteractorStyleKnife::IsDrawingStroke()
{
  return this->Data->Drawing;
}

std::string vtkPVGInteractorStyleKnife::GetStrokeText()
{
  return this->Data->HasStroke ? pvg::FormatStroke(this->Data->Freeform) : std::string();
}

int vtkPVGInteractorStyleKnife::GetNumberOfStrokePoints()
{
  return static_cast<int>(this->Data->Freeform.Points.size());
}

const pvg::Stroke& vtkPVGInteractorStyleKnife::GetStroke() const
{
  return this->Data->Freeform;
}

void vtkPVGInteractorStyleKnife::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "EventTime: " << this->EventTime << "\n";
  os << indent << "NumberOfEvents: " << this->Data->Script.Events.size() << "\n";
  os << indent << "StrokeMode: " << this->StrokeMode << "\n";
  os << indent << "StrokePoints: " << this->Data->Freeform.Points.size() << "\n";
}
