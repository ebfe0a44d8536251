// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The studio's Knife workflow in a real window under Xvfb: a knife cut sent as a script, then
// two freeform stroke cuts drawn as Shift+left drags through Qt mouse events; Ctrl+Z twice and
// Ctrl+Shift+Z once through Qt key events leave the model as it was after the first and the
// second cut (kept and thrown-away volumes, triangles); a third Ctrl+Z gives the whole model
// back. The stroke drawn in the studio is the stroke `pvg knife --stroke` replays: the studio's
// saved stroke cuts the model before it to the same pieces through pvg::StrokeKnifeCut.
#include "pvgKnifeWorkflow.h"

#include "pvgDataLocator.h"
#include "pvgJsonFormats.h"
#include "pvgMeshIO.h"
#include "pvgPolyDataMesh.h"
#include "pvgQVTKOpenGLWidget.h"
#include "pvgStudioMainWindow.h"

#include <QApplication>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QTemporaryDir>
#include <QtTest/QTest>

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>

#include <gtest/gtest.h>

#include <cmath>

namespace
{
std::string SphereModel()
{
  return pvg::ProjectDataDirectory() + "/Knife/sphere.ply";
}

/// What the model looks like after some cuts: enough to tell one state from another.
struct State
{
  std::size_t Cuts = 0;
  double Kept = 0.0, Gone = 0.0;
  std::size_t KeptTriangles = 0;
};

State Now(const pvg::KnifeWorkflow& wf)
{
  State s;
  s.Cuts = wf.outcome().Cuts.size();
  for (const pvg::KnifePiece& piece : wf.outcome().Pieces)
  {
    (piece.Kept ? s.Kept : s.Gone) += piece.Volume;
    s.KeptTriangles += piece.Kept ? piece.Mesh.Triangles.size() : 0;
  }
  return s;
}

void ExpectSame(const State& a, const State& b, const char* what)
{
  EXPECT_EQ(a.Cuts, b.Cuts) << what;
  EXPECT_NEAR(a.Kept, b.Kept, 1e-9 * std::abs(b.Kept)) << what;
  EXPECT_NEAR(a.Gone, b.Gone, 1e-9 * std::max(1.0, std::abs(b.Gone))) << what;
  EXPECT_EQ(a.KeptTriangles, b.KeptTriangles) << what;
}

/// The knife's renderer (the workflow puts its own in the view's window).
vtkRenderer* KnifeRenderer(pvg::StudioMainWindow& window)
{
  return window.view()->renderWindow()->GetRenderers()->GetFirstRenderer();
}

/// A Shift+left drag through Qt mouse events, straight from a to b (VTK display pixels).
void ShiftDrag(pvg::StudioMainWindow& window, double ax, double ay, double bx, double by)
{
  QWidget* view = window.view();
  const double ratio = view->devicePixelRatioF();
  const int height = view->height();
  auto at = [&](double x, double y) { return QPointF(x / ratio, height - y / ratio); };
  auto send = [&](QEvent::Type type, const QPointF& p, Qt::MouseButtons buttons) {
    QMouseEvent event(type, p, view->mapToGlobal(p), Qt::LeftButton, buttons, Qt::ShiftModifier);
    QApplication::sendEvent(view, &event);
  };
  send(QEvent::MouseButtonPress, at(ax, ay), Qt::LeftButton);
  const int steps = 40;
  for (int i = 1; i <= steps; ++i)
  {
    const double t = static_cast<double>(i) / steps;
    send(QEvent::MouseMove, at(ax + t * (bx - ax), ay + t * (by - ay)), Qt::LeftButton);
  }
  send(QEvent::MouseButtonRelease, at(bx, by), Qt::NoButton);
  QApplication::processEvents();
}

/// A vertical stroke over the kept part, at `fraction` of its width seen on screen (0 left,
/// 1 right), from above it to below it: the swept stroke goes through the whole model.
void StrokeAcross(pvg::StudioMainWindow& window, const pvg::KnifeWorkflow& wf, double fraction)
{
  double b[6] = { 1, -1, 1, -1, 1, -1 };
  for (const pvg::KnifePiece& piece : wf.outcome().Pieces)
  {
    for (const pvg::Vec3& p : piece.Kept ? piece.Mesh.Points : std::vector<pvg::Vec3>())
    {
      for (int k = 0; k < 3; ++k)
      {
        b[2 * k] = std::min(b[2 * k], p[k]);
        b[2 * k + 1] = std::max(b[2 * k + 1], p[k]);
      }
    }
  }
  vtkRenderer* renderer = KnifeRenderer(window);
  double lo[2] = { 1e9, 1e9 }, hi[2] = { -1e9, -1e9 };
  for (int c = 0; c < 8; ++c)
  {
    renderer->SetWorldPoint(b[c & 1], b[2 + ((c >> 1) & 1)], b[4 + ((c >> 2) & 1)], 1.0);
    renderer->WorldToDisplay();
    const double* d = renderer->GetDisplayPoint();
    for (int k = 0; k < 2; ++k)
    {
      lo[k] = std::min(lo[k], d[k]);
      hi[k] = std::max(hi[k], d[k]);
    }
  }
  const double x = lo[0] + fraction * (hi[0] - lo[0]);
  ShiftDrag(window, x, hi[1] + 25.0, x, lo[1] - 25.0); // downwards: its left is the right
}

void Key(pvg::StudioMainWindow& window, Qt::KeyboardModifiers modifiers)
{
  // Ctrl+Z is a window shortcut: it fires only in the active window. The suite runs its
  // studio tests side by side on one X server, where another test's window may take the
  // focus at any time, so this window is made Qt's active one right before the key, which is
  // delivered synchronously (no focus event can come between).
  QApplication::setActiveWindow(&window);
  QTest::keyClick(window.view(), Qt::Key_Z, modifiers);
  QApplication::processEvents();
}
}

