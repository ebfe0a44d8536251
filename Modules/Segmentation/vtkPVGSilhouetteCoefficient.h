// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPVGSilhouetteCoefficient
 * @brief   silhouette coefficients S = |N . G| of a volume on a stroke's sweep lattice
 *
 * Dissertation "Practical Volume Graphics", section 6.3.1, step 4. Input 0 is the lattice of
 * vtkPVGStrokeSweep; the source (input 1, SetSourceConnection) is the volume. G is the unit
 * gradient of the volume blurred by a Gaussian of radius R (world units; by default matched
 * to an error margin of 5 pixels at the volume's centre), taken of what the view shows when a
 * transfer-function preset is set, of Alpha x luminance for colour data, of the scalars
 * otherwise. The output is the lattice with a point array "Silhouette" and field data
 * "BlurRadius" (R).
 */
#ifndef vtkPVGSilhouetteCoefficient_h
#define vtkPVGSilhouetteCoefficient_h

#include "PVGSegmentationModule.h"
#include "vtkStructuredGridAlgorithm.h"

#include <string>

class vtkPVGTransferFunctionPreset;

class PVGSEGMENTATION_EXPORT vtkPVGSilhouetteCoefficient : public vtkStructuredGridAlgorithm
{
public:
  static vtkPVGSilhouetteCoefficient* New();
  vtkTypeMacro(vtkPVGSilhouetteCoefficient, vtkStructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The volume (vtkImageData) whose gradient is sampled.
  void SetSourceConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetSourceData(vtkDataObject* data) { this->SetInputData(1, data); }

  ///@{
  /// Blur radius R in world units; 0 (default) derives it from ErrorMargin.
  vtkSetClampMacro(BlurRadius, double, 0.0, 1.0e9);
  vtkGetMacro(BlurRadius, double);
  ///@}

  ///@{
  /// The stroke's error margin in pixels. Default 5.
  vtkSetClampMacro(ErrorMargin, double, 0.5, 100.0);
  vtkGetMacro(ErrorMargin, double);
  ///@}

  ///@{
  /// Gradients below this fraction of the largest on the lattice give S = 0. Default 0.05.
  vtkSetClampMacro(GradientFloor, double, 0.0, 1.0);
  vtkGetMacro(GradientFloor, double);
  ///@}

  ///@{
  /// The view's transfer function (optional).
  virtual void SetPreset(vtkPVGTransferFunctionPreset* preset);
  vtkGetObjectMacro(Preset, vtkPVGTransferFunctionPreset);
  ///@}

  const char* GetErrorMessage() { return this->ErrorMessage.c_str(); }
  vtkMTimeType GetMTime() override;

protected:
  vtkPVGSilhouetteCoefficient();
  ~vtkPVGSilhouetteCoefficient() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double BlurRadius = 0.0;
  double ErrorMargin;   // pvg::CatcherOptions::ErrorMarginPixels, in the constructor
  double GradientFloor; // pvg::SilhouetteOptions::GradientFloor
  vtkPVGTransferFunctionPreset* Preset = nullptr;
  std::string ErrorMessage;

private:
  vtkPVGSilhouetteCoefficient(const vtkPVGSilhouetteCoefficient&) = delete;
  void operator=(const vtkPVGSilhouetteCoefficient&) = delete;
};

#endif
