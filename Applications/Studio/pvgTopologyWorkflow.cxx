#include "pvgTopologyWorkflow.h"

#include "pvgCamera.h"
#include "pvgContourGeometry.h"
#include "pvgContourStack.h"
#include "pvgError.h"
#include "pvgLabelContours.h"
#include "pvgMeshIO.h"
#include "pvgQVTKOpenGLWidget.h"
#include "pvgStackTopology.h"
#include "pvgStudioScene.h"
#include "pvgWorkflowPanel.h"
#include "pvgTopologyEnumerator.h"
#include "vtkPVGContourStackMesher.h"
#include "vtkPVGContourTopology.h"
#include "vtkPVGInteractorStyleStroke.h"
#include "vtkPVGStroke.h"

#include <QAction>
#include <QApplication>
#include <QButtonGroup>
#include <QCheckBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QVBoxLayout>

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkDataArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkImageActor.h>
#include <vtkImageData.h>
#include <vtkImageProperty.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkWeakPointer.h>

#include <algorithm>
#include <cmath>

namespace pvg
{
namespace
{
/// Height of the thumbnail strip, a fraction of the view.
constexpr double StripFraction = 0.22;
/// At least this many thumbnail slots, so one candidate does not fill the strip.
constexpr int MinimumSlots = 4;

const double Background[3] = { 0.11, 0.12, 0.15 }; // the studio's (pvgStudioScene.cxx)
const double ThumbBackground[3] = { 0.16, 0.17, 0.21 };
const double PickedBackground[3] = { 0.24, 0.31, 0.45 };

/// One candidate of the whole stack: a ranked candidate per interspace.
struct StackCandidate
{
  std::vector<int> Ranks;
  int SingularPoints = 0;
  double Objective = 0.0;
  vtkSmartPointer<vtkPolyData> Preview; ///< unsmoothed; empty when it could not be meshed
};

bool Better(const StackCandidate& a, const StackCandidate& b)
{
  if (a.SingularPoints != b.SingularPoints)
  {
    return a.SingularPoints < b.SingularPoints;
  }
  return a.Objective < b.Objective;
}

/**
 * The best `k` stack candidates. The key (singular points, objective) adds up over
 * interspaces and its order is compatible with that sum, so keeping the best k after adding
 * each interspace loses none of the best k overall.
 */
std::vector<StackCandidate> BestCombinations(
  const std::vector<InterspaceCandidates>& results, std::size_t k)
{
  std::vector<StackCandidate> best(1);
  for (const InterspaceCandidates& interspace : results)
  {
    std::vector<StackCandidate> next;
    for (const StackCandidate& partial : best)
    {
      for (std::size_t r = 0; r < interspace.Top.size(); ++r)
      {
        StackCandidate c = partial;
        c.Ranks.push_back(int(r));
        c.SingularPoints += interspace.Top[r].SingularPoints;
        c.Objective += interspace.Top[r].Objective;
        next.push_back(std::move(c));
      }
    }
    std::stable_sort(next.begin(), next.end(), Better);
    if (next.size() > k)
    {
      next.resize(k);
    }
    best = std::move(next);
  }
  return best;
}

QString RanksText(const std::vector<int>& ranks)
{
  QStringList parts;
  for (int r : ranks)
  {
    parts << QString::number(r);
  }
  return parts.join(',');
}

QString CandidateText(int index, const StackCandidate& c)
{
  // "sp": singular points; the ranks are the candidate chosen in each interspace.
  return QStringLiteral("#%1  %2 sp  objective %3  [%4]")
    .arg(index)
    .arg(c.SingularPoints)
    .arg(c.Objective, 0, 'f', 2)
    .arg(RanksText(c.Ranks));
}

/// Restores the cursor when a synchronous run ends, however it ends.
class BusyCursor
{
public:
  BusyCursor() { QApplication::setOverrideCursor(Qt::WaitCursor); }
  ~BusyCursor() { QApplication::restoreOverrideCursor(); }
  BusyCursor(const BusyCursor&) = delete;
  BusyCursor& operator=(const BusyCursor&) = delete;
};

/// Keeps vtkErrorMacro of filters whose errors the workflow reports itself off stderr.
void SwallowVTKMessage(vtkObject*, unsigned long, void*, void*) {}

/// Looks at bounds from the front, a little from the right and above, z up.
void PlaceMeshCamera(vtkRenderer* renderer, const double bounds[6], double zoom)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  const double c[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
    0.5 * (bounds[4] + bounds[5]) };
  camera->ParallelProjectionOff();
  camera->SetFocalPoint(c);
  camera->SetPosition(c[0] + 0.55, c[1] - 1.5, c[2] + 0.75);
  camera->SetViewUp(0.0, 0.0, 1.0);
  renderer->ResetCamera(bounds);
  camera->Dolly(zoom);
  renderer->ResetCameraClippingRange(bounds);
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
  for (const QString& e : extensions)
  {
    if (filter.contains(QStringLiteral("*") + e))
    {
      return path + e;
    }
  }
  return path + extensions.value(0);
}

vtkSmartPointer<vtkActor> LineActor(double r, double g, double b, double width)
{
  auto actor = vtkSmartPointer<vtkActor>::New();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->ScalarVisibilityOff();
  mapper->SetInputData(vtkNew<vtkPolyData>());
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(r, g, b);
  actor->GetProperty()->SetLineWidth(width);
  actor->GetProperty()->LightingOff();
  return actor;
}

void SetInput(vtkActor* actor, vtkPolyData* data)
{
  vtkPolyDataMapper::SafeDownCast(actor->GetMapper())->SetInputData(data);
}
}

struct TopologyWorkflow::Private
{
  enum class Mode
  {
    Slice,
    Mesh
  };

  TopologyWorkflow* Self = nullptr;
  StudioHost* Host = nullptr;
  Mode Shown = Mode::Slice;

