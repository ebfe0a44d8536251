// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgSketchWorkflow.h
 * @brief The studio's sketch-modeling mode: buttons, gestures, animated turns, recording.
 *
 * Owada's volumetric sketch modeler (dissertation, chapter 3; Documentation/sketch-modeling.md)
 * as a studio workflow. It needs no opened volume: the canvas is the model's own view of the
 * cube [-1, 1]^3, in a renderer of its own that replaces the scene's while the mode is active.
 * The view takes vtkPVGInteractorStyleStroke: a left drag draws a stroke, a right drag rotates.
 *
 *  - A closed stroke is a contour; Create inflates the contours drawn since the last operation.
 *  - Extrude/Sweep takes those contours (the last one for an extrusion), turns the view about
 *    90 degrees so that they are seen edge-on (animated, section 3.3.5), and the next stroke is
 *    the second one: ends near the contour's projected ends -> extrusion; closed around it ->
 *    loop extrusion; otherwise -> sweep along it.
 *  - An open stroke with no button pending cuts the model; one ending in a sharp corner
 *    deactivates the side its tail points to. The view then turns to face the cut face.
 *  - A click on empty space (or Reactivate) brings the deactivated voxels back.
 *
 * Every operation that changed the model is appended to an in-memory sketch script
 * (pvgSketchScript.h, what `pvg sketch` replays), each stroke with its camera; Save script
 * writes it. A failed operation reports in the status bar, leaves the model as it was and is
 * not recorded. The panel is pvgSketchPanel.h; the strokes and gestures are in
 * pvgSketchWorkflowStrokes.cxx. Command line: --script FILE replays a script, --save-script
 * OUT writes the recording when the studio quits. The autosaved session holds the recording;
 * restoring replays it (and what was not saved stays unsaved).
 *
 * This header is private to the workflow's own .cxx files. The sketch core reaches vtkSMPTools
 * and TBB, whose headers use the name `emit`: include this header before any Qt header.
 */
#ifndef pvgSketchWorkflow_h
#define pvgSketchWorkflow_h

#include "pvgSketchScript.h"
#include "vtkPVGSketchModel.h"
#include "vtkPVGSketchNPRScene.h"
#include "vtkPVGSketchPendingStrokes.h"

#include "pvgCameraTurn.h"
#include "pvgStrokeInput.h"
#include "pvgStudioWorkflow.h"
#include "vtkPVGInteractorStyleStroke.h"

#include <QPointer>
#include <QString>

#include <vtkActor.h>
#include <vtkNew.h>
#include <vtkPropPicker.h>
#include <vtkRenderer.h>

#include <memory>
#include <string>
#include <vector>

class vtkCamera;

namespace pvg
{
class SketchPanel;

class SketchWorkflow : public StudioWorkflow
{
public:
  SketchWorkflow();
  ~SketchWorkflow() override;

  QWidget* createPanel(QWidget* parent) override;
  vtkInteractorObserver* interactorStyle() override { return this->Style; }
  void activate(StudioHost& host) override;
  void deactivate(StudioHost& host) override;
  bool hasUnsavedResults() const override;
  bool runArguments(StudioHost& host, const WorkflowArguments& arguments, QString* error) override;
  /// The session: the recorded script (with its strokes' cameras) and how much of it was saved.
  QJsonObject sessionState() const override;
  bool restoreSession(StudioHost& host, const QJsonObject& state, QString* error) override;

private:
  // pvgSketchWorkflow.cxx: running, showing, scripts.
  bool run(const SketchOperation& operation, QString* error);
  void show();
  void updatePanel();
  void render();
  void status(const QString& message);
  bool fail(const QString& message, QString* error);
  void turnTo(vtkCamera* target);
  bool replayScript(const QString& path, QString* error);
  /// Replays a parsed script (`source` names it in messages); the model starts anew.
  bool replayScript(const SketchScript& script, const QString& source, QString* error);
  bool saveScript(const QString& path, QString* error);
  bool exportSurface(const QString& path, QString* error);
  void connectPanel(SketchPanel* panel);

  // pvgSketchWorkflowStrokes.cxx: the buttons, the strokes and the gestures.
  void newModel(int size);
  bool create(QString* error);
  bool extrudeSweep(QString* error);
  bool history(const std::string& op, QString* error);
  bool stroke(const Stroke& stroke, const std::string& forced, QString* error);
  bool second(const Stroke& stroke, const std::string& forced, QString* error);
  void click(int x, int y);
  void takeCamera(const Stroke& stroke);
  bool replay(const SketchOperation& operation, QString* error);
  vtkActor* surfaceActor();
  void updatePending();
  static void OnStroke(vtkObject*, unsigned long, void* clientData, void*);
  static void OnInteraction(vtkObject*, unsigned long event, void* clientData, void*);

  StudioHost* Host = nullptr; // while active
  vtkNew<vtkPVGInteractorStyleStroke> Style;
  StrokeCompression Compression{ this->Style };
  vtkNew<vtkPVGSketchModel> Model;
  vtkNew<vtkRenderer> Main; // replaces the scene's renderer while the mode is active
  // The display: NPR lines (Owada's look) unless PVG_STUDIO_SKETCH_PLAIN is set, when plain
  // surfaces are drawn (active opaque, deactivated translucent).
  const bool UseNPR;
  vtkNew<vtkPVGSketchNPRScene> NPR;
  vtkNew<vtkActor> ActiveActor;
  vtkNew<vtkActor> HiddenActor;
  vtkNew<vtkActor> Outline;
  // The strokes drawn but not yet used (Contours and Taken), drawn on the model or the focal
  // plane so that they stay in place when the view turns.
  vtkNew<vtkPVGSketchPendingStrokes> Pending;
  vtkNew<vtkPropPicker> Picker;
  std::unique_ptr<CameraTurn> Turn;
  QPointer<SketchPanel> Panel; // the dock owns it

  SketchScript Record;             // what the person did, replayable by `pvg sketch`
  QString LastOperation;           // what the last operation did, for the panel
  std::size_t SavedOperations = 0; // Record.Operations.size() when the script was last saved
  std::vector<Stroke> Contours;    // closed strokes drawn since the last operation
  std::vector<Stroke> Taken; // the contours taken by Extrude/Sweep, waiting for the 2nd stroke
  bool WaitingSecond = false;
  bool Animate = true;         // off while a script replays
  bool DrawingStarted = false; // the interaction that ends was a left-button drawing
  bool Pierce = false;         // the panel's "Dig through", or the replayed operation's
  double WallVoxels = 4.0;
};
}

#endif
