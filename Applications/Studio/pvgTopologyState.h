// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgTopologyState.h
 * @brief What the contour-topology workflow works on: the contour stack and its candidates.
 *
 * The stack is traced, loaded or extracted; enumerating runs vtkPVGContourTopology over it,
 * which ranks the candidates of the whole stack (pvg::RankStack, as `pvg topology` does);
 * meshing one runs vtkPVGContourStackMesher on the topology filter's candidate table, so the
 * stack is not enumerated again. No widgets and no view: pvgTopologyPanel.h and
 * pvgTopologyView.h show it.
 */
#ifndef pvgTopologyState_h
#define pvgTopologyState_h

#include "pvgContourStack.h"
#include "pvgFilterRun.h"

#include <QString>

#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <vector>

class vtkPVGContourStackMesher;
class vtkPVGContourTopology;
class vtkPolyData;

namespace pvg
{
class StudioHost;
struct InterspaceCandidates;

/// A candidate of the whole stack as the panel lists it: pvg::RankStack's candidate (a ranked
/// candidate per interspace) with its preview.
struct ListedCandidate
{
  std::vector<int> Ranks;
  int Components = 0;
  int SingularPoints = 0;
  double Objective = 0.0;
  vtkSmartPointer<vtkPolyData> Preview; ///< unsmoothed; empty when it could not be meshed
};

class TopologyState
{
public:
  TopologyState();
  ~TopologyState();
  TopologyState(const TopologyState&) = delete;
  TopologyState& operator=(const TopologyState&) = delete;

  const ContourStack& stack() const { return this->Stack; }
  /// Replaces the stack; the candidates (made from the old one) are dropped.
  void setStack(ContourStack stack);
  /// The contours of every slice.
  std::size_t contourCount() const;
  /// The index of the stack's slice at z (within `tolerance`), or -1.
  int sliceAt(double z, double tolerance) const;
  /// Adds a contour on the slice at z (a new slice if there is none). False and `error` when
  /// the stack would not be valid (a self-crossing contour, ...), the stack unchanged.
  bool addContour(double z, double tolerance, const Polygon2& contour, QString* error);

  /**
   * Enumerates the stack's topologies and keeps the best `topK` stack candidates, each with an
   * unsmoothed preview mesh. `singularPoints` as vtkPVGContourTopology::SetSingularPoints.
   * False and `error` on failure, the candidates before kept. `summary` receives a line for
   * the status bar.
   */
  bool enumerate(int topK, int singularPoints, StudioHost* host, QString* summary, QString* error);
  const std::vector<ListedCandidate>& candidates() const { return this->Candidates; }
  /// The listed candidates as JSON, in the shape of `pvg topology --report`'s
  /// "stack_candidates": {"stack_candidates": [{"rank", "ranks", "components",
  /// "singular_points", "objective"}, ...]}.
  std::string candidatesJSON() const;

  /// The mesh of candidate `index` with the mesher's smoothing (vtkPVGContourStackMesher::LOOP,
  /// ...), or nullptr and `error`.
  vtkSmartPointer<vtkPolyData> mesh(std::size_t index, int smoothing, StudioHost* host,
                                    QString* error);
  /// The Euler characteristic of the last mesh made.
  int eulerCharacteristic() const;

private:
  vtkSmartPointer<vtkPolyData> meshCandidate(std::size_t index, int smoothing, StudioHost* host,
                                             QString* error);

  ContourStack Stack;
  std::vector<ListedCandidate> Candidates;
  vtkNew<vtkPVGContourTopology> Topology;
  vtkNew<vtkPVGContourStackMesher> Mesher;
  FilterRun Runner;
};
}

#endif