  vtkNew<vtkPVGInteractorStyleStroke> Style;
  vtkNew<vtkInteractorStyleTrackballCamera> MeshStyle;
  vtkNew<vtkCallbackCommand> Swallow;
  vtkNew<vtkCallbackCommand> Press; // clicks on thumbnails, before the style sees them
  unsigned long PressObserver = 0;
  vtkWeakPointer<vtkGenericRenderWindowInteractor> PressInteractor;
  vtkNew<vtkPVGContourTopology> Topology;
  vtkNew<vtkPVGContourStackMesher> Mesher;

  // The main view: one renderer, one camera per mode.
  vtkNew<vtkRenderer> Main;
  vtkNew<vtkCamera> SliceCamera;
  vtkNew<vtkCamera> MeshCamera;
  vtkNew<vtkImageActor> SliceImage;
  vtkSmartPointer<vtkActor> SliceContours = LineActor(1.0, 0.86, 0.1, 2.5);
  vtkSmartPointer<vtkActor> OtherContours = LineActor(0.35, 0.7, 0.95, 1.0);
  vtkNew<vtkActor> MeshActor;
  vtkSmartPointer<vtkActor> MeshContours = LineActor(1.0, 0.55, 0.1, 2.0);
  vtkNew<vtkTextActor> Caption;
  std::vector<vtkSmartPointer<vtkRenderer>> Thumbs;
  vtkNew<vtkRenderer> Strip; // the strip's background, under the thumbnails and empty slots

  // State.
  ContourStack Stack;
  int Slice = 0;
  std::vector<StackCandidate> Candidates;
  int Picked = -1;
  vtkSmartPointer<vtkPolyData> PickedMesh;
  bool ResetMeshCamera = true;
  bool SliceCameraSet = false;

  // Panel (owned by the dock once created).
  QWidget* Panel = nullptr;
  QSlider* SliceSlider = nullptr;
  QLabel* SliceLabel = nullptr;
  QLabel* StackLabel = nullptr;
  QSpinBox* EveryBox = nullptr;
  QSpinBox* SingularBox = nullptr;
  QSpinBox* TopKBox = nullptr;
  QListWidget* List = nullptr;
  QCheckBox* KeepContours = nullptr;
  QPushButton* SliceButton = nullptr;
  QPushButton* MeshButton = nullptr;
  QPushButton* ExportButton = nullptr;
  QPushButton* SaveButton = nullptr;
  QMetaObject::Connection PanelGone;
  QString LastDirectory;
  bool Updating = false; // the panel is being filled: its signals are not the person's

  static bool Fail(QString* error, const QString& message)
  {
    if (error)
    {
      *error = message;
    }
    return false;
  }

  void status(const QString& message)
  {
    if (this->Host)
    {
      this->Host->showStatus(message);
    }
  }

  void render()
  {
    if (this->Host)
    {
      this->Host->requestRender();
    }
  }

  vtkImageData* volume() const { return this->Host ? this->Host->scene().volume() : nullptr; }

  int sliceCount() const
  {
    vtkImageData* v = this->volume();
    return v ? v->GetExtent()[5] - v->GetExtent()[4] + 1 : 0;
  }

  double sliceZ() const
  {
    vtkImageData* v = this->volume();
    if (!v)
    {
      return 0.0;
    }
    return v->GetOrigin()[2] + (v->GetExtent()[4] + this->Slice) * v->GetSpacing()[2];
  }

  /// The stack's slice at z, or -1.
  int stackSliceAt(double z) const
  {
    vtkImageData* v = this->volume();
    const double tolerance = v ? 1e-3 * std::abs(v->GetSpacing()[2]) : 1e-6;
    for (std::size_t i = 0; i < this->Stack.Slices.size(); ++i)
    {
      if (std::abs(this->Stack.Slices[i].Z - z) <= tolerance)
      {
        return int(i);
      }
    }
    return -1;
  }

  // --- Drawing -------------------------------------------------------------------------------

  static void OnStroke(vtkObject*, unsigned long, void* clientData, void*)
  {
    auto* self = static_cast<Private*>(clientData);
    QString error;
    if (!self->addStroke(self->Style->GetStroke(), &error))
    {
      self->status(error);
    }
    self->Style->ClearStroke(); // the contour (or nothing) is shown in its place
    self->render();
  }

  /// A closed stroke in display pixels becomes a contour of the current slice.
  bool addStroke(vtkPVGStroke* stroke, QString* error)
  {
    vtkImageData* v = this->volume();
    if (!v)
    {
      return Fail(error, QStringLiteral("Drawing needs a volume to draw on: open one (File > Open)"));
    }
    if (this->Shown != Mode::Slice)
    {
      return Fail(error, QStringLiteral("Switch to the slice view to draw contours"));
    }
    const Stroke& drawn = stroke->GetStroke();
    if (drawn.Points.size() < 3 || !drawn.IsClosed())
    {
      return Fail(error, QStringLiteral("The stroke is open: end it near where it began to draw "
                                        "a closed contour"));
    }
    // The stroke is in window pixels; the camera covers the main renderer's viewport only.
    const int* origin = this->Main->GetOrigin();
    const int* size = this->Main->GetSize();
    Camera camera = drawn.Camera;
    camera.WindowSize = { std::max(1, size[0]), std::max(1, size[1]) };
    const double z = this->sliceZ();
    Polygon2 contour;
    double worldPerPixel = 0.0;
    try
    {
      const CameraFrame frame(camera);
      for (const auto& p : drawn.Points)
      {
        const Ray ray = frame.RayThrough(p[0] - origin[0], p[1] - origin[1]);
        if (std::abs(ray.Direction[2]) < 1e-6)
        {
          return Fail(error, QStringLiteral("The view looks along the slice: reset the slice "
                                            "view to draw"));
        }
        const double t = (z - ray.Origin[2]) / ray.Direction[2];
        contour.push_back({ ray.Origin[0] + t * ray.Direction[0],
          ray.Origin[1] + t * ray.Direction[1] });
      }
      worldPerPixel = frame.WorldPerPixel(frame.Depth({ contour[0][0], contour[0][1], z }));
    }
    catch (const std::exception& e)
    {
      return Fail(error, QString::fromStdString(OneLine(e.what())));
    }
    // A hand-drawn stroke has a point every pixel or so: half a pixel is as exact as the hand.
    contour = SimplifyPolygon(RemoveDuplicateVertices(contour), 0.5 * worldPerPixel);
    if (contour.size() < 3)
    {
      return Fail(error, QStringLiteral("The contour is too small"));
    }
    ContourStack next = this->Stack;
    const int at = this->stackSliceAt(z);
    if (at >= 0)
    {
      next.Slices[at].Contours.push_back(contour);
    }
    else
    {
      ContourSlice slice;
      slice.Z = z;
      slice.Contours.push_back(contour);
      next.Slices.push_back(slice);
    }
    try
    {
      ValidateContourStack(next, "the drawn contour");
    }
    catch (const std::exception& e)
    {
      return Fail(error, QString::fromStdString(OneLine(e.what())));
    }
    this->setStack(std::move(next));
    this->status(QStringLiteral("Contour added to slice %1 (z %2): %3 points")
                   .arg(this->Slice)
                   .arg(z, 0, 'g', 5)
                   .arg(contour.size()));
    return true;
  }

