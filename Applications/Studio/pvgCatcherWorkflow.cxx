#include "pvgCatcherWorkflow.h"

#include "pvgCamera.h"
#include "pvgError.h"
#include "pvgMeshIO.h"
#include "pvgQVTKOpenGLWidget.h"
#include "pvgStudioScene.h"
#include "pvgWorkflowPanel.h"
#include "pvgVolumeIO.h"
#include "vtkPVGInteractorStyleStroke.h"
#include "vtkPVGStroke.h"
#include "vtkPVGVolumeCatcher.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QRegularExpression>
#include <QSpinBox>
#include <QVBoxLayout>

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <vector>

namespace pvg
{
namespace
{
/// Figures and data of one state of the region (one entry of the undo stack).
struct RegionState
{
  vtkSmartPointer<vtkImageData> Mask;   ///< nullptr: no region
  vtkSmartPointer<vtkPolyData> Surface; ///< nullptr: no region
  vtkSmartPointer<vtkPolyData> Path;    ///< the 3D path and constraints of the last stroke
  long long Voxels = 0;
  double MM3 = 0.0;
  double QUsed = 0.0;
  QString Timings; ///< the catcher's JSON
  QString What;    ///< "replace", "add", "subtract", "clear"
};

/// The SpinBox value that stands for automatic Q.
constexpr int AutoQ = 7;
/// Undo steps kept: a head mask is about 1 MB.
constexpr std::size_t MaxUndo = 24;

/// Restores the cursor when a synchronous run ends, however it ends.
class BusyCursor
{
public:
  BusyCursor() { QApplication::setOverrideCursor(Qt::WaitCursor); }
  ~BusyCursor() { QApplication::restoreOverrideCursor(); }
  BusyCursor(const BusyCursor&) = delete;
  BusyCursor& operator=(const BusyCursor&) = delete;
};

/// Keeps vtkErrorMacro of objects the workflow reports itself off stderr.
void SwallowVTKMessage(vtkObject*, unsigned long, void*, void*) {}

/// "{"sweep": 1.2, "silhouette": 3.4}" -> lines "sweep  1.2 ms" in the catcher's order.
QString TimingsText(const QString& json)
{
  static const QRegularExpression pair("\"([^\"]+)\"\\s*:\\s*([-+0-9.eE]+)");
  QStringList lines;
  QRegularExpressionMatchIterator it = pair.globalMatch(json);
  while (it.hasNext())
  {
    const QRegularExpressionMatch m = it.next();
    lines << QStringLiteral("%1: %2 ms")
               .arg(m.captured(1), QString::number(m.captured(2).toDouble(), 'f', 1));
  }
  return lines.join('\n');
}

QString WithExtension(QString path, const QString& filter, const QStringList& extensions)
{
  for (const QString& e : extensions)
  {
    if (path.endsWith(e, Qt::CaseInsensitive))
    {
      return path;
    }
  }
  // The filter reads "NIfTI (*.nii.gz *.nii)": take its first pattern.
  static const QRegularExpression first("\\(\\*(\\.[^ )]+)");
  const QRegularExpressionMatch m = first.match(filter);
  return path + (m.hasMatch() ? m.captured(1) : extensions.value(0));
}
}

struct CatcherWorkflow::Private
{
  CatcherWorkflow* Self = nullptr;
  StudioHost* Host = nullptr;
  vtkNew<vtkPVGInteractorStyleStroke> Style;
  vtkNew<vtkPVGVolumeCatcher> Catcher;
  vtkNew<vtkPVGStroke> LastStroke;   // the stroke run last (drawn or replayed)
  vtkNew<vtkRenderer> Overlay;       // layer 1: the region over the volume rendering
  vtkNew<vtkActor> RegionActor;
  vtkNew<vtkActor> PathActor;
  vtkNew<vtkCallbackCommand> Swallow;
  unsigned long StrokeObserver = 0;
  QMetaObject::Connection PanelGone; // the panel may outlive the workflow (the dock owns it)

  std::vector<RegionState> History{ RegionState{} }; // [0]: no region
  std::size_t Current = 0;

