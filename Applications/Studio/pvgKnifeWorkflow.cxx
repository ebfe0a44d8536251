// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The studio's Knife mode: the model, the live gestures, undo/redo and files (see
// pvgKnifeWorkflow.h; the drawing is in pvgKnifeWorkflowView.cxx).
#include "pvgKnifeWorkflow.h"

#include "pvgAtomicFile.h"
#include "pvgCamera.h"
#include "pvgError.h"
#include "pvgKnifePanel.h"
#include "pvgKnifePieces.h"
#include "pvgMeshIO.h"
#include "pvgPolyDataMesh.h"
#include "pvgQVTKOpenGLWidget.h"
#include "pvgStudioDocument.h"
#include "pvgStudioKit.h"
#include "pvgStudioRegistry.h"
#include "pvgStudioScene.h"

#include <QApplication>
#include <QCheckBox>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMessageBox>
#include <QPushButton>
#include <QTimer>

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkPolyData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkSphereSource.h>

#include <cmath>
#include <fstream>
#include <iostream>

namespace pvg
{
namespace
{
/// The model when no mesh is open: a unit sphere of 4,608 triangles.
vtkSmartPointer<vtkPolyData> DefaultModel()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(1.0);
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(50);
  sphere->Update();
  return sphere->GetOutput();
}

QString Phrase(KnifeGestures::Phase phase)
{
  switch (phase)
  {
    case KnifeGestures::Phase::Pressed:
      return QStringLiteral("Pressed on the model: release to put the knife, or hold and drag "
                            "to orient it.");
    case KnifeGestures::Phase::Orienting:
      return QStringLiteral("Orienting: the translucent plane is the knife's x-y plane.");
    case KnifeGestures::Phase::Put:
      return QStringLiteral("The knife is put: left drag moves the blade along y (turn the view "
                            "with a right drag first if y points into the screen).");
    case KnifeGestures::Phase::Moving:
      return QStringLiteral("Cutting: release to finish the cut, stop to snick.");
    case KnifeGestures::Phase::Deforming:
      return QStringLiteral("Snicked: move to turn the flap, release to keep it.");
    default:
      return QStringLiteral("Click on the model to put the knife.");
  }
}
}

KnifeWorkflow::KnifeWorkflow()
{
  vtkNew<vtkCallbackCommand> onRecorded;
  onRecorded->SetCallback(&KnifeWorkflow::OnRecorded);
  onRecorded->SetClientData(this);
  this->Style->AddObserver(vtkPVGInteractorStyleKnife::RecordedEvent, onRecorded);
  vtkNew<vtkCallbackCommand> onStroke;
  onStroke->SetCallback(&KnifeWorkflow::OnStroke);
  onStroke->SetClientData(this);
  this->Style->AddObserver(vtkPVGInteractorStyleKnife::StrokeEvent, onStroke);
  vtkNew<vtkCallbackCommand> onStrokeChanged;
  onStrokeChanged->SetCallback(&KnifeWorkflow::OnStrokeChanged);
  onStrokeChanged->SetClientData(this);
  this->Style->AddObserver(vtkPVGInteractorStyleKnife::StrokeChangedEvent, onStrokeChanged);
  this->Main->SetBackground(0.80, 0.84, 0.89);
  this->setUpActors();
}

KnifeWorkflow::~KnifeWorkflow()
{
  this->Style->RemoveAllObservers();
  delete this->Fade;
  delete this->Pause;
  delete this->Tick;
}

void KnifeWorkflow::OnRecorded(vtkObject*, unsigned long, void* clientData, void*)
{
  static_cast<KnifeWorkflow*>(clientData)->recorded();
}

void KnifeWorkflow::status(const QString& message)
{
  this->Last = message;
  if (this->Host)
  {
    this->Host->showStatus(message);
  }
  this->updatePanel();
}

