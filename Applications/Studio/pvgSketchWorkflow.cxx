// The sketch core reaches vtkSMPTools and TBB, whose headers use the name `emit`: they must
// come before any Qt header defines it as a macro.
#include "pvgSketchCut.h"
#include "pvgSketchExtrude.h"
#include "pvgSketchScript.h"
#include "vtkPVGSketchModel.h"
#include "vtkPVGSketchNPRScene.h"

#include "pvgSketchWorkflow.h"

#include "pvgAtomicFile.h"
#include "pvgCamera.h"
#include "pvgCameraTurn.h"
#include "pvgError.h"
#include "pvgMeshIO.h"
#include "pvgQVTKOpenGLWidget.h"
#include "pvgStrokeGeometry.h"
#include "pvgStudioScene.h"
#include "pvgWorkflowPanel.h"
#include "vtkPVGInteractorStyleStroke.h"
#include "vtkPVGStroke.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QTimer>
#include <QVBoxLayout>

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkOutlineSource.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPropPicker.h>
#include <vtkProperty.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <fstream>
#include <vector>

namespace pvg
{
namespace
{
QString Q(const std::string& text)
{
  return QString::fromStdString(OneLine(text));
}

/// The canvas camera of the shipped scripts (Data/Sketch): the cube seen down -z, parallel.
void DefaultCanvasCamera(vtkCamera* camera)
{
  camera->SetPosition(0.0, 0.0, 5.0);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(1.2);
}

/// Width of a stroke's bounding box in pixels: a jiggled click is not a stroke.
double Extent(const Stroke& stroke)
{
  if (stroke.Points.empty())
  {
    return 0.0;
  }
  double lo[2] = { stroke.Points[0][0], stroke.Points[0][1] }, hi[2] = { lo[0], lo[1] };
  for (const auto& p : stroke.Points)
  {
    for (int a = 0; a < 2; ++a)
    {
      lo[a] = std::min(lo[a], p[a]);
      hi[a] = std::max(hi[a], p[a]);
    }
  }
  return std::max(hi[0] - lo[0], hi[1] - lo[1]);
}
}

struct SketchWorkflow::Private
{
  StudioHost* Host = nullptr;
  vtkNew<vtkPVGInteractorStyleStroke> Style;
  vtkNew<vtkPVGSketchModel> Model;
  vtkNew<vtkRenderer> Main; // replaces the scene's renderer while the mode is active
  // The display: NPR lines (Owada's look) unless PVG_STUDIO_SKETCH_PLAIN is set, when plain
  // surfaces are drawn (active opaque, deactivated translucent).
  const bool UseNPR = !qEnvironmentVariableIsSet("PVG_STUDIO_SKETCH_PLAIN");
  vtkNew<vtkPVGSketchNPRScene> NPR;
  vtkNew<vtkActor> ActiveActor;
  vtkNew<vtkActor> HiddenActor;
  vtkNew<vtkActor> Outline;
  vtkNew<vtkPropPicker> Picker;
  std::unique_ptr<CameraTurn> Turn;
  QMetaObject::Connection PanelGone;

  SketchScript Record;          // what the person did, replayable by `pvg sketch`
  std::vector<Stroke> Contours; // closed strokes drawn since the last operation
  std::vector<Stroke> Taken;    // the contours taken by Extrude/Sweep, waiting for the 2nd stroke
  bool WaitingSecond = false;
  bool Animate = true;          // off while a script replays
  bool DrawingStarted = false;  // the interaction that ends was a left-button drawing
  bool Pierce = false;           // the panel's "Dig through", or the replayed operation's
  double WallVoxels = 4.0;

  // Panel (owned by the dock once created).
  QWidget* Panel = nullptr;
  QComboBox* SizeBox = nullptr;
  QPushButton* ExtrudeButton = nullptr;
  QPushButton* CreateButton = nullptr;
  QPushButton* UndoButton = nullptr;
  QPushButton* RedoButton = nullptr;
  QPushButton* ReactivateButton = nullptr;
  QCheckBox* PierceBox = nullptr;
  QLabel* Figures = nullptr;
  QLabel* Next = nullptr;
  QString LastDirectory;

  void render()
  {
    if (this->Host)
    {
      this->Main->ResetCameraClippingRange();
      this->Host->requestRender();
    }
  }

