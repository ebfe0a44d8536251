// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgSketchModel.h"

#include "pvgError.h"
#include "pvgSketchCreate.h"
#include "pvgSketchCut.h"

#include <vtkMultiBlockDataSet.h>
#include <vtkPolyData.h>

namespace pvg
{
SketchModel::SketchModel(int size)
  : Voxels(std::make_unique<SketchGrid>(size))
{
}

void SketchModel::Reset(int size)
{
  this->Voxels = std::make_unique<SketchGrid>(size);
}

std::size_t SketchModel::Run(const std::string& name, const std::function<void()>& work,
                             const std::string& nothing)
{
  this->Voxels->BeginOperation(name);
  try
  {
    work();
  }
  catch (...)
  {
    this->Voxels->CancelOperation();
    throw;
  }
  const std::size_t changed = this->Voxels->EndOperation();
  if (changed == 0)
  {
    throw InputError(nothing);
  }
  return changed;
}

std::size_t SketchModel::Create(const std::vector<Stroke>& contours)
{
  return this->Run(
    "create", [&] { ApplyCreate(*this->Voxels, contours); },
    "create: the inflated contours lie outside the modelling cube [-1, 1]^3");
}

ExtrudeResult SketchModel::Extrude(const Stroke& contour, const Stroke& silhouette,
                                   const ExtrudeOptions& options)
{
  ExtrudeResult result;
  result.Changed = this->Run(
    "extrude", [&] { result = ApplyExtrude(*this->Voxels, contour, silhouette, options); },
    "extrude: the extrusion changes nothing (a protrusion inside the model, or a dig outside it)");
  return result;
}

SweepResult SketchModel::Sweep(const std::vector<Stroke>& contours, const Stroke& path)
{
  SweepResult result;
  this->Run(
    "sweep", [&] { result = ApplySweep(*this->Voxels, contours, path); },
    "sweep: the sweep changes nothing");
  return result;
}

std::size_t SketchModel::Cut(const Stroke& stroke)
{
  return this->Run(
    "cut", [&] { ApplyCut(*this->Voxels, stroke); }, "cut: the stroke misses the model");
}

std::size_t SketchModel::Deactivate(const Stroke& stroke)
{
  return this->Run(
    "deactivate", [&] { ApplyDeactivate(*this->Voxels, stroke); },
    "deactivate: the stroke misses the model (nothing on the side its tail points to)");
}

std::size_t SketchModel::Reactivate()
{
  return this->Run(
    "reactivate", [&] { ApplyReactivate(*this->Voxels); }, "reactivate: nothing is deactivated");
}

std::size_t SketchModel::UpdateSurfaces()
{
  const std::vector<int> dirty = this->Voxels->TakeDirtyBricks();
  this->ActiveSurface.Update(*this->Voxels, dirty);
  this->HiddenSurface.Update(*this->Voxels, dirty);
  return dirty.size();
}

vtkSmartPointer<vtkPolyData> SketchModel::Surface()
{
  this->UpdateSurfaces();
  return this->ActiveSurface.Mesh();
}

vtkSmartPointer<vtkPolyData> SketchModel::DeactivatedSurface()
{
  this->UpdateSurfaces();
  return this->HiddenSurface.Mesh();
}
}

namespace pvg
{
vtkMultiBlockDataSet* SketchModel::SurfacePieces()
{
  this->UpdateSurfaces();
  return this->ActiveSurface.Pieces();
}

vtkMultiBlockDataSet* SketchModel::DeactivatedSurfacePieces()
{
  this->UpdateSurfaces();
  return this->HiddenSurface.Pieces();
}
}
