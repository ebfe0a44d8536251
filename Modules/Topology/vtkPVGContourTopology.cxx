// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPVGContourTopology.h"

#include "pvgContourStack.h"
#include "pvgError.h"
#include "pvgFilterError.h"
#include "pvgStackRanking.h"
#include "pvgStackTopology.h"

#include <vtkDoubleArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkTable.h>

#include <algorithm>

vtkStandardNewMacro(vtkPVGContourTopology);

struct vtkPVGContourTopology::Internals
{
  pvg::StackTopology Topology;
  std::vector<pvg::InterspaceCandidates>& Results = Topology.Interspaces;
};

vtkPVGContourTopology::vtkPVGContourTopology()
  : Internal(new Internals)
{
  const pvg::EnumerationOptions defaults; // each default is written once, there
  this->SingularPoints = defaults.SingularPoints;
  this->TopK = defaults.TopK;
  this->CountOnly = defaults.CountOnly;
  this->MaximumCandidates = defaults.MaximumCandidates;
  this->SetNumberOfOutputPorts(2);
}

int vtkPVGContourTopology::GetNumberOfStackCandidates() const
{
  return int(this->Internal->Topology.Candidates.size());
}

int vtkPVGContourTopology::GetStackCandidateComponents(int candidate) const
{
  if (candidate < 0 || candidate >= this->GetNumberOfStackCandidates())
  {
    return -1;
  }
  return this->Internal->Topology.Candidates[std::size_t(candidate)].Components;
}

const pvg::StackTopology& vtkPVGContourTopology::GetStackTopology() const
{
  return this->Internal->Topology;
}

vtkPVGContourTopology::~vtkPVGContourTopology()
{
  delete this->Internal;
}

void vtkPVGContourTopology::SetInterspaceSingularPoints(int interspace, int singularPoints)
{
  if (interspace < 0)
  {
    return;
  }
  if (int(this->InterspaceSingularPoints.size()) <= interspace)
  {
    this->InterspaceSingularPoints.resize(std::size_t(interspace) + 1, -2);
  }
  this->InterspaceSingularPoints[interspace] = singularPoints;
  this->Modified();
}

void vtkPVGContourTopology::ClearInterspaceSingularPoints()
{
  this->InterspaceSingularPoints.clear();
  this->Modified();
}

int vtkPVGContourTopology::GetNumberOfInterspaces() const
{
  return int(this->Internal->Results.size());
}

double vtkPVGContourTopology::GetCandidateCount(int interspace) const
{
  if (interspace < 0 || interspace >= this->GetNumberOfInterspaces())
  {
    return 0.0;
  }
  return double(this->Internal->Results[interspace].Count);
}

int vtkPVGContourTopology::GetUsedSingularPoints(int interspace) const
{
  if (interspace < 0 || interspace >= this->GetNumberOfInterspaces())
  {
    return -1;
  }
  return this->Internal->Results[interspace].SingularPoints;
}

const std::vector<pvg::InterspaceCandidates>& vtkPVGContourTopology::GetResults() const
{
  return this->Internal->Results;
}

