// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPVGVolumeReader.h"

#include "pvgError.h"
#include "pvgFilterError.h"
#include "pvgVolumeIO.h"

#include <vtkDataArray.h>
#include <vtkDataObject.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkStreamingDemandDrivenPipeline.h>

vtkStandardNewMacro(vtkPVGVolumeReader);

vtkPVGVolumeReader::vtkPVGVolumeReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkPVGVolumeReader::~vtkPVGVolumeReader()
{
  this->SetFileName(nullptr);
}

int vtkPVGVolumeReader::RequestInformation(vtkInformation*, vtkInformationVector**,
                                           vtkInformationVector* outputVector)
{
  // The whole file is read here: its extent and type are only known once it is parsed, and
  // the formats PVG reads do not stream.
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (!this->Volume || this->VolumeTime < this->GetMTime())
  {
    this->Volume = nullptr;
    this->ErrorMessage.clear();
    try
    {
      this->Volume = pvg::ReadVolume(this->FileName ? this->FileName : "");
    }
    catch (const pvg::Error& e)
    {
      this->ErrorMessage = pvg::OneLine(e.what());
    }
    this->VolumeTime = this->GetMTime();
  }
  if (!this->Volume)
  {
    const int empty[6] = { 0, -1, 0, -1, 0, -1 };
    outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), empty, 6);
    return pvg::FailRequest(this, outputVector, this->ErrorMessage, this->ErrorMessage);
  }
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), this->Volume->GetExtent(), 6);
  outInfo->Set(vtkDataObject::SPACING(), this->Volume->GetSpacing(), 3);
  outInfo->Set(vtkDataObject::ORIGIN(), this->Volume->GetOrigin(), 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, this->Volume->GetScalarType(),
                                              this->Volume->GetNumberOfScalarComponents());
  return 1;
}

int vtkPVGVolumeReader::RequestData(vtkInformation*, vtkInformationVector**,
                                    vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  if (!output)
  {
    return 0;
  }
  if (!this->Volume)
  {
    return pvg::FailRequest(this, outputVector, this->ErrorMessage, this->ErrorMessage);
  }
  output->ShallowCopy(this->Volume);
  return 1;
}

void vtkPVGVolumeReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "ErrorMessage: " << this->ErrorMessage << "\n";
}
