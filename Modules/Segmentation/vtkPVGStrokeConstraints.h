// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPVGStrokeConstraints
 * @brief   foreground and background constraint points on either side of a stroke's 3D path
 *
 * Dissertation "Practical Volume Graphics", section 6.3.2. The input is the 3D path of
 * vtkPVGStrokeDepth; each point is offset by +-e D/|D|, D = view vector x path tangent, with
 * e = 2R (R the blur radius in the input's field data "BlurRadius") unless Offset is set.
 * The right-hand side of the drawing direction is foreground, except for a closed stroke drawn
 * counter-clockwise, whose inside is on the left. The stroke (for its camera and orientation)
 * is required. Output: vertices with the point array "Constraint" (1 foreground, 2 background).
 */
#ifndef vtkPVGStrokeConstraints_h
#define vtkPVGStrokeConstraints_h

#include "PVGSegmentationModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <string>

class vtkPVGStroke;

class PVGSEGMENTATION_EXPORT vtkPVGStrokeConstraints : public vtkPolyDataAlgorithm
{
public:
  static vtkPVGStrokeConstraints* New();
  vtkTypeMacro(vtkPVGStrokeConstraints, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The stroke the path came from. Required.
  virtual void SetStroke(vtkPVGStroke* stroke);
  vtkGetObjectMacro(Stroke, vtkPVGStroke);
  ///@}

  ///@{
  /// Offset e in world units; 0 (default) uses twice the input's "BlurRadius".
  vtkSetClampMacro(Offset, double, 0.0, 1.0e9);
  vtkGetMacro(Offset, double);
  ///@}

  const char* GetErrorMessage() { return this->ErrorMessage.c_str(); }
  vtkMTimeType GetMTime() override;

protected:
  vtkPVGStrokeConstraints() = default;
  ~vtkPVGStrokeConstraints() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkPVGStroke* Stroke = nullptr;
  double Offset = 0.0;
  std::string ErrorMessage;

private:
  vtkPVGStrokeConstraints(const vtkPVGStrokeConstraints&) = delete;
  void operator=(const vtkPVGStrokeConstraints&) = delete;
};

#endif
