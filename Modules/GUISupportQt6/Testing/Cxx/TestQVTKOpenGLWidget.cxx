// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// pvg::QVTKOpenGLWidget in a real window: the VTK frame reaches Qt's framebuffer with alpha 1,
// resizes follow the widget, and mouse, wheel and timers reach the interactor.
#include "pvgQVTKOpenGLWidget.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QMouseEvent>
#include <QWheelEvent>

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkConeSource.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <cstdlib>
#include <functional>
#include <iostream>

namespace
{
int Failures = 0;

void Check(bool condition, const char* what)
{
  if (!condition)
  {
    std::cerr << "FAILED: " << what << std::endl;
    ++Failures;
  }
}

// Runs the event loop until `done` holds or `ms` pass.
bool WaitFor(const std::function<bool()>& done, int ms = 20000)
{
  QElapsedTimer clock;
  clock.start();
  while (!done() && clock.elapsed() < ms)
  {
    QApplication::processEvents(QEventLoop::AllEvents, 20);
  }
  return done();
}

struct Counter
{
  int Count = 0;
  static void Bump(vtkObject*, unsigned long, void* clientData, void*)
  {
    ++static_cast<Counter*>(clientData)->Count;
  }
  unsigned long Observe(vtkObject* object, unsigned long event)
  {
    vtkNew<vtkCallbackCommand> command;
    command->SetClientData(this);
    command->SetCallback(&Counter::Bump);
    return object->AddObserver(event, command);
  }
};
}

