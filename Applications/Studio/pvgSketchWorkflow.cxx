// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgSketchWorkflow.h" // first: the sketch core's TBB headers precede Qt's (see there)

#include "pvgAtomicFile.h"
#include "pvgError.h"
#include "pvgMeshIO.h"
#include "pvgQVTKOpenGLWidget.h"
#include "pvgSketchPanel.h"
#include "pvgStudioKit.h"
#include "pvgStudioRegistry.h"
#include "pvgStudioScene.h"
#include "vtkPVGStroke.h"

#include <QApplication>
#include <QCheckBox>
#include <QMessageBox>
#include <QPushButton>

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkOutlineSource.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>

#include <fstream>
#include <iostream>

namespace pvg
{
namespace
{
/// The canvas camera of the shipped scripts (Data/Sketch): the cube seen down -z, parallel.
void DefaultCanvasCamera(vtkCamera* camera)
{
  camera->SetPosition(0.0, 0.0, 5.0);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(1.2);
}

/**
 * THE STUDIO'S ONE CALL INTO THE SKETCH OPERATIONS. Every change of the model, drawn, pressed
 * or replayed, goes through here. The sketch developer is unifying the sketch filters
 * (vtkPVGSketchCreate, Cut, Extrude, Sweep) and pvg::RunSketchOperation into one module entry
 * point (issue 8, item 1); switch this call to it when that is merged.
 */
SketchOutcome ApplySketchOperation(vtkPVGSketchModel* model, const SketchOperation& operation)
{
  return RunSketchOperation(model->GetModel(), operation);
}
}

SketchWorkflow::SketchWorkflow()
  : UseNPR(!qEnvironmentVariableIsSet("PVG_STUDIO_SKETCH_PLAIN"))
{
  this->Turn = std::make_unique<CameraTurn>([this]() { this->render(); });
  this->Record.Size = this->Model->GetSize();

  vtkNew<vtkCallbackCommand> onStroke;
  onStroke->SetCallback(&SketchWorkflow::OnStroke);
  onStroke->SetClientData(this);
  this->Style->AddObserver(vtkPVGInteractorStyleStroke::StrokeCompletedEvent, onStroke);
  vtkNew<vtkCallbackCommand> onInteraction;
  onInteraction->SetCallback(&SketchWorkflow::OnInteraction);
  onInteraction->SetClientData(this);
  this->Style->AddObserver(vtkCommand::StartInteractionEvent, onInteraction);
  this->Style->AddObserver(vtkCommand::EndInteractionEvent, onInteraction);

  // Plain surfaces: the active model opaque, the deactivated part translucent and unpickable
  // (clicks through it reach empty space: reactivate).
  vtkNew<vtkPolyDataMapper> activeMapper;
  activeMapper->ScalarVisibilityOff();
  this->ActiveActor->SetMapper(activeMapper);
  this->ActiveActor->GetProperty()->SetColor(0.93, 0.80, 0.62);
  this->ActiveActor->GetProperty()->SetSpecular(0.25);
  this->ActiveActor->GetProperty()->SetSpecularPower(30.0);
  vtkNew<vtkPolyDataMapper> hiddenMapper;
  hiddenMapper->ScalarVisibilityOff();
  this->HiddenActor->SetMapper(hiddenMapper);
  this->HiddenActor->GetProperty()->SetColor(0.55, 0.65, 0.80);
  this->HiddenActor->GetProperty()->SetOpacity(0.25);
  this->HiddenActor->PickableOff();
  this->HiddenActor->VisibilityOff();
  // The canvas: a faint outline of the model's cube [-1, 1]^3.
  vtkNew<vtkOutlineSource> cube;
  cube->SetBounds(-1, 1, -1, 1, -1, 1);
  vtkNew<vtkPolyDataMapper> outlineMapper;
  outlineMapper->SetInputConnection(cube->GetOutputPort());
  this->Outline->SetMapper(outlineMapper);
  this->Outline->GetProperty()->SetColor(0.72, 0.72, 0.70);
  this->Outline->GetProperty()->LightingOff();
  this->Outline->PickableOff();

  this->Main->SetBackground(0.80, 0.84, 0.89); // the NPR surface is near white
  if (this->UseNPR)
  {
    this->NPR->SetModel(this->Model);
  }
  else
  {
    this->Main->AddActor(this->ActiveActor);
    this->Main->AddActor(this->HiddenActor);
  }
  this->Main->AddActor(this->Outline);
  this->Pending->SetModel(this->Model);
  this->Pending->GetActor()->PickableOff();
  this->Main->AddActor(this->Pending->GetActor());
  DefaultCanvasCamera(this->Main->GetActiveCamera());
  this->Picker->PickFromListOn();
  this->Picker->AddPickList(this->surfaceActor());
}

SketchWorkflow::~SketchWorkflow()
{
  this->Turn->finish();
  this->Style->RemoveAllObservers();
}

void SketchWorkflow::render()
{
  if (this->Host)
  {
    this->Main->ResetCameraClippingRange();
    this->Host->requestRender();
  }
}

void SketchWorkflow::status(const QString& message)
{
  if (this->Host)
  {
    this->Host->showStatus(message);
  }
}

bool SketchWorkflow::fail(const QString& message, QString* error)
{
  if (error)
  {
    *error = message;
  }
  this->status(message);
  this->render(); // the failed stroke stays shown, the model as it was
  return false;
}

/// Turns the view to `target` (animated unless a script replays).
void SketchWorkflow::turnTo(vtkCamera* target)
{
  this->Turn->start(this->Main->GetActiveCamera(), target, this->Animate ? 0.5 : 0.0);
}

/// The code path of every change: runs, records, shows. The model is unchanged on failure.
bool SketchWorkflow::run(const SketchOperation& operation, QString* error)
{
  SketchOutcome outcome;
  try
  {
    BusyCursor busy;
    outcome = ApplySketchOperation(this->Model, operation);
  }
  catch (const std::exception& e)
  {
    return this->fail(QStringLiteral("Sketch: %1").arg(ErrorText(e)), error);
  }
  this->Record.Operations.push_back(operation);
  this->Contours.clear();
  this->Style->ClearStroke();
  QString what = QString::fromStdString(operation.Op);
  if (!outcome.Detail.empty() && outcome.Detail != operation.Op)
  {
    what += QStringLiteral(" (%1)").arg(QString::fromStdString(outcome.Detail));
  }
  this->LastOperation = QStringLiteral("%1: %2 voxels changed").arg(what).arg(outcome.Changed);
  this->show();
  this->status(this->LastOperation);
  return true;
}

/// Shows the model's surfaces and the panel's state.
void SketchWorkflow::show()
{
  if (this->UseNPR)
  {
    this->NPR->Modified(); // it fetches the model's surfaces when the view renders
    this->updatePanel();
    this->render();
    return;
  }
  vtkPolyDataMapper::SafeDownCast(this->ActiveActor->GetMapper())
    ->SetInputData(this->Model->GetSurface());
  vtkPolyDataMapper::SafeDownCast(this->HiddenActor->GetMapper())
    ->SetInputData(this->Model->GetDeactivatedSurface());
  this->HiddenActor->SetVisibility(this->Model->GetNumberOfDeactivatedVoxels() > 0);
  this->updatePanel();
  this->render();
}

/// The pending display follows Contours and Taken: every change of either ends in updatePanel().
void SketchWorkflow::updatePending()
{
  this->Pending->RemoveAllStrokes();
  for (const std::vector<Stroke>* strokes : { &this->Contours, &this->Taken })
  {
    for (const Stroke& stroke : *strokes)
    {
      vtkNew<vtkPVGStroke> drawn;
      drawn->SetStroke(stroke);
      this->Pending->AddStroke(drawn);
    }
  }
  this->Pending->Update();
  this->render();
}

void SketchWorkflow::updatePanel()
{
  this->updatePending();
  if (!this->Panel)
  {
    return;
  }
  SketchPanelState state;
  state.Size = this->Model->GetSize();
  state.Active = this->Model->GetNumberOfActiveVoxels();
  state.Deactivated = this->Model->GetNumberOfDeactivatedVoxels();
  state.UndoSteps = this->Model->GetNumberOfUndoSteps();
  state.Operations = this->Record.Operations.size();
  if (this->WaitingSecond)
  {
    state.Next = QStringLiteral("Next stroke: the silhouette (from one end of the contour to the "
                                "other: extrusion; around it: loop) or a sweep path.");
  }
  else if (!this->Contours.empty())
  {
    state.Next = QStringLiteral("%1 contour(s) drawn: press Create or Extrude/Sweep, or draw more.")
                   .arg(this->Contours.size());
  }
  else
  {
    state.Next =
      QStringLiteral("Draw a closed contour, or an open stroke across the model to cut.");
  }
  state.CanCreate = !this->Contours.empty() && !this->WaitingSecond;
  state.CanExtrude = this->WaitingSecond || !this->Contours.empty();
  state.WaitingSecond = this->WaitingSecond;
  state.CanUndo = this->Model->CanUndo();
  state.CanRedo = this->Model->CanRedo();
  state.Last = this->LastOperation;
  this->Panel->showState(state);
}

bool SketchWorkflow::hasUnsavedResults() const
{
  return this->Record.Operations.size() != this->SavedOperations;
}

QWidget* SketchWorkflow::createPanel(QWidget* parent)
{
  auto* panel = new SketchPanel(parent);
  this->Panel = panel;
  this->connectPanel(panel);
  this->updatePanel();
  return panel;
}

void SketchWorkflow::connectPanel(SketchPanel* panel)
{
  auto undo = [this]() { this->history("undo", nullptr); };
  auto redo = [this]() { this->history("redo", nullptr); };
  AddUndoRedoShortcuts(panel, undo, redo);
  QObject::connect(panel->UndoButton, &QPushButton::clicked, panel, undo);
  QObject::connect(panel->RedoButton, &QPushButton::clicked, panel, redo);
  QObject::connect(panel->ReactivateButton, &QPushButton::clicked, panel,
                   [this]() { this->history("reactivate", nullptr); });
  QObject::connect(panel->NewButton, &QPushButton::clicked, panel,
                   [this, panel]() { this->newModel(panel->size()); });
  QObject::connect(panel->PierceBox, &QCheckBox::toggled, panel,
                   [this](bool on) { this->Pierce = on; });
  QObject::connect(panel->CreateButton, &QPushButton::clicked, panel,
                   [this]() { this->create(nullptr); });
  QObject::connect(panel->ExtrudeButton, &QPushButton::clicked, panel,
                   [this]() { this->extrudeSweep(nullptr); });
  QObject::connect(panel->ExportButton, &QPushButton::clicked, panel, [this]() {
    const QString path = this->Host
      ? AskSavePath(*this->Host, QStringLiteral("Export surface"), MeshSaveFilters())
      : QString();
    QString error;
    if (!path.isEmpty() && !this->exportSurface(path, &error))
    {
      QMessageBox::warning(this->Panel, QStringLiteral("Sketch"), error);
    }
  });
  QObject::connect(panel->SaveButton, &QPushButton::clicked, panel, [this]() {
    const QString path = this->Host ? AskSavePath(*this->Host, QStringLiteral("Save script"),
                                                  QStringLiteral("PVG sketch script (*.json)"))
                                    : QString();
    QString error;
    if (!path.isEmpty() && !this->saveScript(path, &error))
    {
      QMessageBox::warning(this->Panel, QStringLiteral("Sketch"), error);
    }
  });
}

void SketchWorkflow::activate(StudioHost& host)
{
  this->Host = &host;
  // The canvas is the model's own view: the opened volume (if any) goes away meanwhile.
  vtkRenderWindow* window = host.view()->renderWindow();
  window->RemoveRenderer(host.scene().renderer());
  window->AddRenderer(this->Main);
  if (this->UseNPR)
  {
    this->NPR->SetRenderer(this->Main); // once Main is in the window: it adds its line overlay
  }
  this->Style->ClearStroke();
  this->show();
}

void SketchWorkflow::deactivate(StudioHost& host)
{
  this->Turn->finish();
  this->Style->ClearStroke();
  vtkRenderWindow* window = host.view()->renderWindow();
  if (this->UseNPR)
  {
    this->NPR->SetRenderer(nullptr);
  }
  window->RemoveRenderer(this->Main);
  window->AddRenderer(host.scene().renderer());
  this->Host = nullptr;
}

bool SketchWorkflow::runArguments(StudioHost& host, const WorkflowArguments& arguments,
                                  QString* error)
{
  // --script: replayed through the buttons and strokes, and recorded again.
  const auto script = arguments.find(QStringLiteral("--script"));
  if (script != arguments.end() && !this->replayScript(script->second.last(), error))
  {
    return false;
  }
  // --save-script: what was recorded, when the studio quits (at once in --screenshot mode).
  const auto save = arguments.find(QStringLiteral("--save-script"));
  if (save == arguments.end())
  {
    return true;
  }
  const QString path = save->second.last();
  if (host.batchMode())
  {
    return this->saveScript(path, error);
  }
  QObject::connect(qApp, &QCoreApplication::aboutToQuit, [this, path]() {
    QString why;
    if (!this->saveScript(path, &why))
    {
      std::cerr << "pvg-studio: " << why.toStdString() << std::endl;
    }
  });
  return true;
}

bool SketchWorkflow::replayScript(const QString& path, QString* error)
{
  if (!this->Host)
  {
    return Fail(error, QStringLiteral("the sketch workflow is not active"));
  }
  SketchScript script;
  try
  {
    script = ReadSketchScript(path.toStdString());
  }
  catch (const std::exception& e)
  {
    return this->fail(ErrorText(e), error);
  }
  if (!this->replayScript(script, path, error))
  {
    return false;
  }
  this->SavedOperations = this->Record.Operations.size(); // all of it is in the file
  this->status(
    QStringLiteral("Replayed %1 operations of %2").arg(script.Operations.size()).arg(path));
  return true;
}

bool SketchWorkflow::replayScript(const SketchScript& script, const QString& source, QString* error)
{
  if (!this->Host)
  {
    return Fail(error, QStringLiteral("the sketch workflow is not active"));
  }
  this->Animate = false;
  this->newModel(script.Size);
  bool ok = true;
  for (std::size_t i = 0; i < script.Operations.size() && ok; ++i)
  {
    QString why;
    ok = this->replay(script.Operations[i], &why);
    if (!ok)
    {
      why.remove(QStringLiteral("Sketch: "));
      this->fail(QStringLiteral("%1: operation %2 (%3): %4")
                   .arg(source)
                   .arg(i + 1)
                   .arg(QString::fromStdString(script.Operations[i].Op), why),
                 error);
    }
  }
  this->Animate = true;
  return ok;
}

QJsonObject SketchWorkflow::sessionState() const
{
  if (this->Record.Operations.empty())
  {
    return {};
  }
  QJsonObject state;
  state.insert(QStringLiteral("script"), QString::fromStdString(FormatSketchScript(this->Record)));
  state.insert(QStringLiteral("saved"), static_cast<qint64>(this->SavedOperations));
  return state;
}

bool SketchWorkflow::restoreSession(StudioHost&, const QJsonObject& state, QString* error)
{
  SketchScript script;
  try
  {
    script = ParseSketchScript(state.value(QStringLiteral("script")).toString().toStdString(),
                               "the session's sketch script");
  }
  catch (const std::exception& e)
  {
    return this->fail(ErrorText(e), error);
  }
  if (!this->replayScript(script, QStringLiteral("the session's sketch script"), error))
  {
    return false;
  }
  // What had not been saved before the crash is still unsaved.
  const auto saved =
    static_cast<std::size_t>(std::max<qint64>(0, state.value(QStringLiteral("saved")).toInteger()));
  this->SavedOperations = std::min(saved, this->Record.Operations.size());
  this->status(QStringLiteral("Restored %1 sketch operations").arg(script.Operations.size()));
  return true;
}

bool SketchWorkflow::saveScript(const QString& path, QString* error)
{
  try
  {
    AtomicFile file(path.toStdString());
    {
      std::ofstream out(file.TemporaryPath(), std::ios::binary);
      out << FormatSketchScript(this->Record);
      if (!out.good())
      {
        throw Error(path.toStdString() + ": cannot write the script");
      }
    }
    file.Commit();
  }
  catch (const std::exception& e)
  {
    return this->fail(ErrorText(e), error);
  }
  this->SavedOperations = this->Record.Operations.size();
  this->status(
    QStringLiteral("Saved %1 operations to %2").arg(this->Record.Operations.size()).arg(path));
  return true;
}

bool SketchWorkflow::exportSurface(const QString& path, QString* error)
{
  try
  {
    WriteMesh(path.toStdString(), this->Model->GetSurface());
  }
  catch (const std::exception& e)
  {
    return this->fail(ErrorText(e), error);
  }
  this->status(QStringLiteral("Exported the surface to %1").arg(path));
  return true;
}

namespace
{
void CheckScriptName(const QString& option, const QString& value)
{
  if (!value.endsWith(QStringLiteral(".json"), Qt::CaseInsensitive))
  {
    throw InputError(option.toStdString() + ": '" + value.toStdString() +
                     "' must name a sketch script .json file");
  }
}

const StudioWorkflowRegistration Registration({
  QStringLiteral("sketch"),
  QStringLiteral("Sketch"),
  QStringLiteral("volumetric sketch modeling on a canvas of its own (chapter 3; needs no FILE)"),
  30,
  StudioStartData::Nothing,
  false,
  false,
  { { QStringLiteral("--script"), QStringLiteral("FILE"),
      QStringLiteral("replay a sketch script (pvg sketch's JSON) as if it had been drawn"), false,
      [](const QString& value) { CheckScriptName(QStringLiteral("--script"), value); } },
    { QStringLiteral("--save-script"), QStringLiteral("OUT"),
      QStringLiteral("write what the workflow recorded to OUT (JSON) when the studio\n"
                     "quits (after the screenshot with --screenshot)"),
      false,
      [](const QString& value) { CheckScriptName(QStringLiteral("--save-script"), value); } } },
  {},
  []() { return std::make_unique<SketchWorkflow>(); },
});
}
}
