// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The studio kit: the registry and the command line made from it, FilterRun's reading of VTK's
// error and progress events, and the document that every workflow follows (a region caught on
// one volume does not survive another workflow opening another volume). Runs under Xvfb with
// the xcb platform (label "image": the last test renders the studio window).
#include "pvgCatcherCoverage.h"
#include "pvgDataLocator.h"
#include "pvgError.h"
#include "pvgFilterRun.h"
#include "pvgQVTKOpenGLWidget.h"
#include "pvgStudioDocument.h"
#include "pvgStudioMainWindow.h"
#include "pvgStudioOptions.h"
#include "pvgStudioRegistry.h"
#include "pvgStudioScene.h"
#include "pvgVolumeFrameCache.h"
#include "vtkPVGInteractorStyleStroke.h"
#include "vtkPVGStroke.h"
#include "vtkPVGStrokeRepresentation.h"

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QFontMetrics>
#include <QElapsedTimer>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSlider>
#include <QStatusBar>
#include <QTimer>

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkImageAlgorithm.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkSmartPointer.h>

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <iostream>
#include <vector>

namespace
{
pvg::StudioOptions Parse(std::vector<QString> words)
{
  QStringList arguments{ QStringLiteral("pvg-studio") };
  for (const QString& w : words)
  {
    arguments << w;
  }
  return pvg::ParseStudioOptions(arguments);
}

// Sets `window` up as the window tests use (batch mode, 900x700), opens `file` when one is
// given, and shows it. False when the file did not open.
bool ShowBatchWindow(pvg::StudioMainWindow& window, const std::string& file = {})
{
  window.setBatchMode(true);
  window.resize(900, 700);
  const bool opened = file.empty() || window.openFile(QString::fromStdString(file));
  window.show();
  QApplication::processEvents();
  return opened;
}

// The same set-up with workflow `id` active instead of a file. False when it is not registered.
bool ShowBatchWorkflow(pvg::StudioMainWindow& window, const QString& id)
{
  window.setBatchMode(true);
  window.resize(900, 700);
  const bool activated = window.activateWorkflow(id);
  window.show();
  QApplication::processEvents();
  return activated;
}

/// A filter that reports two stages and then fails as VTK's convention says: vtkErrorMacro
/// and RequestData returning 0.
class FailingStages : public vtkImageAlgorithm
{
public:
  static FailingStages* New();
  vtkTypeMacro(FailingStages, vtkImageAlgorithm);

protected:
  FailingStages() { this->SetNumberOfInputPorts(0); }
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override
  {
    return 1;
  }
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override
  {
    this->SetProgressText("first stage");
    this->UpdateProgress(0.25);
    this->SetProgressText("second stage");
    this->UpdateProgress(0.75);
    vtkErrorMacro("the second stage found no voxels");
    return 0;
  }
};
vtkStandardNewMacro(FailingStages);

/// Records what a workflow's runs show.
class RecordingHost : public pvg::StudioHost
{
public:
  pvg::StudioDocument& document() override { return this->Document; }
  pvg::StudioScene& scene() override { throw pvg::Error("no scene in this test"); }
  pvg::QVTKOpenGLWidget* view() override { return nullptr; }
  QWidget* dialogParent() override { return nullptr; }
  void requestRender() override {}
  void showStatus(const QString&) override {}
  void showProgress(const QString& stage, double fraction) override
  {
    this->Stages << QStringLiteral("%1 %2").arg(stage).arg(fraction);
  }
  bool batchMode() const override { return true; }
  QString lastDirectory() const override { return QString(); }
  void setLastDirectory(const QString&) override {}

  pvg::StudioDocument Document;
  QStringList Stages;
};
}

TEST(StudioRegistry, ListsTheWorkflowsInMenuOrder)
{
  QStringList ids;
  for (const pvg::StudioWorkflowInfo& info : pvg::StudioWorkflows())
  {
    ids << info.Id;
    EXPECT_TRUE(info.Create) << info.Id.toStdString();
  }
  EXPECT_EQ(ids.join(' ').toStdString(), "inspect catcher topology sketch illustration");
  ASSERT_NE(pvg::FindStudioWorkflow(QStringLiteral("catcher")), nullptr);
  EXPECT_TRUE(pvg::FindStudioWorkflow(QStringLiteral("catcher"))->OpensVolumes);
  EXPECT_TRUE(pvg::FindStudioWorkflow(QStringLiteral("inspect"))->OpensMeshes);
  EXPECT_EQ(pvg::FindStudioWorkflow(QStringLiteral("knife")), nullptr);
}

