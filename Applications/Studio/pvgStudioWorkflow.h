/**
 * @file pvgStudioWorkflow.h
 * @brief What a studio workflow (catcher, topology, sketch, ...) plugs into the main window.
 *
 * The studio shows one scene (pvg::StudioScene) in one VTK view. A workflow is a mode of that
 * window: while it is active, its interactor style receives the view's mouse and keys, and its
 * panel (if any) is shown in a dock beside the view. The window owns the workflows; adding one
 * is `window.addWorkflow(std::make_unique<MyWorkflow>())` and needs no change to the window.
 */
#ifndef pvgStudioWorkflow_h
#define pvgStudioWorkflow_h

#include <QString>

class QWidget;
class vtkInteractorObserver;
class vtkRenderer;

namespace pvg
{
class QVTKOpenGLWidget;
class StudioScene;

/// The services of the main window that a workflow may use.
class StudioHost
{
public:
  virtual ~StudioHost() = default;
  /// The scene shown: the opened volume or mesh, its renderer and camera.
  virtual StudioScene& scene() = 0;
  /// The VTK view (its render window, interactor and size).
  virtual QVTKOpenGLWidget* view() = 0;
  /// Schedules a new frame of the view.
  virtual void requestRender() = 0;
  /// Shows a one-line message in the status bar.
  virtual void showStatus(const QString& message) = 0;
};

class StudioWorkflow
{
public:
  virtual ~StudioWorkflow() = default;

  /// Short name shown in the Workflow menu and the dock title ("Volume catcher").
  virtual QString name() const = 0;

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
  /// Called after a new volume or mesh was opened while this workflow is active.
  virtual void dataChanged(StudioHost& host) { (void)host; }
};
}

#endif
