// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPVGStrokeSweep
 * @brief   sweep surface of a stroke through a volume's bounds, as a lattice
 *
 * Pushes a stroke (vtkPVGStroke, drawn over a view) along the view direction through the
 * bounds of the input volume (vtkImageData) and samples the resulting curved surface on a lattice
 * (Owada, "Practical Volume Graphics", section 6.3.1, steps 1-3). The output is a
 * vtkStructuredGrid of dimensions (X_max, Y_max, 1): x (the fastest index) runs along depth
 * from the camera, y along the stroke from its first point. The lattice interval is
 * StepFraction times the diameter of the input's bounding sphere (default 0.3 %).
 *
 * Point data: "Normals" (unit normals of the sweep surface, pointing to the right-hand side of
 * the drawing direction on screen: the inside of a clockwise stroke) and "Depth" (distance
 * from the camera along the view direction). Field data: "LatticeStep" (world units),
 * "PixelsPerStep", "Closed" (1 for a closed stroke) and "StrokeDisplayPoints" (the resampled
 * stroke, one display point per lattice column).
 *
 * Perspective and parallel cameras are both handled. Bad input (no stroke, fewer than 2
 * points, camera inside the volume, stroke missing the volume) is reported with
 * vtkErrorMacro, an empty output, and GetErrorMessage().
 *
 * @sa vtkPVGStroke
 */
#ifndef vtkPVGStrokeSweep_h
#define vtkPVGStrokeSweep_h

#include "PVGCoreModule.h"
#include "vtkStructuredGridAlgorithm.h"

#include <memory>
#include <string>

#ifndef __VTK_WRAP__
#include "pvgSweepLattice.h"
#endif

class vtkPVGStroke;

class PVGCORE_EXPORT vtkPVGStrokeSweep : public vtkStructuredGridAlgorithm
{
public:
  static vtkPVGStrokeSweep* New();
  vtkTypeMacro(vtkPVGStrokeSweep, vtkStructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The stroke to sweep, with its camera. Required.
  virtual void SetStroke(vtkPVGStroke* stroke);
  vtkGetObjectMacro(Stroke, vtkPVGStroke);
  ///@}

  ///@{
  /// Lattice interval as a fraction of the bounding-sphere diameter of the input. Default 0.003.
  vtkSetClampMacro(StepFraction, double, 1e-5, 0.5);
  vtkGetMacro(StepFraction, double);
  ///@}

  /// The last error, one line ("" after a successful update).
  const char* GetErrorMessage() { return this->ErrorMessage.c_str(); }

  /// Includes the stroke's modification time.
  vtkMTimeType GetMTime() override;

protected:
  vtkPVGStrokeSweep();
  ~vtkPVGStrokeSweep() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkPVGStroke* Stroke = nullptr;
  double StepFraction = 0.003;
  std::string ErrorMessage;

private:
  static bool BoundsFromInformation(vtkInformation* inInfo, double bounds[6]);
#ifndef __VTK_WRAP__
  std::unique_ptr<pvg::SweepLattice> Lattice; ///< built in RequestInformation, used once
#endif
  vtkPVGStrokeSweep(const vtkPVGStrokeSweep&) = delete;
  void operator=(const vtkPVGStrokeSweep&) = delete;
};

#endif
