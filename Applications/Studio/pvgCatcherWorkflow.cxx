// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgCatcherWorkflow.cxx
 * @brief The studio's volume-catcher mode: draw around a structure, get its 3D region.
 *
 * Owada's volume catcher ("Practical Volume Graphics", chapter 6) as a studio workflow. The
 * view takes vtkPVGInteractorStyleStroke: a left drag draws a stroke (hatched on its inside),
 * the right button rotates, the wheel zooms, the middle button pans. Each completed stroke runs
 * vtkPVGVolumeCatcher on the shown volume with the view's transfer function, synchronously
 * (well under a second on a head, behind a busy cursor and the filter's stage in the status
 * bar), and the caught region is drawn as a red semi-opaque surface over the rendering (in a
 * renderer layer above the volume, so it is seen through the skin), optionally with the
 * stroke's 3D path.
 *
 * Strokes: the first one (or the first after Clear) replaces the region; later ones add to it;
 * strokes begun with Shift or Ctrl held subtract from it (correction strokes). Every result is
 * kept on a small undo stack of masks (Ctrl+Z undo, Ctrl+Shift+Z or Ctrl+Y redo). The panel
 * (pvgCatcherPanel.h) holds the Q control, the figures of the current region and Save mask /
 * Save surface / Save stroke. A stroke that fails (misses the volume, camera inside it, ...)
 * reports in the status bar and leaves the region as it was. A new volume, opened by any
 * workflow, drops the region and its undo stack: a mask is only ever saved on the grid of the
 * volume shown.
 *
 * Command line: --stroke FILE (repeatable) runs stroke files as if drawn.
 *
 * Session (autosave, pvgStudioSession.h): the strokes that made the current region, each with
 * its camera, mode and Q, since the last Clear or new volume; restoring replays them in order.
 */
#include "pvgCatcherWorkflow.h"

#include "pvgCamera.h"
#include "pvgCatcherCoverage.h"
#include "pvgCatcherPanel.h"
#include "pvgError.h"
#include "pvgFilterRun.h"
#include "pvgJsonFormats.h"
#include "pvgMeshIO.h"
#include "pvgPatientSpace.h"
#include "pvgQVTKOpenGLWidget.h"
#include "pvgStrokeInput.h"
#include "pvgStudioDocument.h"
#include "pvgStudioKit.h"
#include "pvgStudioRegistry.h"
#include "pvgStudioScene.h"
#include "pvgVolumeIO.h"
#include "vtkPVGInteractorStyleStroke.h"
#include "vtkPVGStroke.h"
#include "vtkPVGVolumeCatcher.h"

#include <QCheckBox>
#include <QJsonArray>
#include <QJsonDocument>
#include <QMessageBox>
#include <QPointer>
#include <QPushButton>

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <vector>