int main(int argc, char* argv[])
{
  pvg::QVTKOpenGLWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  {
    pvg::QVTKOpenGLWidget widget;
    vtkNew<vtkRenderer> renderer;
    renderer->SetBackground(0.0, 0.0, 1.0); // blue; the cone is red and fills the centre
    vtkNew<vtkConeSource> cone;
    cone->SetResolution(64);
    cone->SetDirection(0.0, 0.0, 1.0); // seen from its base: a disc in the middle
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(cone->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(1.0, 0.0, 0.0);
    actor->GetProperty()->SetAmbient(1.0);
    actor->GetProperty()->SetDiffuse(0.0);
    renderer->AddActor(actor);
    renderer->ResetCamera();
    widget.renderWindow()->AddRenderer(renderer);
    widget.resize(320, 240);
    widget.show();

    Check(WaitFor([&]() { return widget.hasRenderedFrame(); }), "a frame is rendered after show");
    QImage frame = widget.grabFrame().convertToFormat(QImage::Format_ARGB32);
    const qreal ratio = widget.devicePixelRatioF();
    Check(frame.width() == qRound(320 * ratio) && frame.height() == qRound(240 * ratio),
          "the grabbed frame has the widget's device size");
    const QRgb centre = frame.pixel(frame.width() / 2, frame.height() / 2);
    const QRgb corner = frame.pixel(2, 2);
    std::cout << "centre #" << std::hex << centre << ", corner #" << corner << std::dec
              << std::endl;
    Check(qRed(centre) > 200 && qBlue(centre) < 60, "the cone (red) is in the centre");
    Check(qBlue(corner) > 200 && qRed(corner) < 60, "the background (blue) is in the corner");
    Check(qAlpha(centre) == 255 && qAlpha(corner) == 255, "alpha is forced to 1");

    // Resize: the render window follows in device pixels and a new frame comes.
    const int before = widget.framesRendered();
    widget.resize(400, 300);
    Check(WaitFor([&]() { return widget.framesRendered() > before; }), "a frame after resize");
    const int* size = widget.renderWindow()->GetSize();
    Check(size[0] == qRound(400 * ratio) && size[1] == qRound(300 * ratio),
          "the render window has the widget's device size");

    // A render from outside paintGL, as interactor styles do, reaches the screen too.
    renderer->SetBackground(0.0, 1.0, 0.0);
    const int beforeDirect = widget.framesRendered();
    widget.renderWindow()->Render();
    Check(WaitFor([&]() { return widget.framesRendered() > beforeDirect; }),
          "a frame after a direct Render()");
    frame = widget.grabFrame().convertToFormat(QImage::Format_ARGB32);
    const QRgb greenCorner = frame.pixel(2, 2);
    const QRgb redCentre = frame.pixel(frame.width() / 2, frame.height() / 2);
    Check(qGreen(greenCorner) > 200 && qBlue(greenCorner) < 60 && qAlpha(greenCorner) == 255,
          "the direct render's new background (green) is shown");
    Check(qRed(redCentre) > 200 && qGreen(redCentre) < 60, "the cone is still in the centre");

    // Wheel: three deltas of 40 make exactly one VTK wheel event.
    Counter wheel;
    wheel.Observe(widget.interactor(), vtkCommand::MouseWheelForwardEvent);
    for (int i = 0; i < 3; ++i)
    {
      QWheelEvent event(QPointF(50, 50), widget.mapToGlobal(QPointF(50, 50)), QPoint(),
                        QPoint(0, 40), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
      QApplication::sendEvent(&widget, &event);
    }
    Check(wheel.Count == 1, "wheel deltas accumulate to one event per 120");

    // Mouse: positions become device pixels from the bottom.
    Counter press;
    press.Observe(widget.interactor(), vtkCommand::LeftButtonPressEvent);
    QMouseEvent down(QEvent::MouseButtonPress, QPointF(10, 20), widget.mapToGlobal(QPointF(10, 20)),
                     Qt::LeftButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&widget, &down);
    QMouseEvent up(QEvent::MouseButtonRelease, QPointF(10, 20), widget.mapToGlobal(QPointF(10, 20)),
                   Qt::LeftButton, Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(&widget, &up);
    const int* position = widget.interactor()->GetEventPosition();
    Check(press.Count == 1, "a left press reaches the interactor");
    Check(position[0] == qRound(10 * ratio) && position[1] == size[1] - qRound(20 * ratio) - 1,
          "event positions are flipped in y and scaled by the device pixel ratio");

    // A drag with the trackball style turns the camera and renders a new frame.
    vtkNew<vtkInteractorStyleTrackballCamera> style;
    widget.interactor()->SetInteractorStyle(style);
    double before3[3];
    renderer->GetActiveCamera()->GetPosition(before3);
    const int framesBeforeDrag = widget.framesRendered();
    const QPointF from(200, 150), to(260, 150);
    QMouseEvent grab(QEvent::MouseButtonPress, from, widget.mapToGlobal(from), Qt::LeftButton,
                     Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&widget, &grab);
    QMouseEvent drag(QEvent::MouseMove, to, widget.mapToGlobal(to), Qt::NoButton, Qt::LeftButton,
                     Qt::NoModifier);
    QApplication::sendEvent(&widget, &drag);
    QMouseEvent drop(QEvent::MouseButtonRelease, to, widget.mapToGlobal(to), Qt::LeftButton,
                     Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(&widget, &drop);
    double after3[3];
    renderer->GetActiveCamera()->GetPosition(after3);
    Check(before3[0] != after3[0] || before3[2] != after3[2], "a drag rotates the camera");
    Check(WaitFor([&]() { return widget.framesRendered() > framesBeforeDrag; }),
          "the drag's render reaches the widget");

    // Timers: a one-shot VTK timer fires once through a QTimer.
    Counter timer;
    timer.Observe(widget.interactor(), vtkCommand::TimerEvent);
    const int id = widget.interactor()->CreateOneShotTimer(10);
    Check(id > 0, "the interactor creates a timer");
    Check(WaitFor([&]() { return timer.Count > 0; }, 5000), "the timer fires");
    WaitFor([]() { return false; }, 100);
    Check(timer.Count == 1, "a one-shot timer fires once");
  }
  // Leaving the scope destroyed the widget with its context: reaching here is the check.
  std::cout << (Failures ? "FAILED" : "passed") << std::endl;
  return Failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
