// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPVGSketchNPRScene
 * @brief   non-photorealistic display of the sketch model: silhouettes, creases, dashed hidden
 * lines
 *
 * Draws a surface the way Owada's sketch modeler shows it (dissertation, section 3.4, after
 * the hand-drawn look of Teddy): the Active surface flat-lit in a light tone, its
 * view-dependent silhouette, boundary and crease lines (dihedral angle above FeatureAngle)
 * solid and dark, the hidden parts of those lines (behind the surface) dashed, and the
 * Deactivated surface only as dashed lines in a lighter colour.
 *
 * Design, chosen to be exact and simple under Mesa llvmpipe (no GPU-specific extensions):
 * - Lines are computed on the CPU (pvgFeatureLines.h) at each render in which the camera, the
 *   window size or the surfaces changed (an observer on the renderer's StartEvent). A mesh
 *   edge is a silhouette when the third points of its two triangles lie on the same side of
 *   the plane through the eye and the edge, which does not depend on the triangles' winding.
 *   Edges are chained into polylines so that dashes run on across edges.
 * - Visibility comes from the depth buffer, not from ray casting. The surface and the solid
 *   lines are drawn in the given renderer (layer 0); the surface's fragment depth is pushed
 *   back by its own depth slope (a shader replacement equivalent to polygon offset, local to
 *   this actor, so the global vtkMapper coincident-topology setting is left alone), so the
 *   lines on its silhouette win the depth test. All lines are then drawn again, dashed and
 *   thinner, in an overlay renderer (layer 1, a copy of the camera) whose depth buffer is cleared:
 *   the dashes show everywhere, and where a line is visible they fall on its solid, wider
 *   stroke of the same colour and vanish, so only the hidden parts read as dashed. This needs
 *   no second depth test and no read-back.
 * - Dashes are real geometry: every polyline is split each time the view changes into pieces
 *   DashLength pixels long with GapLength pixel gaps along its arc length in display space,
 *   so dashes keep their length on screen whatever the zoom (no texture, no sampling).
 * - The surfaces are smoothed before drawing by vtkWindowedSincPolyDataFilter
 *   (SmoothingIterations, PassBand), which does not shrink them; the model's brick-wise
 *   [1 2 1] kernel leaves faint terraces whose facing flips would make spurious silhouettes.
 *   A model's surface is shaded with the model's own normals (the gradient of its smoothed
 *   field, passed through the smoothing); other surfaces get normals from their triangles.
 *
 * Works on any vtkPolyData (polygons are triangulated) or on a vtkPVGSketchModel, whose
 * surfaces are fetched at each render. The shared camera's clipping range is widened at each
 * render to include the deactivated surface, which the renderer itself does not hold.
 *
 * @sa vtkPVGSketchModel
 */
#ifndef vtkPVGSketchNPRScene_h
#define vtkPVGSketchNPRScene_h

#include "PVGSketchModule.h"
#include "vtkObject.h"

class vtkActor;
class vtkPolyData;
class vtkPVGSketchModel;
class vtkRenderer;

class PVGSKETCH_EXPORT vtkPVGSketchNPRScene : public vtkObject
{
public:
  static vtkPVGSketchNPRScene* New();
  vtkTypeMacro(vtkPVGSketchNPRScene, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The model whose GetSurface() and GetDeactivatedSurface() are drawn (nullptr by default).
  /// When set, it takes precedence over the surfaces given directly.
  void SetModel(vtkPVGSketchModel* model);
  vtkPVGSketchModel* GetModel();
  ///@}

  ///@{
  /// The surface drawn shaded with solid and dashed hidden lines (nullptr by default).
  void SetActiveSurface(vtkPolyData* surface);
  vtkPolyData* GetActiveSurface();
  ///@}

  ///@{
  /// The surface drawn only as dashed lines in DeactivatedColor (nullptr by default).
  void SetDeactivatedSurface(vtkPolyData* surface);
  vtkPolyData* GetDeactivatedSurface();
  ///@}

  /// Shows the scene in `renderer` (nullptr removes it). Call it once the renderer is in its
  /// render window: the surface and solid-line actors are added to the renderer, an overlay
  /// renderer (layer 1, not interactive) with the dashed lines to its window, whose number of
  /// layers is raised to 2 if needed. Lines then follow the camera by themselves.
  void SetRenderer(vtkRenderer* renderer);
  vtkRenderer* GetRenderer();

  /// The overlay renderer of the dashed lines (layer 1; its camera is a copy of the
  /// renderer's, made before every render).
  vtkRenderer* GetOverlayRenderer();

  /// Recomputes what changed now (surfaces, lines, dashes) for the renderer's camera; done
  /// by itself before every render of the renderer.
  void Update();

  ///@{
  /// The props: the shaded surface and solid lines (in the renderer), the dashed active lines
  /// and dashed deactivated lines (in the overlay renderer).
  vtkActor* GetSurfaceActor();
  vtkActor* GetVisibleLinesActor();
  vtkActor* GetHiddenLinesActor();
  vtkActor* GetDeactivatedLinesActor();
  ///@}

  ///@{
  /// The line geometry of the last update: solid lines (polylines), dashes of the active
  /// lines and of the deactivated lines (one line cell per dash).
  vtkPolyData* GetVisibleLines();
  vtkPolyData* GetHiddenLines();
  vtkPolyData* GetDeactivatedLines();
  ///@}

  ///@{
  /// Windowed-sinc smoothing before drawing: iterations (default 10, 0 for none) and pass
  /// band (default 0.1).
  vtkSetClampMacro(SmoothingIterations, int, 0, 200);
  vtkGetMacro(SmoothingIterations, int);
  vtkSetClampMacro(PassBand, double, 0.001, 2.0);
  vtkGetMacro(PassBand, double);
  ///@}

  ///@{
  /// Dihedral angle in degrees above which an edge is a crease (default 60).
  vtkSetClampMacro(FeatureAngle, double, 0.0, 180.0);
  vtkGetMacro(FeatureAngle, double);
  ///@}

  ///@{
  /// Whether crease lines are drawn (default on) and whether hidden lines are (default on).
  vtkSetMacro(ShowCreases, bool);
  vtkGetMacro(ShowCreases, bool);
  vtkBooleanMacro(ShowCreases, bool);
  vtkSetMacro(ShowHiddenLines, bool);
  vtkGetMacro(ShowHiddenLines, bool);
  vtkBooleanMacro(ShowHiddenLines, bool);
  ///@}

  ///@{
  /// Dash and gap lengths in display pixels (defaults 8 and 5).
  vtkSetClampMacro(DashLength, double, 1.0, 1000.0);
  vtkGetMacro(DashLength, double);
  vtkSetClampMacro(GapLength, double, 0.0, 1000.0);
  vtkGetMacro(GapLength, double);
  ///@}

  ///@{
  /// Line widths in pixels: solid lines (default 2.5), dashes (default 1.5; keep it below the
  /// solid width so that dashes over visible lines do not show).
  vtkSetClampMacro(LineWidth, double, 0.5, 20.0);
  vtkGetMacro(LineWidth, double);
  vtkSetClampMacro(HiddenLineWidth, double, 0.5, 20.0);
  vtkGetMacro(HiddenLineWidth, double);
  ///@}

  ///@{
  /// Colours: surface (default 0.97, 0.96, 0.92), lines solid and hidden (default 0.12, 0.12,
  /// 0.14), deactivated dashes (default 0.45, 0.55, 0.75).
  vtkSetVector3Macro(SurfaceColor, double);
  vtkGetVector3Macro(SurfaceColor, double);
  vtkSetVector3Macro(LineColor, double);
  vtkGetVector3Macro(LineColor, double);
  vtkSetVector3Macro(DeactivatedColor, double);
  vtkGetVector3Macro(DeactivatedColor, double);
  ///@}

protected:
  vtkPVGSketchNPRScene();
  ~vtkPVGSketchNPRScene() override;

private:
  vtkPVGSketchNPRScene(const vtkPVGSketchNPRScene&) = delete;
  void operator=(const vtkPVGSketchNPRScene&) = delete;

  void Attach();
  void Detach();
  static void OnStart(vtkObject* caller, unsigned long event, void* self, void* data);

  int SmoothingIterations = 10;
  double PassBand = 0.1;
  double FeatureAngle = 60.0;
  bool ShowCreases = true;
  bool ShowHiddenLines = true;
  double DashLength = 8.0;
  double GapLength = 5.0;
  double LineWidth = 2.5;
  double HiddenLineWidth = 1.5;
  double SurfaceColor[3] = { 0.97, 0.96, 0.92 };
  double LineColor[3] = { 0.12, 0.12, 0.14 };
  double DeactivatedColor[3] = { 0.45, 0.55, 0.75 };

  struct Internals;
  Internals* Impl;
};

#endif
