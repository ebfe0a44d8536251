// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgStudioMainWindow.h
 * @brief The studio's main window: one VTK view, menus, status bar, and workflow modes.
 *
 * Menus: File (Open, Save screenshot, Quit), Transfer function (the shipped presets and
 * "Load preset file..."), View (the six anatomical views and Reset view), Workflow (one entry
 * per registered workflow, pvgStudioRegistry.h). Files dropped on the window are opened. A
 * file that cannot be opened is reported in the status bar and a message box (or, in batch
 * mode, returned to the caller) and what was shown stays. The status bar shows the stage and
 * progress of long operations (StudioHost::showProgress). Closing the window, or opening
 * other data from the menu or a drop, while a workflow holds unsaved results asks first; so
 * does File > Quit (Ctrl+Q), which closes the window. Interactive runs autosave the session
 * (pvgStudioSession.h) every few seconds when it changed; a clean exit removes it.
 */
#ifndef pvgStudioMainWindow_h
#define pvgStudioMainWindow_h

#include "pvgStudioWorkflow.h"

#include <QElapsedTimer>
#include <QMainWindow>

#include <memory>
#include <vector>

class QActionGroup;
class QDockWidget;
class QLabel;
class QMenu;
class QProgressBar;

namespace pvg
{
class StudioDocument;
class StudioScene;

class StudioMainWindow
  : public QMainWindow
  , public StudioHost
{
  Q_OBJECT

public:
  explicit StudioMainWindow(QWidget* parent = nullptr);
  ~StudioMainWindow() override;

  /// In batch mode (--screenshot) errors are not shown in message boxes; the caller reports
  /// errorMessage(). Off by default.
  void setBatchMode(bool batch) { this->Batch = batch; }
  /// Every frame of the view at full quality, never the quick interactive one nor a kept
  /// image (pvgVolumeFrameCache.h): for --screenshot. Off by default.
  void setFullQualityFrames(bool full);
  /// The last error, one line ("" if none).
  const QString& errorMessage() const { return this->LastError; }

  /// Opens a volume or mesh and shows it from the current anatomical view. On failure returns
  /// false, reports the error, and keeps what was shown.
  bool openFile(const QString& path);
  /// Sets the transfer function (shipped name or preset file). False and a report on failure.
  bool setPreset(const QString& nameOrPath);
  /// Places the camera at an anatomical view ("left", ...). False for an unknown name.
  bool setView(const QString& view);

  /// Makes the workflow registered as `id` the active mode; false if there is none. This counts
  /// as the person's choice: opening a file no longer switches the mode. Until a mode is
  /// chosen, a volume opens in the workflow registered with OpensVolumes and a mesh in the one
  /// with OpensMeshes.
  bool activateWorkflow(const QString& id);
  /// The id of the active workflow.
  QString activeWorkflowId() const;
  /// Runs the active workflow's command-line options (StudioWorkflow::runArguments).
  bool runWorkflowArguments(const WorkflowArguments& arguments, QString* error);
  /// Whether any workflow holds unsaved results.
  bool hasUnsavedResults() const;

  /// The session as the autosave writes it: format, pid, file, preset, active workflow and each
  /// workflow's state (StudioWorkflow::sessionState). Empty when no workflow has any state.
  QJsonObject sessionJson() const;
  /// Restores the workflows' states of a session read from an earlier process, on the data
  /// already opened (its "file"), and makes its active workflow active again. False and
  /// `error` (one line naming the workflow) when one fails.
  bool restoreWorkflows(const QJsonObject& session, QString* error);
  /// Starts autosaving to StudioSessionPath(this process) every `intervalMs` when changed.
  void startAutosave(int intervalMs = 2000);
  /// Writes the session now if it changed since the last write (removes it when empty).
  void autosave();

  // StudioHost
  StudioDocument& document() override { return *this->Document; }
  StudioScene& scene() override { return *this->Scene; }
  QVTKOpenGLWidget* view() override { return this->View; }
  QWidget* dialogParent() override { return this; }
  void requestRender() override;
  void showStatus(const QString& message) override;
  void showProgress(const QString& stage, double fraction) override;
  bool batchMode() const override { return this->Batch; }
  QString lastDirectory() const override { return this->LastDirectory; }
  void setLastDirectory(const QString& folder) override { this->LastDirectory = folder; }

protected:
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

private:
  void createMenus();
  void openFileDialog();
  void loadPresetFileDialog();
  void saveScreenshotDialog();
  void reportError(const QString& message);
  /// True when nothing unsaved would be lost, or the person says to discard it (never asks in
  /// batch mode).
  bool mayDiscardResults(const QString& question);
  void updateStatus();
  void updatePresetMenu();
  void addWorkflows();
  void activateWorkflowAt(std::size_t index);
  bool activateWorkflowWithId(const QString& id);
  void documentChanged();
  QSize viewPixelSize() const;

  StudioDocument* Document = nullptr; // a child of the window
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
  QLabel* StageLabel = nullptr;
  QProgressBar* Progress = nullptr;

  bool Batch = false;
  bool WorkflowChosen = false; // by the menu or activateWorkflow: files opened keep the mode
  QString LastError;
  QString LastDirectory;
  QString SessionFile;    // "" until startAutosave
  QByteArray LastSession; // what was last written there
  QElapsedTimer ProgressPainted; // since the progress widgets were last painted
};
}

#endif
