// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPVGContourTopology
 * @brief   Enumerates and ranks the topologies connecting the contours of neighbouring slices.
 *
 * Owada's topology enumerator (dissertation "Practical Volume Graphics", chapter 5; the
 * contour tree and Morse operators E0, E1_SI, E1_PC after Shinagawa and Kunii). The input is a
 * contour stack as closed polylines (or polygons) at constant z per slice, e.g. from
 * vtkPVGContourStackReader. For every interspace every candidate (a pair of transformed
 * contour trees with identical structure and a node correspondence, using the requested
 * number of singular points) is counted, and the best TopK are listed, fewer singular points
 * first, then the smaller sum of distances between connected contours.
 *
 * The output vtkTable has one row per listed candidate: "interspace", "rank",
 * "singular_points", "objective", "candidates" (the interspace's count), "lower_contours",
 * "upper_contours", "operators" and "correspondence" (text). With CountOnly one row per
 * interspace with rank -1.
 *
 * Ranking (pvgStackRanking.h, the one entry point the CLI and the studio share): EVIDENCE
 * (default) orders each interspace by the overlap of consecutive contours projected onto
 * each other and caps whose cost grows with the contour's area and the spacing, and the
 * stack-wide candidates by the number of connected components, then the summed cost, then
 * the dissertation's criteria; DISSERTATION keeps Owada's order (fewest singular points,
 * then the sum of distances). The second output port is a vtkTable with one row per
 * stack-wide candidate, best first: "rank", "components", "cost", "singular_points",
 * "objective", "ranks" (text, the rank per interspace) and "choice" (one component per contour
 * entry, EncodeChoice), which vtkPVGContourStackMesher meshes from its second input without
 * enumerating again. Bad input or an interspace over MaximumCandidates: vtkErrorMacro
 * (naming the interspace and the count), an empty table and GetErrorMessage().
 */
#ifndef vtkPVGContourTopology_h
#define vtkPVGContourTopology_h

#include "PVGTopologyModule.h"
#include "vtkTableAlgorithm.h"

#include <string>
#include <vector>

class vtkTable;

#ifndef __VTK_WRAP__
namespace pvg
{
struct ContourStack;
struct InterspaceCandidates;
struct StackTopology;
}
#endif

class PVGTOPOLOGY_EXPORT vtkPVGContourTopology : public vtkTableAlgorithm
{
public:
  static vtkPVGContourTopology* New();
  vtkTypeMacro(vtkPVGContourTopology, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Singular points per interspace; -1 (default): the smallest number with a candidate.
  vtkSetMacro(SingularPoints, int);
  vtkGetMacro(SingularPoints, int);
  ///@}
  /// Overrides SingularPoints for one interspace (-1: auto).
  void SetInterspaceSingularPoints(int interspace, int singularPoints);
  void ClearInterspaceSingularPoints();

  ///@{
  /// Candidates listed per interspace and stack-wide, best first. Default 20.
  vtkSetClampMacro(TopK, int, 1, VTK_INT_MAX);
  vtkGetMacro(TopK, int);
  ///@}

  enum Rankings
  {
    EVIDENCE = 0,
    DISSERTATION = 1
  };
  ///@{
  /// The ranking. Default EVIDENCE.
  vtkSetClampMacro(Ranking, int, EVIDENCE, DISSERTATION);
  vtkGetMacro(Ranking, int);
  ///@}

  /// The stack-wide candidates (second output) after an update.
  int GetNumberOfStackCandidates() const;
  int GetStackCandidateComponents(int candidate) const;

  ///@{
  /// Count only, list none. Default off.
  vtkSetMacro(CountOnly, bool);
  vtkGetMacro(CountOnly, bool);
  vtkBooleanMacro(CountOnly, bool);
  ///@}

  ///@{
  /// Interspaces with more candidates are refused (not with CountOnly). Default 1e8.
  vtkSetMacro(MaximumCandidates, double);
  vtkGetMacro(MaximumCandidates, double);
  ///@}

  /// After an update: interspaces, and per interspace the count and singular points used.
  int GetNumberOfInterspaces() const;
  double GetCandidateCount(int interspace) const;
  int GetUsedSingularPoints(int interspace) const;
  /// The report JSON (see Documentation/contour-topology.md).
  std::string GetReportJSON() const { return this->Report; }
  /// The last error, "" when the last update succeeded.
  const char* GetErrorMessage() const { return this->ErrorText.c_str(); }

#ifndef __VTK_WRAP__
  /// Per interspace, Top ordered by the ranking.
  const std::vector<pvg::InterspaceCandidates>& GetResults() const;
  /// The whole result: interspaces and the stack-wide candidates (pvg::RankStack).
  const pvg::StackTopology& GetStackTopology() const;
#endif

protected:
  vtkPVGContourTopology();
  ~vtkPVGContourTopology() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
#ifndef __VTK_WRAP__
  void FillStackTable(const pvg::ContourStack& stack, vtkTable* output);
#endif

  // Defaults from pvg::EnumerationOptions, in the constructor.
  int SingularPoints;
  int Ranking = EVIDENCE;
  int TopK;
  bool CountOnly;
  double MaximumCandidates;
  std::vector<int> InterspaceSingularPoints;
  std::string Report;
  std::string ErrorText;

private:
  vtkPVGContourTopology(const vtkPVGContourTopology&) = delete;
  void operator=(const vtkPVGContourTopology&) = delete;
  struct Internals;
  Internals* Internal;
};

#endif
