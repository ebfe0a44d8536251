// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPVGStrokeRepresentation.h"

#include "pvgStrokeGeometry.h"
#include "vtkPVGStroke.h"

#include <vtkActor2D.h>
#include <vtkCellArray.h>
#include <vtkCoordinate.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkPropCollection.h>
#include <vtkProperty2D.h>
#include <vtkViewport.h>
#include <vtkWindow.h>

#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkPVGStrokeRepresentation);

namespace
{
// Display-coordinate points are given to the 2D mappers as they are.
void SetUpActor(vtkPolyData* data, vtkPolyDataMapper2D* mapper, vtkActor2D* actor)
{
  mapper->SetInputData(data);
  vtkNew<vtkCoordinate> display;
  display->SetCoordinateSystemToDisplay();
  mapper->SetTransformCoordinate(display);
  mapper->ScalarVisibilityOff();
  actor->SetMapper(mapper);
}

pvg::Point2 Normalized(double x, double y)
{
  const double length = std::hypot(x, y);
  if (length <= 1e-12)
  {
    return { 0.0, 0.0 };
  }
  return { x / length, y / length };
}
}

vtkPVGStrokeRepresentation::vtkPVGStrokeRepresentation()
{
  SetUpActor(this->LineData, this->LineMapper, this->LineActor);
  SetUpActor(this->HatchData, this->HatchMapper, this->HatchActor);
  this->LineActor->GetProperty()->SetLineWidth(this->LineWidth);
  this->HatchActor->GetProperty()->SetLineWidth(1.5);
  this->HatchActor->GetProperty()->SetOpacity(0.9);
}

vtkPVGStrokeRepresentation::~vtkPVGStrokeRepresentation() = default;

void vtkPVGStrokeRepresentation::SetStroke(vtkPVGStroke* stroke)
{
  if (!stroke)
  {
    this->ClearStroke();
    return;
  }
  this->Stroke->SetStroke(stroke->GetStroke());
  this->Modified();
}

void vtkPVGStrokeRepresentation::ClearStroke()
{
  this->Stroke->Initialize();
  this->Modified();
}

int vtkPVGStrokeRepresentation::GetNumberOfPoints()
{
  return this->Stroke->GetNumberOfPoints();
}

bool vtkPVGStrokeRepresentation::IsHatched()
{
  const pvg::Stroke& stroke = this->Stroke->GetStroke();
  return stroke.Points.size() >= 2 && (this->Completed || stroke.IsClosed());
}

void vtkPVGStrokeRepresentation::BuildGeometry(int windowWidth, int windowHeight, vtkPolyData* line,
                                               vtkPolyData* hatch)
{
  const pvg::Stroke& stroke = this->Stroke->GetStroke();
  const bool closed = stroke.Points.size() >= 3 && stroke.IsClosed();

  // Where the stroke's camera puts its points in a window of this size.
  const double fromW = stroke.Camera.WindowSize[0], fromH = stroke.Camera.WindowSize[1];
  const bool rescale = windowWidth > 0 && windowHeight > 0 && fromW > 0 && fromH > 0 &&
    (static_cast<int>(fromW) != windowWidth || static_cast<int>(fromH) != windowHeight);
  const double scale = rescale ? windowHeight / fromH : 1.0;
  pvg::Polyline2 points;
  points.reserve(stroke.Points.size());
  for (const pvg::Point2& p : stroke.Points)
  {
    if (rescale)
    {
      points.push_back({ 0.5 * windowWidth + (p[0] - 0.5 * fromW) * scale,
                         0.5 * windowHeight + (p[1] - 0.5 * fromH) * scale });
    }
    else
    {
      points.push_back(p);
    }
  }

  // The line: one polyline, through the first point again when closed.
  {
    vtkNew<vtkPoints> xyz;
    vtkNew<vtkCellArray> cells;
    if (points.size() >= 2)
    {
      std::vector<vtkIdType> ids;
      for (const pvg::Point2& p : points)
      {
        ids.push_back(xyz->InsertNextPoint(p[0], p[1], 0.0));
      }
      if (closed)
      {
        ids.push_back(ids.front());
      }
      cells->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    }
    line->Initialize();
    line->SetPoints(xyz);
    line->SetLines(cells);
  }

  // The hatching: ticks every HatchSpacing pixels, on the inside.
  vtkNew<vtkPoints> xyz;
  vtkNew<vtkCellArray> cells;
  if (this->IsHatched() && pvg::PolylineLength(points, closed) > 1.0)
  {
    const pvg::Polyline2 samples = pvg::ResampleEvenly(points, this->HatchSpacing, closed);
    // Right-hand normal of a direction (dx, dy) with y up is (dy, -dx). A closed loop drawn
    // counter-clockwise has its inside on the left: flip.
    const double side = (closed && !pvg::IsClockwise(points)) ? -1.0 : 1.0;
    const std::size_t n = samples.size();
    const double gap = 0.5 * this->LineWidth + 1.0; // start just off the line
    for (std::size_t i = 0; i < n; ++i)
    {
      if (!closed && (i == 0 || i + 1 == n) && n > 2)
      {
        continue; // no ticks sticking out of an open stroke's ends
      }
      const pvg::Point2& prev = (i > 0) ? samples[i - 1] : (closed ? samples[n - 1] : samples[i]);
      const pvg::Point2& next = (i + 1 < n) ? samples[i + 1] : (closed ? samples[0] : samples[i]);
      const pvg::Point2 t = Normalized(next[0] - prev[0], next[1] - prev[1]);
      if (t[0] == 0.0 && t[1] == 0.0)
      {
        continue;
      }
      const double nx = side * t[1], ny = -side * t[0];
      const pvg::Point2& p = samples[i];
      const vtkIdType ids[2] = {
        xyz->InsertNextPoint(p[0] + gap * nx, p[1] + gap * ny, 0.0),
        xyz->InsertNextPoint(p[0] + (gap + this->HatchLength) * nx,
                             p[1] + (gap + this->HatchLength) * ny, 0.0),
      };
      cells->InsertNextCell(2, ids);
    }
  }
  hatch->Initialize();
  hatch->SetPoints(xyz);
  hatch->SetLines(cells);
}

