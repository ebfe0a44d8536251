// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPVGSketchPendingStrokes
 * @brief   shows the strokes drawn but not yet used by a sketch operation
 *
 * Owada's modeler takes several strokes for one operation (nested contours for create, a
 * contour then a silhouette or path in a second view for extrusion and sweep; dissertation,
 * section 3.3); while the next stroke is drawn, the ones already drawn must stay visible, also
 * after the view has turned. This class keeps those strokes and draws them as 3D polylines:
 * each point goes where the stroke was drawn, on the model's Active surface when a model is set
 * and the point's ray hits it (the place an extrusion or sweep contour will be picked), else on
 * the plane through its camera's focal point (where create inflates). The polylines follow any
 * later camera because they are geometry in world coordinates.
 *
 * Use: AddStroke() for each stroke drawn, RemoveAllStrokes() once the operation ran or was
 * cancelled; add GetActor() to the renderer (it is drawn on top of the surface, pushed forward
 * by VTK's coincident-topology offset for lines). GetOutput() gives the polylines themselves.
 *
 * @sa vtkPVGSketchNPRScene vtkPVGSketchModel vtkPVGStroke
 */
#ifndef vtkPVGSketchPendingStrokes_h
#define vtkPVGSketchPendingStrokes_h

#include "PVGSketchModule.h"
#include "vtkObject.h"

class vtkActor;
class vtkPolyData;
class vtkPVGSketchModel;
class vtkPVGStroke;

class PVGSKETCH_EXPORT vtkPVGSketchPendingStrokes : public vtkObject
{
public:
  static vtkPVGSketchPendingStrokes* New();
  vtkTypeMacro(vtkPVGSketchPendingStrokes, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The strokes waiting for their operation (none by default). A copy of the stroke is kept.
  void AddStroke(vtkPVGStroke* stroke);
  void RemoveAllStrokes();
  int GetNumberOfStrokes();
  ///@}

  ///@{
  /// The model whose Active surface the strokes are placed on (nullptr by default: every
  /// point on its camera's focal plane).
  void SetModel(vtkPVGSketchModel* model);
  vtkPVGSketchModel* GetModel();
  ///@}

  /// The strokes as polylines in world coordinates (one line cell per stroke, a closed stroke
  /// ending on its first point), recomputed when the strokes or the model changed.
  vtkPolyData* GetOutput();
  /// An actor drawing GetOutput() in Color with LineWidth, kept up to date by Update().
  vtkActor* GetActor();
  /// Recomputes the polylines now if the strokes or the model changed.
  void Update();

  ///@{
  /// Line colour (default 0.85, 0.35, 0.1: an orange that differs from the NPR lines) and
  /// width in pixels (default 2).
  vtkSetVector3Macro(Color, double);
  vtkGetVector3Macro(Color, double);
  vtkSetClampMacro(LineWidth, double, 0.5, 20.0);
  vtkGetMacro(LineWidth, double);
  ///@}

protected:
  vtkPVGSketchPendingStrokes();
  ~vtkPVGSketchPendingStrokes() override;

private:
  vtkPVGSketchPendingStrokes(const vtkPVGSketchPendingStrokes&) = delete;
  void operator=(const vtkPVGSketchPendingStrokes&) = delete;

  double Color[3] = { 0.85, 0.35, 0.1 };
  double LineWidth = 2.0;
  struct Internals;
  Internals* Impl;
};

#endif