  /// A new stack: the candidates no longer belong to it.
  void setStack(ContourStack stack)
  {
    this->Stack = std::move(stack);
    this->clearCandidates();
    this->showSlice();
    this->updatePanel();
  }

  void clearSlice()
  {
    const int at = this->stackSliceAt(this->sliceZ());
    if (at < 0 || !this->volume())
    {
      this->status(QStringLiteral("This slice has no contours"));
      return;
    }
    ContourStack next = this->Stack;
    next.Slices.erase(next.Slices.begin() + at);
    this->setStack(std::move(next));
    this->status(QStringLiteral("Cleared slice %1").arg(this->Slice));
    this->render();
  }

  void clearAll()
  {
    this->setStack(ContourStack());
    this->status(QStringLiteral("Cleared every contour"));
    this->render();
  }

  void extractFromLabels()
  {
    vtkImageData* v = this->volume();
    if (!v)
    {
      this->status(QStringLiteral("Extract from labels needs a label volume: open one"));
      return;
    }
    try
    {
      BusyCursor busy;
      const int step = this->EveryBox ? this->EveryBox->value() : 5;
      ContourStack stack = ContoursFromLabels(v, EveryNthSlice(v, step));
      std::size_t contours = 0;
      for (const ContourSlice& s : stack.Slices)
      {
        contours += s.Contours.size();
      }
      if (contours == 0)
      {
        this->status(QStringLiteral("The volume has no labelled voxels"));
        return;
      }
      this->setStack(std::move(stack));
      this->status(QStringLiteral("Extracted %1 contours on %2 slices (every %3)")
                     .arg(contours)
                     .arg(this->Stack.Slices.size())
                     .arg(step));
    }
    catch (const std::exception& e)
    {
      this->status(QString::fromStdString(OneLine(e.what())));
    }
    this->render();
  }

  // --- Candidates ----------------------------------------------------------------------------

  void clearCandidates()
  {
    this->Candidates.clear();
    this->Picked = -1;
    this->PickedMesh = nullptr;
    this->rebuildThumbs();
    if (this->Shown == Mode::Mesh)
    {
      this->setMode(Mode::Slice);
    }
    this->fillList();
  }

  vtkSmartPointer<vtkPolyData> mesh(const StackCandidate& c, int smoothing, QString* error)
  {
    vtkNew<vtkPolyData> contours;
    ContourStackToPolyData(this->Stack, contours);
    this->Mesher->SetInputData(contours);
    this->Mesher->SetSmoothing(smoothing);
    this->Mesher->SetSingularPoints(this->Topology->GetSingularPoints());
    this->Mesher->SetMaximumCandidates(this->Topology->GetMaximumCandidates());
    this->Mesher->ClearChoices();
    for (std::size_t i = 0; i < c.Ranks.size(); ++i)
    {
      this->Mesher->SetChoice(int(i), c.Ranks[i]);
    }
    this->Mesher->Update();
    const QString message = QString::fromUtf8(this->Mesher->GetErrorMessage());
    if (!message.isEmpty())
    {
      Fail(error, QStringLiteral("Mesh: %1").arg(message));
      return nullptr;
    }
    auto result = vtkSmartPointer<vtkPolyData>::New();
    result->DeepCopy(this->Mesher->GetOutput());
    return result;
  }

  bool enumerate(QString* error)
  {
    std::size_t nonEmpty = 0;
    for (const ContourSlice& s : this->Stack.Slices)
    {
      nonEmpty += s.Contours.empty() ? 0 : 1;
    }
    if (this->Stack.Slices.size() < 2 || nonEmpty == 0)
    {
      return Fail(error, QStringLiteral("Enumerate needs contours on at least two slices"));
    }
    BusyCursor busy;
    vtkNew<vtkPolyData> contours;
    ContourStackToPolyData(this->Stack, contours);
    const int topK = this->TopKBox ? this->TopKBox->value() : 6;
    this->Topology->SetInputData(contours);
    this->Topology->SetTopK(topK);
    this->Topology->SetSingularPoints(this->SingularBox ? this->SingularBox->value() : -1);
    this->Topology->Modified();
    this->Topology->Update();
    const QString message = QString::fromUtf8(this->Topology->GetErrorMessage());
    if (!message.isEmpty())
    {
      return Fail(error, QStringLiteral("Contour topology: %1").arg(message));
    }
    const std::vector<InterspaceCandidates>& results = this->Topology->GetResults();
    for (std::size_t i = 0; i < results.size(); ++i)
    {
      if (results[i].Top.empty())
      {
        return Fail(error,
          QStringLiteral("Contour topology: interspace %1 has no candidate with that many "
                         "singular points")
            .arg(i));
      }
    }
    std::vector<StackCandidate> candidates = BestCombinations(results, std::size_t(topK));
    if (candidates.empty())
    {
      return Fail(error, QStringLiteral("Contour topology: no candidate"));
    }
    for (StackCandidate& c : candidates)
    {
      QString ignored;
      c.Preview = this->mesh(c, vtkPVGContourStackMesher::NONE, &ignored);
    }
    double total = 1.0;
    for (const InterspaceCandidates& r : results)
    {
      total *= double(r.Count);
    }
    this->Candidates = std::move(candidates);
    this->Picked = -1;
    this->ResetMeshCamera = true;
    this->rebuildThumbs();
    this->fillList();
    if (!this->choose(0, error))
    {
      return false;
    }
    this->status(QStringLiteral("%1 interspaces, %2 candidates in all; showing the best %3")
                   .arg(results.size())
                   .arg(total, 0, 'g', 6)
                   .arg(this->Candidates.size()));
    return true;
  }

