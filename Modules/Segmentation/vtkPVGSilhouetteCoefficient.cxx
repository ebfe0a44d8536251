// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPVGSilhouetteCoefficient.h"

#include "pvgCatcherImages.h"
#include "pvgError.h"
#include "pvgFilterError.h"
#include "pvgLatticeGrid.h"
#include "pvgSilhouette.h"
#include "pvgVolumeCatcher.h"
#include "vtkPVGTransferFunctionPreset.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkStructuredGrid.h>

#include <algorithm>

vtkStandardNewMacro(vtkPVGSilhouetteCoefficient);
vtkCxxSetObjectMacro(vtkPVGSilhouetteCoefficient, Preset, vtkPVGTransferFunctionPreset);

vtkPVGSilhouetteCoefficient::vtkPVGSilhouetteCoefficient()
  : ErrorMargin(pvg::CatcherOptions{}.ErrorMarginPixels)
  , GradientFloor(pvg::SilhouetteOptions{}.GradientFloor)
{
  this->SetNumberOfInputPorts(2);
}

vtkPVGSilhouetteCoefficient::~vtkPVGSilhouetteCoefficient()
{
  this->SetPreset(nullptr);
}

vtkMTimeType vtkPVGSilhouetteCoefficient::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  return this->Preset ? std::max(t, this->Preset->GetMTime()) : t;
}

int vtkPVGSilhouetteCoefficient::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(),
            port == 0 ? "vtkStructuredGrid" : "vtkImageData");
  return 1;
}

int vtkPVGSilhouetteCoefficient::RequestInformation(vtkInformation*,
                                                    vtkInformationVector** inputVector,
                                                    vtkInformationVector* outputVector)
{
  // The output is the lattice (input 0), not the volume (input 1): take its extent only.
  vtkInformation* lattice = inputVector[0]->GetInformationObject(0);
  vtkInformation* out = outputVector->GetInformationObject(0);
  if (lattice && lattice->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    out->CopyEntry(lattice, vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT());
  }
  return 1;
}

int vtkPVGSilhouetteCoefficient::RequestUpdateExtent(vtkInformation*,
                                                     vtkInformationVector** inputVector,
                                                     vtkInformationVector* outputVector)
{
  vtkInformation* lattice = inputVector[0]->GetInformationObject(0);
  if (lattice && lattice->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    lattice->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
                 lattice->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  }
  (void)outputVector;
  vtkInformation* volume = inputVector[1]->GetInformationObject(0);
  if (volume && volume->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    volume->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
                volume->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  }
  return 1;
}

int vtkPVGSilhouetteCoefficient::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                             vtkInformationVector* outputVector)
{
  vtkStructuredGrid* input = vtkStructuredGrid::GetData(inputVector[0], 0);
  vtkImageData* volume = vtkImageData::GetData(inputVector[1], 0);
  vtkStructuredGrid* output = vtkStructuredGrid::GetData(outputVector, 0);
  output->Initialize();
  this->ErrorMessage.clear();
  try
  {
    if (!volume || volume->GetNumberOfPoints() == 0)
    {
      throw pvg::InputError("no volume (source) to take gradients of");
    }
    const pvg::SweepLattice lattice = pvg::LatticeFromGrid(input);
    const std::vector<float> values =
      pvg::PerceivedValues(volume, this->Preset ? &this->Preset->GetPreset() : nullptr);
    const pvg::ScalarGrid grid = pvg::GridOf(volume, values);
    const double radius = this->BlurRadius > 0.0
      ? this->BlurRadius
      : pvg::BlurRadiusForMargin(lattice, this->ErrorMargin);
    const double sigma = 0.5 * radius;
    const double margin =
      3.0 * sigma + 2.0 * *std::max_element(grid.Spacing.begin(), grid.Spacing.end());
    const pvg::BlurredVolume blurred(grid, sigma,
                                     pvg::LatticeRegionOfInterest(lattice, grid, margin));
    pvg::SilhouetteOptions options;
    options.GradientFloor = this->GradientFloor;
    const std::vector<float> s = pvg::SilhouetteCoefficients(lattice, blurred, options);

    output->ShallowCopy(input);
    vtkNew<vtkFloatArray> silhouette;
    silhouette->SetName("Silhouette");
    silhouette->SetNumberOfValues(static_cast<vtkIdType>(s.size()));
    std::copy(s.begin(), s.end(), silhouette->GetPointer(0));
    output->GetPointData()->AddArray(silhouette);
    output->GetPointData()->SetActiveScalars("Silhouette");
    vtkNew<vtkDoubleArray> r;
    r->SetName("BlurRadius");
    r->InsertNextValue(radius);
    output->GetFieldData()->AddArray(r);
  }
  catch (const pvg::Error& e)
  {
    return pvg::FailRequest(this, outputVector, this->ErrorMessage, e.what());
  }
  return 1;
}

void vtkPVGSilhouetteCoefficient::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "BlurRadius: " << this->BlurRadius
     << (this->BlurRadius == 0 ? " (from ErrorMargin)" : "") << "\n";
  os << indent << "ErrorMargin: " << this->ErrorMargin << "\n";
  os << indent << "GradientFloor: " << this->GradientFloor << "\n";
  os << indent << "Preset: " << this->Preset << "\n";
}
