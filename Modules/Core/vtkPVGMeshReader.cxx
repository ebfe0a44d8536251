// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPVGMeshReader.h"

#include "pvgError.h"
#include "pvgFilterError.h"
#include "pvgMeshIO.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkPVGMeshReader);

vtkPVGMeshReader::vtkPVGMeshReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkPVGMeshReader::~vtkPVGMeshReader()
{
  this->SetFileName(nullptr);
}

int vtkPVGMeshReader::RequestData(vtkInformation*, vtkInformationVector**,
                                  vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!output)
  {
    return 0;
  }
  this->ErrorMessage.clear();
  try
  {
    output->ShallowCopy(pvg::ReadMesh(this->FileName ? this->FileName : ""));
  }
  catch (const pvg::Error& e)
  {
    return pvg::FailRequest(this, outputVector, this->ErrorMessage, e.what());
  }
  return 1;
}

void vtkPVGMeshReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "ErrorMessage: " << this->ErrorMessage << "\n";
}
