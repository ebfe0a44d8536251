// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPVGISISeam
 * @brief   stitches two irregularly sampled images along a minimum-cost seam
 *
 * Owada's dissertation "Practical Volume Graphics", appendix A.2.3 to A.2.6: Kwatra et al.'s
 * graph cut (SIGGRAPH 2003) over the alpha-shape graph of the denser ISI's overlap points,
 * minimised with Boykov & Kolmogorov's max-flow; points on the wrong side of the cut are
 * removed. See pvgISISeam.h.
 *
 * Inputs: port 0 the old ISI, port 1 the new one (vtkPolyData with "Colors" and "SourcePixel",
 * as vtkPVGImageToISI makes them; move the points to register them). Output: the merged ISI (the
 * old points kept, then the new ones) with its alpha shape's triangles; field data "CutCost",
 * "GraphNodes", "SeamNodes".
 */
#ifndef vtkPVGISISeam_h
#define vtkPVGISISeam_h

#include "PVGDistortedSynthesisModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <string>

class PVGDISTORTEDSYNTHESIS_EXPORT vtkPVGISISeam : public vtkPolyDataAlgorithm
{
public:
  static vtkPVGISISeam* New();
  vtkTypeMacro(vtkPVGISISeam, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The new ISI (port 1).
  void SetNewData(vtkDataObject* data) { this->SetInputData(1, data); }
  void SetNewConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

  ///@{
  /// Alpha radius (pixels) of both ISIs' shapes. Default 1.
  vtkSetClampMacro(Alpha, double, 1e-6, 1e6);
  vtkGetMacro(Alpha, double);
  ///@}

  /// The last error ("" after a successful update).
  const char* GetErrorMessage() { return this->ErrorMessage.c_str(); }

protected:
  vtkPVGISISeam();
  ~vtkPVGISISeam() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Alpha = 1.0;
  std::string ErrorMessage;

private:
  vtkPVGISISeam(const vtkPVGISISeam&) = delete;
  void operator=(const vtkPVGISISeam&) = delete;
};

#endif
