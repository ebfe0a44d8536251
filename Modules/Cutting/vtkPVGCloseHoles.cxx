// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPVGCloseHoles.h"

#include "pvgError.h"
#include "pvgFilterError.h"
#include "pvgPolyDataMesh.h"
#include "pvgSolidMesh.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkPVGCloseHoles);

int vtkPVGCloseHoles::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                  vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->ErrorMessage.clear();
  this->NumberOfHolesClosed = 0;
  try
  {
    std::size_t holes = 0;
    const pvg::IndexedMesh closed =
      pvg::CloseHoles(pvg::IndexedMeshFromPolyData(input, "mesh"), "mesh", &holes);
    pvg::IndexedMeshToPolyData(closed, output);
    this->NumberOfHolesClosed = static_cast<int>(holes);
  }
  catch (const pvg::Error& e)
  {
    return pvg::FailRequest(this, outputVector, this->ErrorMessage, e.what());
  }
  return 1;
}

void vtkPVGCloseHoles::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfHolesClosed: " << this->NumberOfHolesClosed << "\n";
}