void KnifeWorkflow::render()
{
  if (this->Host)
  {
    this->Main->ResetCameraClippingRange();
    this->Host->requestRender();
  }
}

bool KnifeWorkflow::startModel(QString* error)
{
  vtkSmartPointer<vtkPolyData> mesh = this->Host ? this->Host->document().mesh() : nullptr;
  this->ModelName = mesh && this->Host ? this->Host->document().path() : QStringLiteral("sphere");
  if (!mesh)
  {
    mesh = DefaultModel();
  }
  try
  {
    const std::string name = this->ModelName.toStdString();
    this->Model = std::make_unique<SolidMesh>(
      SolidMesh::FromIndexedMesh(IndexedMeshFromPolyData(mesh, name), name));
  }
  catch (const std::exception& e)
  {
    this->Model.reset();
    this->Live.reset();
    this->status(QStringLiteral("Knife: %1").arg(ErrorText(e)));
    return Fail(error, ErrorText(e));
  }
  const auto b = this->Model->Bounds();
  this->Size = std::sqrt(std::pow(b[1] - b[0], 2) + std::pow(b[3] - b[2], 2) +
                         std::pow(b[5] - b[4], 2));
  this->forgetHistory();
  this->SavedEvents = 0;
  this->Main->ResetCamera(b.data());
  if (!this->TargetName.isEmpty() && !this->setTarget(this->TargetName, error))
  {
    return false;
  }
  return this->rebuild(error);
}

/// A new live state from the recording: every event replayed (no cut is made twice: the
/// recording holds exactly the gestures of the cuts shown, and what was begun since).
bool KnifeWorkflow::rebuild(QString* error)
{
  if (!this->Model)
  {
    return Fail(error, QStringLiteral("the knife has no model"));
  }
  const KnifeScript& script = this->Style->GetScript();
  vtkRenderWindow* window = this->Host ? this->Host->view()->renderWindow() : nullptr;
  const int* size = window ? window->GetSize() : nullptr;
  const Camera start = !script.Events.empty()
    ? script.Camera
    : CameraFromVTK(this->Main->GetActiveCamera(), size ? std::max(1, size[0]) : 800,
                    size ? std::max(1, size[1]) : 600);
  this->Replaying = true;
  QString failure;
  try
  {
    this->Live.reset();
    this->Previewer.reset();
    this->Live = std::make_unique<KnifeGestures>(this->base(), start,
                                                 this->ModelName.toStdString());
    for (const KnifeEvent& e : script.Events)
    {
      this->Live->Handle(e);
    }
  }
  catch (const std::exception& e)
  {
    failure = ErrorText(e);
  }
  this->Replaying = false;
  if (!failure.isEmpty())
  {
    // Cannot happen for events that were handled once; start afresh rather than show a lie.
    this->Style->ClearScript();
    this->CutEnds.clear();
    this->Live = std::make_unique<KnifeGestures>(this->base(), start,
                                                 this->ModelName.toStdString());
    this->status(QStringLiteral("Knife: %1").arg(failure));
  }
  if (!script.Events.empty())
  {
    ApplyCamera(this->Live->View(), this->Main->GetActiveCamera());
    this->Style->SetScript(this->Style->GetScript(), this->Live->View());
  }
  KnifeOutcome live;
  if (this->Live->NumberOfCuts() > 0)
  {
    live = this->Live->Outcome();
  }
  else
  {
    KnifePiece whole;
    whole.Mesh = this->base().ToIndexedMesh();
    whole.Volume = this->base().Volume();
    live.OriginalVolume = whole.Volume;
    live.Pieces.push_back(std::move(whole));
  }
  this->Shown = this->withStages(std::move(live));
  this->ShownDiscarded = 0;
  for (const KnifePiece& piece : this->Shown.Pieces)
  {
    this->ShownDiscarded += piece.Kept ? 0 : 1;
  }
  this->showPieces(false);
  this->showKnife();
  this->updatePanel();
  this->render();
  return failure.isEmpty() || Fail(error, failure);
}

