// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPVGStrokeDepth
 * @brief   the 3D path of a stroke: the optimal path through its silhouette coefficients
 *
 * Dissertation "Practical Volume Graphics", section 6.3.1, step 5. The input is a sweep
 * lattice with a "Silhouette" point array (vtkPVGSilhouetteCoefficient); the output is the
 * path x = f(y) maximising the sum of S with |f(y_i) - f(y_i+1)| <= Continuity (and closing
 * for a closed stroke), as a polyline of lattice points with point data "DepthIndex" and field
 * data "PathScore", "Closed", and "BlurRadius" passed on.
 */
#ifndef vtkPVGStrokeDepth_h
#define vtkPVGStrokeDepth_h

#include "PVGSegmentationModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <string>

class PVGSEGMENTATION_EXPORT vtkPVGStrokeDepth : public vtkPolyDataAlgorithm
{
public:
  static vtkPVGStrokeDepth* New();
  vtkTypeMacro(vtkPVGStrokeDepth, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The continuity c: largest change of depth index between neighbouring columns. Default 1.
  vtkSetClampMacro(Continuity, int, 0, 1000);
  vtkGetMacro(Continuity, int);
  ///@}

  const char* GetErrorMessage() { return this->ErrorMessage.c_str(); }

protected:
  vtkPVGStrokeDepth() = default;
  ~vtkPVGStrokeDepth() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Continuity = 1;
  std::string ErrorMessage;

private:
  vtkPVGStrokeDepth(const vtkPVGStrokeDepth&) = delete;
  void operator=(const vtkPVGStrokeDepth&) = delete;
};

#endif
