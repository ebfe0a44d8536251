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
 * not recorded. Active voxels are shown opaque, deactivated ones translucent.
 */
#ifndef pvgSketchWorkflow_h
#define pvgSketchWorkflow_h

#include "pvgStudioWorkflow.h"

#include <QString>

#include <memory>
#include <string>

namespace pvg
{
struct Stroke;

class SketchWorkflow : public StudioWorkflow
{
public:
  SketchWorkflow();
  ~SketchWorkflow() override;
  SketchWorkflow(const SketchWorkflow&) = delete;
  SketchWorkflow& operator=(const SketchWorkflow&) = delete;

  /// "Sketch".
  static QString workflowName();

  QString name() const override { return workflowName(); }
  QWidget* createPanel(QWidget* parent) override;
  vtkInteractorObserver* interactorStyle() override;
  void activate(StudioHost& host) override;
  void deactivate(StudioHost& host) override;

  /**
   * Replays a sketch script through the code paths of the buttons and of drawn strokes (the
   * view takes each stroke's camera; turns are not animated). Each operation is recorded
   * again as the person's would be. Stops at the first failure: false and `error` (one line
   * naming the file and the operation), the model keeping what ran before. Needs the
   * workflow to be active.
   */
  bool replayScript(const QString& path, QString* error = nullptr);

  /// The script recorded so far, as JSON text.
  std::string recordedScript() const;
  /// Writes the recorded script (through a temporary file). False and `error` on failure.
  bool saveScript(const QString& path, QString* error = nullptr);
  /// Writes the Active surface (.vtp, .stl, .obj, ...). False and `error` on failure.
  bool exportSurface(const QString& path, QString* error = nullptr);

  /// Voxel counts of the model, for tests and the panel.
  long long activeVoxels() const;
  long long deactivatedVoxels() const;

private:
  struct Private;
  std::unique_ptr<Private> d;
};
}

#endif
