// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPVGContourStackMesher.h"

#include "pvgContourStack.h"
#include "pvgError.h"
#include "pvgFilterError.h"
#include "pvgStackMesher.h"
#include "pvgStackRanking.h"
#include "pvgStackSurface.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkTable.h>

#include <algorithm>

vtkStandardNewMacro(vtkPVGContourStackMesher);

vtkPVGContourStackMesher::vtkPVGContourStackMesher()
  : SingularPoints(pvg::EnumerationOptions{}.SingularPoints)
  , MaximumCandidates(pvg::EnumerationOptions{}.MaximumCandidates)
{
  this->SetNumberOfInputPorts(2);
}

void vtkPVGContourStackMesher::SetChoice(int interspace, int rank)
{
  if (interspace < 0 || rank < 0)
  {
    return;
  }
  if (int(this->Choices.size()) <= interspace)
  {
    this->Choices.resize(std::size_t(interspace) + 1, 0);
  }
  this->Choices[interspace] = rank;
  this->Modified();
}

int vtkPVGContourStackMesher::GetChoice(int interspace) const
{
  return interspace >= 0 && interspace < int(this->Choices.size()) ? this->Choices[interspace] : 0;
}

void vtkPVGContourStackMesher::ClearChoices()
{
  this->Choices.clear();
  this->Modified();
}

int vtkPVGContourStackMesher::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkTable");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkPVGContourStackMesher::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                          vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->ErrorText.clear();
  this->Valid = false;
  this->SelfIntersecting = false;
  this->Components = 0;
  if (!input || input->GetNumberOfCells() == 0)
  {
    return 1;
  }
  try
  {
    pvg::ContourStack stack = pvg::ContourStackFromPolyData(input);
    pvg::ValidateContourStack(stack, "input");
    std::vector<pvg::TopologyCandidate> chosen;
    vtkTable* candidates =
      this->GetNumberOfInputConnections(1) > 0 ? vtkTable::GetData(inputVector[1], 0) : nullptr;
    if (candidates)
    {
      vtkIntArray* choice = vtkIntArray::SafeDownCast(candidates->GetColumnByName("choice"));
      if (!choice || choice->GetNumberOfTuples() == 0)
      {
        throw pvg::InputError(
          "input 1 holds no stack candidates (the topology filter failed or listed none)");
      }
      if (this->Candidate >= choice->GetNumberOfTuples())
      {
        throw pvg::InputError("there is no stack candidate " + std::to_string(this->Candidate) +
                              "; " + std::to_string(choice->GetNumberOfTuples()) + " are listed");
      }
      std::vector<int> code(std::size_t(pvg::EncodedChoiceSize(stack)));
      if (int(code.size()) > choice->GetNumberOfComponents())
      {
        throw pvg::InputError("input 1 was ranked for another contour stack");
      }
      for (std::size_t j = 0; j < code.size(); ++j)
      {
        code[j] = choice->GetTypedComponent(this->Candidate, int(j));
      }
      chosen = pvg::DecodeChoice(stack, code);
    }
    else
    {
      pvg::StackRankingOptions options;
      options.Ranking =
        this->Ranking == 1 ? pvg::TopologyRanking::Dissertation : pvg::TopologyRanking::Evidence;
      options.Topology.Enumeration.SingularPoints = this->SingularPoints;
      options.Topology.Enumeration.MaximumCandidates = this->MaximumCandidates;
      int most = 19;
      for (int c : this->Choices)
      {
        most = std::max(most, c);
      }
      options.Topology.Enumeration.TopK = most + 1;
      options.StackTopK = 1;
      const pvg::StackTopology topology = pvg::RankStack(stack, options);
      std::vector<int> ranks;
      for (std::size_t i = 0; i < topology.Interspaces.size(); ++i)
      {
        ranks.push_back(this->GetChoice(int(i)));
      }
      chosen = pvg::ChosenCandidates(topology, ranks);
    }
    this->UpdateProgress(0.4);
    pvg::StackSurfaceOptions surface;
    surface.Smoothing = static_cast<pvg::StackSmoothing>(this->Smoothing);
    surface.Subdivisions = this->NumberOfSubdivisions;
    surface.Mesh.CapHeight = this->CapHeight;
    const pvg::StackMeshResult result = pvg::BuildStackSurface(stack, chosen, surface);
    this->ExpectedEuler = result.ExpectedEuler;
    this->Euler = result.Check.EulerCharacteristic;
    this->Components = result.Check.Components;
    this->Valid = true;
    this->SelfIntersecting = result.SelfIntersecting;
    output->ShallowCopy(result.Smoothed);
  }
  catch (const pvg::Error& e)
  {
    return pvg::FailRequest(this, outputVector, this->ErrorText, e.what());
  }
  return 1;
}

void vtkPVGContourStackMesher::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Candidate: " << this->Candidate << "\n";
  os << indent << "Ranking: " << this->Ranking << "\n";
  os << indent << "Smoothing: " << this->Smoothing << "\n";
  os << indent << "NumberOfSubdivisions: " << this->NumberOfSubdivisions << "\n";
  os << indent << "SingularPoints: " << this->SingularPoints << "\n";
  os << indent << "MaximumCandidates: " << this->MaximumCandidates << "\n";
  os << indent << "CapHeight: " << this->CapHeight << "\n";
}
