// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The studio's Illustration workflow in a real window under Xvfb (label "image"): a replayed
// cut gives the section `pvg illustrate` makes; clicks on the section select regions and a
// click on empty space closes; the right button rotates on the model and pans elsewhere; the
// section fills in coarse then fine while the event loop keeps running; a modeling session
// saves a model the pipeline reads, never over the model read.
#include "pvgIllustrationWorkflow.h"

#include "pvgAtomicFile.h"
#include "pvgDataLocator.h"
#include "pvgError.h"
#include "pvgGimpPattern.h"
#include "pvgIllustrationPanel.h"
#include "pvgJsonFormats.h"
#include "pvgQVTKOpenGLWidget.h"
#include "pvgStudioMainWindow.h"
#include "pvgStudioOptions.h"

#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QLabel>
#include <QMimeData>
#include <QMouseEvent>
#include <QTemporaryDir>
#include <QTimer>
#include <QUrl>

#include <vtkCallbackCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyle.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>

namespace
{
std::string EggModel()
{
  return pvg::ProjectDataDirectory() + "/Illustration/egg.json";
}

pvg::Stroke EggStroke()
{
  return pvg::ReadStrokeFile(pvg::ProjectDataDirectory() + "/Illustration/egg-cut.json");
}

/// Whether the shipped egg's installed images are here (gimp-data, insighttoolkit5-examples).
bool EggAvailable(std::string* why)
{
  try
  {
    pvg::ReadIllustrationModel(EggModel());
    return true;
  }
  catch (const std::exception& e)
  {
    *why = e.what();
    return false;
  }
}

/// The window with the Illustration workflow active, and the workflow.
pvg::IllustrationWorkflow* Open(pvg::StudioMainWindow& window, bool batch)
{
  window.setBatchMode(batch);
  window.resize(1000, 700);
  EXPECT_TRUE(window.activateWorkflow(QStringLiteral("illustration")));
  window.show();
  QApplication::processEvents();
  auto* panel = window.findChild<QWidget*>(QStringLiteral("IllustrationPanel"));
  if (!panel)
  {
    return nullptr;
  }
  return static_cast<pvg::IllustrationWorkflow*>(
    panel->property("pvgIllustrationWorkflow").value<void*>());
}

pvg::IllustrationAction Action(const std::string& op, const std::string& region = {})
{
  pvg::IllustrationAction a;
  a.Op = op;
  a.Region = region;
  return a;
}

/// A display point of the view over a section pixel of `region` (scanning the view).
bool FindSectionPoint(pvg::IllustrationWorkflow& wf, int region, const QSize& size, int* x, int* y)
{
  const pvg::IllustrationSection& s = *wf.section();
  for (int j = size.height() / 8; j < size.height(); j += 6)
  {
    for (int i = size.width() / 8; i < size.width(); i += 6)
    {
      int px = 0, py = 0;
      if (wf.sectionPixelAt(i, j, &px, &py) &&
          s.Region[static_cast<std::size_t>(py) * s.Width + px] == region)
      {
        *x = i;
        *y = j;
        return true;
      }
    }
  }
  return false;
}
}

#define SKIP_WITHOUT_EGG()                                                                         \
  std::string why;                                                                                 \
  if (!EggAvailable(&why))                                                                         \
  {                                                                                                \
    GTEST_SKIP() << "the shipped egg needs its installed images: " << why;                         \
  }

// The cut replayed in the studio gives the same fine section as the pipeline
// (pvg::CutIllustration with the default options, what `pvg illustrate --section` writes).
TEST(StudioIllustration, ModelFileOpensInTheIllustrationWorkflow)
{
  // `pvg-studio egg.json`, as a newcomer tries it: FILE becomes --model and selects the workflow.
  const QString egg = QString::fromStdString(EggModel());
  const pvg::StudioOptions options = pvg::ParseStudioOptions({ "pvg-studio", egg });
  EXPECT_EQ(options.Workflow.toStdString(), "illustration");
  EXPECT_TRUE(options.File.isEmpty());
  ASSERT_EQ(options.Arguments.count("--model"), 1u);
  EXPECT_EQ(options.Arguments.at("--model").value(0), egg);
  // A JSON file that is no model stays FILE (the volume and mesh readers then say what it is).
  const QString stroke =
    QString::fromStdString(pvg::ProjectDataDirectory() + "/Illustration/egg-cut.json");
  EXPECT_EQ(pvg::ParseStudioOptions({ "pvg-studio", stroke }).File, stroke);
  // The model twice, or with another workflow's option: one line.
  EXPECT_THROW(pvg::ParseStudioOptions({ "pvg-studio", egg, "--model", egg }), pvg::InputError);
  EXPECT_THROW(pvg::ParseStudioOptions({ "pvg-studio", egg, "--script", "s.json" }),
               pvg::InputError);
}

