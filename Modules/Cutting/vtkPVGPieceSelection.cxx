// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPVGPieceSelection.h"

#include "pvgPolyDataMesh.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <vector>

vtkStandardNewMacro(vtkPVGPieceSelection);

int vtkPVGPieceSelection::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                      vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->ErrorMessage.clear();
  vtkDataArray* ids = input ? input->GetCellData()->GetArray(pvg::arrays::PieceId) : nullptr;
  vtkDataArray* sides = input ? input->GetCellData()->GetArray(pvg::arrays::Side) : nullptr;
  vtkDataArray* volumes =
    input ? input->GetFieldData()->GetArray(pvg::arrays::PieceVolume) : nullptr;
  if (!ids || !sides || !volumes)
  {
    this->ErrorMessage = "piece selection: the input has no PieceId, Side or PieceVolume "
                         "array (it is not the output of vtkPVGMeshCut)";
    vtkErrorMacro(<< this->ErrorMessage);
    output->Initialize();
    return 0;
  }
  int largest = -1;
  for (vtkIdType p = 0; p < volumes->GetNumberOfTuples(); ++p)
  {
    if (largest < 0 || volumes->GetComponent(p, 0) > volumes->GetComponent(largest, 0))
    {
      largest = static_cast<int>(p);
    }
  }

  const vtkIdType numberOfCells = input->GetNumberOfCells();
  std::vector<vtkIdType> pointMap(input->GetNumberOfPoints(), -1);
  vtkNew<vtkPoints> points;
  points->SetDataType(input->GetPoints() ? input->GetPoints()->GetDataType() : VTK_DOUBLE);
  vtkNew<vtkCellArray> polys;
  output->Initialize();
  output->GetCellData()->CopyAllocate(input->GetCellData());
  output->GetPointData()->CopyAllocate(input->GetPointData());
  vtkNew<vtkIdList> cell;
  for (vtkIdType c = 0; c < numberOfCells; ++c)
  {
    const int piece = static_cast<int>(ids->GetComponent(c, 0));
    const int side = static_cast<int>(sides->GetComponent(c, 0));
    bool selected = false;
    switch (this->Mode)
    {
      case SELECT_SIDE:
        selected = side == this->Side || (side == 0 && this->KeepUncut);
        break;
      case SELECT_PIECE:
        selected = piece == this->PieceId;
        break;
      default:
        selected = piece == largest;
        break;
    }
    if (selected == this->Invert)
    {
      continue;
    }
    input->GetCellPoints(c, cell);
    for (vtkIdType k = 0; k < cell->GetNumberOfIds(); ++k)
    {
      vtkIdType& mapped = pointMap[cell->GetId(k)];
      if (mapped < 0)
      {
        mapped = points->InsertNextPoint(input->GetPoint(cell->GetId(k)));
        output->GetPointData()->CopyData(input->GetPointData(), cell->GetId(k), mapped);
      }
      cell->SetId(k, mapped);
    }
    const vtkIdType outCell = polys->InsertNextCell(cell);
    output->GetCellData()->CopyData(input->GetCellData(), c, outCell);
  }
  output->SetPoints(points);
  output->SetPolys(polys);
  output->GetFieldData()->ShallowCopy(input->GetFieldData());
  output->Squeeze();
  return 1;
}

void vtkPVGPieceSelection::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mode: " << this->Mode << "\n";
  os << indent << "Side: " << this->Side << "\n";
  os << indent << "KeepUncut: " << this->KeepUncut << "\n";
  os << indent << "PieceId: " << this->PieceId << "\n";
  os << indent << "Invert: " << this->Invert << "\n";
}