  // Panel (owned by the dock once created).
  QWidget* Panel = nullptr;
  QSpinBox* QBox = nullptr;
  QCheckBox* ShowPath = nullptr;
  QLabel* Voxels = nullptr;
  QLabel* MM3 = nullptr;
  QLabel* ML = nullptr;
  QLabel* QUsed = nullptr;
  QLabel* Stroke = nullptr;
  QLabel* Timings = nullptr;
  QPushButton* UndoButton = nullptr;
  QPushButton* RedoButton = nullptr;
  QPushButton* ClearButton = nullptr;
  QPushButton* SaveMask = nullptr;
  QPushButton* SaveSurface = nullptr;
  QPushButton* SaveStroke = nullptr;
  QString LastDirectory;

  static void OnStroke(vtkObject*, unsigned long, void* clientData, void*)
  {
    auto* self = static_cast<Private*>(clientData);
    QString error;
    if (!self->run(self->Style->GetStroke(), self->Style->GetSubtract(), &error) && self->Host)
    {
      self->Host->showStatus(error);
    }
  }

  // Qt folds mouse moves that come faster than the application handles them into one (on
  // X11); a stroke would lose its shape while the view renders. Every move counts while drawing.
  bool CompressionWas = true;
  bool CompressionOff = false;

  static void OnInteraction(vtkObject*, unsigned long event, void* clientData, void*)
  {
    auto* self = static_cast<Private*>(clientData);
    if (event == vtkCommand::StartInteractionEvent && self->Style->IsDrawing() &&
      !self->CompressionOff)
    {
      self->CompressionWas = QCoreApplication::testAttribute(Qt::AA_CompressHighFrequencyEvents);
      QCoreApplication::setAttribute(Qt::AA_CompressHighFrequencyEvents, false);
      self->CompressionOff = true;
    }
    else if (event == vtkCommand::EndInteractionEvent && self->CompressionOff)
    {
      QCoreApplication::setAttribute(Qt::AA_CompressHighFrequencyEvents, self->CompressionWas);
      self->CompressionOff = false;
    }
  }

  const RegionState& current() const { return this->History[this->Current]; }

  bool hasRegion() const { return this->current().Mask && this->current().Voxels > 0; }

