// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPVGMeshCut.h"

#include "pvgError.h"
#include "pvgFilterError.h"
#include "pvgMeshCut.h"
#include "pvgPolyDataMesh.h"
#include "pvgStrokeCutSurface.h"
#include "vtkPVGStroke.h"

#include "vtkAlgorithm.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <vector>

vtkStandardNewMacro(vtkPVGMeshCut);
vtkCxxSetObjectMacro(vtkPVGMeshCut, Stroke, vtkPVGStroke);

/// The checked solids of the inputs, kept while the inputs do not change.
struct vtkPVGMeshCut::Cache
{
  struct Entry
  {
    vtkPolyData* Data = nullptr;
    vtkMTimeType Time = 0;
    bool Checked = false;
    pvg::SolidMesh Solid;
  };
  std::vector<Entry> Entries;
};

vtkPVGMeshCut::vtkPVGMeshCut()
  : Solids(new Cache)
{
  this->SetNumberOfInputPorts(2);
}

vtkPVGMeshCut::~vtkPVGMeshCut()
{
  this->SetStroke(nullptr);
}

int vtkPVGMeshCut::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_IS_REPEATABLE(), 1);
  }
  else
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

vtkMTimeType vtkPVGMeshCut::GetMTime()
{
  vtkMTimeType time = this->Superclass::GetMTime();
  if (this->Stroke)
  {
    time = std::max(time, this->Stroke->GetMTime());
  }
  return time;
}

int vtkPVGMeshCut::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                               vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->ErrorMessage.clear();
  this->NumberOfPieces = 0;
  try
  {
    const int numberOfMeshes = inputVector[0]->GetNumberOfInformationObjects();
    if (numberOfMeshes == 0)
    {
      throw pvg::InputError("cut: no mesh to cut");
    }
    this->Solids->Entries.resize(numberOfMeshes);
    std::vector<const pvg::SolidMesh*> solids;
    double bounds[6] = { 1, -1, 1, -1, 1, -1 };
    for (int i = 0; i < numberOfMeshes; ++i)
    {
      vtkPolyData* input = vtkPolyData::GetData(inputVector[0], i);
      Cache::Entry& entry = this->Solids->Entries[i];
      const std::string name = "mesh " + std::to_string(i);
      if (!entry.Checked || entry.Data != input || entry.Time != input->GetMTime())
      {
        entry.Checked = false;
        pvg::SolidOptions options;
        options.CheckSelfIntersection = this->CheckSelfIntersection;
        entry.Solid =
          pvg::SolidMesh::FromIndexedMesh(pvg::IndexedMeshFromPolyData(input, name), name, options);
        entry.Data = input;
        entry.Time = input->GetMTime();
        entry.Checked = true;
      }
      solids.push_back(&entry.Solid);
      const std::array<double, 6> b = entry.Solid.Bounds();
      for (int k = 0; k < 3; ++k)
      {
        bounds[2 * k] = i == 0 ? b[2 * k] : std::min(bounds[2 * k], b[2 * k]);
        bounds[2 * k + 1] = i == 0 ? b[2 * k + 1] : std::max(bounds[2 * k + 1], b[2 * k + 1]);
      }
    }

    pvg::IndexedMesh surface;
    std::string surfaceName;
    if (vtkPolyData* cutter = vtkPolyData::GetData(inputVector[1], 0))
    {
      surfaceName = "cutting surface";
      surface = pvg::IndexedMeshFromPolyData(cutter, surfaceName);
    }
    else if (this->Stroke)
    {
      surfaceName = "stroke";
      pvg::StrokeSurfaceOptions options;
      options.Spacing = this->StrokeSpacing;
      surface = pvg::SweptStrokeSurface(this->Stroke->GetStroke(), bounds, options);
    }
    else
    {
      throw pvg::InputError("cut: no stroke and no cutting surface");
    }
    this->UpdateProgress(0.1);
    const pvg::CutResult result = pvg::CutSolids(solids, surface, surfaceName);
    this->UpdateProgress(0.9);
    pvg::CutResultToPolyData(result, output);
    this->NumberOfPieces = static_cast<int>(result.Pieces.size());
  }
  catch (const pvg::Error& e)
  {
    return pvg::FailRequest(this, outputVector, this->ErrorMessage, e.what());
  }
  return 1;
}

void vtkPVGMeshCut::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Stroke: " << this->Stroke << "\n";
  os << indent << "StrokeSpacing: " << this->StrokeSpacing << "\n";
  os << indent << "CheckSelfIntersection: " << this->CheckSelfIntersection << "\n";
  os << indent << "NumberOfPieces: " << this->NumberOfPieces << "\n";
}
