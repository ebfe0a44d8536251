// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgStudioMainWindow.h"

#include "pvgAnatomicalView.h"
#include "pvgAtomicFile.h"
#include "pvgError.h"
#include "pvgQVTKOpenGLWidget.h"
#include "pvgStrokeOverlay.h"
#include "pvgVolumeFrameCache.h"
#include "pvgStudioDocument.h"
#include "pvgStudioKit.h"
#include "pvgStudioRegistry.h"
#include "pvgStudioScene.h"
#include "pvgStudioSession.h"
#include "pvgTransferFunctionPresetFile.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFontMetrics>
#include <QJsonArray>
#include <QJsonDocument>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QStatusBar>
#include <QTimer>
#include <QUrl>

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>

namespace pvg
{

struct StudioMainWindow::Private
{
  /// One registered workflow in this window.
  struct Mode
  {
    const StudioWorkflowInfo* Info = nullptr;
    std::unique_ptr<StudioWorkflow> Workflow;
    QWidget* Panel = nullptr; // created on first activation (may stay null); the dock owns it
    bool PanelMade = false;
  };
  vtkSmartPointer<vtkInteractorStyleTrackballCamera> CameraStyle =
    vtkSmartPointer<vtkInteractorStyleTrackballCamera>::New();
  std::vector<Mode> Modes;
  std::size_t Active = 0;
  bool AnyActive = false;

