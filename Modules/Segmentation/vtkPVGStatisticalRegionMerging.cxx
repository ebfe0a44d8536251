// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPVGStatisticalRegionMerging.h"

#include "pvgCatcherImages.h"
#include "pvgError.h"
#include "pvgFilterError.h"
#include "pvgRegionMerging.h"
#include "pvgStrokeConstraints.h"
#include "pvgVolumeCatcher.h"
#include "pvgVolumeIO.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPointSet.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkUnsignedCharArray.h>

vtkStandardNewMacro(vtkPVGStatisticalRegionMerging);

vtkPVGStatisticalRegionMerging::vtkPVGStatisticalRegionMerging()
  : Q(pvg::RegionMergingOptions{}.Q)
{
  this->SetNumberOfInputPorts(2);
}

int vtkPVGStatisticalRegionMerging::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 0 ? "vtkImageData" : "vtkPointSet");
  return 1;
}

int vtkPVGStatisticalRegionMerging::RequestInformation(vtkInformation* request,
                                                       vtkInformationVector** inputVector,
                                                       vtkInformationVector* outputVector)
{
  this->Superclass::RequestInformation(request, inputVector, outputVector);
  vtkDataObject::SetPointDataActiveScalarInfo(outputVector->GetInformationObject(0),
                                              VTK_UNSIGNED_CHAR, 1);
  return 1;
}

int vtkPVGStatisticalRegionMerging::RequestUpdateExtent(vtkInformation*,
                                                        vtkInformationVector** inputVector,
                                                        vtkInformationVector*)
{
  // The whole volume and every seed: neither may be cropped to the output's extent (the
  // default of image filters, which would crop a sweep lattice upstream of the seeds).
  vtkInformation* volume = inputVector[0]->GetInformationObject(0);
  if (volume && volume->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    volume->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
                volume->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  }
  if (vtkInformation* seeds = inputVector[1]->GetInformationObject(0))
  {
    seeds->Remove(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT());
    seeds->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
    seeds->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
    seeds->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
  }
  return 1;
}

int vtkPVGStatisticalRegionMerging::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                                vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0], 0);
  vtkPointSet* seedsIn = vtkPointSet::GetData(inputVector[1], 0);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  output->Initialize();
  this->ErrorMessage.clear();
  this->NumberOfRegions = 0;
  this->RefusedMerges = 0;
  try
  {
    vtkDataArray* labels = seedsIn ? seedsIn->GetPointData()->GetArray("Constraint") : nullptr;
    if (!labels)
    {
      throw pvg::InputError("the constraints have no 'Constraint' point array");
    }
    const std::vector<float> grey = pvg::GreyValues(input);
    const pvg::ScalarGrid grid = pvg::GridOf(input, grey);
    pvg::StrokeConstraints constraints;
    for (vtkIdType i = 0; i < seedsIn->GetNumberOfPoints(); ++i)
    {
      pvg::Vec3 p;
      seedsIn->GetPoint(i, p.data());
      const int label = static_cast<int>(labels->GetTuple1(i));
      (label == 1 ? constraints.Foreground : constraints.Background).push_back(p);
    }
    const std::vector<std::uint8_t> seeds = pvg::SeedVolume(grid, constraints);
    const auto range = pvg::SegmentationRange(grid);
    const pvg::RegionMergingGraph graph(
      pvg::QuantiseLevels(grey.data(), grey.size(), range.first, range.second, 256), grid.Dims);
    this->UpdateProgress(0.4);
    pvg::RegionMergingOptions options;
    options.Q = this->Q;
    const pvg::RegionMergingResult result = pvg::MergeRegions(graph, seeds, options);
    this->NumberOfRegions = static_cast<vtkIdType>(result.Regions);
    this->RefusedMerges = static_cast<vtkIdType>(result.RefusedBySeeds);

    output->CopyStructure(input);
    vtkNew<vtkUnsignedCharArray> mask;
    mask->SetName("Mask");
    mask->SetNumberOfValues(static_cast<vtkIdType>(result.Foreground.size()));
    std::copy(result.Foreground.begin(), result.Foreground.end(), mask->GetPointer(0));
    output->GetPointData()->SetScalars(mask);
    pvg::CopyVolumeHeader(input, output);
  }
  catch (const pvg::Error& e)
  {
    return pvg::FailRequest(this, outputVector, this->ErrorMessage, e.what());
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkPVGStatisticalRegionMerging::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Q: " << this->Q << "\n";
}