  void status(const QString& message)
  {
    if (this->Host)
    {
      this->Host->showStatus(message);
    }
  }

  bool fail(const QString& message, QString* error)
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
  void turnTo(vtkCamera* target)
  {
    this->Turn->start(this->Main->GetActiveCamera(), target, this->Animate ? 0.5 : 0.0);
  }

  /// The code path of every change: runs, records, shows. The model is unchanged on failure.
  bool run(const SketchOperation& operation, QString* error)
  {
    SketchOutcome outcome;
    try
    {
      QApplication::setOverrideCursor(Qt::WaitCursor);
      outcome = RunSketchOperation(this->Model->GetModel(), operation);
      QApplication::restoreOverrideCursor();
    }
    catch (const std::exception& e)
    {
      QApplication::restoreOverrideCursor();
      return this->fail(QStringLiteral("Sketch: %1").arg(Q(e.what())), error);
    }
    this->Record.Operations.push_back(operation);
    this->Contours.clear();
    this->Style->ClearStroke();
    this->show();
    QString what = QString::fromStdString(operation.Op);
    if (!outcome.Detail.empty() && outcome.Detail != operation.Op)
    {
      what += QStringLiteral(" (%1)").arg(QString::fromStdString(outcome.Detail));
    }
    this->status(QStringLiteral("%1: %2 voxels changed").arg(what).arg(outcome.Changed));
    return true;
  }

  /// Shows the model's surfaces and the panel's state.
  void show()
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

  void updatePanel()
  {
    if (!this->Panel)
    {
      return;
    }
    const int size = this->Model->GetSize();
    // (A "%1" followed by "³" would read as placeholder 13: the size goes in on its own.)
    this->Figures->setText(QString::number(size) +
      QStringLiteral("\u00b3 voxels\n%1 active, %2 deactivated\n%3 undo steps, %4 operations recorded")
                             .arg(this->Model->GetNumberOfActiveVoxels())
                             .arg(this->Model->GetNumberOfDeactivatedVoxels())
                             .arg(this->Model->GetNumberOfUndoSteps())
                             .arg(this->Record.Operations.size()));
    QString next;
    if (this->WaitingSecond)
    {
      next = QStringLiteral("Next stroke: the silhouette (from one end of the contour to the "
                            "other: extrusion; around it: loop) or a sweep path.");
    }
    else if (!this->Contours.empty())
    {
      next = QStringLiteral("%1 contour(s) drawn: press Create or Extrude/Sweep, or draw more.")
               .arg(this->Contours.size());
    }
    else
    {
      next = QStringLiteral("Draw a closed contour, or an open stroke across the model to cut.");
    }
    this->Next->setText(next);
    this->CreateButton->setEnabled(!this->Contours.empty() && !this->WaitingSecond);
    this->ExtrudeButton->setEnabled(this->WaitingSecond || !this->Contours.empty());
    this->ExtrudeButton->setText(
      this->WaitingSecond ? QStringLiteral("Cancel extrude/sweep") : QStringLiteral("Extrude/Sweep"));
    this->UndoButton->setEnabled(this->Model->CanUndo());
    this->RedoButton->setEnabled(this->Model->CanRedo());
    this->ReactivateButton->setEnabled(this->Model->GetNumberOfDeactivatedVoxels() > 0);
    const int index = this->SizeBox->findData(size);
    if (index >= 0)
    {
      this->SizeBox->setCurrentIndex(index);
    }
  }

  // --- the buttons -----------------------------------------------------------------------

  /// New: an empty model. At another size the recording starts again (a script has one size).
  void newModel(int size)
  {
    this->Turn->finish();
    this->Contours.clear();
    this->Taken.clear();
    this->WaitingSecond = false;
    this->Style->ClearStroke();
    if (size != this->Model->GetSize() || this->Record.Operations.empty())
    {
      this->Model->Initialize(size);
      this->Record = SketchScript{};
      this->Record.Size = size;
      this->show();
      this->status(QStringLiteral("New model of %1 x %1 x %1 voxels").arg(size));
      return;
    }
    SketchOperation operation;
    operation.Op = "new";
    this->run(operation, nullptr);
  }