TEST(StudioOptions, AWorkflowsOptionSelectsIt)
{
  const pvg::StudioOptions strokes =
    Parse({ "--stroke", "a.json", "head.nii.gz", "--stroke=b.json" });
  EXPECT_EQ(strokes.Workflow.toStdString(), "catcher");
  EXPECT_EQ(strokes.File.toStdString(), "head.nii.gz");
  ASSERT_EQ(strokes.Arguments.count(QStringLiteral("--stroke")), 1u);
  EXPECT_EQ(strokes.Arguments.at(QStringLiteral("--stroke")).join(',').toStdString(),
            "a.json,b.json"); // repeatable, in order
  EXPECT_EQ(Parse({ "--contours", "s.json", "--choose", "2" }).Workflow.toStdString(), "topology");
  EXPECT_EQ(Parse({ "--script", "t.json" }).Workflow.toStdString(), "sketch");
  EXPECT_EQ(Parse({ "--workflow", "inspect" }).Workflow.toStdString(), "inspect");
  EXPECT_TRUE(Parse({}).Workflow.isEmpty());
}

TEST(StudioOptions, BadCombinationsAreOneLineErrors)
{
  const std::vector<std::vector<QString>> bad = {
    { "--workflow", "inspect", "--stroke", "x.json" }, // another workflow's option
    { "--stroke", "x.json", "--script", "y.json" },    // options of two workflows
    { "--choose", "1" },                               // needs --contours
    { "--contours", "s.json", "--choose", "-1" },      // checked by the option
    { "--script", "not-json.txt" },
    { "--workflow", "knife" }, // not registered
    { "--stroke" },            // no value
    { "--size", "10x10" },
    { "--frobnicate" },
  };
  for (const auto& words : bad)
  {
    QString line;
    for (const QString& w : words)
    {
      line += w + ' ';
    }
    try
    {
      Parse(words);
      ADD_FAILURE() << "accepted: " << line.toStdString();
    }
    catch (const pvg::InputError& e)
    {
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
  }
}

TEST(StudioOptions, UsageComesFromTheRegistry)
{
  const std::string usage = pvg::StudioUsage().toStdString();
  for (const pvg::StudioWorkflowInfo& info : pvg::StudioWorkflows())
  {
    EXPECT_NE(usage.find("--workflow " + info.Id.toStdString()), std::string::npos);
    for (const pvg::StudioOption& option : info.Options)
    {
      EXPECT_NE(usage.find(option.Name.toStdString()), std::string::npos);
    }
  }
}

TEST(FilterRun, StopsOnTheFiltersErrorEventAndShowsItsStages)
{
  RecordingHost host;
  vtkNew<FailingStages> filter;
  pvg::FilterRun run;
  run.watch(filter);
  QString error;
  EXPECT_FALSE(run.update(filter, &host, QStringLiteral("Stages"), &error));
  EXPECT_EQ(error.toStdString(), "Stages: the second stage found no voxels");
  // Shown: the start, each stage with its progress, the end (hidden).
  EXPECT_TRUE(host.Stages.contains(QStringLiteral("first stage 0.25")))
    << host.Stages.join('|').toStdString();
  EXPECT_TRUE(host.Stages.contains(QStringLiteral("second stage 0.75")));
  EXPECT_EQ(host.Stages.last().toStdString(), " -1");
  // The filter's own message getter counts too (filters that still keep a string).
  EXPECT_EQ(pvg::FilterRun::MessageOf("ERROR: In /src/x.cxx, line 12\nvtkFoo (0x55d0a1): it "
                                      "broke\n\n")
              .toStdString(),
            "it broke");
}

TEST(StudioDocument, CountsRevisionsAndNotifies)
{
  pvg::StudioDocument document;
  int changes = 0;
  QObject::connect(&document, &pvg::StudioDocument::changed, [&changes]() { ++changes; });
  vtkNew<vtkImageData> volume;
  document.set(QStringLiteral("a.nii"), volume, nullptr);
  document.set(QStringLiteral("b.nii"), nullptr, nullptr);
  EXPECT_EQ(changes, 2);
  EXPECT_EQ(document.revision(), 2u);
  EXPECT_EQ(document.volume(), nullptr);
  EXPECT_EQ(document.path().toStdString(), "b.nii");
}

// Issue 10's stale state: a region caught on one volume, another workflow opens another
// volume, back in the catcher the region is gone (nothing unsaved, nothing to save on the old
// grid).
TEST(StudioWindow, ARegionDoesNotSurviveAnotherVolume)
{
  const std::string head = pvg::DefaultHeadVolume();
  const std::string other = pvg::FindDataFile("someones_anatomy.nii.gz");
  const std::string stroke = pvg::FindDataFile("Strokes/head-brain-left.json");
  if (head.empty() || other.empty() || stroke.empty())
  {
    GTEST_SKIP() << "needs the ITK example head, nibabel's someones_anatomy.nii.gz and "
                    "Data/Strokes/head-brain-left.json";
  }
  pvg::StudioMainWindow window;
  ASSERT_TRUE(ShowBatchWindow(window, head));
  EXPECT_EQ(window.activeWorkflowId().toStdString(), "catcher"); // volumes open there
  QString error;
  ASSERT_TRUE(window.runWorkflowArguments(
    { { QStringLiteral("--stroke"), { QString::fromStdString(stroke) } } }, &error))
    << error.toStdString();
  EXPECT_TRUE(window.hasUnsavedResults()) << "the caught brain is not saved";

  ASSERT_TRUE(window.activateWorkflow(QStringLiteral("topology")));
  ASSERT_TRUE(window.openFile(QString::fromStdString(other)))
    << window.errorMessage().toStdString();
  EXPECT_EQ(window.activeWorkflowId().toStdString(), "topology") << "the mode chosen stays";
  ASSERT_TRUE(window.activateWorkflow(QStringLiteral("catcher")));
  EXPECT_FALSE(window.hasUnsavedResults()) << "the old head's region was dropped";
  EXPECT_EQ(window.document().revision(), 2u);
}

namespace
{
/// Presses `button` of the next message box shown; records whether one was shown.
void AnswerNextQuestion(QMessageBox::StandardButton button, bool* asked)
{
  QTimer::singleShot(200, [button, asked]() {
    auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
    *asked = box != nullptr;
    if (box && box->button(button))
    {
      box->button(button)->click();
    }
  });
}

/// Runs the event loop for a while: a timer of AnswerNextQuestion that found no box fires here,
/// not inside the next question.
void Drain()
{
  QElapsedTimer clock;
  clock.start();
  while (clock.elapsed() < 400)
  {
    QApplication::processEvents(QEventLoop::AllEvents, 50);
  }
}

QAction* QuitAction(QWidget& window)
{
  for (QAction* action : window.findChildren<QAction*>())
  {
    if (action->shortcut() == QKeySequence(QKeySequence::Quit))
    {
      return action;
    }
  }
  return nullptr;
}
}

// Issue 10's lost work: File > Quit (Ctrl+Q) with an unsaved caught region asks first;
// Cancel keeps the window, Discard quits. Without unsaved results it quits at once.
TEST(StudioWindow, QuitWithUnsavedResultsAsks)
{
  const std::string head = pvg::DefaultHeadVolume();
  const std::string stroke = pvg::FindDataFile("Strokes/head-brain-left.json");
  if (head.empty() || stroke.empty())
  {
    GTEST_SKIP() << "needs the ITK example head and Data/Strokes/head-brain-left.json";
  }
  pvg::StudioMainWindow window; // not batch mode: it may ask
  window.resize(900, 700);
  ASSERT_TRUE(window.openFile(QString::fromStdString(head)));
  window.show();
  QApplication::processEvents();
  QAction* quit = QuitAction(window);
  ASSERT_NE(quit, nullptr) << "no action with the platform's Quit shortcut";
  EXPECT_EQ(quit->shortcut(), QKeySequence(QStringLiteral("Ctrl+Q")));

  bool asked = false;
  AnswerNextQuestion(QMessageBox::Cancel, &asked);
  quit->trigger();
  Drain();
  EXPECT_FALSE(asked) << "nothing unsaved yet: no question";
  EXPECT_FALSE(window.isVisible()) << "nothing unsaved: Quit closes at once";

  window.show();
  QApplication::processEvents();
  QString error;
  ASSERT_TRUE(window.runWorkflowArguments(
    { { QStringLiteral("--stroke"), { QString::fromStdString(stroke) } } }, &error))
    << error.toStdString();
  ASSERT_TRUE(window.hasUnsavedResults());
  AnswerNextQuestion(QMessageBox::Cancel, &asked);
  quit->trigger();
  Drain();
  EXPECT_TRUE(asked) << "an unsaved region: Quit must ask";
  EXPECT_TRUE(window.isVisible()) << "Cancel keeps the window open";

  asked = false;

  AnswerNextQuestion(QMessageBox::Discard, &asked);
  quit->trigger();
  Drain();
  EXPECT_TRUE(asked);
  EXPECT_FALSE(window.isVisible()) << "Discard quits";
}

// The session the autosave writes: the catcher's strokes with their cameras, and nothing at
// all when no workflow has results.
TEST(StudioWindow, SessionHoldsTheCatchersStrokes)
{
  const std::string head = pvg::DefaultHeadVolume();
  const std::string stroke = pvg::FindDataFile("Strokes/head-brain-left.json");
  if (head.empty() || stroke.empty())
  {
    GTEST_SKIP() << "needs the ITK example head and Data/Strokes/head-brain-left.json";
  }
  pvg::StudioMainWindow window;
  ASSERT_TRUE(ShowBatchWindow(window, head));
  EXPECT_TRUE(window.sessionJson().isEmpty()) << "nothing caught: nothing to keep";
  QString error;
  ASSERT_TRUE(window.runWorkflowArguments(
    { { QStringLiteral("--stroke"), { QString::fromStdString(stroke) } } }, &error))
    << error.toStdString();
  const QJsonObject session = window.sessionJson();
  EXPECT_EQ(session.value(QStringLiteral("file")).toString().toStdString(), head);
  const QJsonObject catcher = session.value(QStringLiteral("workflows"))
                                .toObject()
                                .value(QStringLiteral("catcher"))
                                .toObject();
  ASSERT_EQ(catcher.value(QStringLiteral("strokes")).toArray().size(), 1);
  EXPECT_FALSE(catcher.value(QStringLiteral("saved")).toBool());

  // Restored on a fresh window over the same head: the same region, still unsaved.
  pvg::StudioMainWindow again;
  ASSERT_TRUE(ShowBatchWindow(again, head));
  ASSERT_TRUE(again.restoreWorkflows(session, &error)) << error.toStdString();
  EXPECT_TRUE(again.hasUnsavedResults());
  EXPECT_EQ(QJsonDocument(again.sessionJson().value(QStringLiteral("workflows")).toObject()),
            QJsonDocument(session.value(QStringLiteral("workflows")).toObject()))
    << "restoring replays the same strokes";
  // A session naming a workflow this studio lacks is refused with one line.
  QJsonObject bad = session;
  bad.insert(QStringLiteral("workflows"), QJsonObject{ { QStringLiteral("nope"), QJsonObject{} } });
  EXPECT_FALSE(again.restoreWorkflows(bad, &error));
  EXPECT_NE(error.indexOf(QStringLiteral("nope")), -1) << error.toStdString();
}

// Contour topology's traced contours are in the session too, and come back as they were.
TEST(StudioWindow, SessionHoldsTheTopologyContours)
{
  const std::string stack = pvg::FindDataFile("Contours/handle.json");
  if (stack.empty())
  {
    GTEST_SKIP() << "needs Data/Contours/handle.json";
  }
  pvg::StudioMainWindow window;
  ASSERT_TRUE(ShowBatchWorkflow(window, QStringLiteral("topology")));
  EXPECT_TRUE(window.sessionJson().isEmpty()) << "no contours: nothing to keep";
  QString error;
  ASSERT_TRUE(window.runWorkflowArguments(
    { { QStringLiteral("--contours"), { QString::fromStdString(stack) } } }, &error))
    << error.toStdString();
  const QJsonObject session = window.sessionJson();
  const QJsonObject topology = session.value(QStringLiteral("workflows"))
                                 .toObject()
                                 .value(QStringLiteral("topology"))
                                 .toObject();
  ASSERT_FALSE(topology.isEmpty());
  EXPECT_NE(topology.value(QStringLiteral("contours")).toString().indexOf(QStringLiteral("slices")),
            -1);

  pvg::StudioMainWindow again;
  ShowBatchWindow(again);
  ASSERT_TRUE(again.restoreWorkflows(session, &error)) << error.toStdString();
  EXPECT_EQ(again.activeWorkflowId().toStdString(), "topology");
  EXPECT_EQ(QJsonDocument(again.sessionJson().value(QStringLiteral("workflows")).toObject()),
            QJsonDocument(session.value(QStringLiteral("workflows")).toObject()));
  // Broken contours in a session are refused with one line, not half restored.
  QJsonObject broken = topology;
  broken.insert(QStringLiteral("contours"), QStringLiteral("{\"slices\": 3}"));
  QJsonObject bad = session;
  bad.insert(QStringLiteral("workflows"), QJsonObject{ { QStringLiteral("topology"), broken } });
  EXPECT_FALSE(again.restoreWorkflows(bad, &error));
  EXPECT_EQ(error.indexOf('\n'), -1) << error.toStdString();
}

// The stage and progress a filter reports appear in the window's status bar while it runs.
TEST(StudioWindow, ShowsTheStageAndProgressOfARun)
{
  pvg::StudioMainWindow window;
  window.setBatchMode(true);
  window.show();
  QApplication::processEvents();
  auto* bar = window.findChild<QProgressBar*>(QStringLiteral("StudioProgress"));
  ASSERT_NE(bar, nullptr);
  EXPECT_FALSE(bar->isVisible()) << "hidden while nothing runs";
  vtkNew<FailingStages> filter;
  pvg::FilterRun run;
  run.watch(filter);
  QStringList seen; // what the bar showed at each stage, read while the filter runs
  vtkNew<vtkCallbackCommand> probe;
  probe->SetClientData(&seen);
  probe->SetCallback([](vtkObject* caller, unsigned long, void* data, void*) {
    auto* list = static_cast<QStringList*>(data);
    for (QWidget* top : QApplication::topLevelWidgets())
    {
      if (auto* b = top->findChild<QProgressBar*>(QStringLiteral("StudioProgress")))
      {
        *list << QStringLiteral("%1 %2 %3")
                   .arg(QString::fromUtf8(vtkAlgorithm::SafeDownCast(caller)->GetProgressText()))
                   .arg(b->value())
                   .arg(b->isVisible() ? "shown" : "hidden");
      }
    }
  });
  filter->AddObserver(vtkCommand::ProgressEvent, probe, -1.0); // after FilterRun's observer
  QString error;
  EXPECT_FALSE(run.update(filter, &window, QStringLiteral("Stages"), &error));
  EXPECT_TRUE(seen.contains(QStringLiteral("first stage 25 shown")))
    << seen.join('|').toStdString();
  EXPECT_TRUE(seen.contains(QStringLiteral("second stage 75 shown")));
  EXPECT_FALSE(bar->isVisible()) << "hidden again after the run";
}

int main(int argc, char* argv[])
{
  pvg::QVTKOpenGLWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}

namespace
{
/// The stroke of `path` moved `shift` pixels to the right, as a file in the temporary folder.
std::string ShiftedStroke(const std::string& path, double shift, const std::string& name)
{
  vtkNew<vtkPVGStroke> stroke;
  EXPECT_TRUE(stroke->Load(path.c_str())) << stroke->GetErrorMessage();
  const int n = stroke->GetNumberOfPoints();
  std::vector<std::array<double, 2>> points(n);
  for (int i = 0; i < n; ++i)
  {
    stroke->GetPoint(i, points[i].data());
  }
  stroke->Initialize();
  for (const auto& p : points)
  {
    stroke->AddPoint(p[0] + shift, p[1]);
  }
  const std::string out = QDir::temp().filePath(QString::fromStdString(name)).toStdString();
  EXPECT_TRUE(stroke->Save(out.c_str())) << stroke->GetErrorMessage();
  return out;
}
}

// The coverage of a stroke's inside by the mask's projection (pvgCatcherCoverage.h) on a
// synthetic case: a 20-voxel cube seen along z through a parallel camera.
TEST(CatcherCoverage, ShareOfTheStrokedPolygon)
{
  vtkNew<vtkImageData> mask;
  mask->SetDimensions(64, 64, 64);
  mask->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* labels = static_cast<unsigned char*>(mask->GetScalarPointer());
  for (int k = 0; k < 64; ++k)
    for (int j = 0; j < 64; ++j)
      for (int i = 0; i < 64; ++i)
        labels[(k * 64 + j) * 64 + i] = (i >= 22 && i < 42 && j >= 22 && j < 42 && k >= 22 && k < 42);
  vtkNew<vtkCamera> camera;
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(31.5, 31.5, 31.5);
  camera->SetPosition(31.5, 31.5, 300.0);
  camera->SetViewUp(0, 1, 0);
  camera->SetParallelScale(32.0); // 64 world units over 400 pixels: 6.25 px per voxel
  camera->SetClippingRange(1, 1000);
  auto square = [&camera](double halfWidth) {
    vtkNew<vtkPVGStroke> stroke;
    stroke->SetCamera(camera, 400, 400);
    const double c = 200.0;
    for (int side = 0; side < 4; ++side)
      for (int t = 0; t < 20; ++t)
      {
        const double u = -halfWidth + 2 * halfWidth * t / 20.0;
        const double x[4] = { u, halfWidth, -u, -halfWidth }, y[4] = { -halfWidth, u, halfWidth, -u };
        stroke->AddPoint(c + x[side], c + y[side]);
      }
    return vtkSmartPointer<vtkPVGStroke>(stroke.GetPointer());
  };
  // The cube covers 20 voxels = 125 px square about the centre.
  EXPECT_GT(pvg::StrokeCoverage(mask, square(60.0)), 0.95) << "a stroke on the outline";
  const double loose = pvg::StrokeCoverage(mask, square(125.0)); // 4x the cube's area
  EXPECT_NEAR(loose, 0.25, 0.05) << "a stroke twice the outline's width";
  EXPECT_LT(loose, pvg::LowCoverage);
  vtkSmartPointer<vtkPVGStroke> open = square(60.0);
  open->SetClosedMode(0);
  EXPECT_EQ(pvg::StrokeCoverage(mask, open), -1.0) << "an open stroke has no inside to cover";
  EXPECT_EQ(pvg::StrokeCoverage(nullptr, square(60.0)), -1.0);
}

// Issue 10: "a poor result gives no hint". A loop around the brain is covered by the caught
// brain and nothing is said; the same loop moved 200 px back (its inside half over the back of
// the head, half over air) catches 88 mL covering a quarter of it, and the panel and the status
// bar say so and suggest a correction stroke.
TEST(StudioWindow, WarnsWhenTheRegionCoversLittleOfItsStroke)
{
  const std::string head = pvg::DefaultHeadVolume();
  const std::string stroke = pvg::FindDataFile("Strokes/head-brain-left.json");
  if (head.empty() || stroke.empty())
  {
    GTEST_SKIP() << "needs the ITK example head and Data/Strokes/head-brain-left.json";
  }
  pvg::StudioMainWindow window;
  ASSERT_TRUE(ShowBatchWindow(window, head));
  auto* warning = window.findChild<QLabel*>(QStringLiteral("CatcherWarning"));
  ASSERT_NE(warning, nullptr);
  QString error;
  ASSERT_TRUE(window.runWorkflowArguments(
    { { QStringLiteral("--stroke"), { QString::fromStdString(stroke) } } }, &error))
    << error.toStdString();
  EXPECT_TRUE(warning->isHidden()) << warning->text().toStdString();
  EXPECT_FALSE(window.statusBar()->currentMessage().contains("covers only"));

  const std::string loose = ShiftedStroke(stroke, 200.0, "pvg-kit-shifted-stroke.json");
  window.openFile(QString::fromStdString(head)); // a new volume: the next stroke replaces
  ASSERT_TRUE(window.runWorkflowArguments(
    { { QStringLiteral("--stroke"), { QString::fromStdString(loose) } } }, &error))
    << error.toStdString();
  std::remove(loose.c_str());
  EXPECT_FALSE(warning->isHidden()) << window.statusBar()->currentMessage().toStdString();
  EXPECT_TRUE(warning->text().contains("covers only")) << warning->text().toStdString();
  EXPECT_TRUE(warning->text().contains("add stroke")) << warning->text().toStdString();
  // The status bar says it too (whole, or in words up to an ellipsis with all of it as tooltip).
  const QString status = window.statusBar()->toolTip().isEmpty()
    ? window.statusBar()->currentMessage()
    : window.statusBar()->toolTip();
  EXPECT_TRUE(status.contains("covers only")) << status.toStdString();
  std::cout << "shifted stroke: " << warning->text().toStdString() << std::endl;
}

// Issue 10's details in the volume catcher: strokes are drawn in the layer above the red region
// (a subtract stroke is not hidden under it), and after Undo the "Last stroke" line describes
// the stroke of the state now shown (its mode), not the one undone.
TEST(StudioWindow, CatcherStrokeAboveTheRegionAndUndoneLastStroke)
{
  const std::string head = pvg::DefaultHeadVolume();
  const std::string stroke = pvg::FindDataFile("Strokes/head-brain-left.json");
  if (head.empty() || stroke.empty())
  {
    GTEST_SKIP() << "needs the ITK example head and Data/Strokes/head-brain-left.json";
  }
  pvg::StudioMainWindow window;
  ASSERT_TRUE(ShowBatchWindow(window, head));
  const QString path = QString::fromStdString(stroke);
  QString error;
  ASSERT_TRUE(window.runWorkflowArguments({ { QStringLiteral("--stroke"), { path, path } } }, &error))
    << error.toStdString(); // the second one adds
  auto* style = vtkPVGInteractorStyleStroke::SafeDownCast(
    window.view()->interactor()->GetInteractorStyle());
  ASSERT_NE(style, nullptr);
  int layer = -1;
  vtkRendererCollection* renderers = window.view()->renderWindow()->GetRenderers();
  renderers->InitTraversal();
  while (vtkRenderer* renderer = renderers->GetNextItem())
  {
    if (renderer->HasViewProp(style->GetRepresentation()))
    {
      layer = renderer->GetLayer();
    }
  }
  EXPECT_EQ(layer, 1) << "the stroke is drawn in the region's layer, above it";

  auto lastStroke = [&window]() {
    for (QLabel* label : window.findChildren<QLabel*>())
    {
      if (label->text().contains(QStringLiteral("points, ")))
      {
        return label->text();
      }
    }
    return QString();
  };
  EXPECT_TRUE(lastStroke().contains(QStringLiteral(", add"))) << lastStroke().toStdString();
  QPushButton* undo = nullptr;
  for (QPushButton* button : window.findChildren<QPushButton*>())
  {
    if (button->text() == QStringLiteral("Undo"))
    {
      undo = button;
    }
  }
  ASSERT_NE(undo, nullptr);
  undo->click();
  EXPECT_TRUE(lastStroke().contains(QStringLiteral(", replace"))) << lastStroke().toStdString();
  EXPECT_FALSE(lastStroke().contains(QStringLiteral(", add"))) << lastStroke().toStdString();
}

// A status message wider than the room beside the permanent labels shows whole words and an
// ellipsis, never a word cut in two; the whole message is the status bar's tooltip.
TEST(StudioWindow, StatusShowsWholeWords)
{
  pvg::StudioMainWindow window;
  ShowBatchWindow(window);
  const QString shortMessage = QStringLiteral("Caught 131260 voxels");
  window.showStatus(shortMessage);
  EXPECT_EQ(window.statusBar()->currentMessage(), shortMessage);
  EXPECT_TRUE(window.statusBar()->toolTip().isEmpty());
  QString longMessage = QStringLiteral("Volume catcher: the stroke misses the volume:");
  for (int i = 0; i < 12; ++i)
  {
    longMessage += QStringLiteral(" none of its points lies over the data, draw it over the head");
  }
  window.showStatus(longMessage);
  const QString shown = window.statusBar()->currentMessage();
  ASSERT_TRUE(shown.endsWith(QStringLiteral(" \u2026"))) << shown.toStdString();
  const QString words = shown.chopped(2);
  EXPECT_TRUE(longMessage.startsWith(words)) << shown.toStdString();
  EXPECT_EQ(longMessage.at(words.size()), QChar(' ')) << "the last word shown is whole";
  EXPECT_LT(QFontMetrics(window.statusBar()->font()).horizontalAdvance(shown),
            window.statusBar()->width());
  EXPECT_EQ(window.statusBar()->toolTip(), longMessage);
}

// File > Open: typing an absolute path into the dialog's file name and accepting opens it.
TEST(StudioWindow, OpenDialogTakesATypedAbsolutePath)
{
  const std::string head = pvg::DefaultHeadVolume();
  if (head.empty())
  {
    GTEST_SKIP() << "needs the ITK example head";
  }
  pvg::StudioMainWindow window; // not batch mode: the dialog is shown
  window.resize(900, 700);
  window.show();
  QApplication::processEvents();
  QAction* open = nullptr;
  for (QAction* action : window.findChildren<QAction*>())
  {
    if (action->shortcut() == QKeySequence(QKeySequence::Open))
    {
      open = action;
    }
  }
  ASSERT_NE(open, nullptr);
  bool typed = false;
  QTimer::singleShot(300, [&typed, &head]() {
    auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget());
    if (!dialog)
    {
      return;
    }
    auto* name = dialog->findChild<QLineEdit*>(QStringLiteral("fileNameEdit"));
    if (name)
    {
      name->setText(QString::fromStdString(head)); // as typed, from another folder
      typed = true;
    }
    QMetaObject::invokeMethod(dialog, "accept", Qt::QueuedConnection);
  });
  open->trigger();
  Drain();
  ASSERT_TRUE(typed) << "no Qt file dialog with a file name field was shown";
  EXPECT_EQ(window.document().path().toStdString(), head);
  EXPECT_EQ(window.scene().info().What, pvg::StudioScene::Kind::Volume);
}