TEST(StudioIllustration, ReplayedCutGivesTheCommandsSection)
{
  SKIP_WITHOUT_EGG();
  pvg::StudioMainWindow window;
  pvg::IllustrationWorkflow* wf = Open(window, true);
  ASSERT_NE(wf, nullptr);
  QString error;
  ASSERT_TRUE(wf->openModel(QString::fromStdString(EggModel()), &error)) << error.toStdString();
  pvg::IllustrationAction cut = Action("cut");
  cut.Cut = EggStroke();
  ASSERT_TRUE(wf->apply(cut, &error)) << error.toStdString();
  ASSERT_TRUE(wf->waitIdle(120000));
  ASSERT_TRUE(wf->isOpen());
  const pvg::IllustrationSection* shown = wf->section();
  ASSERT_NE(shown, nullptr);
  EXPECT_EQ(shown->Level, 0) << "the fine level replaced the coarse preview";

  const pvg::IllustrationModel model = pvg::ReadIllustrationModel(EggModel());
  const pvg::PreparedIllustration prepared(model, pvg::IllustrationOptions());
  const pvg::IllustrationCut reference = pvg::CutIllustration(prepared, EggStroke(), "stroke");
  ASSERT_EQ(shown->Width, reference.Section.Width);
  ASSERT_EQ(shown->Height, reference.Section.Height);
  EXPECT_EQ(shown->Region, reference.Section.Region);
  EXPECT_TRUE(shown->Colour.Values == reference.Section.Colour.Values) << "the same bytes";
  EXPECT_EQ(wf->recording().Actions.size(), 1u);

  // The view shows the section: a good share of the frame is neither background nor surface.
  const QImage frame = window.view()->grabFrame();
  long textured = 0;
  for (int y = 0; y < frame.height(); y += 2)
  {
    for (int x = 0; x < frame.width(); x += 2)
    {
      const QColor c = frame.pixelColor(x, y);
      textured += std::abs(c.red() - c.blue()) > 40 && c.red() < 200; // the yolk's browns
    }
  }
  EXPECT_GT(textured, 500) << "the yolk's section is not in the view";
}

// Clicks: on the section a region is selected (the panel names it); on empty space the model
// closes. Both are recorded.
TEST(StudioIllustration, ClickSelectsARegionAndEmptySpaceCloses)
{
  SKIP_WITHOUT_EGG();
  pvg::StudioMainWindow window;
  pvg::IllustrationWorkflow* wf = Open(window, true);
  ASSERT_NE(wf, nullptr);
  QString error;
  ASSERT_TRUE(wf->openModel(QString::fromStdString(EggModel()), &error));
  pvg::IllustrationAction cut = Action("cut");
  cut.Cut = EggStroke();
  ASSERT_TRUE(wf->apply(cut, &error)) << error.toStdString();
  ASSERT_TRUE(wf->waitIdle(120000));
  window.view()->grabFrame(); // rendered: the picker sees the scene
  const QSize size = window.view()->size() * window.view()->devicePixelRatioF();
  int x = 0, y = 0;
  ASSERT_TRUE(FindSectionPoint(*wf, wf->model()->FindRegion("yolk"), size, &x, &y));
  wf->clicked(x, y);
  EXPECT_EQ(wf->selectedRegion(), QStringLiteral("yolk"));
  auto* panel = static_cast<pvg::IllustrationPanel*>(
    window.findChild<QWidget*>(QStringLiteral("IllustrationPanel")));
  EXPECT_TRUE(panel->RegionLabel->text().startsWith(QStringLiteral("yolk: layered")))
    << panel->RegionLabel->text().toStdString();
  ASSERT_TRUE(FindSectionPoint(*wf, wf->model()->FindRegion("white"), size, &x, &y));
  wf->clicked(x, y);
  EXPECT_EQ(wf->selectedRegion(), QStringLiteral("white"));
  wf->clicked(3, 3); // a corner of the view: empty space
  EXPECT_FALSE(wf->isOpen());
  const auto& actions = wf->recording().Actions;
  ASSERT_EQ(actions.size(), 4u);
  EXPECT_EQ(actions[1].Op, "select");
  EXPECT_EQ(actions[1].Region, "yolk");
  EXPECT_EQ(actions[3].Op, "close");
}