int vtkPVGContourTopology::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkPVGContourTopology::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                       vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkTable* output = vtkTable::GetData(outputVector, 0);
  vtkTable* stackOutput = vtkTable::GetData(outputVector, 1);
  this->Internal->Topology = pvg::StackTopology();
  this->Report.clear();
  this->ErrorText.clear();
  if (!input || input->GetNumberOfCells() == 0)
  {
    return 1;
  }
  pvg::ContourStack stack;
  try
  {
    stack = pvg::ContourStackFromPolyData(input);
    pvg::ValidateContourStack(stack, "input");
    pvg::StackRankingOptions options;
    options.Ranking = this->Ranking == DISSERTATION ? pvg::TopologyRanking::Dissertation
                                                    : pvg::TopologyRanking::Evidence;
    options.StackTopK = this->TopK;
    options.Topology.Enumeration.SingularPoints = this->SingularPoints;
    options.Topology.Enumeration.TopK = this->TopK;
    options.Topology.Enumeration.CountOnly = this->CountOnly;
    options.Topology.Enumeration.MaximumCandidates = this->MaximumCandidates;
    for (int s : this->InterspaceSingularPoints)
    {
      options.Topology.SingularPoints.push_back(s == -2 ? this->SingularPoints : s);
    }
    this->Internal->Topology = pvg::RankStack(stack, options);
    this->Report =
      pvg::StackTopologyReportJSON(stack, this->Internal->Topology, {}, std::size_t(this->TopK));
  }
  catch (const pvg::Error& e)
  {
    this->Internal->Results.clear();
    this->Internal->Topology = pvg::StackTopology();
    return pvg::FailRequest(this, outputVector, this->ErrorText, e.what());
  }
  this->FillStackTable(stack, stackOutput);

  vtkNew<vtkIntArray> interspace, rank, singular, lowerCount, upperCount;
  interspace->SetName("interspace");
  rank->SetName("rank");
  singular->SetName("singular_points");
  lowerCount->SetName("lower_contours");
  upperCount->SetName("upper_contours");
  vtkNew<vtkDoubleArray> objective, candidates;
  objective->SetName("objective");
  candidates->SetName("candidates");
  vtkNew<vtkStringArray> operators, correspondence;
  operators->SetName("operators");
  correspondence->SetName("correspondence");
  auto row = [&](int i, int r, int s, double obj, const std::string& ops, const std::string& map) {
    const pvg::InterspaceCandidates& result = this->Internal->Results[i];
    interspace->InsertNextValue(i);
    rank->InsertNextValue(r);
    singular->InsertNextValue(s);
    objective->InsertNextValue(obj);
    candidates->InsertNextValue(double(result.Count));
    lowerCount->InsertNextValue(result.LowerContours);
    upperCount->InsertNextValue(result.UpperContours);
    operators->InsertNextValue(ops);
    correspondence->InsertNextValue(map);
  };
  for (int i = 0; i < this->GetNumberOfInterspaces(); ++i)
  {
    const pvg::InterspaceCandidates& result = this->Internal->Results[i];
    if (this->CountOnly)
    {
      row(i, -1, result.SingularPoints, 0.0, "", "");
      continue;
    }
    for (std::size_t k = 0; k < result.Top.size(); ++k)
    {
      const pvg::TopologyCandidate& c = result.Top[k];
      row(i, int(k), c.SingularPoints, c.Objective, pvg::DescribeOperators(c),
          pvg::DescribeCorrespondence(c));
    }
  }
  for (vtkAbstractArray* column : std::initializer_list<vtkAbstractArray*>{
         interspace, rank, singular, objective, candidates, lowerCount, upperCount, operators,
         correspondence })
  {
    output->AddColumn(column);
  }
  return 1;
}

void vtkPVGContourTopology::FillStackTable(const pvg::ContourStack& stack, vtkTable* output)
{
  const pvg::StackTopology& topology = this->Internal->Topology;
  vtkNew<vtkIntArray> rank, components, singular, choice;
  rank->SetName("rank");
  components->SetName("components");
  singular->SetName("singular_points");
  choice->SetName("choice");
  choice->SetNumberOfComponents(std::max(1, pvg::EncodedChoiceSize(stack)));
  vtkNew<vtkDoubleArray> cost, objective;
  cost->SetName("cost");
  objective->SetName("objective");
  vtkNew<vtkStringArray> ranks;
  ranks->SetName("ranks");
  for (std::size_t k = 0; k < topology.Candidates.size(); ++k)
  {
    const pvg::StackCandidate& c = topology.Candidates[k];
    rank->InsertNextValue(int(k));
    components->InsertNextValue(c.Components);
    singular->InsertNextValue(c.SingularPoints);
    cost->InsertNextValue(c.Cost);
    objective->InsertNextValue(c.Objective);
    std::string text;
    for (std::size_t i = 0; i < c.Ranks.size(); ++i)
    {
      text += (i ? "," : "") + std::to_string(c.Ranks[i]);
    }
    ranks->InsertNextValue(text);
    std::vector<int> code = pvg::EncodeChoice(stack, pvg::ChosenCandidates(topology, k));
    code.resize(std::size_t(choice->GetNumberOfComponents()), -1);
    choice->InsertNextTypedTuple(code.data());
  }
  for (vtkAbstractArray* column : std::initializer_list<vtkAbstractArray*>{
         rank, components, cost, singular, objective, ranks, choice })
  {
    output->AddColumn(column);
  }
}

void vtkPVGContourTopology::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Ranking: " << (this->Ranking == DISSERTATION ? "dissertation" : "evidence")
     << "\n";
  os << indent << "SingularPoints: " << this->SingularPoints << "\n";
  os << indent << "TopK: " << this->TopK << "\n";
  os << indent << "CountOnly: " << this->CountOnly << "\n";
  os << indent << "MaximumCandidates: " << this->MaximumCandidates << "\n";
}
