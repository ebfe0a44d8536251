// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPVGGimpPatternReader.h"

#include "pvgError.h"
#include "pvgFilterError.h"
#include "pvgGimpPattern.h"
#include "pvgSynthesisVTK.h"

#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkStreamingDemandDrivenPipeline.h>

vtkStandardNewMacro(vtkPVGGimpPatternReader);

vtkPVGGimpPatternReader::vtkPVGGimpPatternReader()
{
  this->SetNumberOfInputPorts(0);
}

int vtkPVGGimpPatternReader::RequestInformation(vtkInformation*, vtkInformationVector**,
                                                vtkInformationVector* outputVector)
{
  // The header is read with the pixels: patterns are small (GIMP's are at most 160 x 160).
  vtkInformation* out = outputVector->GetInformationObject(0);
  try
  {
    const pvg::GimpPattern pattern = pvg::ReadGimpPattern(this->FileName);
    const int extent[6] = { 0, pattern.Width - 1, 0, pattern.Height - 1, 0, 0 };
    out->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
    vtkDataObject::SetPointDataActiveScalarInfo(out, VTK_UNSIGNED_CHAR, pattern.Bytes);
  }
  catch (const pvg::Error& e)
  {
    this->ErrorMessage = pvg::OneLine(e.what());
    vtkErrorMacro(<< this->ErrorMessage);
    return 0;
  }
  out->Set(vtkDataObject::SPACING(), 1.0, 1.0, 1.0);
  out->Set(vtkDataObject::ORIGIN(), 0.0, 0.0, 0.0);
  return 1;
}

int vtkPVGGimpPatternReader::RequestData(vtkInformation*, vtkInformationVector**,
                                         vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  output->Initialize();
  this->ErrorMessage.clear();
  try
  {
    const pvg::GimpPattern pattern = pvg::ReadGimpPattern(this->FileName);
    output->ShallowCopy(pvg::GimpPatternToVTK(pattern));
    this->PatternName = pattern.Name;
  }
  catch (const pvg::Error& e)
  {
    return pvg::FailRequest(this, outputVector, this->ErrorMessage, e.what());
  }
  return 1;
}

void vtkPVGGimpPatternReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "PatternName: " << this->PatternName << "\n";
}