  bool create(QString* error)
  {
    if (this->WaitingSecond)
    {
      return this->fail(QStringLiteral("Sketch: draw the second stroke of the extrusion first"), error);
    }
    if (this->Contours.empty())
    {
      return this->fail(QStringLiteral("Sketch: create: draw closed contours first"), error);
    }
    SketchOperation operation;
    operation.Op = "create";
    operation.Strokes = this->Contours;
    return this->run(operation, error);
  }

  /// Extrude/Sweep: takes the contours and turns the view so they are seen edge-on; pressed
  /// while waiting for the second stroke, it cancels.
  bool extrudeSweep(QString* error)
  {
    if (this->WaitingSecond)
    {
      this->WaitingSecond = false;
      this->Taken.clear();
      this->updatePanel();
      this->status(QStringLiteral("Extrude/sweep cancelled"));
      return true;
    }
    if (this->Contours.empty())
    {
      return this->fail(
        QStringLiteral("Sketch: extrude/sweep: draw a closed contour on the model first"), error);
    }
    this->Taken = this->Contours;
    this->Contours.clear();
    this->WaitingSecond = true;
    this->Style->ClearStroke();
    // From the view the contour was drawn over, whatever the view did since: edge-on.
    vtkNew<vtkCamera> target;
    ApplyCamera(this->Taken.back().Camera, target);
    target->Azimuth(90.0);
    target->OrthogonalizeViewUp();
    this->turnTo(target);
    this->updatePanel();
    this->status(QStringLiteral("Draw the silhouette or the sweep path"));
    return true;
  }

  bool history(const std::string& op, QString* error)
  {
    SketchOperation operation;
    operation.Op = op;
    this->WaitingSecond = false;
    this->Taken.clear();
    return this->run(operation, error);
  }

  // --- the strokes -----------------------------------------------------------------------

  /// A stroke drawn (or replayed). `forced` ("" reads the gesture) names the operation.
  bool stroke(const Stroke& stroke, const std::string& forced, QString* error)
  {
    if (this->WaitingSecond)
    {
      return this->second(stroke, forced, error);
    }
    if (forced == "contour" || (forced.empty() && stroke.IsClosed()))
    {
      this->Contours.push_back(stroke);
      this->updatePanel();
      this->status(QStringLiteral("Contour %1: press Create or Extrude/Sweep").arg(this->Contours.size()));
      return true;
    }
    std::string op = forced;
    if (op.empty())
    {
      op = DetectEndCorner(stroke.Points).Found ? "deactivate" : "cut";
    }
    SketchOperation operation;
    operation.Op = op;
    operation.First = stroke;
    if (!this->run(operation, error))
    {
      return false;
    }
    // Face the cut face (section 3.3.5).
    try
    {
      const Stroke body = op == "deactivate" ? ReadDeactivateGesture(stroke).Body : stroke;
      vtkNew<vtkCamera> target;
      ApplyCamera(CameraFacingCut(body), target);
      this->turnTo(target);
    }
    catch (const std::exception&)
    {
      // The cut is done; the view just stays.
    }
    return true;
  }

  /// The second stroke of an extrusion or a sweep.
  bool second(const Stroke& stroke, const std::string& forced, QString* error)
  {
    std::string op = forced;
    if (op.empty())
    {
      if (stroke.IsClosed())
      {
        op = "extrude"; // loop extrusion
      }
      else
      {
        try
        {
          const ContourFrame frame = FrameContour(
            this->Model->GetModel().Grid(), this->Taken, stroke.Camera, "extrude/sweep");
          op = EndsNearContour(frame, stroke) ? "extrude" : "sweep";
        }
        catch (const std::exception& e)
        {
          return this->fail(QStringLiteral("Sketch: %1 (draw again, or press Cancel)").arg(Q(e.what())), error);
        }
      }
    }
    SketchOperation operation;
    operation.Op = op;
    if (op == "extrude")
    {
      operation.First = this->Taken.back();
      operation.Second = stroke;
      operation.Pierce = this->Pierce;
      operation.WallVoxels = this->WallVoxels;
    }
    else
    {
      operation.Strokes = this->Taken;
      operation.First = stroke;
    }
    if (!this->run(operation, error))
    {
      return false;
    }
    this->WaitingSecond = false;
    this->Taken.clear();
    this->updatePanel();
    return true;
  }

