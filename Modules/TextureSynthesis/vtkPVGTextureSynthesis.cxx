// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPVGTextureSynthesis.h"

#include "pvgError.h"
#include "pvgFilterError.h"
#include "pvgSynthesisVTK.h"
#include "pvgTextureSynthesis.h"

#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkStreamingDemandDrivenPipeline.h>

#include <cmath>
#include <sstream>

vtkStandardNewMacro(vtkPVGTextureSynthesis);

vtkPVGTextureSynthesis::vtkPVGTextureSynthesis()
{
  this->SetNumberOfInputPorts(4);
}

vtkPVGTextureSynthesis::~vtkPVGTextureSynthesis() = default;

int vtkPVGTextureSynthesis::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  if (port > 0)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

void vtkPVGTextureSynthesis::OutputDimensions(vtkInformationVector** inputVector, int size[2])
{
  size[0] = this->OutputSize[0];
  size[1] = this->OutputSize[1];
  for (int port : { 2, 3 })
  {
    vtkInformation* info = inputVector[port]->GetInformationObject(0);
    if (info && info->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
    {
      int e[6];
      info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), e);
      size[0] = e[1] - e[0] + 1;
      size[1] = e[3] - e[2] + 1;
      return;
    }
  }
}

int vtkPVGTextureSynthesis::RequestInformation(vtkInformation*, vtkInformationVector** inputVector,
                                               vtkInformationVector* outputVector)
{
  int size[2];
  this->OutputDimensions(inputVector, size);
  int w = 0, h = 0;
  pvg::LevelSize(std::max(size[0], 1), std::max(size[1], 1),
                 std::min(this->FinestLevel, this->Levels - 1), w, h);
  vtkInformation* out = outputVector->GetInformationObject(0);
  const int extent[6] = { 0, w - 1, 0, h - 1, 0, 0 };
  out->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  const double s = std::ldexp(1.0, std::min(this->FinestLevel, this->Levels - 1));
  out->Set(vtkDataObject::SPACING(), s, s, 1.0);
  out->Set(vtkDataObject::ORIGIN(), 0.0, 0.0, 0.0);
  vtkInformation* ref = inputVector[0]->GetInformationObject(0);
  vtkInformation* scalars = ref
    ? vtkDataObject::GetActiveFieldInformation(ref, vtkDataObject::FIELD_ASSOCIATION_POINTS,
                                               vtkDataSetAttributes::SCALARS)
    : nullptr;
  if (scalars)
  {
    vtkDataObject::SetPointDataActiveScalarInfo(
      out, scalars->Get(vtkDataObject::FIELD_ARRAY_TYPE()),
      scalars->Get(vtkDataObject::FIELD_NUMBER_OF_COMPONENTS()));
  }
  return 1;
}