// Contour topology: Extract from labels asks before it replaces traced contours (Cancel keeps
// them, Yes replaces them); the sketch panel says which operation the last stroke ran.
TEST(StudioWindow, ExtractFromLabelsAsksBeforeReplacingContours)
{
  const std::string labels = pvg::FindDataFile("KmeansTest_T1RawSkullStrip.nii.gz");
  const std::string stack = pvg::FindDataFile("Contours/handle.json");
  if (labels.empty() || stack.empty())
  {
    GTEST_SKIP() << "needs ITK's KmeansTest_T1RawSkullStrip.nii.gz and Data/Contours/handle.json";
  }
  pvg::StudioMainWindow window; // not batch mode: it may ask
  window.resize(900, 700);
  ASSERT_TRUE(window.activateWorkflow(QStringLiteral("topology")));
  ASSERT_TRUE(window.openFile(QString::fromStdString(labels)));
  window.show();
  QApplication::processEvents();
  QString error;
  ASSERT_TRUE(window.runWorkflowArguments(
    { { QStringLiteral("--contours"), { QString::fromStdString(stack) } } }, &error))
    << error.toStdString();
  auto contours = [&window]() {
    return window.sessionJson()
      .value(QStringLiteral("workflows"))
      .toObject()
      .value(QStringLiteral("topology"))
      .toObject()
      .value(QStringLiteral("contours"))
      .toString();
  };
  const QString traced = contours();
  ASSERT_FALSE(traced.isEmpty());
  QPushButton* extract = nullptr;
  for (QPushButton* button : window.findChildren<QPushButton*>())
  {
    if (button->text() == QStringLiteral("Extract from labels"))
    {
      extract = button;
    }
  }
  ASSERT_NE(extract, nullptr);
  bool asked = false;
  AnswerNextQuestion(QMessageBox::Cancel, &asked);
  extract->click();
  Drain();
  EXPECT_TRUE(asked) << "traced contours: Extract asks";
  EXPECT_EQ(contours(), traced) << "Cancel keeps the traced contours";
  asked = false;
  AnswerNextQuestion(QMessageBox::Yes, &asked);
  extract->click();
  Drain();
  EXPECT_TRUE(asked);
  EXPECT_NE(contours(), traced) << "Yes replaces them with the labels' contours";
}