TEST(StudioIllustration, RightDragRotatesOnTheModelAndPansElsewhere)
{
  SKIP_WITHOUT_EGG();
  pvg::StudioMainWindow window;
  pvg::IllustrationWorkflow* wf = Open(window, true);
  ASSERT_NE(wf, nullptr);
  QString error;
  ASSERT_TRUE(wf->openModel(QString::fromStdString(EggModel()), &error));
  window.view()->grabFrame();
  auto* style = vtkInteractorStyle::SafeDownCast(wf->interactorStyle());
  ASSERT_NE(style, nullptr);
  vtkRenderWindowInteractor* interactor = window.view()->interactor();
  const QSize size = window.view()->size() * window.view()->devicePixelRatioF();
  auto press = [&](int x, int y) {
    interactor->SetEventInformation(x, y);
    interactor->InvokeEvent(vtkCommand::RightButtonPressEvent);
    const int state = style->GetState();
    interactor->InvokeEvent(vtkCommand::RightButtonReleaseEvent);
    return state;
  };
  EXPECT_EQ(press(size.width() / 2, size.height() / 2), VTKIS_ROTATE) << "on the egg";
  EXPECT_EQ(press(4, 4), VTKIS_PAN) << "in a corner";
  EXPECT_EQ(style->GetState(), VTKIS_NONE);
}

// Off the GUI thread: the event loop keeps turning while the cut and both levels are made;
// the coarse preview shows first. Prints the times (Documentation/benchmarks.md).
TEST(StudioIllustration, SectionFillsInCoarseThenFineWithoutBlocking)
{
  SKIP_WITHOUT_EGG();
  pvg::StudioMainWindow window;
  pvg::IllustrationWorkflow* wf = Open(window, false);
  ASSERT_NE(wf, nullptr);
  QString error;
  ASSERT_TRUE(wf->openModel(QString::fromStdString(EggModel()), &error));
  ASSERT_TRUE(wf->waitIdle(120000));
  ASSERT_NE(wf->model(), nullptr);
  window.view()->grabFrame();
  QElapsedTimer clock;
  double longest = 0.0, last = 0.0;
  int ticks = 0; // the ticker's turns while the cut is under way
  QTimer ticker;
  ticker.setInterval(5);
  QObject::connect(&ticker, &QTimer::timeout, [&]() {
    const double now = clock.nsecsElapsed() / 1e6;
    longest = std::max(longest, now - last);
    last = now;
    ticks += wf->busy() ? 1 : 0;
  });
  clock.start();
  ticker.start();
  // The reference: the same ticker for a second with nothing to do (the machine's own pauses).
  while (clock.elapsed() < 1000)
  {
    QApplication::processEvents(QEventLoop::AllEvents, 5);
  }
  const double idle = longest;
  longest = 0.0;
  clock.restart();
  last = 0.0;
  bool coarseFirst = false;
  // How long the view's frames take meanwhile (the GUI thread renders them).
  QElapsedTimer frame;
  double longestFrame = 0.0;
  vtkNew<vtkCallbackCommand> onRender;
  onRender->SetClientData(&frame);
  onRender->SetCallback([](vtkObject*, unsigned long event, void* data, void*) {
    auto* t = static_cast<QElapsedTimer*>(data);
    if (event == vtkCommand::StartEvent)
    {
      t->start();
    }
  });
  vtkNew<vtkCallbackCommand> onRendered;
  onRendered->SetClientData(&frame);
  std::pair<QElapsedTimer*, double*> sink{ &frame, &longestFrame };
  onRendered->SetClientData(&sink);
  onRendered->SetCallback([](vtkObject*, unsigned long, void* data, void*) {
    auto* s = static_cast<std::pair<QElapsedTimer*, double*>*>(data);
    *s->second = std::max(*s->second, s->first->nsecsElapsed() / 1e6);
  });
  window.view()->renderWindow()->AddObserver(vtkCommand::StartEvent, onRender);
  window.view()->renderWindow()->AddObserver(vtkCommand::EndEvent, onRendered);
  wf->strokeDrawn(EggStroke());
  EXPECT_TRUE(wf->busy()) << "the cut runs in the background";
  while (wf->times().FineShownMs < 0 && clock.elapsed() < 120000)
  {
    QApplication::processEvents(QEventLoop::AllEvents, 5);
    if (wf->times().CoarseShownMs >= 0 && wf->times().FineShownMs < 0 && wf->section())
    {
      coarseFirst = coarseFirst || wf->section()->Level > 0;
    }
  }
  ticker.stop();
  wf->waitIdle(5000);
  const pvg::IllustrationTimes& t = wf->times();
  ASSERT_GT(t.FineShownMs, 0.0) << "no fine section within 120 s";
  EXPECT_TRUE(coarseFirst) << "the coarse preview was shown before the fine level";
  EXPECT_LT(t.CoarseShownMs, t.FineShownMs);
  std::cout << "[ figures  ] release to coarse shown " << t.CoarseShownMs << " ms, to fine "
            << t.FineShownMs << " ms; longest showing step " << t.LongestBlockMs
            << " ms; longest event-loop gap " << longest << " ms (idle, before: " << idle
            << " ms); longest frame " << longestFrame << " ms" << std::endl;
  // The loop turned while the cut ran in the background: the 5 ms ticker fired during it (a
  // cut on the GUI thread would give it no turn until done). How long the gaps were is load
  // and machine: the figures above and benchmarks.md, not an assertion here.
  EXPECT_GE(ticks, 3) << "the event loop did not turn while the cut was under way";
}