int vtkPVGTextureSynthesis::RequestUpdateExtent(vtkInformation*, vtkInformationVector** inputVector,
                                                vtkInformationVector*)
{
  for (int port = 0; port < 4; ++port)
  {
    vtkInformation* info = inputVector[port]->GetInformationObject(0);
    if (info && info->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
    {
      info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
                info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
    }
  }
  return 1;
}

int vtkPVGTextureSynthesis::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                        vtkInformationVector* outputVector)
{
  vtkImageData* reference = vtkImageData::GetData(inputVector[0], 0);
  vtkImageData* referenceControl = vtkImageData::GetData(inputVector[1], 0);
  vtkImageData* targetControl = vtkImageData::GetData(inputVector[2], 0);
  vtkImageData* mask = vtkImageData::GetData(inputVector[3], 0);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  output->Initialize();
  this->ErrorMessage.clear();
  try
  {
    if (!reference || reference->GetNumberOfPoints() == 0)
    {
      throw pvg::InputError("no reference image to synthesize from");
    }
    if ((referenceControl != nullptr) != (targetControl != nullptr))
    {
      throw pvg::InputError("layered synthesis needs both a reference and a target control map");
    }
    vtkDataArray* refScalars = reference->GetPointData()->GetScalars();
    const pvg::SynthesisImage ref = pvg::SynthesisImageFromVTK(reference, "the reference image");
    pvg::SynthesisImage refControl;
    if (referenceControl)
    {
      refControl = pvg::SynthesisImageFromVTK(referenceControl, "the reference control map");
    }
    std::ostringstream key;
    key << reference << ':' << reference->GetMTime() << ':' << referenceControl << ':'
        << (referenceControl ? referenceControl->GetMTime() : 0) << ':' << this->Levels << ':'
        << this->CoherenceK << ':' << this->DepthLevels;
    if (!this->Exemplar || key.str() != this->ExemplarKey)
    {
      this->Exemplar.reset();
      pvg::ExemplarOptions options;
      options.Levels = this->Levels;
      options.CoherenceK = this->CoherenceK;
      options.DepthLevels = this->DepthLevels;
      this->Exemplar = std::make_unique<pvg::TextureExemplar>(
        ref, options, referenceControl ? &refControl : nullptr);
      this->ExemplarKey = key.str();
    }

    pvg::SynthesisOptions options;
    options.Width = this->OutputSize[0];
    options.Height = this->OutputSize[1];
    options.Seed = this->Seed;
    options.FinestLevel = std::min(this->FinestLevel, this->Levels - 1);
    pvg::SynthesisImage target;
    if (targetControl)
    {
      target = pvg::SynthesisImageFromVTK(targetControl, "the target control map");
      options.Width = target.Width;
      options.Height = target.Height;
      options.TargetControl = &target;
    }
    std::vector<unsigned char> maskValues;
    if (mask)
    {
      const pvg::SynthesisImage m = pvg::SynthesisImageFromVTK(mask, "the mask");
      if (targetControl && (m.Width != target.Width || m.Height != target.Height))
      {
        throw pvg::InputError("the mask and the target control map differ in size");
      }
      options.Width = m.Width;
      options.Height = m.Height;
      maskValues.resize(m.PixelCount());
      for (std::size_t i = 0; i < maskValues.size(); ++i)
      {
        maskValues[i] = m.Values[i * m.Channels] != 0.0f ? 1 : 0;
      }
      options.Mask = &maskValues;
    }
    options.Progress = [this](double fraction) {
      this->UpdateProgress(fraction);
      return !this->GetAbortExecute();
    };
    const pvg::SynthesisResult result = pvg::SynthesizeTexture(*this->Exemplar, options);
    if (result.Aborted)
    {
      output->Initialize();
      return 1;
    }
    const pvg::SynthesisLevel& level = result.Output;
    const int w = level.Image.Width, h = level.Image.Height;
    const double spacing = std::ldexp(1.0, level.Level);
    output->SetExtent(0, w - 1, 0, h - 1, 0, 0);
    output->SetSpacing(spacing, spacing, 1.0);
    output->SetOrigin(0.0, 0.0, 0.0);
    const int c = level.Image.Channels;
    vtkSmartPointer<vtkDataArray> colours;
    if (level.Level == 0)
    {
      colours.TakeReference(vtkDataArray::CreateDataArray(refScalars->GetDataType()));
    }
    else
    {
      colours.TakeReference(vtkDataArray::CreateDataArray(VTK_FLOAT)); // blurred pyramid values
    }
    colours->SetName("Colors");
    colours->SetNumberOfComponents(c);
    colours->SetNumberOfTuples(static_cast<vtkIdType>(w) * h);
    vtkNew<vtkIntArray> sources;
    sources->SetName("SourceMap");
    sources->SetNumberOfComponents(2);
    sources->SetNumberOfTuples(static_cast<vtkIdType>(w) * h);
    const int rw = this->Exemplar->Level(level.Level).Colour.Width;
    for (vtkIdType i = 0; i < static_cast<vtkIdType>(w) * h; ++i)
    {
      const int s = level.Source[i];
      for (int j = 0; j < c; ++j)
      {
        // At the finest level the reference's own values: an exact copy of the source pixel.
        const double v = s < 0
          ? 0.0
          : (level.Level == 0 ? refScalars->GetComponent(s, j) : level.Image.Values[i * c + j]);
        colours->SetComponent(i, j, v);
      }
      sources->SetTypedComponent(i, 0, s < 0 ? -1 : s % rw);
      sources->SetTypedComponent(i, 1, s < 0 ? -1 : s / rw);
    }
    output->GetPointData()->SetScalars(colours);
    output->GetPointData()->AddArray(sources);
    vtkNew<vtkDoubleArray> seconds;
    seconds->SetName("LevelSeconds");
    for (double t : result.LevelSeconds)
    {
      seconds->InsertNextValue(t);
    }
    output->GetFieldData()->AddArray(seconds);
    vtkNew<vtkDoubleArray> exhaustive;
    exhaustive->SetName("ExhaustiveSearches");
    exhaustive->InsertNextValue(static_cast<double>(result.ExhaustiveSearches));
    output->GetFieldData()->AddArray(exhaustive);
  }
  catch (const pvg::Error& e)
  {
    return pvg::FailRequest(this, outputVector, this->ErrorMessage, e.what());
  }
  return 1;
}

void vtkPVGTextureSynthesis::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OutputSize: " << this->OutputSize[0] << " x " << this->OutputSize[1] << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "Levels: " << this->Levels << "\n";
  os << indent << "CoherenceK: " << this->CoherenceK << "\n";
  os << indent << "DepthLevels: " << this->DepthLevels << "\n";
  os << indent << "FinestLevel: " << this->FinestLevel << "\n";
}
