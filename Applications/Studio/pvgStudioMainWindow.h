/**
 * @file pvgStudioMainWindow.h
 * @brief The studio's main window: one VTK view, menus, status bar, and workflow modes.
 *
 * Menus: File (Open, Save screenshot, Quit), Transfer function (the shipped presets and
 * "Load preset file..."), View (the six anatomical views and Reset view), Workflow (the modes
 * added with addWorkflow; "Inspect" is the built-in camera mode). Files dropped on the window
 * are opened. A file that cannot be opened is reported in the status bar and a message box
 * (or, in batch mode, returned to the caller) and what was shown stays.
 */
#ifndef pvgStudioMainWindow_h
#define pvgStudioMainWindow_h

#include "pvgStudioWorkflow.h"

#include <QMainWindow>

#include <memory>
#include <vector>

class QActionGroup;
class QDockWidget;
class QLabel;
class QMenu;

namespace pvg
{
class StudioScene;

class StudioMainWindow : public QMainWindow, public StudioHost
{
  Q_OBJECT

public:
  explicit StudioMainWindow(QWidget* parent = nullptr);
  ~StudioMainWindow() override;

  /// In batch mode (--screenshot) errors are not shown in message boxes; the caller reports
  /// errorMessage(). Off by default.
  void setBatchMode(bool batch) { this->Batch = batch; }
  /// The last error, one line ("" if none).
  const QString& errorMessage() const { return this->LastError; }

  /// Opens a volume or mesh and shows it from the current anatomical view. On failure returns
  /// false, reports the error, and keeps what was shown.
  bool openFile(const QString& path);
  /// Sets the transfer function (shipped name or preset file). False and a report on failure.
  bool setPreset(const QString& nameOrPath);
  /// Places the camera at an anatomical view ("left", ...). False for an unknown name.
  bool setView(const QString& view);

  /// Adds a workflow as a mode of the window (menu entry, dock panel, interactor style).
  void addWorkflow(std::unique_ptr<StudioWorkflow> workflow);
  /// Makes the workflow with this name the active mode; false if there is none. This counts as
  /// the person's choice: opening a file no longer switches the mode (see setVolumeWorkflow).
  bool activateWorkflow(const QString& name);
  /// The name of the workflow that opening a volume makes active (opening a mesh goes back to
  /// "Inspect"), until a workflow is chosen in the Workflow menu or with activateWorkflow.
  /// "" (the default) leaves the mode alone.
  void setVolumeWorkflow(const QString& name) { this->VolumeWorkflow = name; }
  /// The name of the active workflow.
  QString activeWorkflowName() const;

  // StudioHost
  StudioScene& scene() override { return *this->Scene; }
  QVTKOpenGLWidget* view() override { return this->View; }
  void requestRender() override;
  void showStatus(const QString& message) override;

protected:
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

private:
  void createMenus();
  void openFileDialog();
  void loadPresetFileDialog();
  void saveScreenshotDialog();
  void reportError(const QString& message);
  void updateStatus();
  void updatePresetMenu();
  void activateWorkflowAt(std::size_t index);
  bool activateWorkflowNamed(const QString& name);
  QSize viewPixelSize() const;

  std::unique_ptr<StudioScene> Scene;
  QVTKOpenGLWidget* View = nullptr;
  struct Private; // VTK objects and the workflows
  std::unique_ptr<Private> Internals;

  QMenu* PresetMenu = nullptr;
  QActionGroup* PresetGroup = nullptr;
  QActionGroup* ViewGroup = nullptr;
  QMenu* WorkflowMenu = nullptr;
  QActionGroup* WorkflowGroup = nullptr;
  QDockWidget* Dock = nullptr;

  QLabel* FileLabel = nullptr;
  QLabel* DimensionsLabel = nullptr;
  QLabel* SpacingLabel = nullptr;
  QLabel* RangeLabel = nullptr;
  QLabel* PresetLabel = nullptr;

  bool Batch = false;
  bool WorkflowChosen = false; // by the menu or activateWorkflow: files opened keep the mode
  QString VolumeWorkflow;
  QString LastError;
  QString LastDirectory;
};
}

#endif