// A modeling session: the yolk made isotropic from a GIMP wood pattern, cut, saved; the saved
// model reads with the yolk as edited, and saving over the model read is refused.
TEST(StudioIllustration, ModelingSavesAModelThePipelineReads)
{
  SKIP_WITHOUT_EGG();
  if (pvg::FindGimpPattern("Wood/wood2.pat").empty())
  {
    GTEST_SKIP() << "needs gimp-data's Wood/wood2.pat";
  }
  pvg::StudioMainWindow window;
  pvg::IllustrationWorkflow* wf = Open(window, true);
  ASSERT_NE(wf, nullptr);
  QString error;
  ASSERT_TRUE(wf->openModel(QString::fromStdString(EggModel()), &error));
  ASSERT_TRUE(wf->apply(Action("select", "yolk"), &error)) << error.toStdString();
  auto type = Action("type", "yolk");
  type.Type = "isotropic";
  ASSERT_TRUE(wf->apply(type, &error)) << error.toStdString();
  auto image = Action("image", "yolk");
  image.Image = "gimp:Wood/wood2.pat";
  ASSERT_TRUE(wf->apply(image, &error)) << error.toStdString();
  auto outside = Action("rect", "yolk");
  outside.Rect = { 0, 0, 4000, 20 };
  EXPECT_FALSE(wf->apply(outside, &error));
  EXPECT_NE(error.indexOf(QStringLiteral("outside the image")), -1) << error.toStdString();
  auto rect = Action("rect", "yolk");
  rect.Rect = { 8, 8, 64, 56 };
  ASSERT_TRUE(wf->apply(rect, &error)) << error.toStdString();
  EXPECT_TRUE(wf->hasUnsavedResults());
  auto cut = Action("cut");
  cut.Cut = EggStroke();
  ASSERT_TRUE(wf->apply(cut, &error)) << error.toStdString();
  ASSERT_TRUE(wf->waitIdle(120000));
  ASSERT_NE(wf->section(), nullptr);
  EXPECT_EQ(wf->model()->Regions[1].Texture.Type, pvg::TextureType::Isotropic);

  QTemporaryDir folder;
  const QString saved = folder.filePath(QStringLiteral("edited/egg.json"));
  QDir(folder.path()).mkdir(QStringLiteral("edited"));
  auto save = Action("save");
  save.Path = saved.toStdString();
  ASSERT_TRUE(wf->apply(save, &error)) << error.toStdString();
  EXPECT_FALSE(wf->hasUnsavedResults());
  const pvg::IllustrationModel back = pvg::ReadIllustrationModel(saved.toStdString());
  const pvg::RegionTexture& yolk =
    back.Regions[static_cast<std::size_t>(back.FindRegion("yolk"))].Texture;
  EXPECT_EQ(yolk.Type, pvg::TextureType::Isotropic);
  EXPECT_EQ(yolk.Image, "gimp:Wood/wood2.pat");
  EXPECT_EQ(yolk.Rect, (std::array<int, 4>{ 8, 8, 64, 56 }));
  // The saved model cuts as the studio showed it.
  const pvg::PreparedIllustration prepared(back, pvg::IllustrationOptions());
  const pvg::IllustrationCut again = pvg::CutIllustration(prepared, EggStroke(), "stroke");
  EXPECT_EQ(again.Section.Region, wf->section()->Region);

  const std::string before = pvg::ReadTextFile(EggModel());
  auto over = Action("save");
  over.Path = EggModel();
  EXPECT_FALSE(wf->apply(over, &error));
  EXPECT_NE(error.indexOf(QStringLiteral("would overwrite")), -1) << error.toStdString();
  EXPECT_EQ(pvg::ReadTextFile(EggModel()), before);

  // An edit that leaves the model incomplete cannot be saved; the line says why.
  auto layered = Action("type", "white");
  layered.Type = "layered";
  ASSERT_TRUE(wf->apply(layered, &error));
  save.Path = folder.filePath(QStringLiteral("incomplete.json")).toStdString();
  EXPECT_FALSE(wf->apply(save, &error));
  EXPECT_NE(error.indexOf(QStringLiteral("a layered texture needs it")), -1) << error.toStdString();
  EXPECT_FALSE(QFileInfo::exists(folder.filePath(QStringLiteral("incomplete.json"))));
}

