// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPVGStrokeDepth.h"

#include "pvgDepthPath.h"
#include "pvgError.h"
#include "pvgFilterError.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkStructuredGrid.h>

vtkStandardNewMacro(vtkPVGStrokeDepth);

int vtkPVGStrokeDepth::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkStructuredGrid");
  return 1;
}

int vtkPVGStrokeDepth::RequestUpdateExtent(vtkInformation*, vtkInformationVector** inputVector,
                                           vtkInformationVector*)
{
  // The path needs the whole lattice, whatever piece is asked of the output.
  vtkInformation* lattice = inputVector[0]->GetInformationObject(0);
  if (lattice && lattice->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    lattice->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
                 lattice->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  }
  return 1;
}

int vtkPVGStrokeDepth::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                   vtkInformationVector* outputVector)
{
  vtkStructuredGrid* lattice = vtkStructuredGrid::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  this->ErrorMessage.clear();
  vtkDataArray* s = lattice ? lattice->GetPointData()->GetArray("Silhouette") : nullptr;
  vtkDataArray* closedFlag = lattice ? lattice->GetFieldData()->GetArray("Closed") : nullptr;
  if (!s || !closedFlag)
  {
    return pvg::FailRequest(this, outputVector, this->ErrorMessage,
                            "the input is not a lattice with silhouette coefficients");
  }
  int dims[3];
  lattice->GetDimensions(dims);
  std::vector<float> scores(static_cast<std::size_t>(s->GetNumberOfTuples()));
  for (vtkIdType i = 0; i < s->GetNumberOfTuples(); ++i)
  {
    scores[i] = static_cast<float>(s->GetTuple1(i));
  }
  const bool closed = closedFlag->GetTuple1(0) != 0.0;
  pvg::DepthPath path;
  if (!pvg::RunRequest(this, outputVector, this->ErrorMessage, [&] {
        path = pvg::OptimalDepthPath(scores, dims[0], dims[1], this->Continuity, closed);
      }))
  {
    return 0;
  }

  vtkNew<vtkPoints> points;
  vtkNew<vtkIntArray> depth;
  depth->SetName("DepthIndex");
  std::vector<vtkIdType> ids;
  for (int j = 0; j < static_cast<int>(path.Rows.size()); ++j)
  {
    ids.push_back(points->InsertNextPoint(
      lattice->GetPoint(path.Rows[j] + static_cast<vtkIdType>(dims[0]) * j)));
    depth->InsertNextValue(path.Rows[j]);
  }
  if (closed && !ids.empty())
  {
    ids.push_back(ids.front());
  }
  vtkNew<vtkCellArray> lines;
  if (!ids.empty())
  {
    lines->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  }
  output->SetPoints(points);
  output->SetLines(lines);
  output->GetPointData()->AddArray(depth);
  output->GetFieldData()->PassData(lattice->GetFieldData());
  vtkNew<vtkDoubleArray> score;
  score->SetName("PathScore");
  score->InsertNextValue(path.Score);
  output->GetFieldData()->AddArray(score);
  return 1;
}

void vtkPVGStrokeDepth::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Continuity: " << this->Continuity << "\n";
}
