// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPVGContourStackMesher
 * @brief   Meshes a contour stack with a chosen topology per interspace, then smooths it.
 *
 * Follows the initial mesh construction of Owada's topology enumerator (dissertation
 * "Practical Volume Graphics", section 5.4.1): singular points placed at contour centroids
 * (e0) and at midpoints of closest pairs (e1), spread evenly in height within each connected
 * component of an interspace; joined contours split at the singular point so every remaining
 * pair is one-to-one and tiled by the minimum-area path through the toroidal graph (Fuchs,
 * Kedem and Uselton, CACM 1977). The initial mesh is closed, manifold and outward oriented
 * with the genus the topology implies. Smoothing: Loop subdivision (vtkLoopSubdivisionFilter,
 * approximating) or an interpolating butterfly subdivision that keeps the traced contours on
 * the surface.
 *
 * Input 0: a contour stack as closed polylines (vtkPVGContourStackReader). Input 1
 * (optional): the stack-wide candidates of vtkPVGContourTopology (its second output port);
 * the row Candidate is meshed as it is encoded there, so the stack is not enumerated again
 * (the pipeline re-runs the topology filter only when its input or settings change). Without
 * input 1 (kept for older callers) the stack is ranked here (pvg::RankStack with Ranking)
 * and per interspace the candidate of rank Choice is meshed. The smoothed mesh is checked for
 * self-intersection (CGAL; GetSelfIntersecting). Bad input: vtkErrorMacro, an empty output
 * and GetErrorMessage().
 */
#ifndef vtkPVGContourStackMesher_h
#define vtkPVGContourStackMesher_h

#include "PVGTopologyModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <string>
#include <vector>

class PVGTOPOLOGY_EXPORT vtkPVGContourStackMesher : public vtkPolyDataAlgorithm
{
public:
  static vtkPVGContourStackMesher* New();
  vtkTypeMacro(vtkPVGContourStackMesher, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum SmoothingModes
  {
    NONE = 0,
    LOOP = 1,
    INTERPOLATING = 2
  };

  ///@{
  /// Smoothing. Default LOOP.
  vtkSetClampMacro(Smoothing, int, NONE, INTERPOLATING);
  vtkGetMacro(Smoothing, int);
  ///@}

  ///@{
  /// Subdivision levels of the smoothing. Default 2.
  vtkSetClampMacro(NumberOfSubdivisions, int, 0, 6);
  vtkGetMacro(NumberOfSubdivisions, int);
  ///@}

  ///@{
  /// Singular points per interspace; -1 (default): the smallest number with a candidate.
  vtkSetMacro(SingularPoints, int);
  vtkGetMacro(SingularPoints, int);
  ///@}

  ///@{
  /// The stack-wide candidate meshed from input 1 (a row of its table). Default 0, the best.
  vtkSetClampMacro(Candidate, int, 0, VTK_INT_MAX);
  vtkGetMacro(Candidate, int);
  ///@}

  /// Input 1: vtkPVGContourTopology's second output port.
  void SetTopologyConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

  ///@{
  /// Without input 1: the ranking (vtkPVGContourTopology::EVIDENCE or DISSERTATION). Default
  /// EVIDENCE.
  vtkSetClampMacro(Ranking, int, 0, 1);
  vtkGetMacro(Ranking, int);
  ///@}

  /// Without input 1: the rank of the candidate meshed in one interspace (default 0, the best).
  void SetChoice(int interspace, int rank);
  int GetChoice(int interspace) const;
  void ClearChoices();

  ///@{
  /// Interspaces with more candidates are refused. Default 1e8.
  vtkSetMacro(MaximumCandidates, double);
  vtkGetMacro(MaximumCandidates, double);
  ///@}

  ///@{
  /// Height of the cones closing the first and last slices; <= 0 (default): half the
  /// neighbouring interspace.
  vtkSetMacro(CapHeight, double);
  vtkGetMacro(CapHeight, double);
  ///@}

  /// After an update: the Euler characteristic the topology implies, and the mesh's.
  int GetExpectedEulerCharacteristic() const { return this->ExpectedEuler; }
  int GetEulerCharacteristic() const { return this->Euler; }
  /// Whether the initial mesh was closed, manifold and consistently oriented.
  bool GetInitialMeshValid() const { return this->Valid; }
  /// After an update: connected components, and whether the smoothed mesh intersects itself.
  int GetComponents() const { return this->Components; }
  bool GetSelfIntersecting() const { return this->SelfIntersecting; }
  /// The last error, "" when the last update succeeded.
  const char* GetErrorMessage() const { return this->ErrorText.c_str(); }

protected:
  vtkPVGContourStackMesher();
  ~vtkPVGContourStackMesher() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Candidate = 0;
  int Ranking = 0;
  int Components = 0;
  bool SelfIntersecting = false;
  int Smoothing = LOOP;
  int NumberOfSubdivisions = 2;
  int SingularPoints;       // pvg::EnumerationOptions, in the constructor
  double MaximumCandidates; // pvg::EnumerationOptions
  double CapHeight = 0.0;
  std::vector<int> Choices;
  int ExpectedEuler = 0;
  int Euler = 0;
  bool Valid = false;
  std::string ErrorText;

private:
  vtkPVGContourStackMesher(const vtkPVGContourStackMesher&) = delete;
  void operator=(const vtkPVGContourStackMesher&) = delete;
};

#endif