  bool choose(int index, QString* error)
  {
    if (index < 0 || index >= int(this->Candidates.size()))
    {
      return Fail(error,
        this->Candidates.empty()
          ? QStringLiteral("No candidates: enumerate first")
          : QStringLiteral("No candidate %1: the enumeration listed %2 (0 to %3)")
              .arg(index)
              .arg(this->Candidates.size())
              .arg(this->Candidates.size() - 1));
    }
    BusyCursor busy;
    const bool keep = this->KeepContours && this->KeepContours->isChecked();
    vtkSmartPointer<vtkPolyData> smoothed = this->mesh(this->Candidates[index],
      keep ? vtkPVGContourStackMesher::INTERPOLATING : vtkPVGContourStackMesher::LOOP, error);
    if (!smoothed)
    {
      return false;
    }
    this->Picked = index;
    this->PickedMesh = smoothed;
    SetInput(this->MeshActor, smoothed);
    vtkNew<vtkPolyData> lines;
    ContourStackToPolyData(this->Stack, lines);
    SetInput(this->MeshContours, lines);
    const StackCandidate& c = this->Candidates[index];
    this->Caption->SetInput(
      QStringLiteral("Candidate %1 of %2: %3 singular point%4, objective %5 (%6)")
        .arg(index)
        .arg(this->Candidates.size())
        .arg(c.SingularPoints)
        .arg(c.SingularPoints == 1 ? "" : "s")
        .arg(c.Objective, 0, 'f', 2)
        .arg(keep ? "contours kept" : "Loop subdivision")
        .toUtf8()
        .constData());
    for (std::size_t i = 0; i < this->Thumbs.size(); ++i)
    {
      this->Thumbs[i]->SetBackground(int(i) == index ? PickedBackground : ThumbBackground);
    }
    if (this->List && this->List->currentRow() != index)
    {
      this->Updating = true;
      this->List->setCurrentRow(index);
      this->Updating = false;
    }
    this->setMode(Mode::Mesh);
    if (this->ResetMeshCamera)
    {
      PlaceMeshCamera(this->Main, smoothed->GetBounds(), 1.2);
      this->ResetMeshCamera = false;
    }
    this->updatePanel();
    this->status(QStringLiteral("Candidate %1: %2 singular points, objective %3, Euler "
                                "characteristic %4")
                   .arg(index)
                   .arg(c.SingularPoints)
                   .arg(c.Objective, 0, 'f', 2)
                   .arg(this->Mesher->GetEulerCharacteristic()));
    this->render();
    return true;
  }

  // --- The view ------------------------------------------------------------------------------

  void rebuildThumbs()
  {
    vtkRenderWindow* window = this->Host ? this->Host->view()->renderWindow() : nullptr;
    for (vtkRenderer* thumb : this->Thumbs)
    {
      if (window)
      {
        window->RemoveRenderer(thumb);
      }
    }
    this->Thumbs.clear();
    const int n = int(this->Candidates.size());
    const int places = std::max(n, MinimumSlots);
    if (window)
    {
      // Slots without a candidate would show the window's uncleared pixels: cover the strip.
      window->RemoveRenderer(this->Strip);
      if (n > 0)
      {
        this->Strip->SetViewport(0.0, 0.0, 1.0, StripFraction);
        this->Strip->SetBackground(ThumbBackground);
        this->Strip->InteractiveOff();
        window->AddRenderer(this->Strip);
      }
    }
    for (int i = 0; i < n; ++i)
    {
      auto thumb = vtkSmartPointer<vtkRenderer>::New();
      thumb->SetViewport(double(i) / places, 0.0, double(i + 1) / places, StripFraction);
      thumb->SetBackground(ThumbBackground);
      thumb->InteractiveOff(); // clicks pick (see OnPress), they do not move its camera
      const StackCandidate& c = this->Candidates[i];
      if (c.Preview && c.Preview->GetNumberOfPoints() > 0)
      {
        vtkNew<vtkActor> actor;
        vtkNew<vtkPolyDataMapper> mapper;
        mapper->SetInputData(c.Preview);
        mapper->ScalarVisibilityOff();
        actor->SetMapper(mapper);
        actor->GetProperty()->SetColor(0.82, 0.78, 0.70);
        thumb->AddActor(actor);
        PlaceMeshCamera(thumb, c.Preview->GetBounds(), 1.3);
      }
      vtkNew<vtkTextActor> label;
      label->SetInput(
        (c.Preview ? QStringLiteral("#%1  %2 sp  %3")
                   : QStringLiteral("#%1  %2 sp  %3  (no mesh)"))
          .arg(i)
          .arg(c.SingularPoints)
          .arg(c.Objective, 0, 'f', 1)
          .toUtf8()
          .constData());
      label->GetTextProperty()->SetFontSize(13);
      label->GetTextProperty()->SetColor(0.9, 0.9, 0.9);
      label->SetPosition(6, 6);
      thumb->AddViewProp(label);
      this->Thumbs.push_back(thumb);
      if (window)
      {
        window->AddRenderer(thumb);
      }
    }
    this->Main->SetViewport(0.0, n > 0 ? StripFraction : 0.0, 1.0, 1.0);
  }

