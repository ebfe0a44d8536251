// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPVGSketchExtrude.h"

#include "pvgError.h"
#include "pvgSketchModel.h"
#include "pvgSketchScript.h"
#include "vtkPVGSketchModel.h"
#include "vtkPVGStroke.h"

#include <vtkObjectFactory.h>

class vtkPVGSketchExtrude::Strokes
{
public:
  pvg::Stroke Contour, Silhouette;
  bool HasContour = false, HasSilhouette = false;
};

vtkStandardNewMacro(vtkPVGSketchExtrude);

vtkPVGSketchExtrude::vtkPVGSketchExtrude()
  : Data(new Strokes)
{
}

vtkPVGSketchExtrude::~vtkPVGSketchExtrude()
{
  delete this->Data;
}

void vtkPVGSketchExtrude::SetContour(vtkPVGStroke* contour)
{
  this->Data->HasContour = contour != nullptr;
  if (contour)
  {
    this->Data->Contour = contour->GetStroke();
  }
  this->Modified();
}

void vtkPVGSketchExtrude::SetSilhouette(vtkPVGStroke* silhouette)
{
  this->Data->HasSilhouette = silhouette != nullptr;
  if (silhouette)
  {
    this->Data->Silhouette = silhouette->GetStroke();
  }
  this->Modified();
}

vtkIdType vtkPVGSketchExtrude::Run(vtkPVGSketchModel* model)
{
  if (!this->Data->HasContour || !this->Data->HasSilhouette)
  {
    throw pvg::InputError("extrude: needs a contour and a silhouette");
  }
  pvg::SketchOperation operation;
  operation.Op = "extrude";
  operation.First = this->Data->Contour;
  operation.Second = this->Data->Silhouette;
  operation.Pierce = this->Pierce;
  operation.WallVoxels = this->WallVoxels;
  const pvg::ExtrudeResult result = pvg::RunSketchOperation(model->GetModel(), operation).Extrude;
  this->Kind = int(result.Type);
  this->DepthScale = result.DepthScale;
  return vtkIdType(result.Changed);
}

void vtkPVGSketchExtrude::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Pierce: " << this->Pierce << "\n";
  os << indent << "WallVoxels: " << this->WallVoxels << "\n";
  os << indent << "Kind: " << this->Kind << "\n";
}