  vtkActor* surfaceActor() { return this->UseNPR ? this->NPR->GetSurfaceActor() : this->ActiveActor.Get(); }

  /// A click: on empty space it reactivates.
  void click(int x, int y)
  {
    if (this->WaitingSecond || this->Model->GetNumberOfDeactivatedVoxels() == 0)
    {
      return;
    }
    if (this->Picker->Pick(x, y, 0.0, this->Main) && this->Picker->GetActor() == this->surfaceActor())
    {
      return;
    }
    this->history("reactivate", nullptr);
  }

  static void OnStroke(vtkObject*, unsigned long, void* clientData, void*)
  {
    auto* self = static_cast<Private*>(clientData);
    const Stroke stroke = self->Style->GetStroke()->GetStroke();
    if (Extent(stroke) < 4.0)
    {
      self->Style->ClearStroke();
      return;
    }
    self->Turn->finish();
    self->stroke(stroke, "", nullptr);
  }

  static void OnInteraction(vtkObject*, unsigned long event, void* clientData, void*)
  {
    auto* self = static_cast<Private*>(clientData);
    if (event == vtkCommand::StartInteractionEvent)
    {
      self->DrawingStarted = self->Style->IsDrawing();
      return;
    }
    // EndInteractionEvent: a drawing of fewer than 2 points is a click.
    if (self->DrawingStarted && self->Style->GetStroke()->GetNumberOfPoints() < 2 &&
      self->Style->GetInteractor())
    {
      const int* p = self->Style->GetInteractor()->GetEventPosition();
      const int x = p[0], y = p[1];
      // After the style has finished with the release.
      QTimer::singleShot(0, [self, x, y]() { self->click(x, y); });
    }
    self->DrawingStarted = false;
  }

  /// Looks at the model as the person who drew the stroke did.
  void takeCamera(const Stroke& stroke)
  {
    this->Turn->finish();
    ApplyCamera(stroke.Camera, this->Main->GetActiveCamera());
  }

