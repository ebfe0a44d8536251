#include "vtkPVGContourStackMesher.h"

#include "pvgContourStack.h"
#include "pvgError.h"
#include "pvgFilterError.h"
#include "pvgStackMesher.h"
#include "pvgStackTopology.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include <algorithm>

vtkStandardNewMacro(vtkPVGContourStackMesher);

vtkPVGContourStackMesher::vtkPVGContourStackMesher()
  : SingularPoints(pvg::EnumerationOptions{}.SingularPoints)
  , MaximumCandidates(pvg::EnumerationOptions{}.MaximumCandidates)
{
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

int vtkPVGContourStackMesher::FillInputPortInformation(int, vtkInformation* info)
{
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
    options.Enumeration.MaximumCandidates = this->MaximumCandidates;
    int most = 0;
    for (int c : this->Choices)
    {
      most = std::max(most, c);
    }
    options.Enumeration.TopK = most + 1;
    this->UpdateProgress(0.1);
    const auto results = pvg::EnumerateStack(stack, options);
    std::vector<pvg::TopologyCandidate> chosen;
    for (std::size_t i = 0; i < results.size(); ++i)
    {
      const int rank = this->GetChoice(int(i));
      if (rank >= int(results[i].Top.size()))
      {
        throw pvg::InputError("interspace " + std::to_string(i) + " has " + std::to_string(results[i].Top.size()) +
          " candidates; there is no rank " + std::to_string(rank));
      }
      chosen.push_back(results[i].Top[rank]);
    }
    this->UpdateProgress(0.4);
    const pvg::TriangleMesh mesh = pvg::MeshContourStack(stack, chosen, { this->CapHeight });
    const pvg::MeshCheck check = pvg::CheckMesh(mesh);
    this->ExpectedEuler = pvg::ExpectedEulerCharacteristic(stack, chosen);
    this->Euler = check.EulerCharacteristic;
    this->Valid = check.Closed && check.Manifold && check.Oriented;
    vtkNew<vtkPolyData> initial;
    pvg::TriangleMeshToPolyData(mesh, initial);
    this->UpdateProgress(0.6);
    pvg::SmoothStackMesh(initial, static_cast<pvg::StackSmoothing>(this->Smoothing), this->NumberOfSubdivisions,
      pvg::StackContourEdges(stack), output);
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
  os << indent << "Smoothing: " << this->Smoothing << "\n";
  os << indent << "NumberOfSubdivisions: " << this->NumberOfSubdivisions << "\n";
  os << indent << "SingularPoints: " << this->SingularPoints << "\n";
  os << indent << "MaximumCandidates: " << this->MaximumCandidates << "\n";
  os << indent << "CapHeight: " << this->CapHeight << "\n";
}
