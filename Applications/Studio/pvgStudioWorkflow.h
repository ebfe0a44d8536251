// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgStudioWorkflow.h
 * @brief What a studio workflow (catcher, topology, sketch, ...) plugs into the main window.
 *
 * The studio shows one scene (pvg::StudioScene) of one document (pvg::StudioDocument, the
 * opened volume or mesh) in one VTK view. A workflow is a mode of that window: while it is
 * active, its interactor style receives the view's mouse and keys, and its panel (if any) is
 * shown in a dock beside the view. Workflows register themselves (pvgStudioRegistry.h); the
 * window makes one of each and needs no change when one is added.
 */
#ifndef pvgStudioWorkflow_h
#define pvgStudioWorkflow_h

#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <map>

class QWidget;
class vtkInteractorObserver;

namespace pvg
{
class QVTKOpenGLWidget;
class StudioDocument;
class StudioScene;

/// A workflow's command-line options as given: option name ("--stroke") -> values in order.
using WorkflowArguments = std::map<QString, QStringList>;

/// The services of the main window that a workflow may use.
class StudioHost
{
public:
  virtual ~StudioHost() = default;
  /// The opened data and its change notification.
  virtual StudioDocument& document() = 0;
  /// The scene shown: the opened volume or mesh, its renderer and camera.
  virtual StudioScene& scene() = 0;
  /// The VTK view (its render window, interactor and size).
  virtual QVTKOpenGLWidget* view() = 0;
  /// The window, as the parent of dialogs.
  virtual QWidget* dialogParent() = 0;
  /// Schedules a new frame of the view.
  virtual void requestRender() = 0;
  /// Shows a one-line message in the status bar.
  virtual void showStatus(const QString& message) = 0;
  /// Shows the stage and progress (0..1) of a running operation; a negative fraction hides it.
  virtual void showProgress(const QString& stage, double fraction) = 0;
  /// True in --screenshot mode: no dialogs, errors go to the caller.
  virtual bool batchMode() const = 0;
  /// The folder file dialogs start in (the last one used for opening or saving).
  virtual QString lastDirectory() const = 0;
  virtual void setLastDirectory(const QString& folder) = 0;
};

class StudioWorkflow
{
public:
  virtual ~StudioWorkflow() = default;

  /// The dock panel's contents, created once on first activation; the window takes ownership.
  /// nullptr (the default) means the workflow has no panel.
  virtual QWidget* createPanel(QWidget* parent)
  {
    (void)parent;
    return nullptr;
  }

  /// The interactor style to use while active; owned by the workflow. nullptr keeps the
  /// studio's camera style (trackball).
  virtual vtkInteractorObserver* interactorStyle() { return nullptr; }

  /// Called when the workflow becomes the active mode, after its style was installed.
  virtual void activate(StudioHost& host) { (void)host; }
  /// Called before another workflow becomes active; remove any props added to the scene.
  virtual void deactivate(StudioHost& host) { (void)host; }

  /**
   * Called on every workflow, active or not, after the document changed (a new volume or mesh,
   * whichever workflow opened it). Results made on the old data must be dropped or rebuilt:
   * what a workflow shows and saves always belongs to the data shown. `host` is for reading the
   * new data; an inactive workflow must not render.
   */
  virtual void documentChanged(StudioHost& host) { (void)host; }

  /// Whether the workflow holds results that were changed since they were last saved.
  virtual bool hasUnsavedResults() const { return false; }

  /**
   * The workflow's part of the autosaved session (pvgStudioSession.h): what it needs to rebuild
   * its results on the same data (strokes with their cameras, a script, contours), as JSON.
   * Empty (the default) when there is nothing to keep. Called every few seconds: keep it cheap.
   */
  virtual QJsonObject sessionState() const { return {}; }

  /**
   * Rebuilds the results from what sessionState() returned in an earlier process, once the
   * session's data is open and this workflow is active. Restored results count as unsaved.
   * False and `error` (one line) when they cannot be rebuilt.
   */
  virtual bool restoreSession(StudioHost& host, const QJsonObject& state, QString* error)
  {
    (void)host;
    (void)state;
    (void)error;
    return true;
  }

  /**
   * Runs the workflow's own command-line options (those of its registration) once the studio
   * has opened its file and made the workflow active. False and `error` (one line) on failure.
   */
  virtual bool runArguments(StudioHost& host, const WorkflowArguments& arguments, QString* error)
  {
    (void)host;
    (void)arguments;
    (void)error;
    return true;
  }
};
}

#endif
