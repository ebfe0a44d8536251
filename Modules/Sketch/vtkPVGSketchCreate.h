// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPVGSketchCreate
 * @brief   Create: inflate the region between one or more closed contours
 *
 * Owada's Create (dissertation, sections 3.3.1 and 3.4): the region between nested contours is
 * inflated, leaving holes (two nested circles give a torus). Balls on the medial axis of the
 * drawn region (ridges of its distance field) with the distances as radii are filled by a
 * distance transform seeded at their centres with the radii as offsets; the shape is centred
 * on the plane through the camera's focal point. See pvgSketchCreate.h.
 *
 * @sa vtkPVGSketchModel
 */
#ifndef vtkPVGSketchCreate_h
#define vtkPVGSketchCreate_h

#include "PVGSketchModule.h"
#include "vtkPVGSketchOperation.h"

#include <vector>

class vtkPVGStroke;

class PVGSKETCH_EXPORT vtkPVGSketchCreate : public vtkPVGSketchOperation
{
public:
  static vtkPVGSketchCreate* New();
  vtkTypeMacro(vtkPVGSketchCreate, vtkPVGSketchOperation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Adds a closed contour (copied). Contours use the first one's camera. None by default.
  void AddContour(vtkPVGStroke* contour);
  void RemoveAllContours();
  int GetNumberOfContours();

protected:
  vtkPVGSketchCreate();
  ~vtkPVGSketchCreate() override;
  vtkIdType Run(vtkPVGSketchModel* model) override;

private:
  vtkPVGSketchCreate(const vtkPVGSketchCreate&) = delete;
  void operator=(const vtkPVGSketchCreate&) = delete;

  class Strokes;
  Strokes* Contours;
};

#endif
