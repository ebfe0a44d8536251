#include "pvgTopologyState.h"

#include "pvgContourGeometry.h"
#include "pvgStackTopology.h"
#include "pvgStudioKit.h"
#include "pvgTopologyEnumerator.h"
#include "vtkPVGContourStackMesher.h"
#include "vtkPVGContourTopology.h"

#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>

namespace pvg
{
namespace
{
bool Better(const StackCandidate& a, const StackCandidate& b)
{
  if (a.SingularPoints != b.SingularPoints)
  {
    return a.SingularPoints < b.SingularPoints;
  }
  return a.Objective < b.Objective;
}
}

/**
 * THE STUDIO'S ONE PLACE OF STACK-WIDE RANKING. The topology developer is moving this ranking
 * into PVG::Topology (issue 8, item 1), where `pvg topology` will use it too; switch this
 * function's body to that entry point when it is merged, and the studio ranks as the CLI does.
 *
 * The key (singular points, objective) adds up over interspaces and its order is compatible
 * with that sum, so keeping the best k after adding each interspace loses none of the best k
 * overall.
 */
std::vector<StackCandidate> RankStackCandidates(
  const std::vector<InterspaceCandidates>& interspaces, std::size_t k)
{
  std::vector<StackCandidate> best(1);
  for (const InterspaceCandidates& interspace : interspaces)
  {
    std::vector<StackCandidate> next;
    for (const StackCandidate& partial : best)
    {
      for (std::size_t r = 0; r < interspace.Top.size(); ++r)
      {
        StackCandidate c = partial;
        c.Ranks.push_back(int(r));
        c.SingularPoints += interspace.Top[r].SingularPoints;
        c.Objective += interspace.Top[r].Objective;
        next.push_back(std::move(c));
      }
    }
    std::stable_sort(next.begin(), next.end(), Better);
    if (next.size() > k)
    {
      next.resize(k);
    }
    best = std::move(next);
  }
  return best;
}

TopologyState::TopologyState()
{
  this->Runner.watch(this->Topology);
  this->Runner.watch(this->Mesher);
}

TopologyState::~TopologyState() = default;

void TopologyState::setStack(ContourStack stack)
{
  this->Stack = std::move(stack);
  this->Candidates.clear();
}

std::size_t TopologyState::contourCount() const
{
  std::size_t contours = 0;
  for (const ContourSlice& s : this->Stack.Slices)
  {
    contours += s.Contours.size();
  }
  return contours;
}

int TopologyState::sliceAt(double z, double tolerance) const
{
  for (std::size_t i = 0; i < this->Stack.Slices.size(); ++i)
  {
    if (std::abs(this->Stack.Slices[i].Z - z) <= tolerance)
    {
      return int(i);
    }
  }
  return -1;
}

bool TopologyState::addContour(double z, double tolerance, const Polygon2& contour, QString* error)
{
  ContourStack next = this->Stack;
  const int at = this->sliceAt(z, tolerance);
  if (at >= 0)
  {
    next.Slices[at].Contours.push_back(contour);
  }
  else
  {
    ContourSlice slice;
    slice.Z = z;
    slice.Contours.push_back(contour);
    next.Slices.push_back(slice);
  }
  try
  {
    ValidateContourStack(next, "the drawn contour");
  }
  catch (const std::exception& e)
  {
    return Fail(error, ErrorText(e));
  }
  this->setStack(std::move(next));
  return true;
}

vtkSmartPointer<vtkPolyData> TopologyState::meshRanks(
  const std::vector<int>& ranks, int smoothing, StudioHost* host, QString* error)
{
  vtkNew<vtkPolyData> contours;
  ContourStackToPolyData(this->Stack, contours);
  this->Mesher->SetInputData(contours);
  this->Mesher->SetSmoothing(smoothing);
  this->Mesher->SetSingularPoints(this->Topology->GetSingularPoints());
  this->Mesher->SetMaximumCandidates(this->Topology->GetMaximumCandidates());
  this->Mesher->ClearChoices();
  for (std::size_t i = 0; i < ranks.size(); ++i)
  {
    this->Mesher->SetChoice(int(i), ranks[i]);
  }
  if (!this->Runner.update(this->Mesher, host, QStringLiteral("Mesh"), error,
        [this]() { return QString::fromUtf8(this->Mesher->GetErrorMessage()); }))
  {
    return nullptr;
  }
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->DeepCopy(this->Mesher->GetOutput());
  return result;
}

vtkSmartPointer<vtkPolyData> TopologyState::mesh(
  std::size_t index, int smoothing, StudioHost* host, QString* error)
{
  if (index >= this->Candidates.size())
  {
    Fail(error, QStringLiteral("No candidate %1").arg(index));
    return nullptr;
  }
  return this->meshRanks(this->Candidates[index].Ranks, smoothing, host, error);
}

int TopologyState::eulerCharacteristic() const
{
  return this->Mesher->GetEulerCharacteristic();
}

bool TopologyState::enumerate(
  int topK, int singularPoints, StudioHost* host, QString* summary, QString* error)
{
  std::size_t nonEmpty = 0;
  for (const ContourSlice& s : this->Stack.Slices)
  {
    nonEmpty += s.Contours.empty() ? 0 : 1;
  }
  if (this->Stack.Slices.size() < 2 || nonEmpty == 0)
  {
    return Fail(error, QStringLiteral("Enumerate needs contours on at least two slices"));
  }
  vtkNew<vtkPolyData> contours;
  ContourStackToPolyData(this->Stack, contours);
  this->Topology->SetInputData(contours);
  this->Topology->SetTopK(topK);
  this->Topology->SetSingularPoints(singularPoints);
  this->Topology->Modified();
  if (!this->Runner.update(this->Topology, host, QStringLiteral("Contour topology"), error,
        [this]() { return QString::fromUtf8(this->Topology->GetErrorMessage()); }))
  {
    return false;
  }
  const std::vector<InterspaceCandidates>& results = this->Topology->GetResults();
  for (std::size_t i = 0; i < results.size(); ++i)
  {
    if (results[i].Top.empty())
    {
      return Fail(error,
        QStringLiteral("Contour topology: interspace %1 has no candidate with that many "
                       "singular points")
          .arg(i));
    }
  }
  std::vector<StackCandidate> candidates = RankStackCandidates(results, std::size_t(topK));
  if (candidates.empty())
  {
    return Fail(error, QStringLiteral("Contour topology: no candidate"));
  }
  for (StackCandidate& c : candidates)
  {
    QString ignored; // a candidate that cannot be meshed is listed with "(no mesh)"
    c.Preview = this->meshRanks(c.Ranks, vtkPVGContourStackMesher::NONE, host, &ignored);
  }
  double total = 1.0;
  for (const InterspaceCandidates& r : results)
  {
    total *= double(r.Count);
  }
  this->Candidates = std::move(candidates);
  if (summary)
  {
    *summary = QStringLiteral("%1 interspaces, %2 candidates in all; showing the best %3")
                 .arg(results.size())
                 .arg(total, 0, 'g', 6)
                 .arg(this->Candidates.size());
  }
  return true;
}
}
