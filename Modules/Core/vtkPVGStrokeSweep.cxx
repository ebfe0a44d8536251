// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPVGStrokeSweep.h"

#include "pvgError.h"
#include "pvgFilterError.h"
#include "vtkPVGStroke.h"

#include <vtkDataSet.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSMPTools.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkStructuredGrid.h>

vtkStandardNewMacro(vtkPVGStrokeSweep);
vtkCxxSetObjectMacro(vtkPVGStrokeSweep, Stroke, vtkPVGStroke);

vtkPVGStrokeSweep::vtkPVGStrokeSweep() = default;

vtkPVGStrokeSweep::~vtkPVGStrokeSweep()
{
  this->SetStroke(nullptr);
}

vtkMTimeType vtkPVGStrokeSweep::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->Stroke)
  {
    t = std::max(t, this->Stroke->GetMTime());
  }
  return t;
}

int vtkPVGStrokeSweep::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

bool vtkPVGStrokeSweep::BoundsFromInformation(vtkInformation* inInfo, double bounds[6])
{
  if (!inInfo || !inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    return false;
  }
  int extent[6];
  double origin[3] = { 0, 0, 0 }, spacing[3] = { 1, 1, 1 };
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
  if (inInfo->Has(vtkDataObject::ORIGIN()))
  {
    inInfo->Get(vtkDataObject::ORIGIN(), origin);
  }
  if (inInfo->Has(vtkDataObject::SPACING()))
  {
    inInfo->Get(vtkDataObject::SPACING(), spacing);
  }
  for (int a = 0; a < 3; ++a)
  {
    bounds[2 * a] = origin[a] + extent[2 * a] * spacing[a];
    bounds[2 * a + 1] = origin[a] + extent[2 * a + 1] * spacing[a];
  }
  return extent[1] >= extent[0] && extent[3] >= extent[2] && extent[5] >= extent[4];
}

int vtkPVGStrokeSweep::RequestInformation(vtkInformation*, vtkInformationVector** inputVector,
                                          vtkInformationVector* outputVector)
{
  // The lattice's size depends only on the stroke and the volume's bounds, both known now:
  // build it here so that the output announces its true whole extent downstream.
  this->ErrorMessage.clear();
  this->Lattice.reset();
  double bounds[6];
  int extent[6] = { 0, -1, 0, -1, 0, -1 };
  if (!this->Stroke)
  {
    this->ErrorMessage = "no stroke is set";
  }
  else if (!BoundsFromInformation(inputVector[0]->GetInformationObject(0), bounds))
  {
    this->ErrorMessage = "the input is empty: nothing to sweep through";
  }
  else
  {
    pvg::SweepOptions options;
    options.StepFraction = this->StepFraction;
    try
    {
      this->Lattice = std::make_unique<pvg::SweepLattice>(
        pvg::BuildSweepLattice(this->Stroke->GetStroke(), bounds, options));
      extent[1] = this->Lattice->DepthSamples - 1;
      extent[3] = this->Lattice->StrokeSamples - 1;
      extent[5] = 0;
    }
    catch (const pvg::Error& e)
    {
      this->ErrorMessage = pvg::OneLine(e.what());
    }
  }
  outputVector->GetInformationObject(0)->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(),
                                             extent, 6);
  return 1;
}

int vtkPVGStrokeSweep::RequestUpdateExtent(vtkInformation*, vtkInformationVector** inputVector,
                                           vtkInformationVector*)
{
  // Only the input's bounds are used; ask for all of it.
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  if (inInfo && inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
                inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  }
  return 1;
}

namespace
{
// Copies the lattice into VTK arrays, split over threads.
struct CopyLattice
{
  const pvg::SweepLattice& Lattice;
  vtkPoints* Points;
  vtkFloatArray* Normals;
  vtkFloatArray* Depth;

  void operator()(vtkIdType begin, vtkIdType end)
  {
    const int nx = this->Lattice.DepthSamples;
    for (vtkIdType id = begin; id < end; ++id)
    {
      const pvg::Vec3& p = this->Lattice.Points[id];
      const pvg::Vec3& n = this->Lattice.Normals[id];
      this->Points->SetPoint(id, p.data());
      this->Normals->SetTuple3(id, n[0], n[1], n[2]);
      this->Depth->SetValue(id,
                            static_cast<float>(this->Lattice.DepthOf(static_cast<int>(id % nx))));
    }
  }
};
}

int vtkPVGStrokeSweep::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                   vtkInformationVector* outputVector)
{
  vtkStructuredGrid* output = vtkStructuredGrid::GetData(outputVector, 0);
  output->Initialize();
  (void)inputVector; // the lattice was built from the input's bounds in RequestInformation
  if (!this->Lattice)
  {
    return pvg::FailRequest(this, outputVector, this->ErrorMessage, this->ErrorMessage);
  }
  const pvg::SweepLattice& lattice = *this->Lattice;
  this->UpdateProgress(0.5);

  const vtkIdType count = static_cast<vtkIdType>(lattice.Points.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(count);
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(count);
  vtkNew<vtkFloatArray> depth;
  depth->SetName("Depth");
  depth->SetNumberOfTuples(count);
  CopyLattice copy{ lattice, points, normals, depth };
  vtkSMPTools::For(0, count, copy);

  output->SetDimensions(lattice.DepthSamples, lattice.StrokeSamples, 1);
  output->SetPoints(points);
  output->GetPointData()->SetNormals(normals);
  output->GetPointData()->AddArray(depth);

  auto addScalar = [&](const char* name, double value) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->InsertNextValue(value);
    output->GetFieldData()->AddArray(a);
  };
  addScalar("LatticeStep", lattice.Step);
  addScalar("PixelsPerStep", lattice.PixelsPerStep);
  vtkNew<vtkIntArray> closed;
  closed->SetName("Closed");
  closed->InsertNextValue(lattice.Closed ? 1 : 0);
  output->GetFieldData()->AddArray(closed);
  vtkNew<vtkDoubleArray> display;
  display->SetName("StrokeDisplayPoints");
  display->SetNumberOfComponents(2);
  for (const pvg::Point2& p : lattice.DisplayPoints)
  {
    display->InsertNextTuple2(p[0], p[1]);
  }
  output->GetFieldData()->AddArray(display);
  this->Lattice.reset();
  this->UpdateProgress(1.0);
  return 1;
}

void vtkPVGStrokeSweep::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Stroke: " << this->Stroke << "\n";
  os << indent << "StepFraction: " << this->StepFraction << "\n";
}