/// One event the style recorded: handed to the live gestures, then drawn.
void KnifeWorkflow::recorded()
{
  if (this->Replaying || !this->Live)
  {
    return;
  }
  const KnifeScript& script = this->Style->GetScript();
  if (script.Events.empty())
  {
    return;
  }
  const KnifeEvent event = script.Events.back();
  const std::size_t cuts = this->Live->NumberOfCuts();
  if (event.Type == KnifeEventType::Press && event.Button == KnifeButton::Left)
  {
    this->startClock();
  }
  try
  {
    BusyCursor busy;
    this->Live->Handle(event);
  }
  catch (const std::exception& e)
  {
    // The failed gesture is dropped from the recording: back to the last cut.
    const QString why = ErrorText(e);
    this->Style->TruncateScript(static_cast<int>(this->CutEnds.empty() ? 0 : this->CutEnds.back()));
    this->rebuild(nullptr);
    this->status(QStringLiteral("Knife: %1").arg(why));
    return;
  }
  if (this->Live->NumberOfCuts() > cuts)
  {
    this->CutEnds.push_back(script.Events.size());
    this->Undone.clear();
    this->Shown = this->withStages(this->Live->Outcome());
    this->Previewer.reset();
    this->showPieces(this->Animate);
    this->scoreCut();
    const KnifeCutRecord& cut = this->Shown.Cuts.back();
    this->status(QStringLiteral("Cut %1 (%2%3): %4 ms")
                   .arg(this->Shown.Cuts.size())
                   .arg(QString::fromStdString(cut.Mode))
                   .arg(cut.Deformed ? QStringLiteral(", flap turned") : QString())
                   .arg(cut.CutMs, 0, 'f', 0));
  }
  else if (this->Live->Now() == KnifeGestures::Phase::Deforming)
  {
    try
    {
      KnifeOutcome flap = this->Shown;
      std::vector<KnifePiece> pieces = this->Live->DeformationPreview();
      flap.Pieces = pieces;
      for (const KnifePiece& piece : this->Shown.Pieces)
      {
        if (!piece.Kept)
        {
          flap.Pieces.push_back(piece);
        }
      }
      std::swap(flap, this->Shown);
      this->showPieces(false);
      std::swap(flap, this->Shown);
    }
    catch (const std::exception& e)
    {
      this->status(QStringLiteral("Knife: %1").arg(ErrorText(e)));
    }
  }
  if (this->Live->Now() == KnifeGestures::Phase::Moving && event.Type == KnifeEventType::Move &&
      this->Pause)
  {
    this->Pause->start(); // the snick comes with the next move after half a second's pause
  }
  this->showKnife();
  this->updatePanel();
  this->render();
}

void KnifeWorkflow::updatePanel()
{
  if (!this->Panel)
  {
    return;
  }
  KnifePanelState state;
  state.Now = this->Live ? Phrase(this->Live->Now()) : QStringLiteral("No closed model.");
  double kept = 0.0, gone = 0.0;
  for (const KnifePiece& piece : this->Shown.Pieces)
  {
    (piece.Kept ? kept : gone) += piece.Volume;
  }
  state.Figures = QStringLiteral("Cuts: %1\nKept volume: %2\nThrown away: %3")
                    .arg(this->Shown.Cuts.size())
                    .arg(kept, 0, 'g', 6)
                    .arg(gone, 0, 'g', 6);
  if (!this->Shown.Cuts.empty())
  {
    const KnifeCutRecord& cut = this->Shown.Cuts.back();
    state.Figures += QStringLiteral("\nLast cut: %1, r = %2, path %3")
                       .arg(QString::fromStdString(cut.Mode))
                       .arg(cut.R, 0, 'g', 3)
                       .arg(cut.PathLength, 0, 'g', 3);
  }
  state.Game = this->gameFigures();
  if (!this->Last.isEmpty())
  {
    state.Figures += QStringLiteral("\n%1").arg(this->Last);
  }
  state.CanUndo = !this->CutEnds.empty() || !this->Stages.empty();
  state.CanRedo = !this->Undone.empty();
  this->Panel->showState(state);
}

