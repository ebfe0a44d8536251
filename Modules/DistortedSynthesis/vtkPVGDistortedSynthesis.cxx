// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPVGDistortedSynthesis.h"

#include "pvgDistortedSynthesis.h"
#include "pvgError.h"
#include "pvgFilterError.h"
#include "pvgISIVTK.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include <memory>

vtkStandardNewMacro(vtkPVGDistortedSynthesis);

vtkPVGDistortedSynthesis::vtkPVGDistortedSynthesis()
{
  // Defaults are the core's, written once in pvg::DistortedSynthesisOptions.
  const pvg::DistortedSynthesisOptions defaults;
  this->OutputSize[0] = defaults.Width;
  this->OutputSize[1] = defaults.Height;
  this->PatchSize = defaults.PatchSize;
  this->AlphaFactor = defaults.AlphaFactor;
  this->Gamma = defaults.Gamma;
  this->Candidates = defaults.Candidates;
  this->RefinementPatches = defaults.RefinementPatches;
}

vtkPVGDistortedSynthesis::~vtkPVGDistortedSynthesis() = default;

int vtkPVGDistortedSynthesis::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

namespace
{
void AddValue(vtkFieldData* data, const char* name, double value)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->InsertNextValue(value);
  data->AddArray(array);
}
}

int vtkPVGDistortedSynthesis::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                          vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  return pvg::RunRequest(this, outputVector, this->ErrorMessage, [&] {
    if (!this->CurvesJson.empty() && !this->FieldJson.empty())
    {
      throw pvg::InputError("give CurvesJson or FieldJson, not both");
    }
    int dims[3] = { 0, 0, 0 };
    if (input)
    {
      input->GetDimensions(dims);
    }
    const pvg::ISI exemplar = pvg::ISIFromVTKImage(input, "the exemplar");
    pvg::DistortedSynthesisOptions options;
    options.Width = this->OutputSize[0];
    options.Height = this->OutputSize[1];
    if (options.Width <= 0 || options.Height <= 0)
    {
      throw pvg::InputError("the output size must be positive");
    }
    options.PatchSize = this->PatchSize;
    options.AlphaFactor = this->AlphaFactor;
    options.Gamma = this->Gamma;
    options.Candidates = this->Candidates;
    options.RefinementPatches = this->RefinementPatches;
    options.Seed = this->Seed;
    std::unique_ptr<pvg::DistortionField> field;
    std::vector<double> pinnedLevel; // "rows": "pinned": the kiwi constraint
    if (!this->CurvesJson.empty())
    {
      field = pvg::MakeCurvesField(pvg::ParseCurvesSpec(this->CurvesJson, "CurvesJson"),
                                   "CurvesJson", options.Width, options.Height, dims[1],
                                   pinnedLevel);
      options.TargetLevel = pinnedLevel.empty() ? nullptr : &pinnedLevel;
    }
    else if (!this->FieldJson.empty())
    {
      field = pvg::ParseFieldJson(this->FieldJson, "FieldJson", options.Width, options.Height);
    }
    options.Field = field.get();
    const int total = 1 + (options.Width * options.Height) /
        std::max(1, (options.PatchSize * options.PatchSize) / 4);
    options.PatchDone = [this, total](const pvg::ISI&, int placed) {
      this->UpdateProgress(std::min(0.95, static_cast<double>(placed) / total));
      return !this->GetAbortExecute();
    };
    const pvg::DistortedSynthesisResult result =
      pvg::SynthesizeDistorted(exemplar, dims[0], dims[1], options);
    if (result.Aborted)
    {
      throw pvg::InputError("aborted");
    }
    output->ShallowCopy(pvg::ISIToPolyData(result.Output, &result.Triangles));
    vtkFieldData* data = output->GetFieldData();
    AddValue(data, "Alpha", result.Alpha);
    AddValue(data, "CoveringPatches", result.CoveringPatches);
    AddValue(data, "RefinementPatches", result.RefinementPatches);
    AddValue(data, "SeamCost", result.SeamCost);
    AddValue(data, "CoveredFraction", result.CoveredFraction);
    vtkNew<vtkDoubleArray> seconds;
    seconds->SetName("StageSeconds");
    for (double s : { result.DistortSeconds, result.MatchSeconds, result.StitchSeconds,
                      result.MergeSeconds, result.ShapeSeconds })
    {
      seconds->InsertNextValue(s);
    }
    data->AddArray(seconds);
  });
}

void vtkPVGDistortedSynthesis::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OutputSize: " << this->OutputSize[0] << " x " << this->OutputSize[1] << "\n";
  os << indent << "PatchSize: " << this->PatchSize << "\n";
  os << indent << "AlphaFactor: " << this->AlphaFactor << "\n";
  os << indent << "Gamma: " << this->Gamma << "\n";
  os << indent << "Candidates: " << this->Candidates << "\n";
  os << indent << "RefinementPatches: " << this->RefinementPatches << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "CurvesJson: " << (this->CurvesJson.empty() ? "(none)" : "set") << "\n";
  os << indent << "FieldJson: " << (this->FieldJson.empty() ? "(none)" : "set") << "\n";
}
