// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgTopologyState.h"

#include "pvgContourGeometry.h"
#include "pvgStackRanking.h"
#include "pvgStudioKit.h"
#include "pvgTopologyEnumerator.h"
#include "vtkPVGContourStackMesher.h"
#include "vtkPVGContourTopology.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>

namespace pvg
{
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

vtkSmartPointer<vtkPolyData> TopologyState::meshCandidate(std::size_t index, int smoothing,
                                                          StudioHost* host, QString* error)
{
  // The mesher reads the topology filter's table of stack candidates (its second port): the
  // candidate is meshed as ranked there, and the stack is not enumerated again.
  this->Mesher->SetInputConnection(0, this->Topology->GetInputConnection(0, 0));
  this->Mesher->SetTopologyConnection(this->Topology->GetOutputPort(1));
  this->Mesher->SetCandidate(int(index));
  this->Mesher->SetSmoothing(smoothing);
  if (!this->Runner.update(this->Mesher, host, QStringLiteral("Mesh"), error,
                           [this]() { return QString::fromUtf8(this->Mesher->GetErrorMessage()); }))
  {
    return nullptr;
  }
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->DeepCopy(this->Mesher->GetOutput());
  return result;
}

vtkSmartPointer<vtkPolyData> TopologyState::mesh(std::size_t index, int smoothing, StudioHost* host,
                                                 QString* error)
{
  if (index >= this->Candidates.size())
  {
    Fail(error, QStringLiteral("No candidate %1").arg(index));
    return nullptr;
  }
  return this->meshCandidate(index, smoothing, host, error);
}

int TopologyState::eulerCharacteristic() const
{
  return this->Mesher->GetEulerCharacteristic();
}

bool TopologyState::enumerate(int topK, int singularPoints, StudioHost* host, QString* summary,
                              QString* error)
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
  // The filter's own per-interspace TopK (as `pvg topology` keeps by default), so that the
  // studio ranks the stack exactly as the CLI does; the panel lists the best topK of it.
  this->Topology->SetSingularPoints(singularPoints);
  this->Topology->Modified();
  if (!this->Runner.update(
        this->Topology, host, QStringLiteral("Contour topology"), error,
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
  const std::vector<pvg::StackCandidate>& ranked = this->Topology->GetStackTopology().Candidates;
  if (ranked.empty())
  {
    return Fail(error, QStringLiteral("Contour topology: no candidate"));
  }
  std::vector<ListedCandidate> candidates;
  for (std::size_t i = 0; i < ranked.size() && int(i) < topK; ++i)
  {
    ListedCandidate c;
    c.Ranks = ranked[i].Ranks;
    c.Components = ranked[i].Components;
    c.SingularPoints = ranked[i].SingularPoints;
    c.Objective = ranked[i].Objective;
    QString ignored; // a candidate that cannot be meshed is listed with "(no mesh)"
    c.Preview = this->meshCandidate(i, vtkPVGContourStackMesher::NONE, host, &ignored);
    candidates.push_back(std::move(c));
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

std::string TopologyState::candidatesJSON() const
{
  QJsonArray list;
  for (std::size_t i = 0; i < this->Candidates.size(); ++i)
  {
    const ListedCandidate& c = this->Candidates[i];
    QJsonArray ranks;
    for (int r : c.Ranks)
    {
      ranks.append(r);
    }
    list.append(QJsonObject{ { "rank", int(i) },
                             { "ranks", ranks },
                             { "components", c.Components },
                             { "singular_points", c.SingularPoints },
                             { "objective", c.Objective } });
  }
  return QJsonDocument(QJsonObject{ { "stack_candidates", list } }).toJson().toStdString();
}
}