  static void OnPress(vtkObject* caller, unsigned long, void* clientData, void*)
  {
    auto* self = static_cast<Private*>(clientData);
    auto* interactor = vtkRenderWindowInteractor::SafeDownCast(caller);
    const int* p = interactor->GetEventPosition();
    for (std::size_t i = 0; i < self->Thumbs.size(); ++i)
    {
      if (self->Thumbs[i]->IsInViewport(p[0], p[1]))
      {
        self->Press->SetAbortFlag(1); // neither a stroke nor a rotation starts
        QString error;
        if (!self->choose(int(i), &error))
        {
          self->status(error);
        }
        return;
      }
    }
  }

  void setMode(Mode mode)
  {
    this->Shown = mode;
    const bool slice = mode == Mode::Slice;
    this->Main->SetActiveCamera(slice ? this->SliceCamera.Get() : this->MeshCamera.Get());
    this->SliceImage->SetVisibility(slice && this->volume() != nullptr);
    this->SliceContours->SetVisibility(slice);
    this->OtherContours->SetVisibility(slice);
    this->MeshActor->SetVisibility(!slice && this->PickedMesh != nullptr);
    this->MeshContours->SetVisibility(!slice && this->PickedMesh != nullptr);
    if (slice)
    {
      this->showSlice();
    }
    else
    {
      this->Style->ClearStroke();
    }
    if (this->Host)
    {
      // Drawing needs the stroke style; the mesh is turned with the left button.
      this->Host->view()->interactor()->SetInteractorStyle(
        slice ? static_cast<vtkInteractorObserver*>(this->Style)
              : static_cast<vtkInteractorObserver*>(this->MeshStyle));
    }
    if (this->SliceButton)
    {
      this->Updating = true;
      this->SliceButton->setChecked(slice);
      this->MeshButton->setChecked(!slice);
      this->Updating = false;
    }
    this->updatePanel();
  }

  void resetSliceCamera()
  {
    vtkImageData* v = this->volume();
    if (!v)
    {
      return;
    }
    double b[6];
    v->GetBounds(b);
    const double cx = 0.5 * (b[0] + b[1]);
    const double cy = 0.5 * (b[2] + b[3]);
    const double z = this->sliceZ();
    const double radius = 0.5 * std::hypot(b[1] - b[0], b[3] - b[2]);
    vtkCamera* camera = this->SliceCamera;
    camera->ParallelProjectionOn();
    camera->SetFocalPoint(cx, cy, z);
    camera->SetPosition(cx, cy, z + 4.0 * radius + 1.0);
    camera->SetViewUp(0.0, 1.0, 0.0);
    camera->SetParallelScale(0.8 * radius);
    this->SliceCameraSet = true;
  }

  /// Shows the current slice of the volume with its contours (and the others', flat on it).
  void showSlice()
  {
    vtkImageData* v = this->volume();
    const double z = this->sliceZ();
    vtkNew<vtkPolyData> here;
    vtkNew<vtkPolyData> others;
    const int at = this->stackSliceAt(z);
    ContourStack current;
    ContourStack rest;
    for (int i = 0; i < int(this->Stack.Slices.size()); ++i)
    {
      ContourSlice s = this->Stack.Slices[i];
      // Lifted a little towards the camera, so the image plane does not hide them.
      const double lift = v ? 0.05 * std::abs(v->GetSpacing()[2]) : 0.0;
      s.Z = z + lift;
      (i == at ? current : rest).Slices.push_back(std::move(s));
    }
    ContourStackToPolyData(current, here);
    ContourStackToPolyData(rest, others);
    SetInput(this->SliceContours, here);
    SetInput(this->OtherContours, others);
    if (v)
    {
      const int* e = v->GetExtent();
      const int k = std::clamp(e[4] + this->Slice, e[4], e[5]);
      this->SliceImage->SetInputData(v);
      this->SliceImage->SetDisplayExtent(e[0], e[1], e[2], e[3], k, k);
      double range[2] = { 0.0, 1.0 };
      if (vtkDataArray* scalars = v->GetPointData()->GetScalars())
      {
        scalars->GetRange(range, 0);
      }
      this->SliceImage->GetProperty()->SetColorWindow(std::max(range[1] - range[0], 1e-6));
      this->SliceImage->GetProperty()->SetColorLevel(0.5 * (range[0] + range[1]));
      this->SliceImage->GetProperty()->SetInterpolationTypeToLinear();
      // Follow the slice with the camera, keeping its zoom and pan.
      vtkCamera* camera = this->SliceCamera;
      if (!this->SliceCameraSet)
      {
        this->resetSliceCamera();
      }
      double f[3], p[3];
      camera->GetFocalPoint(f);
      camera->GetPosition(p);
      const double dz = z - f[2];
      camera->SetFocalPoint(f[0], f[1], f[2] + dz);
      camera->SetPosition(p[0], p[1], p[2] + dz);
    }
    this->SliceImage->SetVisibility(this->Shown == Mode::Slice && v != nullptr);
    if (this->Shown == Mode::Slice)
    {
      std::size_t n = at >= 0 ? this->Stack.Slices[at].Contours.size() : 0;
      this->Caption->SetInput(
        (v ? QStringLiteral("Slice %1 of %2, z %3: %4 contour%5. Draw closed contours with the "
                            "left button.")
               .arg(this->Slice)
               .arg(this->sliceCount())
               .arg(z, 0, 'g', 5)
               .arg(n)
               .arg(n == 1 ? "" : "s")
           : QStringLiteral("No volume to draw on: load contours, or open a volume"))
          .toUtf8()
          .constData());
      this->Main->ResetCameraClippingRange();
    }
  }

  void setSlice(int slice)
  {
    const int n = this->sliceCount();
    if (n == 0)
    {
      return;
    }
    this->Slice = std::clamp(slice, 0, n - 1);
    if (this->Shown != Mode::Slice)
    {
      this->setMode(Mode::Slice);
    }
    this->showSlice();
    this->updatePanel();
    this->render();
  }

  // --- The panel -----------------------------------------------------------------------------

