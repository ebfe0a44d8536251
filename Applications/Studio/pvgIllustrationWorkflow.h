// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgIllustrationWorkflow.h
 * @brief The studio's volumetric illustration mode: browse a model by cutting it, and model it.
 *
 * Owada, "Practical Volume Graphics", chapter 4 (Owada et al., SIGGRAPH 2004), as a studio
 * workflow (Documentation/studio-illustration.md). It needs no opened volume: the canvas shows
 * the model's surfaces (PVG::Illustration) in a renderer of its own.
 *
 * Browsing (section 4.2): a left stroke cuts the model (the stroke swept along the view,
 * pvg::CutIllustration, as `pvg illustrate --cut`); the part left of the stroke opens, moved
 * away along the cut's normal over half a second; the section fills in coarse to fine (the
 * coarsest pyramid level first, then the full one, both computed off the GUI thread so the
 * window keeps answering); a click on empty space closes (back to the whole model). Right drag
 * on the model rotates, elsewhere translates; the wheel zooms.
 *
 * Modeling (section 4.3): a click on the section selects the region under it (the panel shows
 * its name, texture type and image); the panel chooses its type, opens a reference image,
 * takes a rectangle rubber-banded on the image, the layered bounds drawn on the image, a
 * bound clicked on the section (the surface whose boundary is nearest) or drawn on it (a 3D
 * polyline), and flow arrows drawn on the section or the surface; it shows the reference cube
 * (pvg::MakeReferenceCube). Edits change the model's JSON document; each complete edit is
 * validated (pvg::ParseIllustrationModel) and prepared anew off the GUI thread, and an open
 * cut is synthesized again. File > Save (the panel's Save model...) writes the document with
 * paths relative to the new file (pvg::WriteIllustrationModel), never over the model read
 * without asking.
 *
 * Every action is recorded as an illustration script (pvgIllustrationScript.h);
 * --illustration-script replays one through the same code (synchronously),
 * --save-illustration-script writes the recording when the studio quits, --section writes the section shown (RGBA PNG, `pvg illustrate --section`'s
 * layout) after a replay.
 *
 * Private to the workflow's .cxx files: pvgIllustrationWorkflow.cxx (mode, model, options,
 * scripts), pvgIllustrationWorkflowCut.cxx (the cut, the pieces, the animation, the section's
 * texture), pvgIllustrationWorkflowInput.cxx (picking, clicks, strokes),
 * pvgIllustrationWorkflowModel.cxx (the modeling edits and saving),
 * pvgIllustrationWorkflowPanel.cxx (guidance marks, the panel's state and buttons).
 */
#ifndef pvgIllustrationWorkflow_h
#define pvgIllustrationWorkflow_h

#include "pvgIllustrationModelWriter.h"
#include "pvgIllustrationScript.h"
#include "pvgIllustrationSection.h"

#include "pvgCameraTurn.h"
#include "pvgStrokeInput.h"
#include "pvgStudioWorkflow.h"
#include "vtkPVGInteractorStyleStroke.h"

#include <QElapsedTimer>
#include <QImage>
#include <QObject>
#include <QPointer>
#include <QString>
#include <QTimer>

#include <vtkActor.h>
#include <vtkCellPicker.h>
#include <vtkNew.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <array>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

namespace pvg
{
class IllustrationPanel;

/// The stroke style with the right button of the illustration mode: a drag that starts on the
/// model rotates, one that starts elsewhere translates (pans).
class IllustrationStyle : public vtkPVGInteractorStyleStroke
{
public:
  static IllustrationStyle* New();
  vtkTypeMacro(IllustrationStyle, vtkPVGInteractorStyleStroke);
  /// Whether a display point lies on the model (set by the workflow).
  std::function<bool(int x, int y)> OnModel;
  void OnRightButtonDown() override;
  void OnRightButtonUp() override;

protected:
  IllustrationStyle() = default;
  ~IllustrationStyle() override = default;

private:
  IllustrationStyle(const IllustrationStyle&) = delete;
  void operator=(const IllustrationStyle&) = delete;
};

/// A validated model and what synthesis prepared of it: the coarse preview's and the full level's.
struct IllustrationBundle
{
  IllustrationModel Model; // PreparedIllustration points at it: the bundle is never moved
  std::unique_ptr<PreparedIllustration> Coarse, Fine;
  double PrepareSeconds = 0.0;
};

/// What the view's left stroke does while the section is open (the panel's "Stroke draws").
enum class IllustrationStrokeMode
{
  Cut,        ///< a new cut
  UpperLine,  ///< the selected region's upper bound, drawn on the section (3D polyline)
  LowerLine,  ///< its lower bound
  Arrow,      ///< a flow arrow on the section or the surface (from the start to the end)
  UpperClick, ///< a click on the section takes the nearest boundary's surface as upper bound
  LowerClick  ///< ... as lower bound
};

/// The responsiveness of the last cut (ms from the stroke's release).
struct IllustrationTimes
{
  double CoarseShownMs = -1.0;
  double FineShownMs = -1.0;
  double LongestBlockMs = 0.0; ///< the longest GUI-thread step of the cut (showing a level)
};

class IllustrationWorkflow : public StudioWorkflow
{
public:
  IllustrationWorkflow();
  ~IllustrationWorkflow() override;

  QWidget* createPanel(QWidget* parent) override;
  vtkInteractorObserver* interactorStyle() override { return this->Style; }
  void activate(StudioHost& host) override;
  void deactivate(StudioHost& host) override;
  bool hasUnsavedResults() const override;
  bool runArguments(StudioHost& host, const WorkflowArguments& arguments, QString* error) override;
  QJsonObject sessionState() const override;
  bool restoreSession(StudioHost& host, const QJsonObject& state, QString* error) override;

  // For the tests (Applications/Studio/Testing/TestStudioIllustration.cxx).
  bool openModel(const QString& path, QString* error);
  bool replayScript(const QString& path, QString* error);
  bool apply(const IllustrationAction& action, QString* error); // records on success
  /// Waits (running the event loop) until no background work is left; false after `ms`.
  bool waitIdle(int ms);
  const IllustrationSection* section() const;
  const IllustrationModel* model() const;
  const nlohmann::json& document() const { return this->Document; }
  const IllustrationScript& recording() const { return this->Record; }
  QString selectedRegion() const { return this->Selected; }
  bool isOpen() const { return this->Cut != nullptr; }
  const IllustrationTimes& times() const { return this->Times; }
  bool busy() const { return this->Worker.joinable(); }
  vtkRenderer* renderer() { return this->Main; }
  void setStrokeMode(IllustrationStrokeMode mode);
  /// The section pixel (fine level) under a display point, or false when none.
  bool sectionPixelAt(int x, int y, int* px, int* py);
  bool writeSection(const QString& path, QString* error);
  /// The last drawn stroke handled as if it had just been released (tests drive the view).
  void strokeDrawn(const Stroke& stroke);
  void clicked(int x, int y);

private:
  friend class IllustrationPanelLink;
  // pvgIllustrationWorkflow.cxx
  void render();
  void status(const QString& message);
  bool fail(const QString& message, QString* error);
  void updatePanel();
  void showModel(); // the whole model, closed
  /// Parses `text` (when not empty) into the bundle's model and prepares it, off the GUI thread.
  void prepare(std::shared_ptr<IllustrationBundle> bundle, const std::string& text,
               std::function<void()> done);
  void runInBackground(std::function<void()> work, std::function<void()> done);
  bool saveScript(const QString& path, QString* error);
  void connectPanel(IllustrationPanel* panel);
  bool synchronous() const;

  // pvgIllustrationWorkflowCut.cxx
  bool cut(const Stroke& stroke, QString* error, bool record = true);
  void showCut(double since);
  void showFine(double since);
  void close();
  void startOpening();
  void stepOpening();
  vtkSmartPointer<vtkActor> PieceActor(const CutPiece& piece, vtkSmartPointer<vtkActor>* caps);
  void updateSectionTexture();
  bool pickCap(int x, int y, Vec3* point);
  bool pickSurface(int x, int y, Vec3* point);
  int nearestBoundarySurface(int px, int py);
  static void OnStroke(vtkObject*, unsigned long, void* clientData, void*);
  static void OnInteraction(vtkObject*, unsigned long event, void* clientData, void*);

  // pvgIllustrationWorkflowModel.cxx
  bool edit(const IllustrationAction& action, QString* error);
  bool revalidate(QString* error);
  bool saveModel(const QString& path, QString* error);
  QString modelProblem() const { return this->Problem; }
  void showReferenceCube();
  void showMarks(); // the selected region's bounds drawn on the model and its arrows
  nlohmann::json* regionTexture(const std::string& region, QString* error);
  std::array<int, 2> imageSize(const std::string& spec); // throws pvg::InputError
  const QImage& panelImage(const std::string& spec);

  std::map<std::string, QImage> Images; // reference images shown in the panel, by spec
  QTimer Revalidation;                  // edits are validated 300 ms after the last one

  StudioHost* Host = nullptr;
  vtkNew<IllustrationStyle> Style;
  StrokeCompression Compression{ this->Style };
  vtkNew<vtkRenderer> Main;
  vtkNew<vtkCellPicker> Picker;
  QPointer<IllustrationPanel> Panel;
  QObject Receiver; // results of background work arrive here, on the GUI thread
  std::thread Worker;
  std::vector<std::function<void()>> Queue; // work waiting for the worker (in order)

  QString ModelPath;       // the file read ("" before any)
  std::string BaseFolder;  // relative paths of Document are relative to it
  nlohmann::json Document; // the model being edited (may be incomplete: Problem says why)
  QString Problem;         // why Document is not a valid model now ("" when it is)
  std::shared_ptr<IllustrationBundle> Bundle; // the last valid model, prepared
  bool Preparing = false;
  unsigned PrepareGeneration = 0;
  bool Dirty = false; // Document edited since it was last validated
  bool ModelChanged = false; // edits since the model was read or saved

  std::shared_ptr<IllustrationCut> Cut; // the open cut (coarse section until Fine arrives)
  std::shared_ptr<IllustrationSection> Fine;
  Stroke CutStroke;
  unsigned Generation = 0; // of the cut shown: results of an older one are dropped
  std::vector<vtkSmartPointer<vtkActor>> Kept, Removed; // the pieces right and left of it
  std::vector<vtkSmartPointer<vtkActor>> Whole;         // the model's surfaces, closed
  vtkNew<vtkActor> Marks;       // guidance on the model: polyline bounds, flow arrows
  std::vector<vtkActor*> Caps; // the actors of Kept and Removed that are caps (the section)
  bool isCaps(vtkActor* actor) const
  {
    return std::find(this->Caps.begin(), this->Caps.end(), actor) != this->Caps.end();
  }
  Vec3 OpenDirection{ 0, 0, 0 };
  double OpenDistance = 0.0;
  QTimer OpenTimer;
  std::unique_ptr<CameraTurn> Turn; // after a new cut, the view turns to face the section
  bool TurnToSection = false;
  bool CameraPlaced = false; // the first model shown places the camera; later ones keep it
  QElapsedTimer OpenClock;
  bool Animate = true;

  IllustrationStrokeMode StrokeMode = IllustrationStrokeMode::Cut;
  QString Selected; // region name
  IllustrationScript Record;
  std::size_t SavedActions = 0;
  IllustrationTimes Times;
  QElapsedTimer Released; // from the stroke's release
  bool DrawingStarted = false;
  bool Replaying = false;
};
}

#endif