TEST(StudioWindow, SketchPanelSaysWhichOperationRan)
{
  const std::string script = pvg::FindDataFile("Sketch/torus.json");
  if (script.empty())
  {
    GTEST_SKIP() << "needs Data/Sketch/torus.json";
  }
  pvg::StudioMainWindow window;
  ASSERT_TRUE(ShowBatchWorkflow(window, QStringLiteral("sketch")));
  auto* last = window.findChild<QLabel*>(QStringLiteral("SketchLastOperation"));
  ASSERT_NE(last, nullptr);
  EXPECT_TRUE(last->text().isEmpty());
  QString error;
  ASSERT_TRUE(window.runWorkflowArguments(
    { { QStringLiteral("--script"), { QString::fromStdString(script) } } }, &error))
    << error.toStdString();
  QFile file(QString::fromStdString(script));
  ASSERT_TRUE(file.open(QIODevice::ReadOnly));
  const QJsonArray operations =
    QJsonDocument::fromJson(file.readAll()).object().value(QStringLiteral("operations")).toArray();
  ASSERT_FALSE(operations.isEmpty());
  const QString op = operations.last().toObject().value(QStringLiteral("op")).toString();
  EXPECT_TRUE(last->text().startsWith(QStringLiteral("Last: ") + op)) << last->text().toStdString();
  EXPECT_TRUE(last->text().contains(QStringLiteral("voxels changed"))) << last->text().toStdString();
}