  void fillList()
  {
    if (!this->List)
    {
      return;
    }
    this->Updating = true;
    this->List->clear();
    for (std::size_t i = 0; i < this->Candidates.size(); ++i)
    {
      this->List->addItem(CandidateText(int(i), this->Candidates[i]));
    }
    if (this->Picked >= 0)
    {
      this->List->setCurrentRow(this->Picked);
    }
    this->Updating = false;
  }

  void updatePanel()
  {
    if (!this->Panel)
    {
      return;
    }
    this->Updating = true;
    const int n = this->sliceCount();
    this->SliceSlider->setEnabled(n > 0);
    this->SliceSlider->setRange(0, std::max(0, n - 1));
    this->SliceSlider->setValue(this->Slice);
    this->Updating = false;
    const int at = this->stackSliceAt(this->sliceZ());
    this->SliceLabel->setText(n > 0
        ? QStringLiteral("slice %1 of %2, z %3, %4 contours")
            .arg(this->Slice)
            .arg(n)
            .arg(this->sliceZ(), 0, 'g', 5)
            .arg(at >= 0 ? this->Stack.Slices[at].Contours.size() : 0)
        : QStringLiteral("no volume to draw on"));
    std::size_t contours = 0;
    for (const ContourSlice& s : this->Stack.Slices)
    {
      contours += s.Contours.size();
    }
    this->StackLabel->setText(QStringLiteral("%1 slices, %2 contours")
                                .arg(this->Stack.Slices.size())
                                .arg(contours));
    this->ExportButton->setEnabled(this->PickedMesh != nullptr);
    this->SaveButton->setEnabled(contours > 0);
    this->MeshButton->setEnabled(this->PickedMesh != nullptr);
  }

  void loadDialog()
  {
    const QString path = QFileDialog::getOpenFileName(this->Panel,
      QStringLiteral("Load contours"), this->LastDirectory,
      QStringLiteral("Contour stack JSON (*.json);;All files (*)"));
    if (path.isEmpty())
    {
      return;
    }
    QString error;
    if (!this->Self->loadContours(path, &error))
    {
      this->status(error);
    }
    this->render();
  }

  void saveContours()
  {
    QString path = QFileDialog::getSaveFileName(this->Panel, QStringLiteral("Save contours"),
      this->LastDirectory, QStringLiteral("Contour stack JSON (*.json)"));
    if (path.isEmpty())
    {
      return;
    }
    path = WithExtension(path, QString(), { ".json" });
    try
    {
      WriteContourStackFile(path.toStdString(), this->Stack);
      this->LastDirectory = QFileInfo(path).absolutePath();
      this->status(QStringLiteral("Saved the contours to %1").arg(path));
    }
    catch (const std::exception& e)
    {
      this->status(QString::fromStdString(OneLine(e.what())));
    }
  }

  void exportMesh()
  {
    if (!this->PickedMesh)
    {
      return;
    }
    QString filter;
    QString path = QFileDialog::getSaveFileName(this->Panel, QStringLiteral("Export mesh"),
      this->LastDirectory, QStringLiteral("VTK polydata (*.vtp);;STL (*.stl);;OBJ (*.obj)"),
      &filter);
    if (path.isEmpty())
    {
      return;
    }
    path = WithExtension(path, filter, { ".vtp", ".stl", ".obj" });
    try
    {
      WriteMesh(path.toStdString(), this->PickedMesh);
      this->LastDirectory = QFileInfo(path).absolutePath();
      this->status(QStringLiteral("Exported the mesh to %1").arg(path));
    }
    catch (const std::exception& e)
    {
      this->status(QString::fromStdString(OneLine(e.what())));
    }
  }
};

TopologyWorkflow::TopologyWorkflow()
  : d(std::make_unique<Private>())
{
  d->Self = this;
  d->Swallow->SetCallback(SwallowVTKMessage);
  for (vtkObject* filter :
    { static_cast<vtkObject*>(d->Topology.Get()), static_cast<vtkObject*>(d->Mesher.Get()) })
  {
    filter->AddObserver(vtkCommand::ErrorEvent, d->Swallow);
    filter->AddObserver(vtkCommand::WarningEvent, d->Swallow);
  }

  vtkNew<vtkCallbackCommand> onStroke;
  onStroke->SetCallback(&Private::OnStroke);
  onStroke->SetClientData(d.get());
  d->Style->AddObserver(vtkPVGInteractorStyleStroke::StrokeCompletedEvent, onStroke);
  d->Press->SetCallback(&Private::OnPress);
  d->Press->SetClientData(d.get());

  d->Main->SetBackground(Background);
  d->Main->SetActiveCamera(d->SliceCamera);
  d->Main->AddViewProp(d->SliceImage);
  d->Main->AddActor(d->OtherContours);
  d->Main->AddActor(d->SliceContours);
  vtkNew<vtkPolyDataMapper> meshMapper;
  meshMapper->ScalarVisibilityOff();
  meshMapper->SetInputData(vtkNew<vtkPolyData>());
  d->MeshActor->SetMapper(meshMapper);
  d->MeshActor->GetProperty()->SetColor(0.82, 0.78, 0.70);
  d->MeshActor->GetProperty()->SetSpecular(0.15);
  d->MeshActor->GetProperty()->SetSpecularPower(20.0);
  d->Main->AddActor(d->MeshActor);
  d->Main->AddActor(d->MeshContours);
  d->Caption->GetTextProperty()->SetFontSize(15);
  d->Caption->GetTextProperty()->SetColor(0.92, 0.92, 0.92);
  d->Caption->SetPosition(10, 10);
  d->Main->AddViewProp(d->Caption);
  d->Main->ResetCamera(-10, 10, -10, 10, -10, 10);
  d->MeshActor->VisibilityOff();
  d->MeshContours->VisibilityOff();
}

TopologyWorkflow::~TopologyWorkflow()
{
  QObject::disconnect(d->PanelGone);
  d->Style->RemoveAllObservers();
  if (d->PressInteractor)
  {
    d->PressInteractor->RemoveObserver(d->PressObserver);
  }
}