  /// The code path of every stroke, drawn or replayed.
  bool run(vtkPVGStroke* stroke, bool subtract, QString* error)
  {
    auto fail = [error](const QString& message) {
      if (error)
      {
        *error = message;
      }
      return false;
    };
    if (!this->Host)
    {
      return fail(QStringLiteral("The volume catcher is not the active workflow"));
    }
    vtkImageData* volume = this->Host->scene().volume();
    if (!volume)
    {
      return fail(QStringLiteral("The volume catcher needs a volume: open one (File > Open)"));
    }
    if (subtract && !this->hasRegion())
    {
      return fail(QStringLiteral("Nothing to subtract from: draw around a region first"));
    }
    this->LastStroke->SetStroke(stroke->GetStroke());
    const int mode = !this->hasRegion()
      ? vtkPVGVolumeCatcher::REPLACE
      : (subtract ? vtkPVGVolumeCatcher::SUBTRACT : vtkPVGVolumeCatcher::ADD);
    this->Catcher->SetInputData(volume);
    this->Catcher->SetStroke(this->LastStroke);
    this->Catcher->SetPreset(this->Host->scene().preset());
    const int q = this->QBox ? this->QBox->value() : AutoQ;
    this->Catcher->SetQ(q <= AutoQ ? 0.0 : double(q));
    this->Catcher->SetMode(mode);
    this->Catcher->SetCurrentMask(
      mode == vtkPVGVolumeCatcher::REPLACE ? nullptr : this->current().Mask.Get());
    {
      BusyCursor busy;
      this->Catcher->Modified(); // a replayed stroke may equal the last one: run it all the same
      this->Catcher->Update();
    }
    this->Catcher->SetCurrentMask(nullptr);
    const QString message = QString::fromUtf8(this->Catcher->GetErrorMessage());
    if (!message.isEmpty())
    {
      return fail(QStringLiteral("Volume catcher: %1").arg(message));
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
    state.What = mode == vtkPVGVolumeCatcher::REPLACE
      ? QStringLiteral("replace")
      : (mode == vtkPVGVolumeCatcher::ADD ? QStringLiteral("add") : QStringLiteral("subtract"));
    this->push(std::move(state));

    const RegionState& now = this->current();
    this->Host->showStatus(QStringLiteral("Caught %1 voxels, %2 mL (%3, Q %4)")
                             .arg(now.Voxels)
                             .arg(now.MM3 / 1000.0, 0, 'f', 1)
                             .arg(now.What)
                             .arg(now.QUsed, 0, 'g', 4));
    return true;
  }

  void push(RegionState state)
  {
    this->History.resize(this->Current + 1); // a new change drops what could be redone
    this->History.push_back(std::move(state));
    while (this->History.size() > MaxUndo + 1)
    {
      this->History.erase(this->History.begin());
    }
    this->Current = this->History.size() - 1;
    this->show();
  }

  /// Shows the current state: the region's actors and the panel's figures.
  void show()
  {
    const RegionState& state = this->current();
    const bool region = state.Surface && state.Surface->GetNumberOfPoints() > 0;
    vtkPolyDataMapper::SafeDownCast(this->RegionActor->GetMapper())
      ->SetInputData(region ? state.Surface.Get() : vtkNew<vtkPolyData>().GetPointer());
    this->RegionActor->SetVisibility(region);
    const bool path = state.Path && state.Path->GetNumberOfLines() > 0 && this->ShowPath &&
      this->ShowPath->isChecked();
    if (state.Path)
    {
      vtkPolyDataMapper::SafeDownCast(this->PathActor->GetMapper())->SetInputData(state.Path);
    }
    this->PathActor->SetVisibility(path);
    this->updatePanel();
    if (this->Host)
    {
      this->Host->requestRender();
    }
  }

  void updatePanel()
  {
    if (!this->Panel)
    {
      return;
    }
    const RegionState& state = this->current();
    const bool region = this->hasRegion();
    this->Voxels->setText(region ? QString::number(state.Voxels) : QStringLiteral("-"));
    this->MM3->setText(region ? QString::number(state.MM3, 'f', 0) : QStringLiteral("-"));
    this->ML->setText(region ? QString::number(state.MM3 / 1000.0, 'f', 2) : QStringLiteral("-"));
    this->QUsed->setText(region ? QString::number(state.QUsed, 'g', 4) : QStringLiteral("-"));
    const int points = this->LastStroke->GetNumberOfPoints();
    this->Stroke->setText(
      points >= 2
        ? QStringLiteral("%1 points, %2, %3")
            .arg(points)
            .arg(this->LastStroke->IsClosed() ? QStringLiteral("closed") : QStringLiteral("open"))
            .arg(state.What.isEmpty() ? QStringLiteral("-") : state.What)
        : QStringLiteral("-"));
    this->Timings->setText(
      state.Timings.isEmpty() ? QStringLiteral("-") : TimingsText(state.Timings));
    this->UndoButton->setEnabled(this->Current > 0);
    this->RedoButton->setEnabled(this->Current + 1 < this->History.size());
    this->ClearButton->setEnabled(region);
    this->SaveMask->setEnabled(region);
    this->SaveSurface->setEnabled(region);
    this->SaveStroke->setEnabled(points >= 2);
  }

  void reset()
  {
    this->History.assign(1, RegionState{});
    this->Current = 0;
    this->LastStroke->Initialize();
    this->Style->ClearStroke();
    this->show();
  }

  void saveMask()
  {
    if (!this->hasRegion() || !this->Host)
    {
      return;
    }
    QString filter;
    const QString filters =
      QStringLiteral("NIfTI (*.nii.gz *.nii);;NRRD (*.nrrd);;MetaImage (*.mha);;VTK image (*.vti)");
    QString path = QFileDialog::getSaveFileName(
      this->Panel, QStringLiteral("Save mask"), this->LastDirectory, filters, &filter);
    if (path.isEmpty())
    {
      return;
    }
    path = WithExtension(path, filter, { ".nii.gz", ".nii", ".nrrd", ".mha", ".vti" });
    try
    {
      WriteVolume(path.toStdString(), this->current().Mask, this->Host->scene().volume());
      this->LastDirectory = QFileInfo(path).absolutePath();
      this->Host->showStatus(QStringLiteral("Saved the mask to %1").arg(path));
    }
    catch (const std::exception& e)
    {
      this->report(QString::fromStdString(OneLine(e.what())));
    }
  }

  void saveSurface()
  {
    if (!this->hasRegion() || !this->Host)
    {
      return;
    }
    QString filter;
    QString path = QFileDialog::getSaveFileName(this->Panel, QStringLiteral("Save surface"),
      this->LastDirectory, QStringLiteral("VTK polydata (*.vtp);;STL (*.stl);;OBJ (*.obj)"),
      &filter);
    if (path.isEmpty())
    {
      return;
    }
    path = WithExtension(path, filter, { ".vtp", ".stl", ".obj" });
    try
    {
      WriteMesh(path.toStdString(), this->current().Surface);
      this->LastDirectory = QFileInfo(path).absolutePath();
      this->Host->showStatus(QStringLiteral("Saved the surface to %1").arg(path));
    }
    catch (const std::exception& e)
    {
      this->report(QString::fromStdString(OneLine(e.what())));
    }
  }

  void saveStroke()
  {
    if (this->LastStroke->GetNumberOfPoints() < 2 || !this->Host)
    {
      return;
    }
    QString path = QFileDialog::getSaveFileName(this->Panel, QStringLiteral("Save stroke"),
      this->LastDirectory, QStringLiteral("PVG stroke JSON (*.json)"));
    if (path.isEmpty())
    {
      return;
    }
    if (!path.endsWith(QStringLiteral(".json"), Qt::CaseInsensitive))
    {
      path += QStringLiteral(".json");
    }
    if (this->LastStroke->Save(path.toUtf8().constData()))
    {
      this->LastDirectory = QFileInfo(path).absolutePath();
      this->Host->showStatus(QStringLiteral("Saved the stroke to %1").arg(path));
    }
    else
    {
      this->report(QString::fromUtf8(this->LastStroke->GetErrorMessage()));
    }
  }

  void report(const QString& message)
  {
    if (this->Host)
    {
      this->Host->showStatus(message);
    }
    QMessageBox::warning(this->Panel, QStringLiteral("Volume catcher"), message);
  }
};

CatcherWorkflow::CatcherWorkflow()
  : d(std::make_unique<Private>())
{
  d->Self = this;
  d->Swallow->SetCallback(SwallowVTKMessage);
  d->Catcher->AddObserver(vtkCommand::ErrorEvent, d->Swallow);
  d->Catcher->AddObserver(vtkCommand::WarningEvent, d->Swallow);
  d->LastStroke->AddObserver(vtkCommand::ErrorEvent, d->Swallow);

  vtkNew<vtkCallbackCommand> onStroke;
  onStroke->SetCallback(&Private::OnStroke);
  onStroke->SetClientData(d.get());
  d->StrokeObserver =
    d->Style->AddObserver(vtkPVGInteractorStyleStroke::StrokeCompletedEvent, onStroke);
  vtkNew<vtkCallbackCommand> onInteraction;
  onInteraction->SetCallback(&Private::OnInteraction);
  onInteraction->SetClientData(d.get());
  d->Style->AddObserver(vtkCommand::StartInteractionEvent, onInteraction);
  d->Style->AddObserver(vtkCommand::EndInteractionEvent, onInteraction);

  // The region: red, semi-opaque, front faces only, drawn over the volume (layer 1).
  vtkNew<vtkPolyDataMapper> regionMapper;
  regionMapper->ScalarVisibilityOff();
  d->RegionActor->SetMapper(regionMapper);
  vtkProperty* red = d->RegionActor->GetProperty();
  red->SetColor(0.95, 0.12, 0.08);
  red->SetOpacity(0.6);
  red->SetSpecular(0.2);
  red->SetSpecularPower(20.0);
  red->BackfaceCullingOn();
  d->RegionActor->VisibilityOff();
  vtkNew<vtkPolyDataMapper> pathMapper;
  pathMapper->ScalarVisibilityOff();
  d->PathActor->SetMapper(pathMapper);
  d->PathActor->GetProperty()->SetColor(1.0, 0.86, 0.1);
  d->PathActor->GetProperty()->SetLineWidth(2.0);
  d->PathActor->GetProperty()->SetPointSize(3.0);
  d->PathActor->GetProperty()->LightingOff();
  d->PathActor->VisibilityOff();
  d->Overlay->SetLayer(1);
  d->Overlay->InteractiveOff(); // strokes are drawn over the scene's renderer
  d->Overlay->AddActor(d->RegionActor);
  d->Overlay->AddActor(d->PathActor);
}

CatcherWorkflow::~CatcherWorkflow()
{
  QObject::disconnect(d->PanelGone);
  d->Style->RemoveAllObservers();
}

QString CatcherWorkflow::workflowName()
{
  return QStringLiteral("Volume catcher");
}

vtkInteractorObserver* CatcherWorkflow::interactorStyle()
{
  return d->Style;
}

QWidget* CatcherWorkflow::createPanel(QWidget* parent)
{
  QVBoxLayout* layout = nullptr;
  QWidget* panel = CreateWorkflowPanel(parent, QStringLiteral("CatcherPanel"), QStringLiteral(
    "Draw around a structure with the <b>left</b> button: its 3D region is caught.<br>"
    "Later strokes add; <b>Shift</b>+drag subtracts.<br>"
    "Right drag rotates, wheel zooms, middle drag pans."), layout);

  auto* settings = new QGroupBox(QStringLiteral("Segmentation"), panel);
  auto* form = new QFormLayout(settings);
  d->QBox = new QSpinBox(settings);
  d->QBox->setObjectName(QStringLiteral("CatcherQ"));
  d->QBox->setRange(AutoQ, 256);
  d->QBox->setSpecialValueText(QStringLiteral("Auto"));
  d->QBox->setValue(32); // the measured default (Documentation/volume-catcher.md)
  d->QBox->setToolTip(QStringLiteral(
    "Statistical region merging's Q: larger finds smaller regions. 32 is the measured default; Auto chooses per stroke from 8 to 256."));
  form->addRow(QStringLiteral("Q"), d->QBox);
  d->ShowPath = new QCheckBox(QStringLiteral("Show the stroke's 3D path"), settings);
  form->addRow(d->ShowPath);
  layout->addWidget(settings);

  auto* figures = new QGroupBox(QStringLiteral("Region"), panel);
  auto* grid = new QFormLayout(figures);
  auto label = [figures]() {
    auto* l = new QLabel(QStringLiteral("-"), figures);
    l->setTextInteractionFlags(Qt::TextSelectableByMouse);
    l->setWordWrap(true);
    return l;
  };
  d->Voxels = label();
  d->MM3 = label();
  d->ML = label();
  d->QUsed = label();
  d->Stroke = label();
  d->Timings = label();
  grid->addRow(QStringLiteral("Voxels"), d->Voxels);
  grid->addRow(QStringLiteral("Volume (mm\u00b3)"), d->MM3);
  grid->addRow(QStringLiteral("Volume (mL)"), d->ML);
  grid->addRow(QStringLiteral("Q used"), d->QUsed);
  grid->addRow(QStringLiteral("Last stroke"), d->Stroke);
  grid->addRow(QStringLiteral("Time"), d->Timings);
  layout->addWidget(figures);

  auto* edit = new QHBoxLayout();
  d->UndoButton = new QPushButton(QStringLiteral("Undo"), panel);
  d->RedoButton = new QPushButton(QStringLiteral("Redo"), panel);
  d->ClearButton = new QPushButton(QStringLiteral("Clear"), panel);
  d->UndoButton->setToolTip(QStringLiteral("Ctrl+Z"));
  d->RedoButton->setToolTip(QStringLiteral("Ctrl+Shift+Z"));
  d->ClearButton->setToolTip(QStringLiteral("Empty the region: the next stroke replaces"));
  edit->addWidget(d->UndoButton);
  edit->addWidget(d->RedoButton);
  edit->addWidget(d->ClearButton);
  layout->addLayout(edit);
  d->SaveMask = new QPushButton(QStringLiteral("Save mask..."), panel);
  d->SaveSurface = new QPushButton(QStringLiteral("Save surface..."), panel);
  d->SaveStroke = new QPushButton(QStringLiteral("Save stroke..."), panel);
  layout->addWidget(d->SaveMask);
  layout->addWidget(d->SaveSurface);
  layout->addWidget(d->SaveStroke);
  layout->addStretch(1);

  // Shortcuts live on the panel: active while it is shown (this workflow is active).
  auto* undo = new QAction(QStringLiteral("Undo"), panel);
  undo->setShortcut(QKeySequence(QStringLiteral("Ctrl+Z")));
  undo->setShortcutContext(Qt::WindowShortcut);
  auto* redo = new QAction(QStringLiteral("Redo"), panel);
  redo->setShortcuts(
    { QKeySequence(QStringLiteral("Ctrl+Shift+Z")), QKeySequence(QStringLiteral("Ctrl+Y")) });
  redo->setShortcutContext(Qt::WindowShortcut);
  panel->addAction(undo);
  panel->addAction(redo);

  QObject::connect(undo, &QAction::triggered, panel, [this]() { this->undo(); });
  QObject::connect(redo, &QAction::triggered, panel, [this]() { this->redo(); });
  QObject::connect(d->UndoButton, &QPushButton::clicked, panel, [this]() { this->undo(); });
  QObject::connect(d->RedoButton, &QPushButton::clicked, panel, [this]() { this->redo(); });
  QObject::connect(d->ClearButton, &QPushButton::clicked, panel, [this]() { this->clearRegion(); });
  QObject::connect(d->SaveMask, &QPushButton::clicked, panel, [this]() { d->saveMask(); });
  QObject::connect(d->SaveSurface, &QPushButton::clicked, panel, [this]() { d->saveSurface(); });
  QObject::connect(d->SaveStroke, &QPushButton::clicked, panel, [this]() { d->saveStroke(); });
  QObject::connect(d->ShowPath, &QCheckBox::toggled, panel, [this]() { d->show(); });
  // The panel goes with the dock; forget it when it is destroyed.
  d->PanelGone = QObject::connect(panel, &QObject::destroyed, [this]() {
    d->Panel = nullptr;
    d->QBox = nullptr;
    d->ShowPath = nullptr;
  });

  d->Panel = panel;
  d->updatePanel();
  return panel;
}

void CatcherWorkflow::activate(StudioHost& host)
{
  d->Host = &host;
  vtkRenderWindow* window = host.view()->renderWindow();
  if (window->GetNumberOfLayers() < 2)
  {
    window->SetNumberOfLayers(2);
  }
  d->Overlay->SetActiveCamera(host.scene().renderer()->GetActiveCamera());
  window->AddRenderer(d->Overlay);
  d->Style->ClearStroke();
  d->show();
}

void CatcherWorkflow::deactivate(StudioHost& host)
{
  d->Style->ClearStroke();
  host.view()->renderWindow()->RemoveRenderer(d->Overlay);
  d->Host = nullptr;
}

void CatcherWorkflow::dataChanged(StudioHost& host)
{
  d->Host = &host;
  // A new volume: the old region does not belong to it. Its renderer keeps its camera object.
  d->Overlay->SetActiveCamera(host.scene().renderer()->GetActiveCamera());
  d->reset();
}

bool CatcherWorkflow::catchStroke(vtkPVGStroke* stroke, bool subtract, QString* error)
{
  if (!stroke || stroke->GetNumberOfPoints() < 2)
  {
    if (error)
    {
      *error = QStringLiteral("the stroke has fewer than 2 points");
    }
    return false;
  }
  if (d->Host)
  {
    // Look at the data as the person who drew the stroke did: the overlay then lies over what
    // it was drawn on (vtkPVGStrokeRepresentation scales it to the view's size).
    vtkRenderer* renderer = d->Host->scene().renderer();
    ApplyCamera(stroke->GetStroke().Camera, renderer->GetActiveCamera());
    renderer->ResetCameraClippingRange();
    d->Style->ShowStroke(stroke, renderer, subtract);
  }
  const bool ok = d->run(stroke, subtract, error);
  if (!ok && d->Host)
  {
    d->Host->requestRender(); // the stroke stays shown, the region as it was
  }
  return ok;
}

bool CatcherWorkflow::catchStrokeFile(const QString& path, bool subtract, QString* error)
{
  vtkNew<vtkPVGStroke> stroke;
  stroke->AddObserver(vtkCommand::ErrorEvent, d->Swallow);
  if (!stroke->Load(path.toUtf8().constData()))
  {
    if (error)
    {
      *error = QString::fromUtf8(stroke->GetErrorMessage());
    }
    return false;
  }
  return this->catchStroke(stroke, subtract, error);
}

bool CatcherWorkflow::undo()
{
  if (d->Current == 0)
  {
    return false;
  }
  --d->Current;
  d->Style->ClearStroke();
  d->show();
  if (d->Host)
  {
    d->Host->showStatus(QStringLiteral("Undone"));
  }
  return true;
}

bool CatcherWorkflow::redo()
{
  if (d->Current + 1 >= d->History.size())
  {
    return false;
  }
  ++d->Current;
  d->Style->ClearStroke();
  d->show();
  if (d->Host)
  {
    d->Host->showStatus(QStringLiteral("Redone"));
  }
  return true;
}

void CatcherWorkflow::clearRegion()
{
  if (!d->hasRegion())
  {
    return;
  }
  RegionState empty;
  empty.What = QStringLiteral("clear");
  d->Style->ClearStroke();
  d->push(std::move(empty));
}

long long CatcherWorkflow::voxelCount() const
{
  return d->hasRegion() ? d->current().Voxels : 0;
}

double CatcherWorkflow::volumeMM3() const
{
  return d->hasRegion() ? d->current().MM3 : 0.0;
}
}