namespace pvg
{
CatcherWorkflow::CatcherWorkflow()
{
  this->Runner.watch(this->Catcher);
  this->Runner.watchErrors(this->LastStroke);
  vtkNew<vtkCallbackCommand> onStroke;
  onStroke->SetCallback(&CatcherWorkflow::OnStroke);
  onStroke->SetClientData(this);
  this->Style->AddObserver(vtkPVGInteractorStyleStroke::StrokeCompletedEvent, onStroke);

  // The region: red, semi-opaque, front faces only, drawn over the volume (layer 1).
  vtkNew<vtkPolyDataMapper> regionMapper;
  regionMapper->ScalarVisibilityOff();
  this->RegionActor->SetMapper(regionMapper);
  vtkProperty* red = this->RegionActor->GetProperty();
  red->SetColor(0.95, 0.12, 0.08);
  red->SetOpacity(0.6);
  red->SetSpecular(0.2);
  red->SetSpecularPower(20.0);
  red->BackfaceCullingOn();
  this->RegionActor->VisibilityOff();
  vtkNew<vtkPolyDataMapper> pathMapper;
  pathMapper->ScalarVisibilityOff();
  this->PathActor->SetMapper(pathMapper);
  this->PathActor->GetProperty()->SetColor(1.0, 0.86, 0.1);
  this->PathActor->GetProperty()->SetLineWidth(2.0);
  this->PathActor->GetProperty()->SetPointSize(3.0);
  this->PathActor->GetProperty()->LightingOff();
  this->PathActor->VisibilityOff();
  this->Overlay->SetLayer(1);
  this->Overlay->InteractiveOff(); // strokes are drawn over the scene's renderer
  this->Overlay->AddActor(this->RegionActor);
  this->Overlay->AddActor(this->PathActor);
  // Strokes (the subtract stroke above all) are drawn above the region, not hidden under it.
  this->Style->SetStrokeRenderer(this->Overlay);
}

CatcherWorkflow::~CatcherWorkflow()
{
  this->Style->RemoveAllObservers();
}

void CatcherWorkflow::OnStroke(vtkObject*, unsigned long, void* clientData, void*)
{
  auto* self = static_cast<CatcherWorkflow*>(clientData);
  QString error;
  if (!self->run(self->Style->GetStroke(), self->Style->GetSubtract(), &error))
  {
    self->status(error);
  }
}

void CatcherWorkflow::status(const QString& message)
{
  if (this->Host)
  {
    this->Host->showStatus(message);
  }
}

/// The code path of every stroke, drawn or replayed.
bool CatcherWorkflow::run(vtkPVGStroke* stroke, bool subtract, QString* error)
{
  if (!this->Host)
  {
    return Fail(error, QStringLiteral("The volume catcher is not the active workflow"));
  }
  vtkImageData* volume = this->Host->document().volume();
  if (!volume)
  {
    return Fail(error, QStringLiteral("The volume catcher needs a volume: open one (File > Open)"));
  }
  if (subtract && !this->hasRegion())
  {
    return Fail(error, QStringLiteral("Nothing to subtract from: draw around a region first"));
  }
  this->LastStroke->SetStroke(stroke->GetStroke());
  const int mode = !this->hasRegion()
    ? vtkPVGVolumeCatcher::REPLACE
    : (subtract ? vtkPVGVolumeCatcher::SUBTRACT : vtkPVGVolumeCatcher::ADD);
  this->Catcher->SetInputData(volume);
  this->Catcher->SetStroke(this->LastStroke);
  this->Catcher->SetPreset(this->Host->scene().preset());
  if (this->ReplayQ >= 0.0)
  {
    this->Catcher->SetQ(this->ReplayQ);
  }
  else if (this->Panel)
  {
    this->Catcher->SetQ(this->Panel->q());
  }
  const double askedQ = this->Catcher->GetQ();
  this->Catcher->SetMode(mode);
  this->Catcher->SetCurrentMask(mode == vtkPVGVolumeCatcher::REPLACE ? nullptr
                                                                     : this->current().Mask.Get());
  this->Catcher->Modified(); // a replayed stroke may equal the last one: run it all the same
  const bool ok =
    this->Runner.update(this->Catcher, this->Host, QStringLiteral("Volume catcher"), error,
                        [this]() { return QString::fromUtf8(this->Catcher->GetErrorMessage()); });
  this->Catcher->SetCurrentMask(nullptr);
  if (!ok)
  {
    return false;
  }

  RegionState state;
  state.Mask = vtkSmartPointer<vtkImageData>::New();
  state.Mask->DeepCopy(this->Catcher->GetMask());
  state.Surface = vtkSmartPointer<vtkPolyData>::New();
  state.Surface->DeepCopy(this->Catcher->GetSurface());
  state.Path = vtkSmartPointer<vtkPolyData>::New();
  state.Path->DeepCopy(this->Catcher->GetPathAndConstraints());
  state.Voxels = this->Catcher->GetVoxelCount();
  state.MM3 = this->Catcher->GetVolumeMM3();
  state.QUsed = this->Catcher->GetQUsed();
  state.Timings = QString::fromStdString(this->Catcher->GetTimingsJSON());
  state.Revision = this->Host->document().revision();
  state.What = mode == vtkPVGVolumeCatcher::REPLACE
    ? QStringLiteral("replace")
    : (mode == vtkPVGVolumeCatcher::ADD ? QStringLiteral("add") : QStringLiteral("subtract"));
  state.Stroke =
    QStringLiteral("%1 points, %2")
      .arg(this->LastStroke->GetNumberOfPoints())
      .arg(this->LastStroke->IsClosed() ? QStringLiteral("closed") : QStringLiteral("open"));
  if (mode != vtkPVGVolumeCatcher::REPLACE)
  {
    state.Steps = this->current().Steps;
  }
  if (mode != vtkPVGVolumeCatcher::SUBTRACT)
  {
    // A traced outline should be filled by the region's projection (pvgCatcherCoverage.h).
    state.Coverage = StrokeCoverage(state.Mask, this->LastStroke);
    if (state.Coverage >= 0.0 && state.Coverage < LowCoverage)
    {
      state.Warning =
        QStringLiteral("The region covers only %1 % of the stroke's inside: the catch may have "
                       "missed part of the structure. Draw an add stroke around what is "
                       "missing, or Undo and raise Q.")
          .arg(qRound(100.0 * state.Coverage));
    }
  }
  QJsonObject step;
  step.insert(
    QStringLiteral("stroke"),
    QJsonDocument::fromJson(QByteArray::fromStdString(FormatStroke(this->LastStroke->GetStroke())))
      .object());
  step.insert(QStringLiteral("subtract"), subtract);
  step.insert(QStringLiteral("q"), askedQ);
  state.Steps.append(step);
  this->push(std::move(state));

  const RegionState& now = this->current();
  const QString caught = QStringLiteral("Caught %1 voxels, %2 mL (%3, Q %4)")
                           .arg(now.Voxels)
                           .arg(now.MM3 / 1000.0, 0, 'f', 1)
                           .arg(now.What)
                           .arg(now.QUsed, 0, 'g', 4);
  this->status(now.Warning.isEmpty() ? caught : caught + ". " + now.Warning);
  return true;
}

void CatcherWorkflow::push(RegionState state)
{
  this->History.resize(this->Current + 1); // a new change drops what could be redone
  this->History.push_back(std::move(state));
  while (this->History.size() > MaxUndo + 1)
  {
    this->History.erase(this->History.begin());
  }
  this->Current = this->History.size() - 1;
  this->Saved = !this->hasRegion();
  this->show();
}

/// Shows the current state: the region's actors and the panel's figures.
void CatcherWorkflow::show()
{
  const RegionState& state = this->current();
  const bool region = state.Surface && state.Surface->GetNumberOfPoints() > 0;
  vtkPolyDataMapper::SafeDownCast(this->RegionActor->GetMapper())
    ->SetInputData(region ? state.Surface.Get() : vtkNew<vtkPolyData>().GetPointer());
  this->RegionActor->SetVisibility(region);
  const bool path =
    state.Path && state.Path->GetNumberOfLines() > 0 && this->Panel && this->Panel->showPath();
  if (state.Path)
  {
    vtkPolyDataMapper::SafeDownCast(this->PathActor->GetMapper())->SetInputData(state.Path);
  }
  this->PathActor->SetVisibility(path);
  if (this->Panel)
  {
    CatcherFigures figures;
    figures.Region = this->hasRegion();
    figures.Voxels = state.Voxels;
    figures.MM3 = state.MM3;
    figures.QUsed = state.QUsed;
    // The stroke and mode of this state (after Undo: of the state undone to, not the last drawn).
    figures.Stroke = state.Stroke.isEmpty() ? QString() : state.Stroke + ", " + state.What;
    if (!figures.Stroke.isEmpty() && state.Coverage >= 0.0)
    {
      figures.Stroke += QStringLiteral(", region covers %1 % of its inside")
                          .arg(qRound(100.0 * state.Coverage));
    }
    figures.Timings = state.Timings;
    figures.Warning = state.Warning;
    figures.CanUndo = this->Current > 0;
    figures.CanRedo = this->Current + 1 < this->History.size();
    figures.CanSaveStroke = this->LastStroke->GetNumberOfPoints() >= 2;
    this->Panel->showFigures(figures);
  }
  if (this->Host)
  {
    this->Host->requestRender();
  }
}

void CatcherWorkflow::reset()
{
  this->History.assign(1, RegionState{});
  this->Current = 0;
  this->Saved = true;
  this->LastStroke->Initialize();
  this->Style->ClearStroke();
  this->show();
}

void CatcherWorkflow::report(const QString& message)
{
  this->status(message);
  if (this->Host && !this->Host->batchMode())
  {
    QMessageBox::warning(this->Panel, QStringLiteral("Volume catcher"), message);
  }
}

QWidget* CatcherWorkflow::createPanel(QWidget* parent)
{
  auto* panel = new CatcherPanel(parent, vtkNew<vtkPVGVolumeCatcher>()->GetQ());
  AddUndoRedoShortcuts(
    panel, [this]() { this->undo(); }, [this]() { this->redo(); });
  QObject::connect(panel->UndoButton, &QPushButton::clicked, panel, [this]() { this->undo(); });
  QObject::connect(panel->RedoButton, &QPushButton::clicked, panel, [this]() { this->redo(); });
  QObject::connect(panel->ClearButton, &QPushButton::clicked, panel,
                   [this]() { this->clearRegion(); });
  QObject::connect(panel->SaveMask, &QPushButton::clicked, panel, [this]() { this->saveMask(); });
  QObject::connect(panel->SaveSurface, &QPushButton::clicked, panel,
                   [this]() { this->saveSurface(); });
  QObject::connect(panel->SaveStroke, &QPushButton::clicked, panel,
                   [this]() { this->saveStroke(); });
  QObject::connect(panel->ShowPath, &QCheckBox::toggled, panel, [this]() { this->show(); });
  this->Panel = panel;
  this->show();
  return panel;
}

void CatcherWorkflow::activate(StudioHost& host)
{
  this->Host = &host;
  vtkRenderWindow* window = host.view()->renderWindow();
  if (window->GetNumberOfLayers() < 2)
  {
    window->SetNumberOfLayers(2);
  }
  this->Overlay->SetActiveCamera(host.scene().renderer()->GetActiveCamera());
  window->AddRenderer(this->Overlay);
  this->Style->ClearStroke();
  this->show();
}

void CatcherWorkflow::deactivate(StudioHost& host)
{
  this->Style->ClearStroke();
  host.view()->renderWindow()->RemoveRenderer(this->Overlay);
  this->Host = nullptr;
}

void CatcherWorkflow::documentChanged(StudioHost&)
{
  // A new volume (opened by any workflow): the old region does not belong to it.
  this->reset();
}

bool CatcherWorkflow::catchStroke(vtkPVGStroke* stroke, bool subtract, QString* error)
{
  if (!stroke || stroke->GetNumberOfPoints() < 2)
  {
    return Fail(error, QStringLiteral("the stroke has fewer than 2 points"));
  }
  if (this->Host)
  {
    // Look at the data as the person who drew the stroke did: the overlay then lies over what
    // it was drawn on (vtkPVGStrokeRepresentation scales it to the view's size).
    vtkRenderer* renderer = this->Host->scene().renderer();
    ApplyCamera(stroke->GetStroke().Camera, renderer->GetActiveCamera());
    renderer->ResetCameraClippingRange();
    this->Style->ShowStroke(stroke, this->Overlay, subtract); // above the region
  }
  const bool ok = this->run(stroke, subtract, error);
  if (!ok && this->Host)
  {
    this->Host->requestRender(); // the stroke stays shown, the region as it was
  }
  return ok;
}

bool CatcherWorkflow::runArguments(StudioHost&, const WorkflowArguments& arguments, QString* error)
{
  const auto strokes = arguments.find(QStringLiteral("--stroke"));
  if (strokes == arguments.end())
  {
    return true;
  }
  // Each file runs through the catcher as a drawn stroke would (later ones add).
  for (const QString& path : strokes->second)
  {
    vtkNew<vtkPVGStroke> stroke;
    this->Runner.watchErrors(stroke);
    if (!stroke->Load(path.toUtf8().constData()))
    {
      return Fail(error, QString::fromUtf8(stroke->GetErrorMessage()));
    }
    if (!this->catchStroke(stroke, false, error))
    {
      return false;
    }
  }
  return true;
}

bool CatcherWorkflow::undo()
{
  if (this->Current == 0)
  {
    return false;
  }
  --this->Current;
  this->Style->ClearStroke();
  this->show();
  this->status(QStringLiteral("Undone"));
  return true;
}

bool CatcherWorkflow::redo()
{
  if (this->Current + 1 >= this->History.size())
  {
    return false;
  }
  ++this->Current;
  this->Style->ClearStroke();
  this->show();
  this->status(QStringLiteral("Redone"));
  return true;
}

void CatcherWorkflow::clearRegion()
{
  if (!this->hasRegion())
  {
    return;
  }
  RegionState empty;
  empty.What = QStringLiteral("clear");
  this->Style->ClearStroke();
  this->push(std::move(empty));
}

namespace
{
const StudioWorkflowRegistration Registration({
  QStringLiteral("catcher"),
  QStringLiteral("Volume catcher"),
  QStringLiteral("draw around a structure to segment its 3D region (chapter 6)"),
  10,
  StudioStartData::DefaultHead,
  true, // volumes open here
  false,
  { { QStringLiteral("--stroke"),
      QStringLiteral("FILE"),
      QStringLiteral("run a stroke JSON file through the volume catcher as if it had\n"
                     "been drawn (the view takes the stroke's camera); later ones add"),
      true,
      {} } },
  {},
  []() { return std::make_unique<CatcherWorkflow>(); },
});
}
}
