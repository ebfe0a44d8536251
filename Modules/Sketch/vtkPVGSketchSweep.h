// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPVGSketchSweep
 * @brief   Sweep: contours on the surface swept along a path drawn in a turned view
 *
 * Owada's Sweep (dissertation, sections 3.3.4 and 3.4): closed contours drawn on the surface,
 * then an open path whose ends are not at the ends of the projected contour. The sweep of the
 * outermost contour is subtracted from the model, then the regions between the contours are
 * swept and added: two nested contours give a tube. See pvgSketchSweep.h.
 *
 * @sa vtkPVGSketchModel vtkPVGSketchExtrude
 */
#ifndef vtkPVGSketchSweep_h
#define vtkPVGSketchSweep_h

#include "PVGSketchModule.h"
#include "vtkPVGSketchOperation.h"

class vtkPVGStroke;

class PVGSKETCH_EXPORT vtkPVGSketchSweep : public vtkPVGSketchOperation
{
public:
  static vtkPVGSketchSweep* New();
  vtkTypeMacro(vtkPVGSketchSweep, vtkPVGSketchOperation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Adds a closed contour on the surface (copied). None by default.
  void AddContour(vtkPVGStroke* contour);
  void RemoveAllContours();
  /// The open sweep path of the second view (copied).
  void SetPath(vtkPVGStroke* path);

  /// Voxels the last Apply removed (outermost sweep) and added (between the contours).
  vtkGetMacro(RemovedVoxels, vtkIdType);
  vtkGetMacro(AddedVoxels, vtkIdType);

protected:
  vtkPVGSketchSweep();
  ~vtkPVGSketchSweep() override;
  vtkIdType Run(vtkPVGSketchModel* model) override;

  vtkIdType RemovedVoxels = 0;
  vtkIdType AddedVoxels = 0;

private:
  vtkPVGSketchSweep(const vtkPVGSketchSweep&) = delete;
  void operator=(const vtkPVGSketchSweep&) = delete;

  class Strokes;
  Strokes* Data;
};

#endif