QString TopologyWorkflow::workflowName()
{
  return QStringLiteral("Contour topology");
}

vtkInteractorObserver* TopologyWorkflow::interactorStyle()
{
  return d->Style;
}

QWidget* TopologyWorkflow::createPanel(QWidget* parent)
{
  QVBoxLayout* layout = nullptr;
  QWidget* panel = CreateWorkflowPanel(parent, QStringLiteral("TopologyPanel"), QStringLiteral(
    "Trace closed contours on slices with the <b>left</b> button (or load a stack), then "
    "<b>Enumerate</b>. Click a thumbnail to pick a candidate.<br>"
    "Right drag rotates, wheel zooms, middle drag pans; PgUp/PgDn change the slice."), layout, 300);

  auto* contours = new QGroupBox(QStringLiteral("Contours"), panel);
  auto* contoursLayout = new QVBoxLayout(contours);
  auto* files = new QHBoxLayout();
  auto* load = new QPushButton(QStringLiteral("Load contours..."), contours);
  d->SaveButton = new QPushButton(QStringLiteral("Save contours..."), contours);
  files->addWidget(load);
  files->addWidget(d->SaveButton);
  contoursLayout->addLayout(files);
  d->SliceSlider = new QSlider(Qt::Horizontal, contours);
  d->SliceSlider->setObjectName(QStringLiteral("TopologySlice"));
  d->SliceSlider->setToolTip(QStringLiteral("The z slice of the volume to draw on"));
  contoursLayout->addWidget(d->SliceSlider);
  d->SliceLabel = new QLabel(contours);
  contoursLayout->addWidget(d->SliceLabel);
  auto* clear = new QHBoxLayout();
  auto* clearSlice = new QPushButton(QStringLiteral("Clear slice"), contours);
  auto* clearAll = new QPushButton(QStringLiteral("Clear all"), contours);
  clear->addWidget(clearSlice);
  clear->addWidget(clearAll);
  contoursLayout->addLayout(clear);
  auto* labels = new QHBoxLayout();
  auto* extract = new QPushButton(QStringLiteral("Extract from labels"), contours);
  extract->setToolTip(QStringLiteral(
    "Outline the non-zero voxels of the volume (a label map) on every N-th slice"));
  d->EveryBox = new QSpinBox(contours);
  d->EveryBox->setRange(1, 100);
  d->EveryBox->setValue(5);
  d->EveryBox->setPrefix(QStringLiteral("every "));
  labels->addWidget(extract);
  labels->addWidget(d->EveryBox);
  contoursLayout->addLayout(labels);
  d->StackLabel = new QLabel(contours);
  contoursLayout->addWidget(d->StackLabel);
  layout->addWidget(contours);

  auto* topology = new QGroupBox(QStringLiteral("Topology"), panel);
  auto* topologyLayout = new QVBoxLayout(topology);
  auto* form = new QFormLayout();
  d->SingularBox = new QSpinBox(topology);
  d->SingularBox->setRange(-1, 64);
  d->SingularBox->setValue(-1);
  d->SingularBox->setSpecialValueText(QStringLiteral("auto"));
  d->SingularBox->setToolTip(QStringLiteral(
    "Singular points per interspace; auto: the fewest with which the contours connect"));
  d->TopKBox = new QSpinBox(topology);
  d->TopKBox->setRange(1, 12);
  d->TopKBox->setValue(6);
  form->addRow(QStringLiteral("Singular points"), d->SingularBox);
  form->addRow(QStringLiteral("Candidates shown"), d->TopKBox);
  topologyLayout->addLayout(form);
  auto* enumerate = new QPushButton(QStringLiteral("Enumerate"), topology);
  enumerate->setToolTip(QStringLiteral("Ctrl+Return"));
  topologyLayout->addWidget(enumerate);
  d->List = new QListWidget(topology);
  d->List->setObjectName(QStringLiteral("TopologyCandidates"));
  d->List->setMinimumHeight(120);
  d->List->setToolTip(QStringLiteral(
    "Rank, singular points (sp), objective (sum of distances), and the rank chosen in each "
    "interspace"));
  topologyLayout->addWidget(d->List);
  layout->addWidget(topology);

  auto* meshBox = new QGroupBox(QStringLiteral("Mesh"), panel);
  auto* meshLayout = new QVBoxLayout(meshBox);
  d->KeepContours = new QCheckBox(QStringLiteral("Keep the traced contours on the surface"), meshBox);
  d->KeepContours->setToolTip(QStringLiteral(
    "Interpolating subdivision through the contours instead of Loop subdivision"));
  meshLayout->addWidget(d->KeepContours);
  auto* show = new QHBoxLayout();
  d->SliceButton = new QPushButton(QStringLiteral("Slices"), meshBox);
  d->MeshButton = new QPushButton(QStringLiteral("Mesh"), meshBox);
  d->SliceButton->setCheckable(true);
  d->MeshButton->setCheckable(true);
  auto* group = new QButtonGroup(meshBox);
  group->setExclusive(true);
  group->addButton(d->SliceButton);
  group->addButton(d->MeshButton);
  d->SliceButton->setChecked(true);
  show->addWidget(new QLabel(QStringLiteral("Show"), meshBox));
  show->addWidget(d->SliceButton);
  show->addWidget(d->MeshButton);
  meshLayout->addLayout(show);
  d->ExportButton = new QPushButton(QStringLiteral("Export mesh..."), meshBox);
  meshLayout->addWidget(d->ExportButton);
  layout->addWidget(meshBox);
  layout->addStretch(1);

  auto* next = new QAction(QStringLiteral("Next slice"), panel);
  next->setShortcut(QKeySequence(Qt::Key_PageUp));
  auto* previous = new QAction(QStringLiteral("Previous slice"), panel);
  previous->setShortcut(QKeySequence(Qt::Key_PageDown));
  auto* run = new QAction(QStringLiteral("Enumerate"), panel);
  run->setShortcut(QKeySequence(QStringLiteral("Ctrl+Return")));
  for (QAction* action : { next, previous, run })
  {
    action->setShortcutContext(Qt::WindowShortcut);
    panel->addAction(action);
  }

  auto runEnumerate = [this]() {
    QString error;
    if (!d->enumerate(&error))
    {
      d->status(error);
    }
    d->render();
  };
  QObject::connect(next, &QAction::triggered, panel, [this]() { d->setSlice(d->Slice + 1); });
  QObject::connect(previous, &QAction::triggered, panel, [this]() { d->setSlice(d->Slice - 1); });
  QObject::connect(run, &QAction::triggered, panel, runEnumerate);
  QObject::connect(enumerate, &QPushButton::clicked, panel, runEnumerate);
  QObject::connect(load, &QPushButton::clicked, panel, [this]() { d->loadDialog(); });
  QObject::connect(d->SaveButton, &QPushButton::clicked, panel, [this]() { d->saveContours(); });
  QObject::connect(d->ExportButton, &QPushButton::clicked, panel, [this]() { d->exportMesh(); });
  QObject::connect(clearSlice, &QPushButton::clicked, panel, [this]() { d->clearSlice(); });
  QObject::connect(clearAll, &QPushButton::clicked, panel, [this]() { d->clearAll(); });
  QObject::connect(extract, &QPushButton::clicked, panel, [this]() { d->extractFromLabels(); });
  QObject::connect(d->SliceSlider, &QSlider::valueChanged, panel, [this](int value) {
    if (!d->Updating)
    {
      d->setSlice(value);
    }
  });
  QObject::connect(d->List, &QListWidget::currentRowChanged, panel, [this](int row) {
    if (!d->Updating && row >= 0)
    {
      QString error;
      if (!d->choose(row, &error))
      {
        d->status(error);
      }
    }
  });
  QObject::connect(d->KeepContours, &QCheckBox::toggled, panel, [this]() {
    if (d->Picked >= 0)
    {
      QString error;
      if (!d->choose(d->Picked, &error))
      {
        d->status(error);
      }
    }
  });
  QObject::connect(d->SliceButton, &QPushButton::clicked, panel, [this]() {
    if (!d->Updating)
    {
      d->setMode(Private::Mode::Slice);
      d->render();
    }
  });
  QObject::connect(d->MeshButton, &QPushButton::clicked, panel, [this]() {
    if (!d->Updating && d->PickedMesh)
    {
      d->setMode(Private::Mode::Mesh);
      d->render();
    }
  });
  d->PanelGone = QObject::connect(panel, &QObject::destroyed, [this]() {
    d->Panel = nullptr;
    d->List = nullptr;
    d->KeepContours = nullptr;
    d->SliceButton = nullptr;
    d->MeshButton = nullptr;
    d->SingularBox = nullptr;
    d->TopKBox = nullptr;
    d->EveryBox = nullptr;
  });

  d->Panel = panel;
  d->fillList();
  d->updatePanel();
  return panel;
}

