// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPVGSketchPendingStrokes.h"

#include "pvgSketchModel.h"
#include "pvgSketchProjection.h"
#include "vtkPVGSketchModel.h"
#include "vtkPVGStroke.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkSmartPointer.h>

#include <vector>

vtkStandardNewMacro(vtkPVGSketchPendingStrokes);

struct vtkPVGSketchPendingStrokes::Internals
{
  std::vector<pvg::Stroke> Strokes;
  vtkSmartPointer<vtkPVGSketchModel> Model;
  vtkNew<vtkPolyData> Output;
  vtkNew<vtkPolyDataMapper> Mapper;
  vtkNew<vtkActor> Actor;
  vtkMTimeType Built = 0;
};

vtkPVGSketchPendingStrokes::vtkPVGSketchPendingStrokes()
  : Impl(new Internals)
{
  this->Impl->Mapper->SetInputData(this->Impl->Output);
  this->Impl->Mapper->ScalarVisibilityOff();
  this->Impl->Mapper->SetResolveCoincidentTopologyToPolygonOffset();
  this->Impl->Actor->SetMapper(this->Impl->Mapper);
  this->Impl->Actor->GetProperty()->LightingOff();
}

vtkPVGSketchPendingStrokes::~vtkPVGSketchPendingStrokes()
{
  delete this->Impl;
}

void vtkPVGSketchPendingStrokes::AddStroke(vtkPVGStroke* stroke)
{
  if (stroke)
  {
    this->Impl->Strokes.push_back(stroke->GetStroke());
    this->Modified();
  }
}

void vtkPVGSketchPendingStrokes::RemoveAllStrokes()
{
  this->Impl->Strokes.clear();
  this->Modified();
}

int vtkPVGSketchPendingStrokes::GetNumberOfStrokes()
{
  return int(this->Impl->Strokes.size());
}

void vtkPVGSketchPendingStrokes::SetModel(vtkPVGSketchModel* model)
{
  if (this->Impl->Model != model)
  {
    this->Impl->Model = model;
    this->Modified();
  }
}

vtkPVGSketchModel* vtkPVGSketchPendingStrokes::GetModel()
{
  return this->Impl->Model;
}

void vtkPVGSketchPendingStrokes::Update()
{
  vtkMTimeType time = this->GetMTime();
  if (this->Impl->Model)
  {
    time = std::max(time, this->Impl->Model->GetMTime());
  }
  if (time == this->Impl->Built)
  {
    return;
  }
  this->Impl->Built = time;
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  const pvg::SketchGrid* grid = this->Impl->Model ? &this->Impl->Model->GetModel().Grid() : nullptr;
  for (const pvg::Stroke& stroke : this->Impl->Strokes)
  {
    if (stroke.Points.size() < 2)
    {
      continue;
    }
    const pvg::CameraFrame frame(stroke.Camera);
    const double focal = frame.Depth(stroke.Camera.FocalPoint);
    const bool closed = stroke.IsClosed();
    lines->InsertNextCell(vtkIdType(stroke.Points.size() + (closed ? 1 : 0)));
    vtkIdType first = -1;
    for (const pvg::Point2& p : stroke.Points)
    {
      std::optional<pvg::Vec3> hit;
      if (grid)
      {
        hit = pvg::PickSurface(*grid, frame, p[0], p[1]);
      }
      const pvg::Vec3 world = hit ? *hit : frame.PointAtDepth(p[0], p[1], focal);
      const vtkIdType id = points->InsertNextPoint(world.data());
      lines->InsertCellPoint(id);
      first = first < 0 ? id : first;
    }
    if (closed)
    {
      lines->InsertCellPoint(first);
    }
  }
  this->Impl->Output->Initialize();
  this->Impl->Output->SetPoints(points);
  this->Impl->Output->SetLines(lines);
  this->Impl->Actor->GetProperty()->SetColor(this->Color);
  this->Impl->Actor->GetProperty()->SetLineWidth(float(this->LineWidth));
}

vtkPolyData* vtkPVGSketchPendingStrokes::GetOutput()
{
  this->Update();
  return this->Impl->Output;
}

vtkActor* vtkPVGSketchPendingStrokes::GetActor()
{
  this->Update();
  return this->Impl->Actor;
}

void vtkPVGSketchPendingStrokes::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Strokes: " << this->Impl->Strokes.size() << "\n";
  os << indent << "Model: " << this->Impl->Model.GetPointer() << "\n";
  os << indent << "Color: " << this->Color[0] << " " << this->Color[1] << " " << this->Color[2]
     << "\n";
  os << indent << "LineWidth: " << this->LineWidth << "\n";
}
