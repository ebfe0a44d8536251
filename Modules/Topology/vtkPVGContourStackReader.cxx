// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPVGContourStackReader.h"

#include "pvgContourStack.h"
#include "pvgError.h"
#include "pvgFilterError.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkPVGContourStackReader);

vtkPVGContourStackReader::vtkPVGContourStackReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkPVGContourStackReader::~vtkPVGContourStackReader()
{
  this->SetFileName(nullptr);
}

int vtkPVGContourStackReader::RequestData(vtkInformation*, vtkInformationVector**,
                                          vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->ErrorText.clear();
  if (!this->FileName)
  {
    return pvg::FailRequest(this, outputVector, this->ErrorText, "no file name");
  }
  try
  {
    pvg::ContourStackToPolyData(pvg::ReadContourStackFile(this->FileName), output);
  }
  catch (const pvg::Error& e)
  {
    return pvg::FailRequest(this, outputVector, this->ErrorText, e.what());
  }
  return 1;
}

void vtkPVGContourStackReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
