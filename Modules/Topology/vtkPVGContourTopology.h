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
 * interspace with rank -1. Bad input or an interspace over MaximumCandidates: vtkErrorMacro
 * (naming the interspace and the count), an empty table and GetErrorMessage().
 */
#ifndef vtkPVGContourTopology_h
#define vtkPVGContourTopology_h

#include "PVGTopologyModule.h"
#include "vtkTableAlgorithm.h"

#include <string>
#include <vector>

#ifndef __VTK_WRAP__
namespace pvg
{
struct InterspaceCandidates;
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
  /// Candidates listed per interspace, best first. Default 20.
  vtkSetClampMacro(TopK, int, 1, VTK_INT_MAX);
  vtkGetMacro(TopK, int);
  ///@}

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
  const std::vector<pvg::InterspaceCandidates>& GetResults() const;
#endif

protected:
  vtkPVGContourTopology();
  ~vtkPVGContourTopology() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  // Defaults from pvg::EnumerationOptions, in the constructor.
  int SingularPoints;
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
