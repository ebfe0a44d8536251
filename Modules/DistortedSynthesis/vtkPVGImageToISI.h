// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPVGImageToISI
 * @brief   an image as an irregularly sampled image (ISI): one coloured point per pixel
 *
 * Owada's dissertation "Practical Volume Graphics", appendix A.2.1: images as sets of coloured
 * 2D points that can be distorted without being resampled. Input: a 2D vtkImageData with 8-bit
 * scalars (1 to 4 components). Output: vtkPolyData with a point at each pixel centre in ISI
 * coordinates (x right, y down from the image's top-left corner; see pvgISIVTK.h), point arrays
 * "Colors" and "SourcePixel", one vertex per point, and with Alpha > 0 the triangles of the
 * points' alpha shape (CGAL Alpha_shape_2, pvgAlphaShape.h) as polygons for rendering.
 */
#ifndef vtkPVGImageToISI_h
#define vtkPVGImageToISI_h

#include "PVGDistortedSynthesisModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <string>

class PVGDISTORTEDSYNTHESIS_EXPORT vtkPVGImageToISI : public vtkPolyDataAlgorithm
{
public:
  static vtkPVGImageToISI* New();
  vtkTypeMacro(vtkPVGImageToISI, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Alpha radius (pixels) of the triangles added; 0 adds none. Default 1 (a pixel grid's
  /// triangles have circumradius 0.71).
  vtkSetClampMacro(Alpha, double, 0.0, 1e6);
  vtkGetMacro(Alpha, double);
  ///@}

  /// The last error ("" after a successful update).
  const char* GetErrorMessage() { return this->ErrorMessage.c_str(); }

protected:
  vtkPVGImageToISI();
  ~vtkPVGImageToISI() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Alpha = 1.0;
  std::string ErrorMessage;

private:
  vtkPVGImageToISI(const vtkPVGImageToISI&) = delete;
  void operator=(const vtkPVGImageToISI&) = delete;
};

#endif