// Contour topology opens on the volume's middle slice (slice 0 of the head is black), whether
// the volume was opened before or after the workflow was chosen.
TEST(StudioWindow, TopologyOpensOnTheMiddleSlice)
{
  const std::string head = pvg::DefaultHeadVolume();
  if (head.empty())
  {
    GTEST_SKIP() << "needs the ITK example head";
  }
  for (const bool topologyFirst : { false, true })
  {
    pvg::StudioMainWindow window;
    window.setBatchMode(true);
    window.resize(900, 700);
    if (topologyFirst)
    {
      ASSERT_TRUE(window.activateWorkflow(QStringLiteral("topology")));
    }
    ASSERT_TRUE(window.openFile(QString::fromStdString(head)));
    ASSERT_TRUE(window.activateWorkflow(QStringLiteral("topology")));
    window.show();
    QApplication::processEvents();
    auto* slider = window.findChild<QSlider*>(QStringLiteral("TopologySlice"));
    ASSERT_NE(slider, nullptr);
    const int slices = window.document().volume()->GetDimensions()[2];
    EXPECT_EQ(slider->maximum(), slices - 1);
    EXPECT_EQ(slider->value(), slices / 2) << (topologyFirst ? "chosen first" : "opened first");
  }
}

// The volume's kept image (pvgVolumeFrameCache.h): after the full-quality frame that follows
// idle time, a render of the same view reuses it and shows the same picture as a full-quality
// cast; a camera move casts again, at interactive quality.
TEST(StudioWindow, KeptVolumeFrameShowsWhatAFullRenderShows)
{
  const std::string head = pvg::DefaultHeadVolume();
  if (head.empty())
  {
    GTEST_SKIP() << "needs the ITK example head";
  }
  pvg::StudioMainWindow window;
  ASSERT_TRUE(ShowBatchWindow(window, head));
  auto* cache = window.view()->findChild<pvg::VolumeFrameCache*>();
  ASSERT_NE(cache, nullptr);
  QElapsedTimer clock;
  clock.start();
  while (!cache->lastRenderFull() && clock.elapsed() < 60000)
  {
    QApplication::processEvents(QEventLoop::AllEvents, 50); // the full frame after idle
  }
  ASSERT_TRUE(cache->lastRenderFull()) << "no full-quality frame within 60 s";
  const QImage full = window.view()->grabFrame();
  window.requestRender();
  const QImage kept = window.view()->grabFrame();
  EXPECT_TRUE(cache->lastRenderReused()) << "the same view: the kept image";
  ASSERT_EQ(full.size(), kept.size());
  long differ = 0;
  for (int y = 0; y < full.height(); ++y)
  {
    for (int x = 0; x < full.width(); ++x)
    {
      const QRgb a = full.pixel(x, y), b = kept.pixel(x, y);
      differ += std::abs(qRed(a) - qRed(b)) + std::abs(qGreen(a) - qGreen(b)) +
          std::abs(qBlue(a) - qBlue(b)) > 12;
    }
  }
  EXPECT_LT(differ, full.width() * full.height() / 200) << differ << " pixels differ";
  window.setView(QStringLiteral("anterior"));
  window.view()->grabFrame();
  EXPECT_FALSE(cache->lastRenderReused()) << "another view: cast anew";
  EXPECT_FALSE(cache->lastRenderFull()) << "at interactive quality first";
}