void vtkPVGStrokeRepresentation::UpdateActors(vtkViewport* viewport)
{
  int size[2] = { 0, 0 };
  if (vtkWindow* window = viewport ? viewport->GetVTKWindow() : nullptr)
  {
    const int* actual = window->GetActualSize();
    size[0] = actual[0];
    size[1] = actual[1];
  }
  const vtkMTimeType mtime = std::max(this->GetMTime(), this->Stroke->GetMTime());
  if (mtime > this->BuiltTime || size[0] != this->BuiltSize[0] || size[1] != this->BuiltSize[1])
  {
    this->BuildGeometry(size[0], size[1], this->LineData, this->HatchData);
    const double* colour = this->Subtract ? this->SubtractColor : this->AddColor;
    this->LineActor->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
    this->LineActor->GetProperty()->SetLineWidth(this->LineWidth);
    this->HatchActor->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
    this->BuiltTime = mtime;
    this->BuiltSize[0] = size[0];
    this->BuiltSize[1] = size[1];
  }
}

int vtkPVGStrokeRepresentation::RenderOpaqueGeometry(vtkViewport*)
{
  return 0;
}

int vtkPVGStrokeRepresentation::RenderOverlay(vtkViewport* viewport)
{
  if (!this->GetVisibility() || this->Stroke->GetNumberOfPoints() < 2)
  {
    return 0;
  }
  this->UpdateActors(viewport);
  int rendered = this->LineActor->RenderOverlay(viewport);
  if (this->HatchData->GetNumberOfCells() > 0)
  {
    rendered += this->HatchActor->RenderOverlay(viewport);
  }
  return rendered;
}

void vtkPVGStrokeRepresentation::ReleaseGraphicsResources(vtkWindow* window)
{
  this->LineActor->ReleaseGraphicsResources(window);
  this->HatchActor->ReleaseGraphicsResources(window);
}

void vtkPVGStrokeRepresentation::GetActors2D(vtkPropCollection* collection)
{
  collection->AddItem(this->LineActor);
  collection->AddItem(this->HatchActor);
}

void vtkPVGStrokeRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfPoints: " << this->Stroke->GetNumberOfPoints() << "\n";
  os << indent << "Completed: " << (this->Completed ? "On" : "Off") << "\n";
  os << indent << "Subtract: " << (this->Subtract ? "On" : "Off") << "\n";
  os << indent << "AddColor: (" << this->AddColor[0] << ", " << this->AddColor[1] << ", "
     << this->AddColor[2] << ")\n";
  os << indent << "SubtractColor: (" << this->SubtractColor[0] << ", " << this->SubtractColor[1]
     << ", " << this->SubtractColor[2] << ")\n";
  os << indent << "LineWidth: " << this->LineWidth << "\n";
  os << indent << "HatchLength: " << this->HatchLength << "\n";
  os << indent << "HatchSpacing: " << this->HatchSpacing << "\n";
}