  StudioWorkflow& active() { return *this->Modes[this->Active].Workflow; }
};

StudioMainWindow::StudioMainWindow(QWidget* parent)
  : QMainWindow(parent)
  , Document(new StudioDocument(this))
  , Scene(std::make_unique<StudioScene>())
  , Internals(std::make_unique<Private>())
{
  this->setWindowTitle(QStringLiteral("PVG Studio"));
  this->setAcceptDrops(true);

  this->View = new QVTKOpenGLWidget(this);
  this->View->renderWindow()->AddRenderer(this->Scene->renderer());
  this->View->interactor()->SetInteractorStyle(this->Internals->CameraStyle);
  this->setCentralWidget(this->View);
  // Strokes are painted above the last frame while they are drawn (pvgStrokeOverlay.h).
  new StrokeOverlay(this->View);
  // Quick renders while the view changes, full quality when idle, frames reused
  // (pvgVolumeFrameCache.h).
  new VolumeFrameCache(this->View, this->Scene->renderer(),
                       [this]() { return this->Scene->volumeProp(); },
                       [this](bool interactive) { this->Scene->setInteractive(interactive); });

  this->Dock = new QDockWidget(this);
  this->Dock->setObjectName(QStringLiteral("WorkflowDock"));
  this->Dock->setAllowedAreas(Qt::LeftDockWidgetArea | Qt::RightDockWidgetArea);
  this->addDockWidget(Qt::RightDockWidgetArea, this->Dock);
  this->Dock->hide();

  this->FileLabel = new QLabel(this);
  this->DimensionsLabel = new QLabel(this);
  this->SpacingLabel = new QLabel(this);
  this->RangeLabel = new QLabel(this);
  this->PresetLabel = new QLabel(this);
  for (QLabel* label : { this->FileLabel, this->DimensionsLabel, this->SpacingLabel,
                         this->RangeLabel, this->PresetLabel })
  {
    label->setContentsMargins(6, 0, 6, 0);
    this->statusBar()->addPermanentWidget(label);
  }
  // The stage and progress of a long operation, shown while it runs (showProgress).
  this->StageLabel = new QLabel(this);
  this->Progress = new QProgressBar(this);
  this->Progress->setObjectName(QStringLiteral("StudioProgress"));
  this->Progress->setRange(0, 100);
  this->Progress->setMaximumWidth(160);
  this->statusBar()->addWidget(this->StageLabel);
  this->statusBar()->addWidget(this->Progress);
  this->StageLabel->hide();
  this->Progress->hide();

  this->createMenus();
  this->addWorkflows();
  QObject::connect(this->Document, &StudioDocument::changed, this,
                   &StudioMainWindow::documentChanged);
  this->activateWorkflowAt(0);
  this->updateStatus();
}

StudioMainWindow::~StudioMainWindow()
{
  if (!this->SessionFile.isEmpty())
  {
    QFile::remove(this->SessionFile); // a clean exit: nothing to recover
  }
  if (this->Internals->AnyActive)
  {
    this->Internals->active().deactivate(*this);
  }
}

QSize StudioMainWindow::viewPixelSize() const
{
  const qreal ratio = this->View->devicePixelRatioF();
  return QSize(static_cast<int>(std::lround(this->View->width() * ratio)),
               static_cast<int>(std::lround(this->View->height() * ratio)));
}

void StudioMainWindow::setFullQualityFrames(bool full)
{
  if (auto* cache = this->View->findChild<VolumeFrameCache*>())
  {
    cache->setAlwaysFull(full);
  }
}

bool StudioMainWindow::openFile(const QString& path)
{
  try
  {
    this->Scene->open(path.toStdString());
  }
  catch (const std::exception& e)
  {
    this->reportError(QString::fromStdString(OneLine(e.what())));
    return false;
  }
  this->LastDirectory = QFileInfo(path).absolutePath();
  const QSize size = this->viewPixelSize();
  this->Scene->resetView(size.width(), size.height());
  this->setWindowTitle(QStringLiteral("%1 - PVG Studio").arg(QFileInfo(path).fileName()));
  this->updateStatus();
  if (!this->WorkflowChosen)
  {
    const bool volume = this->Scene->info().What == StudioScene::Kind::Volume;
    for (std::size_t i = 0; i < this->Internals->Modes.size(); ++i)
    {
      const StudioWorkflowInfo& info = *this->Internals->Modes[i].Info;
      if (volume ? info.OpensVolumes : info.OpensMeshes)
      {
        this->activateWorkflowAt(i);
        break;
      }
    }
  }
  // Every workflow hears of the new data (documentChanged), active or not.
  this->Document->set(path, this->Scene->volume(), this->Scene->mesh());
  this->requestRender();
  return true;
}

void StudioMainWindow::documentChanged()
{
  for (Private::Mode& mode : this->Internals->Modes)
  {
    mode.Workflow->documentChanged(*this);
  }
}

bool StudioMainWindow::setPreset(const QString& nameOrPath)
{
  try
  {
    this->Scene->setPreset(nameOrPath.toStdString());
  }
  catch (const std::exception& e)
  {
    this->reportError(QString::fromStdString(OneLine(e.what())));
    this->updatePresetMenu(); // the check mark goes back to the preset in use
    return false;
  }
  this->updateStatus();
  this->requestRender();
  return true;
}

bool StudioMainWindow::setView(const QString& view)
{
  const QSize size = this->viewPixelSize();
  try
  {
    this->Scene->setView(view.toStdString(), size.width(), size.height());
  }
  catch (const std::exception& e)
  {
    this->reportError(QString::fromStdString(OneLine(e.what())));
    return false;
  }
  for (QAction* action : this->ViewGroup->actions())
  {
    action->setChecked(action->data().toString().toStdString() == this->Scene->viewName());
  }
  this->requestRender();
  return true;
}

void StudioMainWindow::addWorkflows()
{
  for (const StudioWorkflowInfo& info : StudioWorkflows())
  {
    const std::size_t index = this->Internals->Modes.size();
    QAction* action = this->WorkflowMenu->addAction(info.Title);
    action->setCheckable(true);
    action->setData(info.Id);
    this->WorkflowGroup->addAction(action);
    QObject::connect(action, &QAction::triggered, this, [this, index]() {
      this->WorkflowChosen = true;
      this->activateWorkflowAt(index);
    });
    Private::Mode mode;
    mode.Info = &info;
    mode.Workflow = info.Create();
    this->Internals->Modes.push_back(std::move(mode));
  }
}

bool StudioMainWindow::activateWorkflow(const QString& id)
{
  if (!this->activateWorkflowWithId(id))
  {
    return false;
  }
  this->WorkflowChosen = true;
  return true;
}

QString StudioMainWindow::activeWorkflowId() const
{
  const Private& d = *this->Internals;
  return d.AnyActive ? d.Modes[d.Active].Info->Id : QString();
}

bool StudioMainWindow::runWorkflowArguments(const WorkflowArguments& arguments, QString* error)
{
  return !this->Internals->AnyActive ||
    this->Internals->active().runArguments(*this, arguments, error);
}

bool StudioMainWindow::hasUnsavedResults() const
{
  for (const Private::Mode& mode : this->Internals->Modes)
  {
    if (mode.Workflow->hasUnsavedResults())
    {
      return true;
    }
  }
  return false;
}

QJsonObject StudioMainWindow::sessionJson() const
{
  QJsonObject workflows;
  for (const Private::Mode& mode : this->Internals->Modes)
  {
    const QJsonObject state = mode.Workflow->sessionState();
    if (!state.isEmpty())
    {
      workflows.insert(mode.Info->Id, state);
    }
  }
  if (workflows.isEmpty())
  {
    return {};
  }
  QJsonObject session;
  session.insert(QStringLiteral("format"), StudioSessionFormat());
  session.insert(QStringLiteral("version"), 1);
  session.insert(QStringLiteral("pid"), static_cast<qint64>(QCoreApplication::applicationPid()));
  session.insert(QStringLiteral("file"), this->Document->path());
  session.insert(QStringLiteral("preset"), QString::fromStdString(this->Scene->presetName()));
  session.insert(QStringLiteral("active"), this->activeWorkflowId());
  session.insert(QStringLiteral("workflows"), workflows);
  return session;
}

bool StudioMainWindow::restoreWorkflows(const QJsonObject& session, QString* error)
{
  const QJsonObject workflows = session.value(QStringLiteral("workflows")).toObject();
  for (auto it = workflows.begin(); it != workflows.end(); ++it)
  {
    if (!this->activateWorkflowWithId(it.key()))
    {
      return Fail(error, tr("session: no workflow '%1' in this studio").arg(it.key()));
    }
    QString why;
    if (!this->Internals->active().restoreSession(*this, it.value().toObject(), &why))
    {
      return Fail(error, tr("session: %1: %2").arg(it.key(), why));
    }
  }
  const QString active = session.value(QStringLiteral("active")).toString();
  if (!active.isEmpty())
  {
    this->activateWorkflowWithId(active);
  }
  this->showStatus(
    tr("Restored the session of %1").arg(QFileInfo(this->Document->path()).fileName()));
  return true;
}

void StudioMainWindow::startAutosave(int intervalMs)
{
  this->SessionFile = StudioSessionPath(QCoreApplication::applicationPid());
  auto* timer = new QTimer(this);
  QObject::connect(timer, &QTimer::timeout, this, &StudioMainWindow::autosave);
  timer->start(intervalMs);
}

void StudioMainWindow::autosave()
{
  if (this->SessionFile.isEmpty())
  {
    return;
  }
  const QJsonObject session = this->sessionJson();
  const QByteArray text = session.isEmpty() ? QByteArray() : QJsonDocument(session).toJson();
  if (text == this->LastSession)
  {
    return;
  }
  try
  {
    if (text.isEmpty())
    {
      QFile::remove(this->SessionFile);
    }
    else
    {
      WriteStudioSession(this->SessionFile, session);
    }
    this->LastSession = text;
  }
  catch (const std::exception& e)
  {
    // Not a message box every two seconds: the status bar says it, the next tick tries again.
    this->showStatus(tr("Autosave failed: %1").arg(ErrorText(e)));
  }
}

bool StudioMainWindow::activateWorkflowWithId(const QString& id)
{
  for (std::size_t i = 0; i < this->Internals->Modes.size(); ++i)
  {
    if (this->Internals->Modes[i].Info->Id == id)
    {
      this->activateWorkflowAt(i);
      return true;
    }
  }
  return false;
}

void StudioMainWindow::activateWorkflowAt(std::size_t index)
{
  Private& d = *this->Internals;
  if (d.AnyActive && d.Active == index)
  {
    return;
  }
  if (d.AnyActive)
  {
    d.active().deactivate(*this);
    if (d.Modes[d.Active].Panel)
    {
      d.Modes[d.Active].Panel->hide();
    }
  }
  Private::Mode& mode = d.Modes[index];
  StudioWorkflow& workflow = *mode.Workflow;
  if (!mode.PanelMade)
  {
    mode.Panel = workflow.createPanel(this->Dock);
    mode.PanelMade = true;
  }
  if (QWidget* panel = mode.Panel)
  {
    this->Dock->setWidget(panel); // the dock owns the panel from now on
    this->Dock->setWindowTitle(mode.Info->Title);
    panel->show();
    this->Dock->show();
  }
  else
  {
    this->Dock->hide();
  }
  vtkInteractorObserver* style = workflow.interactorStyle();
  this->View->interactor()->SetInteractorStyle(
    style ? style : static_cast<vtkInteractorObserver*>(d.CameraStyle));
  d.Active = index;
  d.AnyActive = true;
  this->WorkflowGroup->actions().at(static_cast<int>(index))->setChecked(true);
  workflow.activate(*this);
  this->requestRender();
}

void StudioMainWindow::requestRender()
{
  this->View->render();
}

void StudioMainWindow::showStatus(const QString& message)
{
  // Qt clips a message wider than the room beside the permanent labels in the middle of a word
  // (issue 10: "...none of its points lies ·"). Show whole words and an ellipsis instead; the
  // whole message is the status bar's tooltip.
  int room = this->statusBar()->width() - 24;
  for (QLabel* label : { this->FileLabel, this->DimensionsLabel, this->SpacingLabel,
                         this->RangeLabel, this->PresetLabel })
  {
    if (label->isVisible())
    {
      // The hint: a label whose text just changed is not laid out to its width yet.
      room -= std::max(label->width(), label->sizeHint().width()) + 8;
    }
  }
  const QFontMetrics metrics(this->statusBar()->font());
  QString shown = message;
  if (this->statusBar()->isVisible() && metrics.horizontalAdvance(message) > room)
  {
    const QString ellipsis = QStringLiteral(" \u2026");
    shown.clear();
    for (const QString& word : message.split(' ', Qt::SkipEmptyParts))
    {
      const QString longer = shown.isEmpty() ? word : shown + ' ' + word;
      if (metrics.horizontalAdvance(longer + ellipsis) > room)
      {
        break;
      }
      shown = longer;
    }
    shown += ellipsis;
  }
  this->statusBar()->setToolTip(shown == message ? QString() : message);
  this->statusBar()->showMessage(shown, 10000);
}

void StudioMainWindow::showProgress(const QString& stage, double fraction)
{
  if (fraction < 0.0)
  {
    this->StageLabel->hide();
    this->Progress->hide();
    this->ProgressPainted.invalidate();
    return;
  }
  const int percent = static_cast<int>(std::lround(100.0 * std::min(fraction, 1.0)));
  if (this->Progress->isVisible() && this->Progress->value() == percent &&
      (stage.isEmpty() || this->StageLabel->text() == stage))
  {
    return; // nothing new to draw
  }
  if (!stage.isEmpty())
  {
    this->StageLabel->setText(stage);
  }
  this->Progress->setValue(percent);
  this->StageLabel->show();
  this->Progress->show();
  // The operation runs on this thread: paint the two widgets now, not after it returns. At most
  // every 100 ms: each paint composes the whole window with the GL view, tens of milliseconds
  // on llvmpipe, and a person reads no faster.
  if (!this->ProgressPainted.isValid() || this->ProgressPainted.elapsed() >= 100)
  {
    this->StageLabel->repaint();
    this->Progress->repaint();
    this->ProgressPainted.start();
  }
}

bool StudioMainWindow::mayDiscardResults(const QString& question)
{
  if (this->Batch || !this->hasUnsavedResults())
  {
    return true;
  }
  return QMessageBox::question(this, tr("PVG Studio"),
                               tr("A workflow has results that were not saved. %1").arg(question),
                               QMessageBox::Discard | QMessageBox::Cancel,
                               QMessageBox::Cancel) == QMessageBox::Discard;
}

void StudioMainWindow::closeEvent(QCloseEvent* event)
{
  if (this->mayDiscardResults(tr("Quit anyway?")))
  {
    event->accept();
  }
  else
  {
    event->ignore();
  }
}

void StudioMainWindow::reportError(const QString& message)
{
  this->LastError = message;
  this->statusBar()->showMessage(message, 15000);
  if (!this->Batch)
  {
    QMessageBox::warning(this, tr("PVG Studio"), message);
  }
}

void StudioMainWindow::openFileDialog()
{
  const QString path = AskOpenPath(
    *this, tr("Open volume or mesh"),
    tr("Volumes and meshes (*.nii *.nii.gz *.nrrd *.nhdr *.mha *.mhd *.vti *.vtk *.slc *.vtp "
       "*.stl *.obj *.ply *.off);;All files (*)"));
  if (!path.isEmpty() && this->mayDiscardResults(tr("Open another file anyway?")))
  {
    this->openFile(path);
  }
}

void StudioMainWindow::loadPresetFileDialog()
{
  const QString path = AskOpenPath(*this, tr("Load transfer function preset"),
                                   tr("ParaView presets (*.json);;All files (*)"));
  if (!path.isEmpty())
  {
    this->setPreset(path);
  }
}

void StudioMainWindow::saveScreenshotDialog()
{
  const QString path =
    AskSavePath(*this, tr("Save screenshot of the view"), tr("PNG images (*.png)"));
  if (path.isEmpty())
  {
    return;
  }
  try
  {
    AtomicFile file(path.toStdString());
    if (!this->View->grabFrame().save(QString::fromStdString(file.TemporaryPath()), "PNG"))
    {
      throw Error(path.toStdString() + ": cannot write the image");
    }
    file.Commit();
    this->showStatus(tr("Saved %1").arg(path));
  }
  catch (const std::exception& e)
  {
    this->reportError(QString::fromStdString(OneLine(e.what())));
  }
}

void StudioMainWindow::dragEnterEvent(QDragEnterEvent* event)
{
  const QMimeData* mime = event->mimeData();
  if (mime->hasUrls() && !mime->urls().isEmpty() && mime->urls().first().isLocalFile())
  {
    event->acceptProposedAction();
  }
}

void StudioMainWindow::dropEvent(QDropEvent* event)
{
  const QList<QUrl> urls = event->mimeData()->urls();
  if (!urls.isEmpty() && urls.first().isLocalFile())
  {
    event->acceptProposedAction();
    // Open after the drop returns: a message box inside the drop would block the source.
    const QString path = urls.first().toLocalFile();
    QMetaObject::invokeMethod(
      this,
      [this, path]() {
        if (this->mayDiscardResults(tr("Open another file anyway?")))
        {
          this->openFile(path);
        }
      },
      Qt::QueuedConnection);
  }
}
}
