// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPVGSketchCut
 * @brief   Cut or deactivate the part of the model left of a stroke
 *
 * Owada's Cut and temporary cut (dissertation, sections 3.3.3 and 3.4): the stroke's ends are
 * extended until they meet or leave the screen, and the voxels projecting to the left of it
 * are removed. A stroke ending in a sharp corner deactivates instead, on the side the short
 * last segment points to. Mode: AUTO (default) tells the two apart by the corner, CUT and
 * DEACTIVATE force one. After Apply, GetFacingCamera gives the view that shows the cut face
 * head-on (section 3.3.5's animation assistance ends there).
 *
 * @sa vtkPVGSketchModel
 */
#ifndef vtkPVGSketchCut_h
#define vtkPVGSketchCut_h

#include "PVGSketchModule.h"
#include "vtkPVGSketchOperation.h"

class vtkCamera;
class vtkPVGStroke;

class PVGSKETCH_EXPORT vtkPVGSketchCut : public vtkPVGSketchOperation
{
public:
  static vtkPVGSketchCut* New();
  vtkTypeMacro(vtkPVGSketchCut, vtkPVGSketchOperation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Modes
  {
    AUTO = 0,
    CUT = 1,
    DEACTIVATE = 2
  };

  /// The cutting stroke (copied).
  void SetStroke(vtkPVGStroke* stroke);
  ///@{
  /// AUTO (default), CUT or DEACTIVATE.
  vtkSetClampMacro(Mode, int, AUTO, DEACTIVATE);
  vtkGetMacro(Mode, int);
  ///@}
  /// Whether the last Apply deactivated (true) or cut (false).
  vtkGetMacro(Deactivated, bool);
  /// Sets `camera` to the stroke's camera turned to face the cut face.
  void GetFacingCamera(vtkCamera* camera);

protected:
  vtkPVGSketchCut();
  ~vtkPVGSketchCut() override;
  vtkIdType Run(vtkPVGSketchModel* model) override;

  int Mode = AUTO;
  bool Deactivated = false;

private:
  vtkPVGSketchCut(const vtkPVGSketchCut&) = delete;
  void operator=(const vtkPVGSketchCut&) = delete;

  class Strokes;
  Strokes* Data;
};

#endif
