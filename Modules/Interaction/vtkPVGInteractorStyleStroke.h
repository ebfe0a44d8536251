// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPVGInteractorStyleStroke
 * @brief   draw freeform strokes over a rendered view; the other buttons move the camera
 *
 * The interaction of Owada's volume catcher ("Practical Volume Graphics", section 6.2): the
 * person traces the outline of a structure on the rendering with the left mouse button, and
 * the program does the 3D work. Bindings:
 *  - left drag: draws a stroke, shown live over the view (vtkPVGStrokeRepresentation: a yellow
 *    2-pixel polyline, hatched on its inside once its ends meet and at release);
 *    Shift or Ctrl held when the drag starts makes it a *subtract* stroke (drawn cyan);
 *  - right drag: rotates the camera (trackball camera behaviour);
 *  - middle drag: pans; the wheel zooms (dolly);
 *  - Escape while drawing: drops the stroke (nothing is fired).
 * Keys of vtkInteractorStyle (wireframe, quit, pick, stereo, ...) are not bound: the style
 * lives inside applications.
 *
 * InteractionEvent is fired for every point added while drawing (StartInteractionEvent at the
 * press, EndInteractionEvent at the release), so an application can draw the stroke itself.
 * At release the style fires StrokeCompletedEvent (call data: the vtkPVGStroke) with the
 * stroke in display pixels (origin bottom-left) and the camera and render-window size at the
 * time the drawing started (vtkPVGStroke::SetCamera), so the stroke replays anywhere. A stroke
 * of fewer than 2 points (a click) fires nothing and is not shown. The stroke stays shown
 * until ClearStroke(), the next stroke, or (ClearStrokeOnCameraMove, default on) the next
 * camera move, after which the 2D overlay would no longer lie over what it was drawn on.
 *
 * @sa vtkPVGStroke vtkPVGStrokeRepresentation vtkInteractorStyleTrackballCamera
 */
#ifndef vtkPVGInteractorStyleStroke_h
#define vtkPVGInteractorStyleStroke_h

#include "PVGInteractionModule.h"
#include "vtkCommand.h"
#include "vtkInteractorStyleTrackballCamera.h"
#include "vtkWeakPointer.h"

class vtkPVGStroke;
class vtkPVGStrokeRepresentation;
class vtkRenderer;

class PVGINTERACTION_EXPORT vtkPVGInteractorStyleStroke : public vtkInteractorStyleTrackballCamera
{
public:
  static vtkPVGInteractorStyleStroke* New();
  vtkTypeMacro(vtkPVGInteractorStyleStroke, vtkInteractorStyleTrackballCamera);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum EventIds
  {
    /// Fired at the release of a stroke of at least 2 points; call data: the vtkPVGStroke*.
    StrokeCompletedEvent = vtkCommand::UserEvent + 1
  };

  /// The last stroke drawn (or being drawn), with its camera and window size. Never null.
  vtkPVGStroke* GetStroke();
  /// Whether the last stroke is a subtract stroke (Shift or Ctrl held when it started).
  bool GetSubtract() { return this->Subtract; }
  /// Whether a left drag is drawing a stroke now.
  bool IsDrawing() { return this->Drawing; }

  /// The overlay that draws the stroke (never null): its colours, widths and hatching.
  vtkPVGStrokeRepresentation* GetRepresentation();

  /// Removes the overlay from the view and empties the stroke. Does not render.
  void ClearStroke();

  /**
   * Shows a stroke that was not drawn here (loaded from JSON, say) in a renderer, completed
   * (hatched) and in the subtract colour if asked, as if it had just been drawn: it is copied
   * into GetStroke(). Fires nothing and does not render.
   */
  void ShowStroke(vtkPVGStroke* stroke, vtkRenderer* renderer, bool subtract);

  ///@{
  /**
   * The renderer the stroke is shown in while and after it is drawn; nullptr (the default)
   * shows it in the renderer under the mouse, whose camera the stroke takes either way. Give
   * a renderer of a higher layer to draw the stroke above what that layer shows (the studio's
   * catcher: above the red region, issue 10).
   */
  void SetStrokeRenderer(vtkRenderer* renderer);
  vtkRenderer* GetStrokeRenderer();
  ///@}

  ///@{
  /// Clear the shown stroke when the camera starts to move. Default on.
  vtkSetMacro(ClearStrokeOnCameraMove, bool);
  vtkGetMacro(ClearStrokeOnCameraMove, bool);
  vtkBooleanMacro(ClearStrokeOnCameraMove, bool);
  ///@}

  ///@{
  /**
   * While drawing, the view is rendered again for a new point only when this many seconds (or,
   * if longer, as long as the last render took) have passed since the last render ended, so a
   * slow volume rendering does not hold the mouse events back; every point is kept all the
   * same, and the release always renders. Default 0.03. 0 renders for every point.
   */
  vtkSetClampMacro(MinimumRenderInterval, double, 0.0, 10.0);
  vtkGetMacro(MinimumRenderInterval, double);
  ///@}

  ///@{
  /**
   * Whether the view is rendered while a stroke is drawn (for new points, throttled by
   * MinimumRenderInterval, and at the release). Turn it off where the application draws the
   * stroke itself above the last rendered image (the studio's 2D overlay, issue 10): then no
   * volume is rendered between the press and the release, every mouse move only adds a point
   * and fires InteractionEvent, and the completed stroke appears with the next render the
   * application asks for (after a click, which drops the stroke, the style still renders).
   * Default on.
   */
  vtkSetMacro(RenderWhileDrawing, bool);
  vtkGetMacro(RenderWhileDrawing, bool);
  vtkBooleanMacro(RenderWhileDrawing, bool);
  ///@}

  ///@{
  /// A mouse position closer than this (pixels) to the last point is not added. Default 1.
  vtkSetClampMacro(MinimumPointDistance, double, 0.0, 100.0);
  vtkGetMacro(MinimumPointDistance, double);
  ///@}

  // Event bindings (vtkInteractorStyle).
  void OnMouseMove() override;
  void OnLeftButtonDown() override;
  void OnLeftButtonUp() override;
  void OnRightButtonDown() override;
  void OnRightButtonUp() override;
  void OnMiddleButtonDown() override;
  void OnMouseWheelForward() override;
  void OnMouseWheelBackward() override;
  void OnKeyPress() override;
  void OnChar() override;

  // Camera motions clear the stroke first (ClearStrokeOnCameraMove).
  void StartRotate() override;
  void StartPan() override;
  void StartDolly() override;
  void StartSpin() override;

protected:
  vtkPVGInteractorStyleStroke();
  ~vtkPVGInteractorStyleStroke() override;

  void AddEventPoint();
  void CameraWillMove();
  void RenderNow();

  vtkPVGStroke* Stroke;
  vtkPVGStrokeRepresentation* Representation;
  vtkWeakPointer<vtkRenderer> StrokeRenderer; // where the representation was added
  vtkWeakPointer<vtkRenderer> ShowIn;         // SetStrokeRenderer
  bool Drawing = false;
  bool Subtract = false;
  bool ClearStrokeOnCameraMove = true;
  bool RenderWhileDrawing = true;
  double MinimumPointDistance = 1.0;
  double MinimumRenderInterval = 0.03;
  double LastRenderEnd = 0.0;     // seconds, steady clock
  double LastRenderSeconds = 0.0; // how long the last render took

private:
  vtkPVGInteractorStyleStroke(const vtkPVGInteractorStyleStroke&) = delete;
  void operator=(const vtkPVGInteractorStyleStroke&) = delete;
};

#endif
