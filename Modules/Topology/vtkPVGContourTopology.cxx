#include "vtkPVGContourTopology.h"

#include "pvgContourStack.h"
#include "pvgError.h"
#include "pvgFilterError.h"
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

vtkStandardNewMacro(vtkPVGContourTopology);

struct vtkPVGContourTopology::Internals
{
  std::vector<pvg::InterspaceCandidates> Results;
};

vtkPVGContourTopology::vtkPVGContourTopology()
  : Internal(new Internals)
{
  const pvg::EnumerationOptions defaults; // each default is written once, there
  this->SingularPoints = defaults.SingularPoints;
  this->TopK = defaults.TopK;
  this->CountOnly = defaults.CountOnly;
  this->MaximumCandidates = defaults.MaximumCandidates;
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
  this->Internal->Results.clear();
  this->Report.clear();
  this->ErrorText.clear();
  if (!input || input->GetNumberOfCells() == 0)
  {
    return 1;
  }
  try
  {
    pvg::ContourStack stack = pvg::ContourStackFromPolyData(input);
    pvg::ValidateContourStack(stack, "input");
    pvg::StackTopologyOptions options;
    options.Enumeration.SingularPoints = this->SingularPoints;
    options.Enumeration.TopK = this->TopK;
    options.Enumeration.CountOnly = this->CountOnly;
    options.Enumeration.MaximumCandidates = this->MaximumCandidates;
    for (int s : this->InterspaceSingularPoints)
    {
      options.SingularPoints.push_back(s == -2 ? this->SingularPoints : s);
    }
    this->Internal->Results = pvg::EnumerateStack(stack, options);
    this->Report = pvg::TopologyReportJSON(stack, this->Internal->Results, {});
  }
  catch (const pvg::Error& e)
  {
    this->Internal->Results.clear();
    return pvg::FailRequest(this, outputVector, this->ErrorText, e.what());
  }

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
      row(i, int(k), c.SingularPoints, c.Objective, pvg::DescribeOperators(c), pvg::DescribeCorrespondence(c));
    }
  }
  for (vtkAbstractArray* column : std::initializer_list<vtkAbstractArray*>{ interspace, rank, singular, objective,
         candidates, lowerCount, upperCount, operators, correspondence })
  {
    output->AddColumn(column);
  }
  return 1;
}

void vtkPVGContourTopology::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SingularPoints: " << this->SingularPoints << "\n";
  os << indent << "TopK: " << this->TopK << "\n";
  os << indent << "CountOnly: " << this->CountOnly << "\n";
  os << indent << "MaximumCandidates: " << this->MaximumCandidates << "\n";
}