// The drawn gestures: a drag on the panel's image rubber-bands the rectangle, a drag in the
// bound mode draws the layered bound; a stroke over the open section in the lower-line mode
// becomes a 3D polyline on the section, a click near the yolk's boundary in the upper-click mode
// takes the yolk's surface. Each is recorded as its action.
TEST(StudioIllustration, GesturesOnTheImageAndTheSectionBecomeActions)
{
  SKIP_WITHOUT_EGG();
  pvg::StudioMainWindow window;
  pvg::IllustrationWorkflow* wf = Open(window, true);
  ASSERT_NE(wf, nullptr);
  window.resize(1100, 900);
  QApplication::processEvents();
  QString error;
  ASSERT_TRUE(wf->openModel(QString::fromStdString(EggModel()), &error));
  pvg::IllustrationAction cut = Action("cut");
  cut.Cut = EggStroke();
  ASSERT_TRUE(wf->apply(cut, &error)) << error.toStdString();
  ASSERT_TRUE(wf->apply(Action("select", "white"), &error));
  window.view()->grabFrame();
  auto* panel = static_cast<pvg::IllustrationPanel*>(
    window.findChild<QWidget*>(QStringLiteral("IllustrationPanel")));
  pvg::IllustrationImageView* image = panel->Picture;
  ASSERT_TRUE(image->isVisible());
  auto drag = [image](const std::vector<QPointF>& points) {
    auto send = [image](QEvent::Type type, const QPointF& p, Qt::MouseButtons buttons) {
      QMouseEvent event(type, p, image->mapToGlobal(p), Qt::LeftButton, buttons, Qt::NoModifier);
      QApplication::sendEvent(image, &event);
    };
    send(QEvent::MouseButtonPress, points.front(), Qt::LeftButton);
    for (std::size_t i = 1; i < points.size(); ++i)
    {
      send(QEvent::MouseMove, points[i], Qt::LeftButton);
    }
    send(QEvent::MouseButtonRelease, points.back(), Qt::NoButton);
  };
  // The white's crinkle paper is 128 x 128: image pixel (x, y) is at widget (x, y) * scale.
  const QPointF a = image->toWidget(QPointF(10, 20)), b = image->toWidget(QPointF(90, 100));
  drag({ a, (a + b) / 2, b });
  ASSERT_FALSE(wf->recording().Actions.empty());
  const pvg::IllustrationAction& rect = wf->recording().Actions.back();
  EXPECT_EQ(rect.Op, "rect");
  EXPECT_NEAR(rect.Rect[0], 10, 1);
  EXPECT_NEAR(rect.Rect[1], 20, 1);
  EXPECT_NEAR(rect.Rect[2], 90, 1);
  EXPECT_NEAR(rect.Rect[3], 100, 1);
  panel->ImageMode->setCurrentIndex(1); // upper bound
  drag({ image->toWidget(QPointF(5, 10)), image->toWidget(QPointF(60, 14)),
         image->toWidget(QPointF(120, 10)) });
  EXPECT_EQ(wf->recording().Actions.back().Op, "image_bound");
  EXPECT_EQ(wf->recording().Actions.back().Bound, "upper");
  EXPECT_GE(wf->recording().Actions.back().ImagePoints.size(), 3u);

  // On the section: a stroke across the yolk in the lower-line mode.
  const QSize size = window.view()->size() * window.view()->devicePixelRatioF();
  int x = 0, y = 0;
  ASSERT_TRUE(FindSectionPoint(*wf, wf->model()->FindRegion("yolk"), size, &x, &y));
  wf->setStrokeMode(pvg::IllustrationStrokeMode::LowerLine);
  pvg::Stroke line = EggStroke();
  line.Points = { { x - 8.0, y - 8.0 }, { x + 0.0, y + 0.0 }, { x + 8.0, y + 8.0 } };
  wf->strokeDrawn(line);
  const pvg::IllustrationAction& bound = wf->recording().Actions.back();
  ASSERT_EQ(bound.Op, "bound_polyline");
  EXPECT_EQ(bound.Bound, "lower");
  EXPECT_GE(bound.Polyline.size(), 2u);
  // Near the yolk's boundary: scan outwards from the yolk point to the first white pixel.
  int px = 0, py = 0;
  ASSERT_TRUE(wf->sectionPixelAt(x, y, &px, &py));
  wf->setStrokeMode(pvg::IllustrationStrokeMode::UpperClick);
  wf->clicked(x, y);
  const pvg::IllustrationAction& surface = wf->recording().Actions.back();
  ASSERT_EQ(surface.Op, "bound_surface");
  EXPECT_EQ(surface.Bound, "upper");
  EXPECT_EQ(surface.Surface, "yolk") << "the boundary nearest a yolk pixel is the yolk's surface";

  // An image file dropped on the picture becomes the region's reference ("open or drop").
  const std::string dropped = pvg::FindDataFile("VisibleWomanHeadSlice.png");
  const std::string selected = surface.Region;
  if (!dropped.empty())
  {
    QMimeData data;
    data.setUrls({ QUrl::fromLocalFile(QString::fromStdString(dropped)) });
    // As a drag from a file manager arrives: enter (accepted only for an image), then drop.
    QDragEnterEvent enter(QPoint(20, 20), Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(image, &enter);
    EXPECT_TRUE(enter.isAccepted());
    QDropEvent drop(QPointF(20, 20), Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(image, &drop);
    EXPECT_TRUE(drop.isAccepted());
    ASSERT_EQ(wf->recording().Actions.back().Op, "image");
    EXPECT_EQ(wf->recording().Actions.back().Image, dropped);
    EXPECT_EQ(wf->recording().Actions.back().Region, selected);
    QMimeData text;
    text.setText(QStringLiteral("not a file"));
    EXPECT_TRUE(pvg::IllustrationImageView::DroppedImage(&text).isEmpty());
  }
}

TEST(StudioIllustration, BadModelIsOneLine)
{
  pvg::StudioMainWindow window;
  pvg::IllustrationWorkflow* wf = Open(window, true);
  ASSERT_NE(wf, nullptr);
  QTemporaryDir folder;
  const QString path = folder.filePath(QStringLiteral("bad.json"));
  pvg::WriteTextFile(path.toStdString(),
                     "{\"format\": \"pvg-illustration\", \"version\": 1, \"regions\": [{\"name\": "
                     "\"a\", \"mesh\": \"missing.ply\", \"texture\": {\"type\": \"isotropic\"}}]}");
  QString error;
  EXPECT_FALSE(wf->openModel(path, &error));
  EXPECT_FALSE(error.isEmpty());
  EXPECT_EQ(error.indexOf(QLatin1Char('\n')), -1) << error.toStdString();
  EXPECT_EQ(wf->model(), nullptr);
}

int main(int argc, char* argv[])
{
  pvg::QVTKOpenGLWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