TEST(StudioKnife, UndoTwiceRedoOnceThroughQtKeys)
{
  pvg::StudioMainWindow window;
  window.setBatchMode(true); // no dialogs; events still go through Qt
  window.resize(1000, 700);
  ASSERT_TRUE(window.openFile(QString::fromStdString(SphereModel())));
  ASSERT_TRUE(window.activateWorkflow(QStringLiteral("knife")));
  window.show();
  window.activateWindow();
  QApplication::processEvents();
  auto* panel = window.findChild<QWidget*>(QStringLiteral("knifePanel"));
  ASSERT_NE(panel, nullptr);
  auto* wf = static_cast<pvg::KnifeWorkflow*>(panel->property("pvgKnifeWorkflow").value<void*>());
  ASSERT_NE(wf, nullptr);
  const State whole = Now(*wf);
  ASSERT_EQ(whole.Cuts, 0u);

  // Cut 1: the slice of Data/Knife, sent as mouse events to the view.
  QString error;
  pvg::WorkflowArguments arguments;
  arguments[QStringLiteral("--knife-script")] = QStringList(
    QString::fromStdString(pvg::ProjectDataDirectory() + "/Knife/sphere-slice.json"));
  ASSERT_TRUE(window.runWorkflowArguments(arguments, &error)) << error.toStdString();
  const State one = Now(*wf);
  ASSERT_EQ(one.Cuts, 1u);
  window.view()->grabFrame();

  // Cuts 2 and 3: freeform strokes through Qt mouse events with Shift held.
  StrokeAcross(window, *wf, 0.70);
  const State two = Now(*wf);
  ASSERT_EQ(two.Cuts, 2u) << wf->lastStatus().toStdString();
  EXPECT_LT(two.Kept, one.Kept);
  EXPECT_EQ(wf->outcome().Cuts.back().Mode, "stroke");
  const pvg::Stroke drawn = wf->lastStroke();
  StrokeAcross(window, *wf, 0.45);
  const State three = Now(*wf);
  ASSERT_EQ(three.Cuts, 3u) << wf->lastStatus().toStdString();
  EXPECT_LT(three.Kept, two.Kept);
  for (const State& s : { one, two, three })
  {
    EXPECT_NEAR((s.Kept + s.Gone) / whole.Kept, 1.0, 1e-6) << "the pieces add up to the sphere";
  }

  Key(window, Qt::ControlModifier);
  ExpectSame(Now(*wf), two, "after one Ctrl+Z: the second cut");
  Key(window, Qt::ControlModifier);
  ExpectSame(Now(*wf), one, "after two Ctrl+Z: the first cut");
  Key(window, Qt::ControlModifier | Qt::ShiftModifier);
  ExpectSame(Now(*wf), two, "after Ctrl+Shift+Z: the second cut again");
  Key(window, Qt::ControlModifier);
  Key(window, Qt::ControlModifier);
  ExpectSame(Now(*wf), whole, "the knife's cut undone too: the whole sphere");
  Key(window, Qt::ControlModifier | Qt::ShiftModifier);
  ExpectSame(Now(*wf), one, "the knife's cut redone");

  // The stroke drawn is the stroke `pvg knife --stroke` replays: cut 2 was made on what cut
  // 1 kept; written as stroke JSON and read back, it cuts that to the same pieces.
  QTemporaryDir folder;
  const std::string path = folder.filePath(QStringLiteral("stroke.json")).toStdString();
  pvg::WriteStrokeFile(path, drawn);
  pvg::IndexedMesh kept;
  for (const pvg::KnifePiece& piece : wf->outcome().Pieces)
  {
    if (piece.Kept)
    {
      kept = piece.Mesh;
    }
  }
  const pvg::KnifeOutcome replayed = pvg::StrokeKnifeCut(
    pvg::SolidMesh::FromIndexedMesh(kept, "cut 1's kept piece"), pvg::ReadStrokeFile(path));
  double replayedKept = 0.0;
  for (const pvg::KnifePiece& piece : replayed.Pieces)
  {
    replayedKept += piece.Kept ? piece.Volume : 0.0;
    EXPECT_TRUE(piece.Closed);
  }
  EXPECT_NEAR(replayedKept, two.Kept, 1e-9 * two.Kept);
}

int main(int argc, char* argv[])
{
  pvg::QVTKOpenGLWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