  /// One operation of a script, through the paths of the buttons and the strokes.
  bool replay(const SketchOperation& operation, QString* error)
  {
    const std::string& op = operation.Op;
    if (op == "create")
    {
      for (const Stroke& contour : operation.Strokes)
      {
        this->takeCamera(contour);
        this->stroke(contour, "contour", error);
      }
      return this->create(error);
    }
    if (op == "extrude" || op == "sweep")
    {
      const std::vector<Stroke> contours =
        op == "extrude" ? std::vector<Stroke>{ operation.First } : operation.Strokes;
      for (const Stroke& contour : contours)
      {
        this->takeCamera(contour);
        this->stroke(contour, "contour", error);
      }
      this->Pierce = operation.Pierce;
      this->WallVoxels = operation.WallVoxels;
      if (!this->extrudeSweep(error))
      {
        return false;
      }
      const Stroke& second = op == "extrude" ? operation.Second : operation.First;
      this->takeCamera(second);
      const bool ok = this->stroke(second, op, error);
      this->WallVoxels = 4.0;
      this->Pierce = this->PierceBox && this->PierceBox->isChecked();
      return ok;
    }
    if (op == "cut" || op == "deactivate")
    {
      this->takeCamera(operation.First);
      return this->stroke(operation.First, op, error);
    }
    if (op == "new")
    {
      this->newModel(this->Model->GetSize());
      return true;
    }
    return this->history(op, error); // undo, redo, reactivate
  }
};

SketchWorkflow::SketchWorkflow()
  : d(std::make_unique<Private>())
{
  d->Turn = std::make_unique<CameraTurn>([this]() { d->render(); });
  d->Record.Size = d->Model->GetSize();

  vtkNew<vtkCallbackCommand> onStroke;
  onStroke->SetCallback(&Private::OnStroke);
  onStroke->SetClientData(d.get());
  d->Style->AddObserver(vtkPVGInteractorStyleStroke::StrokeCompletedEvent, onStroke);
  vtkNew<vtkCallbackCommand> onInteraction;
  onInteraction->SetCallback(&Private::OnInteraction);
  onInteraction->SetClientData(d.get());
  d->Style->AddObserver(vtkCommand::StartInteractionEvent, onInteraction);
  d->Style->AddObserver(vtkCommand::EndInteractionEvent, onInteraction);

  // Plain surfaces: the active model opaque, the deactivated part translucent and unpickable
  // (clicks through it reach empty space: reactivate).
  vtkNew<vtkPolyDataMapper> activeMapper;
  activeMapper->ScalarVisibilityOff();
  d->ActiveActor->SetMapper(activeMapper);
  d->ActiveActor->GetProperty()->SetColor(0.93, 0.80, 0.62);
  d->ActiveActor->GetProperty()->SetSpecular(0.25);
  d->ActiveActor->GetProperty()->SetSpecularPower(30.0);
  vtkNew<vtkPolyDataMapper> hiddenMapper;
  hiddenMapper->ScalarVisibilityOff();
  d->HiddenActor->SetMapper(hiddenMapper);
  d->HiddenActor->GetProperty()->SetColor(0.55, 0.65, 0.80);
  d->HiddenActor->GetProperty()->SetOpacity(0.25);
  d->HiddenActor->PickableOff();
  d->HiddenActor->VisibilityOff();
  // The canvas: a faint outline of the model's cube [-1, 1]^3.
  vtkNew<vtkOutlineSource> cube;
  cube->SetBounds(-1, 1, -1, 1, -1, 1);
  vtkNew<vtkPolyDataMapper> outlineMapper;
  outlineMapper->SetInputConnection(cube->GetOutputPort());
  d->Outline->SetMapper(outlineMapper);
  d->Outline->GetProperty()->SetColor(0.72, 0.72, 0.70);
  d->Outline->GetProperty()->LightingOff();
  d->Outline->PickableOff();

  d->Main->SetBackground(0.80, 0.84, 0.89); // the NPR surface is near white
  if (d->UseNPR)
  {
    d->NPR->SetModel(d->Model);
  }
  else
  {
    d->Main->AddActor(d->ActiveActor);
    d->Main->AddActor(d->HiddenActor);
  }
  d->Main->AddActor(d->Outline);
  DefaultCanvasCamera(d->Main->GetActiveCamera());
  d->Picker->PickFromListOn();
  d->Picker->AddPickList(d->surfaceActor());
}

SketchWorkflow::~SketchWorkflow()
{
  QObject::disconnect(d->PanelGone);
  d->Turn->finish();
  d->Style->RemoveAllObservers();
}

QString SketchWorkflow::workflowName()
{
  return QStringLiteral("Sketch");
}

vtkInteractorObserver* SketchWorkflow::interactorStyle()
{
  return d->Style;
}

QWidget* SketchWorkflow::createPanel(QWidget* parent)
{
  QVBoxLayout* layout = nullptr;
  QWidget* panel = CreateWorkflowPanel(parent, QStringLiteral("SketchPanel"), QStringLiteral(
    "<b>Left</b> drag draws: closed contours, then <b>Create</b> or <b>Extrude/Sweep</b>; "
    "an open stroke across the model cuts, one ending in a sharp corner deactivates. "
    "Click on empty space to reactivate. <b>Right</b> drag rotates, wheel zooms."), layout);

  auto* model = new QGroupBox(QStringLiteral("Model"), panel);
  auto* grid = new QGridLayout(model);
  d->SizeBox = new QComboBox(model);
  d->SizeBox->setObjectName(QStringLiteral("SketchSize"));
  d->SizeBox->addItem(QStringLiteral("128\u00b3"), 128);
  d->SizeBox->addItem(QStringLiteral("256\u00b3"), 256);
  d->SizeBox->setCurrentIndex(1);
  auto* newButton = new QPushButton(QStringLiteral("New"), model);
  d->CreateButton = new QPushButton(QStringLiteral("Create"), model);
  d->ExtrudeButton = new QPushButton(QStringLiteral("Extrude/Sweep"), model);
  d->UndoButton = new QPushButton(QStringLiteral("Undo"), model);
  d->RedoButton = new QPushButton(QStringLiteral("Redo"), model);
  d->ReactivateButton = new QPushButton(QStringLiteral("Reactivate"), model);
  d->PierceBox = new QCheckBox(QStringLiteral("Dig through (pierce)"), model);
  d->PierceBox->setToolTip(QStringLiteral(
    "Let a dig go through the far wall; off, it stops 4 voxels short of it"));
  d->CreateButton->setToolTip(QStringLiteral("Inflate the closed contours drawn since the last operation"));
  d->ExtrudeButton->setToolTip(QStringLiteral(
    "Take the contours, turn the view edge-on, then draw the silhouette or sweep path"));
  d->UndoButton->setToolTip(QStringLiteral("Ctrl+Z"));
  d->RedoButton->setToolTip(QStringLiteral("Ctrl+Shift+Z"));
  grid->addWidget(d->SizeBox, 0, 0);
  grid->addWidget(newButton, 0, 1);
  grid->addWidget(d->CreateButton, 1, 0);
  grid->addWidget(d->ExtrudeButton, 1, 1);
  grid->addWidget(d->UndoButton, 2, 0);
  grid->addWidget(d->RedoButton, 2, 1);
  grid->addWidget(d->ReactivateButton, 3, 0);
  grid->addWidget(d->PierceBox, 4, 0, 1, 2);
  layout->addWidget(model);

  auto* state = new QGroupBox(QStringLiteral("State"), panel);
  auto* form = new QVBoxLayout(state);
  d->Figures = new QLabel(state);
  d->Figures->setTextInteractionFlags(Qt::TextSelectableByMouse);
  d->Next = new QLabel(state);
  d->Next->setWordWrap(true);
  form->addWidget(d->Figures);
  form->addWidget(d->Next);
  layout->addWidget(state);

  auto* exportButton = new QPushButton(QStringLiteral("Export surface..."), panel);
  auto* saveButton = new QPushButton(QStringLiteral("Save script..."), panel);
  saveButton->setToolTip(QStringLiteral("Everything done since New, replayable with pvg sketch"));
  layout->addWidget(exportButton);
  layout->addWidget(saveButton);
  layout->addStretch(1);

  auto* undo = new QAction(QStringLiteral("Undo"), panel);
  undo->setShortcut(QKeySequence(QStringLiteral("Ctrl+Z")));
  undo->setShortcutContext(Qt::WindowShortcut);
  auto* redo = new QAction(QStringLiteral("Redo"), panel);
  redo->setShortcuts(
    { QKeySequence(QStringLiteral("Ctrl+Shift+Z")), QKeySequence(QStringLiteral("Ctrl+Y")) });
  redo->setShortcutContext(Qt::WindowShortcut);
  panel->addAction(undo);
  panel->addAction(redo);

  QObject::connect(undo, &QAction::triggered, panel, [this]() { d->history("undo", nullptr); });
  QObject::connect(redo, &QAction::triggered, panel, [this]() { d->history("redo", nullptr); });
  QObject::connect(d->UndoButton, &QPushButton::clicked, panel, [this]() { d->history("undo", nullptr); });
  QObject::connect(d->RedoButton, &QPushButton::clicked, panel, [this]() { d->history("redo", nullptr); });
  QObject::connect(d->ReactivateButton, &QPushButton::clicked, panel,
    [this]() { d->history("reactivate", nullptr); });
  QObject::connect(newButton, &QPushButton::clicked, panel,
    [this]() { d->newModel(d->SizeBox->currentData().toInt()); });
  QObject::connect(d->PierceBox, &QCheckBox::toggled, panel, [this](bool on) { d->Pierce = on; });
  QObject::connect(d->CreateButton, &QPushButton::clicked, panel, [this]() { d->create(nullptr); });
  QObject::connect(d->ExtrudeButton, &QPushButton::clicked, panel, [this]() { d->extrudeSweep(nullptr); });
  QObject::connect(exportButton, &QPushButton::clicked, panel, [this]() {
    QString filter;
    QString path = QFileDialog::getSaveFileName(d->Panel, QStringLiteral("Export surface"),
      d->LastDirectory, QStringLiteral("VTK polydata (*.vtp);;STL (*.stl);;OBJ (*.obj)"), &filter);
    if (path.isEmpty())
    {
      return;
    }
    if (QFileInfo(path).suffix().isEmpty())
    {
      path += filter.contains("stl") ? ".stl" : filter.contains("obj") ? ".obj" : ".vtp";
    }
    QString error;
    if (!this->exportSurface(path, &error))
    {
      QMessageBox::warning(d->Panel, QStringLiteral("Sketch"), error);
    }
    d->LastDirectory = QFileInfo(path).absolutePath();
  });
  QObject::connect(saveButton, &QPushButton::clicked, panel, [this]() {
    QString path = QFileDialog::getSaveFileName(d->Panel, QStringLiteral("Save script"),
      d->LastDirectory, QStringLiteral("PVG sketch script (*.json)"));
    if (path.isEmpty())
    {
      return;
    }
    if (!path.endsWith(QStringLiteral(".json"), Qt::CaseInsensitive))
    {
      path += QStringLiteral(".json");
    }
    QString error;
    if (!this->saveScript(path, &error))
    {
      QMessageBox::warning(d->Panel, QStringLiteral("Sketch"), error);
    }
    d->LastDirectory = QFileInfo(path).absolutePath();
  });
  d->PanelGone = QObject::connect(panel, &QObject::destroyed, [this]() {
    d->Panel = nullptr;
    d->PierceBox = nullptr;
  });

  d->Panel = panel;
  d->updatePanel();
  return panel;
}

void SketchWorkflow::activate(StudioHost& host)
{
  d->Host = &host;
  // The canvas is the model's own view: the opened volume (if any) goes away meanwhile.
  vtkRenderWindow* window = host.view()->renderWindow();
  window->RemoveRenderer(host.scene().renderer());
  window->AddRenderer(d->Main);
  if (d->UseNPR)
  {
    d->NPR->SetRenderer(d->Main); // once Main is in the window: it adds its line overlay
  }
  d->Style->ClearStroke();
  d->show();
}

void SketchWorkflow::deactivate(StudioHost& host)
{
  d->Turn->finish();
  d->Style->ClearStroke();
  vtkRenderWindow* window = host.view()->renderWindow();
  if (d->UseNPR)
  {
    d->NPR->SetRenderer(nullptr);
  }
  window->RemoveRenderer(d->Main);
  window->AddRenderer(host.scene().renderer());
  d->Host = nullptr;
}

bool SketchWorkflow::replayScript(const QString& path, QString* error)
{
  if (!d->Host)
  {
    if (error)
    {
      *error = QStringLiteral("the sketch workflow is not active");
    }
    return false;
  }
  SketchScript script;
  try
  {
    script = ReadSketchScript(path.toStdString());
  }
  catch (const std::exception& e)
  {
    return d->fail(Q(e.what()), error);
  }
  d->Animate = false;
  d->newModel(script.Size);
  bool ok = true;
  for (std::size_t i = 0; i < script.Operations.size() && ok; ++i)
  {
    QString why;
    ok = d->replay(script.Operations[i], &why);
    if (!ok)
    {
      why.remove(QStringLiteral("Sketch: "));
      d->fail(QStringLiteral("%1: operation %2 (%3): %4")
                .arg(path)
                .arg(i + 1)
                .arg(QString::fromStdString(script.Operations[i].Op), why),
        error);
    }
  }
  d->Animate = true;
  if (ok)
  {
    d->status(QStringLiteral("Replayed %1 operations of %2").arg(script.Operations.size()).arg(path));
  }
  return ok;
}

std::string SketchWorkflow::recordedScript() const
{
  return FormatSketchScript(d->Record);
}

bool SketchWorkflow::saveScript(const QString& path, QString* error)
{
  try
  {
    AtomicFile file(path.toStdString());
    {
      std::ofstream out(file.TemporaryPath(), std::ios::binary);
      out << this->recordedScript();
      if (!out.good())
      {
        throw Error(path.toStdString() + ": cannot write the script");
      }
    }
    file.Commit();
  }
  catch (const std::exception& e)
  {
    return d->fail(Q(e.what()), error);
  }
  d->status(QStringLiteral("Saved %1 operations to %2").arg(d->Record.Operations.size()).arg(path));
  return true;
}

bool SketchWorkflow::exportSurface(const QString& path, QString* error)
{
  try
  {
    WriteMesh(path.toStdString(), d->Model->GetSurface());
  }
  catch (const std::exception& e)
  {
    return d->fail(Q(e.what()), error);
  }
  d->status(QStringLiteral("Exported the surface to %1").arg(path));
  return true;
}

long long SketchWorkflow::activeVoxels() const
{
  return d->Model->GetNumberOfActiveVoxels();
}

long long SketchWorkflow::deactivatedVoxels() const
{
  return d->Model->GetNumberOfDeactivatedVoxels();
}
}
