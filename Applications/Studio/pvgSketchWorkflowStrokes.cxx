// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The sketch workflow's buttons, strokes and gestures (pvgSketchWorkflow.h), and the replay of a
// script's operations through the same paths.
#include "pvgSketchWorkflow.h" // first: the sketch core's TBB headers precede Qt's (see there)

#include "pvgCamera.h"
#include "pvgError.h"
#include "pvgSketchCut.h"
#include "pvgSketchExtrude.h"
#include "pvgSketchPanel.h"
#include "pvgStrokeGeometry.h"
#include "pvgStudioKit.h"
#include "vtkPVGStroke.h"

#include <QCheckBox>
#include <QTimer>

#include <vtkCamera.h>
#include <vtkRenderWindowInteractor.h>

#include <algorithm>

namespace pvg
{
namespace
{
QString Q(const std::string& text)
{
  return QString::fromStdString(OneLine(text));
}

/// Width of a stroke's bounding box in pixels: a jiggled click is not a stroke.
double Extent(const Stroke& stroke)
{
  if (stroke.Points.empty())
  {
    return 0.0;
  }
  double lo[2] = { stroke.Points[0][0], stroke.Points[0][1] }, hi[2] = { lo[0], lo[1] };
  for (const auto& p : stroke.Points)
  {
    for (int a = 0; a < 2; ++a)
    {
      lo[a] = std::min(lo[a], p[a]);
      hi[a] = std::max(hi[a], p[a]);
    }
  }
  return std::max(hi[0] - lo[0], hi[1] - lo[1]);
}
}

/// New: an empty model. At another size the recording starts again (a script has one size).
void SketchWorkflow::newModel(int size)
{
  this->Turn->finish();
  this->Contours.clear();
  this->Taken.clear();
  this->WaitingSecond = false;
  this->Style->ClearStroke();
  if (size != this->Model->GetSize() || this->Record.Operations.empty())
  {
    this->Model->Initialize(size);
    this->Record = SketchScript{};
    this->Record.Size = size;
    this->show();
    this->status(QStringLiteral("New model of %1 x %1 x %1 voxels").arg(size));
    return;
  }
  SketchOperation operation;
  operation.Op = "new";
  this->run(operation, nullptr);
}

bool SketchWorkflow::create(QString* error)
{
  if (this->WaitingSecond)
  {
    return this->fail(QStringLiteral("Sketch: draw the second stroke of the extrusion first"),
                      error);
  }
  if (this->Contours.empty())
  {
    return this->fail(QStringLiteral("Sketch: create: draw closed contours first"), error);
  }
  SketchOperation operation;
  operation.Op = "create";
  operation.Strokes = this->Contours;
  return this->run(operation, error);
}

/// Extrude/Sweep: takes the contours and turns the view so they are seen edge-on; pressed
/// while waiting for the second stroke, it cancels.
bool SketchWorkflow::extrudeSweep(QString* error)
{
  if (this->WaitingSecond)
  {
    this->WaitingSecond = false;
    this->Taken.clear();
    this->updatePanel();
    this->status(QStringLiteral("Extrude/sweep cancelled"));
    return true;
  }
  if (this->Contours.empty())
  {
    return this->fail(
      QStringLiteral("Sketch: extrude/sweep: draw a closed contour on the model first"), error);
  }
  this->Taken = this->Contours;
  this->Contours.clear();
  this->WaitingSecond = true;
  this->Style->ClearStroke();
  // From the view the contour was drawn over, whatever the view did since: edge-on.
  vtkNew<vtkCamera> target;
  ApplyCamera(this->Taken.back().Camera, target);
  target->Azimuth(90.0);
  target->OrthogonalizeViewUp();
  this->turnTo(target);
  this->updatePanel();
  this->status(QStringLiteral("Draw the silhouette or the sweep path"));
  return true;
}

bool SketchWorkflow::history(const std::string& op, QString* error)
{
  SketchOperation operation;
  operation.Op = op;
  this->WaitingSecond = false;
  this->Taken.clear();
  return this->run(operation, error);
}

/// A stroke drawn (or replayed). `forced` ("" reads the gesture) names the operation.
bool SketchWorkflow::stroke(const Stroke& stroke, const std::string& forced, QString* error)
{
  if (this->WaitingSecond)
  {
    return this->second(stroke, forced, error);
  }
  if (forced == "contour" || (forced.empty() && stroke.IsClosed()))
  {
    this->Contours.push_back(stroke);
    // The pending display (vtkPVGSketchPendingStrokes) takes over from the stroke overlay: the
    // contour stays in place on the model or the focal plane when the view turns.
    this->Style->ClearStroke();
    this->updatePanel();
    this->status(
      QStringLiteral("Contour %1: press Create or Extrude/Sweep").arg(this->Contours.size()));
    return true;
  }
  std::string op = forced;
  if (op.empty())
  {
    op = DetectEndCorner(stroke.Points).Found ? "deactivate" : "cut";
  }
  SketchOperation operation;
  operation.Op = op;
  operation.First = stroke;
  if (!this->run(operation, error))
  {
    return false;
  }
  // Face the cut face (section 3.3.5).
  try
  {
    const Stroke body = op == "deactivate" ? ReadDeactivateGesture(stroke).Body : stroke;
    vtkNew<vtkCamera> target;
    ApplyCamera(CameraFacingCut(body), target);
    this->turnTo(target);
  }
  catch (const std::exception&)
  {
    // The cut is done; the view just stays.
  }
  return true;
}

/// The second stroke of an extrusion or a sweep.
bool SketchWorkflow::second(const Stroke& stroke, const std::string& forced, QString* error)
{
  std::string op = forced;
  if (op.empty())
  {
    if (stroke.IsClosed())
    {
      op = "extrude"; // loop extrusion
    }
    else
    {
      try
      {
        const ContourFrame frame =
          FrameContour(this->Model->GetModel().Grid(), this->Taken, stroke.Camera, "extrude/sweep");
        op = EndsNearContour(frame, stroke) ? "extrude" : "sweep";
      }
      catch (const std::exception& e)
      {
        return this->fail(
          QStringLiteral("Sketch: %1 (draw again, or press Cancel)").arg(Q(e.what())), error);
      }
    }
  }
  SketchOperation operation;
  operation.Op = op;
  if (op == "extrude")
  {
    operation.First = this->Taken.back();
    operation.Second = stroke;
    operation.Pierce = this->Pierce;
    operation.WallVoxels = this->WallVoxels;
  }
  else
  {
    operation.Strokes = this->Taken;
    operation.First = stroke;
  }
  if (!this->run(operation, error))
  {
    return false;
  }
  this->WaitingSecond = false;
  this->Taken.clear();
  this->updatePanel();
  return true;
}

/// A click: on empty space it reactivates.
void SketchWorkflow::click(int x, int y)
{
  if (this->WaitingSecond || this->Model->GetNumberOfDeactivatedVoxels() == 0)
  {
    return;
  }
  if (this->Picker->Pick(x, y, 0.0, this->Main) && this->Picker->GetActor() == this->surfaceActor())
  {
    return;
  }
  this->history("reactivate", nullptr);
}

void SketchWorkflow::OnStroke(vtkObject*, unsigned long, void* clientData, void*)
{
  auto* self = static_cast<SketchWorkflow*>(clientData);
  const Stroke stroke = self->Style->GetStroke()->GetStroke();
  if (Extent(stroke) < 4.0)
  {
    self->Style->ClearStroke();
    return;
  }
  self->Turn->finish();
  self->stroke(stroke, "", nullptr);
}

void SketchWorkflow::OnInteraction(vtkObject*, unsigned long event, void* clientData, void*)
{
  auto* self = static_cast<SketchWorkflow*>(clientData);
  if (event == vtkCommand::StartInteractionEvent)
  {
    self->DrawingStarted = self->Style->IsDrawing();
    return;
  }
  // EndInteractionEvent: a drawing of fewer than 2 points is a click.
  if (self->DrawingStarted && self->Style->GetStroke()->GetNumberOfPoints() < 2 &&
      self->Style->GetInteractor())
  {
    const int* p = self->Style->GetInteractor()->GetEventPosition();
    const int x = p[0], y = p[1];
    // After the style has finished with the release.
    QTimer::singleShot(0, [self, x, y]() { self->click(x, y); });
  }
  self->DrawingStarted = false;
}

/// Looks at the model as the person who drew the stroke did.
void SketchWorkflow::takeCamera(const Stroke& stroke)
{
  this->Turn->finish();
  ApplyCamera(stroke.Camera, this->Main->GetActiveCamera());
}

/// One operation of a script, through the paths of the buttons and the strokes.
bool SketchWorkflow::replay(const SketchOperation& operation, QString* error)
{
  const std::string& op = operation.Op;
  if (op == "create")
  {
    for (const Stroke& contour : operation.Strokes)
    {
      this->takeCamera(contour);
      this->stroke(contour, "contour", error);
    }
    return this->create(error);
  }
  if (op == "extrude" || op == "sweep")
  {
    const std::vector<Stroke> contours =
      op == "extrude" ? std::vector<Stroke>{ operation.First } : operation.Strokes;
    for (const Stroke& contour : contours)
    {
      this->takeCamera(contour);
      this->stroke(contour, "contour", error);
    }
    this->Pierce = operation.Pierce;
    this->WallVoxels = operation.WallVoxels;
    if (!this->extrudeSweep(error))
    {
      return false;
    }
    const Stroke& second = op == "extrude" ? operation.Second : operation.First;
    this->takeCamera(second);
    const bool ok = this->stroke(second, op, error);
    this->WallVoxels = 4.0;
    this->Pierce = this->Panel && this->Panel->PierceBox->isChecked();
    return ok;
  }
  if (op == "cut" || op == "deactivate")
  {
    this->takeCamera(operation.First);
    return this->stroke(operation.First, op, error);
  }
  if (op == "new")
  {
    this->newModel(this->Model->GetSize());
    return true;
  }
  return this->history(op, error); // undo, redo, reactivate
}

vtkActor* SketchWorkflow::surfaceActor()
{
  return this->UseNPR ? this->NPR->GetSurfaceActor() : this->ActiveActor.Get();
}
}
