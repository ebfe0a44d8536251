// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPVGStroke.h"

#include "pvgError.h"
#include "pvgJsonFormats.h"

#include <vtkCamera.h>
#include <vtkObjectFactory.h>

vtkStandardNewMacro(vtkPVGStroke);

vtkPVGStroke::vtkPVGStroke() = default;
vtkPVGStroke::~vtkPVGStroke() = default;

bool vtkPVGStroke::Load(const char* fileName)
{
  pvg::Stroke loaded;
  if (!pvg::CaptureError([&] { loaded = pvg::ReadStrokeFile(fileName ? fileName : ""); },
                         this->ErrorMessage))
  {
    vtkErrorMacro(<< this->ErrorMessage);
    return false;
  }
  this->SetStroke(loaded);
  return true;
}

bool vtkPVGStroke::Save(const char* fileName)
{
  if (!pvg::CaptureError([&] { pvg::WriteStrokeFile(fileName ? fileName : "", this->Data); },
                         this->ErrorMessage))
  {
    vtkErrorMacro(<< this->ErrorMessage);
    return false;
  }
  return true;
}

bool vtkPVGStroke::SetFromJSON(const char* text)
{
  pvg::Stroke parsed;
  if (!pvg::CaptureError([&] { parsed = pvg::ParseStroke(text ? text : "", "stroke"); },
                         this->ErrorMessage))
  {
    vtkErrorMacro(<< this->ErrorMessage);
    return false;
  }
  this->SetStroke(parsed);
  return true;
}

std::string vtkPVGStroke::GetAsJSON()
{
  return pvg::FormatStroke(this->Data);
}

void vtkPVGStroke::Initialize()
{
  this->Data.Points.clear();
  this->Modified();
}

void vtkPVGStroke::AddPoint(double x, double y)
{
  this->Data.Points.push_back({ x, y });
  this->Modified();
}

int vtkPVGStroke::GetNumberOfPoints()
{
  return static_cast<int>(this->Data.Points.size());
}

void vtkPVGStroke::GetPoint(int i, double point[2])
{
  if (i < 0 || i >= this->GetNumberOfPoints())
  {
    vtkErrorMacro(<< "point index " << i << " out of range");
    point[0] = point[1] = 0.0;
    return;
  }
  point[0] = this->Data.Points[i][0];
  point[1] = this->Data.Points[i][1];
}

void vtkPVGStroke::SetCamera(vtkCamera* camera, int windowWidth, int windowHeight)
{
  if (!camera)
  {
    return;
  }
  this->Data.Camera = pvg::CameraFromVTK(camera, windowWidth, windowHeight);
  this->Modified();
}

void vtkPVGStroke::GetCamera(vtkCamera* camera)
{
  if (camera)
  {
    pvg::ApplyCamera(this->Data.Camera, camera);
  }
}

void vtkPVGStroke::GetWindowSize(int size[2])
{
  size[0] = this->Data.Camera.WindowSize[0];
  size[1] = this->Data.Camera.WindowSize[1];
}

void vtkPVGStroke::SetClosedMode(int mode)
{
  if (mode < 0)
  {
    this->Data.Closed.reset();
  }
  else
  {
    this->Data.Closed = mode != 0;
  }
  this->Modified();
}

int vtkPVGStroke::GetClosedMode()
{
  return this->Data.Closed.has_value() ? (*this->Data.Closed ? 1 : 0) : -1;
}

bool vtkPVGStroke::IsClosed()
{
  return this->Data.IsClosed();
}

bool vtkPVGStroke::IsClockwise()
{
  return pvg::IsClockwise(this->Data.Points);
}

bool vtkPVGStroke::SelfIntersects()
{
  return pvg::SelfIntersects(this->Data.Points, this->IsClosed());
}

void vtkPVGStroke::Resample(double spacing)
{
  if (!(spacing > 0.0))
  {
    vtkErrorMacro(<< "resampling spacing must be positive, not " << spacing);
    return;
  }
  this->Data.Points = pvg::ResampleEvenly(this->Data.Points, spacing, this->IsClosed());
  this->Modified();
}

double vtkPVGStroke::GetLength()
{
  return pvg::PolylineLength(this->Data.Points, this->IsClosed());
}

void vtkPVGStroke::SetStroke(const pvg::Stroke& stroke)
{
  this->Data = stroke;
  this->Modified();
}

void vtkPVGStroke::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfPoints: " << this->Data.Points.size() << "\n";
  os << indent << "ClosedMode: " << this->GetClosedMode() << "\n";
  os << indent << "WindowSize: " << this->Data.Camera.WindowSize[0] << " x "
     << this->Data.Camera.WindowSize[1] << "\n";
}
