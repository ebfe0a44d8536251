// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPVGSketchOperation.h"

#include "pvgError.h"
#include "vtkPVGSketchModel.h"

vtkPVGSketchOperation::vtkPVGSketchOperation() = default;
vtkPVGSketchOperation::~vtkPVGSketchOperation() = default;

bool vtkPVGSketchOperation::Apply(vtkPVGSketchModel* model)
{
  if (!model)
  {
    this->ErrorMessage = "no sketch model";
    return false;
  }
  try
  {
    this->ChangedVoxels = this->Run(model);
  }
  catch (const pvg::Error& error)
  {
    this->ErrorMessage = pvg::OneLine(error.what());
    model->SetErrorMessage(this->ErrorMessage);
    return false;
  }
  this->ErrorMessage.clear();
  model->Modified();
  return true;
}

void vtkPVGSketchOperation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ChangedVoxels: " << this->ChangedVoxels << "\n";
  os << indent << "ErrorMessage: " << this->ErrorMessage << "\n";
}
