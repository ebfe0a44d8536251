// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPVGSketchExtrude
 * @brief   Extrusion and loop extrusion: a contour on the surface, a silhouette seen edge-on
 *
 * Owada's Extrusion (dissertation, sections 3.3.2, 3.3.3 and 3.4): a closed Contour drawn on
 * the visible surface, then, in a view turned about 90 degrees, a Silhouette from one end of
 * the projected contour to the other. Drawn outside the model it adds a protrusion; drawn into
 * it, it digs. A closed silhouette around the projected contour is a loop extrusion, dug in
 * both directions and through Deactivated voxels too (a hollow, once they are reactivated).
 *
 * Depth control (beyond the paper, section 3.6): a dig stops WallVoxels (default 4) short of
 * the far surface unless Pierce is on (default off). See pvgSketchExtrude.h.
 *
 * @sa vtkPVGSketchModel vtkPVGSketchSweep
 */
#ifndef vtkPVGSketchExtrude_h
#define vtkPVGSketchExtrude_h

#include "PVGSketchModule.h"
#include "vtkPVGSketchOperation.h"

class vtkPVGStroke;

class PVGSKETCH_EXPORT vtkPVGSketchExtrude : public vtkPVGSketchOperation
{
public:
  static vtkPVGSketchExtrude* New();
  vtkTypeMacro(vtkPVGSketchExtrude, vtkPVGSketchOperation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The closed contour on the surface, and the silhouette of the second view (copied).
  void SetContour(vtkPVGStroke* contour);
  void SetSilhouette(vtkPVGStroke* silhouette);

  ///@{
  /// Let a dig pierce the far wall (Owada's behaviour). Default off.
  vtkSetMacro(Pierce, bool);
  vtkGetMacro(Pierce, bool);
  vtkBooleanMacro(Pierce, bool);
  ///@}
  ///@{
  /// Wall thickness in voxels a dig leaves when it may not pierce. Default 4.
  vtkSetClampMacro(WallVoxels, double, 0.0, 64.0);
  vtkGetMacro(WallVoxels, double);
  ///@}

  /// What the last Apply did: 0 added, 1 dug, 2 loop-dug (-1 before).
  vtkGetMacro(Kind, int);
  /// < 1 when depth control shortened the last dig.
  vtkGetMacro(DepthScale, double);

protected:
  vtkPVGSketchExtrude();
  ~vtkPVGSketchExtrude() override;
  vtkIdType Run(vtkPVGSketchModel* model) override;

  bool Pierce = false;
  double WallVoxels = 4.0;
  int Kind = -1;
  double DepthScale = 1.0;

private:
  vtkPVGSketchExtrude(const vtkPVGSketchExtrude&) = delete;
  void operator=(const vtkPVGSketchExtrude&) = delete;

  class Strokes;
  Strokes* Data;
};

#endif