QWidget* KnifeWorkflow::createPanel(QWidget* parent)
{
  auto* panel = new KnifePanel(parent);
  this->Panel = panel;
  panel->setProperty("pvgKnifeWorkflow", QVariant::fromValue<void*>(this)); // for tests
  auto undo = [this]() { this->undo(); };
  auto redo = [this]() { this->redo(); };
  AddUndoRedoShortcuts(panel, undo, redo);
  QObject::connect(panel->UndoButton, &QPushButton::clicked, panel, undo);
  QObject::connect(panel->RedoButton, &QPushButton::clicked, panel, redo);
  QObject::connect(panel->StrokeBox, &QCheckBox::toggled, panel,
                   [this](bool on) { this->Style->SetStrokeMode(on); });
  QObject::connect(panel->SaveButton, &QPushButton::clicked, panel, [this]() {
    const QString path = this->Host ? AskSavePath(*this->Host, QStringLiteral("Save knife script"),
                                                  QStringLiteral("PVG knife script (*.json)"))
                                    : QString();
    QString error;
    if (!path.isEmpty() && !this->saveScript(path, &error))
    {
      QMessageBox::warning(this->Panel, QStringLiteral("Knife"), error);
    }
  });
  QObject::connect(panel->ExportButton, &QPushButton::clicked, panel, [this]() {
    const QString path =
      this->Host ? AskSavePath(*this->Host, QStringLiteral("Export kept pieces"), MeshSaveFilters())
                 : QString();
    if (path.isEmpty())
    {
      return;
    }
    try
    {
      vtkNew<vtkPolyData> kept;
      KnifePiecesToPolyData(this->Shown, true, kept);
      WriteMesh(path.toStdString(), kept);
      this->status(QStringLiteral("Exported the kept pieces to %1").arg(path));
    }
    catch (const std::exception& e)
    {
      QMessageBox::warning(this->Panel, QStringLiteral("Knife"), ErrorText(e));
    }
  });
  this->updatePanel();
  return panel;
}

void KnifeWorkflow::activate(StudioHost& host)
{
  this->Host = &host;
  vtkRenderWindow* window = host.view()->renderWindow();
  window->RemoveRenderer(host.scene().renderer());
  window->AddRenderer(this->Main);
  if (!this->Pause)
  {
    this->Pause = new QTimer();
    this->Pause->setSingleShot(true);
    this->Pause->setInterval(500);
    QObject::connect(this->Pause, &QTimer::timeout, [this]() {
      if (this->Live && this->Live->Now() == KnifeGestures::Phase::Moving)
      {
        this->status(QStringLiteral("Paused: the next move snicks the model and turns the flap"));
      }
    });
  }
  if (!this->Model)
  {
    this->startModel(nullptr);
  }
  this->render();
}

void KnifeWorkflow::deactivate(StudioHost& host)
{
  vtkRenderWindow* window = host.view()->renderWindow();
  window->RemoveRenderer(this->Main);
  window->AddRenderer(host.scene().renderer());
  this->Host = nullptr;
}

void KnifeWorkflow::documentChanged(StudioHost& host)
{
  // The knife cuts the mesh shown: a new document starts anew.
  StudioHost* active = this->Host;
  this->Host = &host;
  this->Model.reset();
  this->Live.reset();
  if (active)
  {
    this->startModel(nullptr);
  }
  this->Host = active;
}

bool KnifeWorkflow::hasUnsavedResults() const
{
  return !this->Stages.empty() ||
    (this->Style->GetScript().Events.size() != this->SavedEvents && !this->CutEnds.empty());
}
}