void TopologyWorkflow::activate(StudioHost& host)
{
  d->Host = &host;
  vtkRenderWindow* window = host.view()->renderWindow();
  // The workflow has its own views (the slice or mesh, and the thumbnails): the scene's
  // volume rendering goes away while it is active and comes back in deactivate.
  window->RemoveRenderer(host.scene().renderer());
  window->AddRenderer(d->Main);
  if (!d->Thumbs.empty())
  {
    window->AddRenderer(d->Strip);
  }
  for (vtkRenderer* thumb : d->Thumbs)
  {
    window->AddRenderer(thumb);
  }
  d->PressInteractor = host.view()->interactor();
  d->PressObserver =
    d->PressInteractor->AddObserver(vtkCommand::LeftButtonPressEvent, d->Press, 10.0);
  if (d->Slice >= d->sliceCount())
  {
    d->Slice = d->sliceCount() / 2;
  }
  d->setMode(d->Shown == Private::Mode::Mesh && d->PickedMesh ? Private::Mode::Mesh
                                                              : Private::Mode::Slice);
  d->render();
}

void TopologyWorkflow::deactivate(StudioHost& host)
{
  d->Style->ClearStroke();
  vtkRenderWindow* window = host.view()->renderWindow();
  window->RemoveRenderer(d->Main);
  window->RemoveRenderer(d->Strip);
  for (vtkRenderer* thumb : d->Thumbs)
  {
    window->RemoveRenderer(thumb);
  }
  window->AddRenderer(host.scene().renderer());
  if (d->PressInteractor)
  {
    d->PressInteractor->RemoveObserver(d->PressObserver);
    d->PressInteractor = nullptr;
  }
  d->Host = nullptr;
}

void TopologyWorkflow::dataChanged(StudioHost& host)
{
  d->Host = &host;
  // A new volume: the contours are in world units and stay; the slice starts in the middle.
  d->Slice = d->sliceCount() / 2;
  d->SliceCameraSet = false;
  if (d->Shown == Private::Mode::Slice)
  {
    d->setMode(Private::Mode::Slice);
  }
  d->updatePanel();
}

bool TopologyWorkflow::loadContours(const QString& path, QString* error)
{
  ContourStack stack;
  try
  {
    stack = ReadContourStackFile(path.toStdString());
  }
  catch (const std::exception& e)
  {
    return Private::Fail(error, QString::fromStdString(OneLine(e.what())));
  }
  d->LastDirectory = QFileInfo(path).absolutePath();
  std::size_t contours = 0;
  for (const ContourSlice& s : stack.Slices)
  {
    contours += s.Contours.size();
  }
  d->setStack(std::move(stack));
  d->status(QStringLiteral("Loaded %1: %2 slices, %3 contours")
              .arg(QFileInfo(path).fileName())
              .arg(d->Stack.Slices.size())
              .arg(contours));
  d->render();
  return true;
}

bool TopologyWorkflow::enumerate(QString* error)
{
  return d->enumerate(error);
}

bool TopologyWorkflow::choose(int index, QString* error)
{
  return d->choose(index, error);
}

int TopologyWorkflow::candidateCount() const
{
  return int(d->Candidates.size());
}
}
