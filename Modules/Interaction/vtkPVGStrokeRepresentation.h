// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPVGStrokeRepresentation
 * @brief   draws a freeform stroke over a view, hatched on its inside
 *
 * vtkPVGStrokeRepresentation is a 2D prop: add it to a renderer and it draws a vtkPVGStroke
 * as a polyline over the rendered image (in display pixels, on top of everything), and, once
 * the stroke is complete or its ends meet, short ticks on the stroke's inside: the hatching of
 * Owada's volume catcher ("Practical Volume Graphics", section 6.2), which tells the person
 * which side the catcher takes as the region. The inside of an open stroke is the right-hand
 * side of its drawing direction; the inside of a closed stroke is the inside of its loop,
 * whichever way it was drawn (pvg::IsClockwise).
 *
 * The stroke is drawn for the window it was drawn in (vtkPVGStroke::GetWindowSize). When the
 * window has another size now, the points are scaled about the window's centre by the ratio
 * of the heights, which is where the stroke's camera (vertical view angle or parallel scale)
 * puts them in the new window; so a stroke loaded from JSON and shown with its own camera
 * lines up with the data. Ticks keep their length in pixels. The renderer is assumed to cover
 * its whole window (the studio's and the tests' layout).
 *
 * Colours: yellow for a plain (add/replace) stroke, cyan for a subtract stroke.
 *
 * @sa vtkPVGInteractorStyleStroke vtkPVGStroke
 */
#ifndef vtkPVGStrokeRepresentation_h
#define vtkPVGStrokeRepresentation_h

#include "PVGInteractionModule.h"
#include "vtkNew.h"
#include "vtkProp.h"

class vtkActor2D;
class vtkPVGStroke;
class vtkPolyData;
class vtkPolyDataMapper2D;
class vtkPropCollection;
class vtkViewport;
class vtkWindow;

class PVGINTERACTION_EXPORT vtkPVGStrokeRepresentation : public vtkProp
{
public:
  static vtkPVGStrokeRepresentation* New();
  vtkTypeMacro(vtkPVGStrokeRepresentation, vtkProp);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Copies the points, window size and closed mode of a stroke (nullptr clears). Call again
  /// after the stroke changed (the style does this for every point it adds).
  void SetStroke(vtkPVGStroke* stroke);
  /// Removes the points: nothing is drawn.
  void ClearStroke();
  /// The number of points shown.
  int GetNumberOfPoints();

  ///@{
  /// A complete stroke (released) is hatched even when open; an incomplete one (being drawn)
  /// only once its ends meet. Default off.
  vtkSetMacro(Completed, bool);
  vtkGetMacro(Completed, bool);
  vtkBooleanMacro(Completed, bool);
  ///@}

  ///@{
  /// Draws the stroke in SubtractColor instead of AddColor. Default off.
  vtkSetMacro(Subtract, bool);
  vtkGetMacro(Subtract, bool);
  vtkBooleanMacro(Subtract, bool);
  ///@}

  ///@{
  /// Colour of a plain stroke. Default yellow (1, 0.86, 0.1).
  vtkSetVector3Macro(AddColor, double);
  vtkGetVector3Macro(AddColor, double);
  ///@}

  ///@{
  /// Colour of a subtract stroke. Default cyan (0.1, 0.85, 1).
  vtkSetVector3Macro(SubtractColor, double);
  vtkGetVector3Macro(SubtractColor, double);
  ///@}

  ///@{
  /// Width of the stroke's line in pixels. Default 2.
  vtkSetClampMacro(LineWidth, double, 0.5, 20.0);
  vtkGetMacro(LineWidth, double);
  ///@}

  ///@{
  /// Length of a hatch tick in pixels. Default 7.
  vtkSetClampMacro(HatchLength, double, 1.0, 100.0);
  vtkGetMacro(HatchLength, double);
  ///@}

  ///@{
  /// Distance between hatch ticks along the stroke in pixels. Default 9.
  vtkSetClampMacro(HatchSpacing, double, 2.0, 200.0);
  vtkGetMacro(HatchSpacing, double);
  ///@}

  /// Whether the hatching is drawn now (completed, or the ends meet, and at least 2 points).
  bool IsHatched();

  /**
   * Computes the line and the ticks for a window of this size (display pixels) into `line` and
   * `hatch` (polylines and two-point lines). Used by rendering; public so tests can check the
   * geometry without rendering.
   */
  void BuildGeometry(int windowWidth, int windowHeight, vtkPolyData* line, vtkPolyData* hatch);

  // vtkProp
  int RenderOverlay(vtkViewport* viewport) override;
  int RenderOpaqueGeometry(vtkViewport* viewport) override;
  vtkTypeBool HasTranslucentPolygonalGeometry() override { return 0; }
  void ReleaseGraphicsResources(vtkWindow* window) override;
  void GetActors2D(vtkPropCollection* collection) override;

protected:
  vtkPVGStrokeRepresentation();
  ~vtkPVGStrokeRepresentation() override;

  void UpdateActors(vtkViewport* viewport);

  vtkNew<vtkPVGStroke> Stroke;
  vtkNew<vtkPolyData> LineData;
  vtkNew<vtkPolyData> HatchData;
  vtkNew<vtkPolyDataMapper2D> LineMapper;
  vtkNew<vtkPolyDataMapper2D> HatchMapper;
  vtkNew<vtkActor2D> LineActor;
  vtkNew<vtkActor2D> HatchActor;

  bool Completed = false;
  bool Subtract = false;
  double AddColor[3] = { 1.0, 0.86, 0.1 };
  double SubtractColor[3] = { 0.1, 0.85, 1.0 };
  double LineWidth = 2.0;
  double HatchLength = 7.0;
  double HatchSpacing = 9.0;

  vtkMTimeType BuiltTime = 0;
  int BuiltSize[2] = { 0, 0 };

private:
  vtkPVGStrokeRepresentation(const vtkPVGStrokeRepresentation&) = delete;
  void operator=(const vtkPVGStrokeRepresentation&) = delete;
};

#endif
