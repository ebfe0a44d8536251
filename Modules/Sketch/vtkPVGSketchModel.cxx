// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPVGSketchModel.h"

#include "pvgError.h"
#include "pvgSketchModel.h"

#include <vtkImageData.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>

vtkStandardNewMacro(vtkPVGSketchModel);

vtkPVGSketchModel::vtkPVGSketchModel()
  : Model(new pvg::SketchModel(256))
{
}

vtkPVGSketchModel::~vtkPVGSketchModel()
{
  delete this->Model;
}

bool vtkPVGSketchModel::Initialize(int size)
{
  try
  {
    this->Model->Reset(size);
  }
  catch (const pvg::Error& error)
  {
    this->ErrorMessage = error.what();
    return false;
  }
  this->ErrorMessage.clear();
  this->Modified();
  return true;
}

int vtkPVGSketchModel::GetSize()
{
  return this->Model->Grid().Size();
}
double vtkPVGSketchModel::GetSpacing()
{
  return this->Model->Grid().Spacing();
}

bool vtkPVGSketchModel::Undo()
{
  const bool done = this->Model->Undo();
  if (done)
  {
    this->Modified();
  }
  return done;
}

bool vtkPVGSketchModel::Redo()
{
  const bool done = this->Model->Redo();
  if (done)
  {
    this->Modified();
  }
  return done;
}

bool vtkPVGSketchModel::CanUndo()
{
  return this->Model->Grid().CanUndo();
}
bool vtkPVGSketchModel::CanRedo()
{
  return this->Model->Grid().CanRedo();
}
int vtkPVGSketchModel::GetNumberOfUndoSteps()
{
  return int(this->Model->Grid().UndoHistory().size());
}
vtkIdType vtkPVGSketchModel::GetHistoryBytes()
{
  return vtkIdType(this->Model->Grid().HistoryBytes());
}

bool vtkPVGSketchModel::Reactivate()
{
  try
  {
    this->Model->Reactivate();
  }
  catch (const pvg::Error& error)
  {
    this->ErrorMessage = error.what();
    return false;
  }
  this->ErrorMessage.clear();
  this->Modified();
  return true;
}

vtkIdType vtkPVGSketchModel::GetNumberOfActiveVoxels()
{
  return vtkIdType(this->Model->Grid().Count(pvg::VoxelActive));
}
vtkIdType vtkPVGSketchModel::GetNumberOfDeactivatedVoxels()
{
  return vtkIdType(this->Model->Grid().Count(pvg::VoxelDeactivated));
}
int vtkPVGSketchModel::GetVoxel(int i, int j, int k)
{
  return this->Model->Grid().At(i, j, k);
}

void vtkPVGSketchModel::GetVolume(vtkImageData* volume)
{
  if (!volume)
  {
    return;
  }
  const pvg::SketchGrid& grid = this->Model->Grid();
  const int n = grid.Size();
  volume->Initialize();
  volume->SetDimensions(n, n, n);
  volume->SetOrigin(-1.0, -1.0, -1.0);
  volume->SetSpacing(grid.Spacing(), grid.Spacing(), grid.Spacing());
  vtkNew<vtkUnsignedCharArray> states;
  states->SetName("SketchState");
  states->SetNumberOfTuples(vtkIdType(grid.Data().size()));
  std::copy(grid.Data().begin(), grid.Data().end(), states->GetPointer(0));
  volume->GetPointData()->SetScalars(states);
}

vtkPolyData* vtkPVGSketchModel::GetSurface()
{
  this->UpdatedBricks = int(this->Model->UpdateSurfaces());
  return this->Model->Surface();
}

vtkPolyData* vtkPVGSketchModel::GetDeactivatedSurface()
{
  this->UpdatedBricks = int(this->Model->UpdateSurfaces());
  return this->Model->DeactivatedSurface();
}

vtkMultiBlockDataSet* vtkPVGSketchModel::GetSurfacePieces()
{
  this->UpdatedBricks = int(this->Model->UpdateSurfaces());
  return this->Model->SurfacePieces();
}

vtkMultiBlockDataSet* vtkPVGSketchModel::GetDeactivatedSurfacePieces()
{
  this->UpdatedBricks = int(this->Model->UpdateSurfaces());
  return this->Model->DeactivatedSurfacePieces();
}

void vtkPVGSketchModel::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Size: " << this->GetSize() << "\n";
  os << indent << "UndoSteps: " << this->GetNumberOfUndoSteps() << "\n";
  os << indent << "HistoryBytes: " << this->GetHistoryBytes() << "\n";
  os << indent << "ErrorMessage: " << this->ErrorMessage << "\n";
}
