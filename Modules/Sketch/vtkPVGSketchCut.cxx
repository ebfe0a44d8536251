// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPVGSketchCut.h"

#include "pvgError.h"
#include "pvgSketchCut.h"
#include "pvgSketchModel.h"
#include "pvgSketchScript.h"
#include "vtkPVGSketchModel.h"
#include "vtkPVGStroke.h"

#include <vtkCamera.h>
#include <vtkObjectFactory.h>

class vtkPVGSketchCut::Strokes
{
public:
  pvg::Stroke Stroke;
  bool HasStroke = false;
};

vtkStandardNewMacro(vtkPVGSketchCut);

vtkPVGSketchCut::vtkPVGSketchCut()
  : Data(new Strokes)
{
}

vtkPVGSketchCut::~vtkPVGSketchCut()
{
  delete this->Data;
}

void vtkPVGSketchCut::SetStroke(vtkPVGStroke* stroke)
{
  this->Data->HasStroke = stroke != nullptr;
  if (stroke)
  {
    this->Data->Stroke = stroke->GetStroke();
  }
  this->Modified();
}

vtkIdType vtkPVGSketchCut::Run(vtkPVGSketchModel* model)
{
  if (!this->Data->HasStroke)
  {
    throw pvg::InputError("cut: needs a stroke");
  }
  bool deactivate = this->Mode == DEACTIVATE;
  if (this->Mode == AUTO)
  {
    deactivate = pvg::DetectEndCorner(this->Data->Stroke.Points).Found;
  }
  this->Deactivated = deactivate;
  pvg::SketchOperation operation;
  operation.Op = deactivate ? "deactivate" : "cut";
  operation.First = this->Data->Stroke;
  return vtkIdType(pvg::RunSketchOperation(model->GetModel(), operation).Changed);
}

void vtkPVGSketchCut::GetFacingCamera(vtkCamera* camera)
{
  if (camera && this->Data->HasStroke)
  {
    pvg::Stroke stroke = this->Data->Stroke;
    try
    {
      if (this->Deactivated)
      {
        stroke = pvg::ReadDeactivateGesture(stroke).Body;
      }
      pvg::ApplyCamera(pvg::CameraFacingCut(stroke), camera);
    }
    catch (const pvg::Error& error)
    {
      this->ErrorMessage = error.what();
    }
  }
}

void vtkPVGSketchCut::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mode: " << this->Mode << "\n";
  os << indent << "Deactivated: " << this->Deactivated << "\n";
}
