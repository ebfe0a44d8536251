// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPVGVolumeWriter.h"

#include "pvgError.h"
#include "pvgFilterError.h"
#include "pvgVolumeIO.h"

#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkStreamingDemandDrivenPipeline.h>

vtkStandardNewMacro(vtkPVGVolumeWriter);
vtkCxxSetObjectMacro(vtkPVGVolumeWriter, HeaderImage, vtkImageData);

vtkPVGVolumeWriter::vtkPVGVolumeWriter()
{
  this->SetNumberOfOutputPorts(0);
}

vtkPVGVolumeWriter::~vtkPVGVolumeWriter()
{
  this->SetFileName(nullptr);
  this->SetHeaderImage(nullptr);
}

bool vtkPVGVolumeWriter::Write()
{
  this->ErrorMessage.clear();
  this->Written = false;
  if (this->GetNumberOfInputConnections(0) < 1)
  {
    this->ErrorMessage =
      std::string(this->FileName ? this->FileName : "volume") + ": no input to write";
    vtkErrorMacro(<< this->ErrorMessage);
    return false;
  }
  // A write is asked for each time, even if nothing changed since the last one.
  this->Modified();
  this->Update();
  if (!this->Written && this->ErrorMessage.empty())
  {
    // The executive did not run RequestData: a filter upstream failed and said why.
    this->ErrorMessage = std::string(this->FileName ? this->FileName : "volume") +
      ": nothing written (the filter upstream failed)";
  }
  return this->Written;
}

int vtkPVGVolumeWriter::RequestInformation(vtkInformation*, vtkInformationVector**,
                                           vtkInformationVector*)
{
  return 1; // a sink: no output information
}

int vtkPVGVolumeWriter::RequestUpdateExtent(vtkInformation*, vtkInformationVector** inputVector,
                                            vtkInformationVector*)
{
  // The whole volume is written.
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  if (inInfo && inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
                inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  }
  return 1;
}

int vtkPVGVolumeWriter::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                    vtkInformationVector*)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0], 0);
  const std::string path = this->FileName ? this->FileName : "";
  try
  {
    if (path.empty())
    {
      throw pvg::Error("volume: no file name to write to");
    }
    pvg::WriteVolume(path, input, this->HeaderImage);
    this->Written = true;
  }
  catch (const pvg::Error& e)
  {
    return pvg::FailRequest(this, nullptr, this->ErrorMessage, e.what());
  }
  return 1;
}

void vtkPVGVolumeWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "HeaderImage: " << this->HeaderImage << "\n";
  os << indent << "ErrorMessage: " << this->ErrorMessage << "\n";
}
