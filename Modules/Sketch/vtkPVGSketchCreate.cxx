// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPVGSketchCreate.h"

#include "pvgError.h"
#include "pvgSketchModel.h"
#include "pvgSketchScript.h"
#include "vtkPVGSketchModel.h"
#include "vtkPVGStroke.h"

#include <vtkObjectFactory.h>

#include <vector>

class vtkPVGSketchCreate::Strokes : public std::vector<pvg::Stroke>
{
};

vtkStandardNewMacro(vtkPVGSketchCreate);

vtkPVGSketchCreate::vtkPVGSketchCreate()
  : Contours(new Strokes)
{
}

vtkPVGSketchCreate::~vtkPVGSketchCreate()
{
  delete this->Contours;
}

void vtkPVGSketchCreate::AddContour(vtkPVGStroke* contour)
{
  if (contour)
  {
    this->Contours->push_back(contour->GetStroke());
    this->Modified();
  }
}

void vtkPVGSketchCreate::RemoveAllContours()
{
  this->Contours->clear();
  this->Modified();
}

int vtkPVGSketchCreate::GetNumberOfContours()
{
  return int(this->Contours->size());
}

vtkIdType vtkPVGSketchCreate::Run(vtkPVGSketchModel* model)
{
  pvg::SketchOperation operation;
  operation.Op = "create";
  operation.Strokes = *this->Contours;
  return vtkIdType(pvg::RunSketchOperation(model->GetModel(), operation).Changed);
}

void vtkPVGSketchCreate::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Contours: " << this->Contours->size() << "\n";
}
