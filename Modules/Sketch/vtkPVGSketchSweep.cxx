// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPVGSketchSweep.h"

#include "pvgError.h"
#include "pvgSketchModel.h"
#include "pvgSketchScript.h"
#include "vtkPVGSketchModel.h"
#include "vtkPVGStroke.h"

#include <vtkObjectFactory.h>

#include <vector>

class vtkPVGSketchSweep::Strokes
{
public:
  std::vector<pvg::Stroke> Contours;
  pvg::Stroke Path;
  bool HasPath = false;
};

vtkStandardNewMacro(vtkPVGSketchSweep);

vtkPVGSketchSweep::vtkPVGSketchSweep()
  : Data(new Strokes)
{
}

vtkPVGSketchSweep::~vtkPVGSketchSweep()
{
  delete this->Data;
}

void vtkPVGSketchSweep::AddContour(vtkPVGStroke* contour)
{
  if (contour)
  {
    this->Data->Contours.push_back(contour->GetStroke());
    this->Modified();
  }
}

void vtkPVGSketchSweep::RemoveAllContours()
{
  this->Data->Contours.clear();
  this->Modified();
}

void vtkPVGSketchSweep::SetPath(vtkPVGStroke* path)
{
  this->Data->HasPath = path != nullptr;
  if (path)
  {
    this->Data->Path = path->GetStroke();
  }
  this->Modified();
}

vtkIdType vtkPVGSketchSweep::Run(vtkPVGSketchModel* model)
{
  if (!this->Data->HasPath)
  {
    throw pvg::InputError("sweep: needs a path");
  }
  pvg::SketchOperation operation;
  operation.Op = "sweep";
  operation.Strokes = this->Data->Contours;
  operation.First = this->Data->Path;
  const pvg::SweepResult result = pvg::RunSketchOperation(model->GetModel(), operation).Sweep;
  this->RemovedVoxels = vtkIdType(result.Removed);
  this->AddedVoxels = vtkIdType(result.Added);
  return this->RemovedVoxels + this->AddedVoxels;
}

void vtkPVGSketchSweep::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Contours: " << this->Data->Contours.size() << "\n";
  os << indent << "RemovedVoxels: " << this->RemovedVoxels << "\n";
  os << indent << "AddedVoxels: " << this->AddedVoxels << "\n";
}
