// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgQVTKOpenGLWidget.h"

#include <QCursor>
#include <QGuiApplication>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QSurfaceFormat>
#include <QTimer>
#include <QWheelEvent>

#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLState.h>
#include <vtkRenderWindow.h> // VTK_CURSOR_*

#include <cmath>

namespace
{
// X11 keysym names, which VTK's interactor styles compare against (vtkXRenderWindowInteractor
// produces them natively). Printable keys use their character.
const char* KeySymFor(int key)
{
  switch (key)
  {
    case Qt::Key_Backspace:
      return "BackSpace";
    case Qt::Key_Tab:
      return "Tab";
    case Qt::Key_Return:
      return "Return";
    case Qt::Key_Enter:
      return "KP_Enter";
    case Qt::Key_Escape:
      return "Escape";
    case Qt::Key_Space:
      return "space";
    case Qt::Key_Delete:
      return "Delete";
    case Qt::Key_Insert:
      return "Insert";
    case Qt::Key_Home:
      return "Home";
    case Qt::Key_End:
      return "End";
    case Qt::Key_PageUp:
      return "Prior";
    case Qt::Key_PageDown:
      return "Next";
    case Qt::Key_Left:
      return "Left";
    case Qt::Key_Right:
      return "Right";
    case Qt::Key_Up:
      return "Up";
    case Qt::Key_Down:
      return "Down";
    case Qt::Key_Shift:
      return "Shift_L";
    case Qt::Key_Control:
      return "Control_L";
    case Qt::Key_Alt:
      return "Alt_L";
    case Qt::Key_Meta:
      return "Super_L";
    case Qt::Key_Plus:
      return "plus";
    case Qt::Key_Minus:
      return "minus";
    case Qt::Key_F1:
      return "F1";
    case Qt::Key_F2:
      return "F2";
    case Qt::Key_F3:
      return "F3";
    case Qt::Key_F4:
      return "F4";
    case Qt::Key_F5:
      return "F5";
    case Qt::Key_F6:
      return "F6";
    case Qt::Key_F7:
      return "F7";
    case Qt::Key_F8:
      return "F8";
    case Qt::Key_F9:
      return "F9";
    case Qt::Key_F10:
      return "F10";
    case Qt::Key_F11:
      return "F11";
    case Qt::Key_F12:
      return "F12";
    default:
      return nullptr;
  }
}

Qt::CursorShape CursorFor(int vtkCursor)
{
  switch (vtkCursor)
  {
    case VTK_CURSOR_SIZENE:
    case VTK_CURSOR_SIZESW:
      return Qt::SizeBDiagCursor;
    case VTK_CURSOR_SIZENW:
    case VTK_CURSOR_SIZESE:
      return Qt::SizeFDiagCursor;
    case VTK_CURSOR_SIZENS:
      return Qt::SizeVerCursor;
    case VTK_CURSOR_SIZEWE:
      return Qt::SizeHorCursor;
    case VTK_CURSOR_SIZEALL:
      return Qt::SizeAllCursor;
    case VTK_CURSOR_HAND:
      return Qt::PointingHandCursor;
    case VTK_CURSOR_CROSSHAIR:
      return Qt::CrossCursor;
    default:
      return Qt::ArrowCursor;
  }
}
}

namespace pvg
{
QVTKOpenGLWidget::QVTKOpenGLWidget(QWidget* parent, Qt::WindowFlags flags)
  : QOpenGLWidget(parent, flags)
  , RenderWindow(vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New())
  , Interactor(vtkSmartPointer<vtkGenericRenderWindowInteractor>::New())
{
  this->setFocusPolicy(Qt::StrongFocus);
  this->setMouseTracking(true); // VTK styles and pickers want moves without a button, too
  this->setMinimumSize(32, 32);

  // VTK 9.1 cannot draw into Qt's framebuffer object: it draws into its own and copies the
  // result into a display framebuffer, which paintGL copies into Qt's
  // (Documentation/platform-notes.md).
  this->RenderWindow->SetFrameBlitModeToNoBlit();
  // There is no context before initializeGL: every Render() until then must be a no-op.
  this->RenderWindow->SetReadyForRendering(false);
  this->RenderWindow->SetInteractor(this->Interactor);
  this->Interactor->SetRenderWindow(this->RenderWindow);

  auto& rw = this->RenderWindowObservers;
  rw[0] = this->RenderWindow->AddObserver(vtkCommand::WindowMakeCurrentEvent, this,
                                          &QVTKOpenGLWidget::onRenderWindowEvent);
  rw[1] = this->RenderWindow->AddObserver(vtkCommand::WindowIsCurrentEvent, this,
                                          &QVTKOpenGLWidget::onRenderWindowEvent);
  rw[2] = this->RenderWindow->AddObserver(vtkCommand::WindowFrameEvent, this,
                                          &QVTKOpenGLWidget::onRenderWindowEvent);
  rw[3] = this->RenderWindow->AddObserver(vtkCommand::CursorChangedEvent, this,
                                          &QVTKOpenGLWidget::onRenderWindowEvent);

  // The generic interactor makes timers only when these events are observed
  // (Documentation/platform-notes.md). QTimers repeat natively, so VTK need not re-create repeating
  // timers after every shot.
  this->Interactor->TimerEventResetsTimerOff();
  this->InteractorObservers[0] = this->Interactor->AddObserver(
    vtkCommand::CreateTimerEvent, this, &QVTKOpenGLWidget::onInteractorEvent);
  this->InteractorObservers[1] = this->Interactor->AddObserver(
    vtkCommand::DestroyTimerEvent, this, &QVTKOpenGLWidget::onInteractorEvent);
  this->Interactor->Initialize();
}

QVTKOpenGLWidget::~QVTKOpenGLWidget()
{
  // Without this, exit crashes: VTK would release GL objects after Qt destroyed the context.
  QObject::disconnect(this->ContextDestroyed);
  this->releaseGraphics();
  for (unsigned long id : this->RenderWindowObservers)
  {
    this->RenderWindow->RemoveObserver(id);
  }
  for (unsigned long id : this->InteractorObservers)
  {
    this->Interactor->RemoveObserver(id);
  }
  for (auto& timer : this->Timers)
  {
    timer.second->stop();
  }
  this->Interactor->SetRenderWindow(nullptr);
  this->RenderWindow->SetInteractor(nullptr);
}

vtkGenericOpenGLRenderWindow* QVTKOpenGLWidget::renderWindow() const
{
  return this->RenderWindow;
}

vtkGenericRenderWindowInteractor* QVTKOpenGLWidget::interactor() const
{
  return this->Interactor;
}

void QVTKOpenGLWidget::render()
{
  this->NeedsRender = true;
  this->update();
}

QImage QVTKOpenGLWidget::grabFrame()
{
  // grabFramebuffer runs paintGL into Qt's framebuffer object and reads it back; the alpha
  // that paintGL forces to 1 keeps the image from coming out transparent.
  return this->grabFramebuffer();
}

void QVTKOpenGLWidget::setDefaultSurfaceFormat()
{
  QSurfaceFormat format;
  format.setRenderableType(QSurfaceFormat::OpenGL);
  format.setVersion(3, 2);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
  format.setRedBufferSize(8);
  format.setGreenBufferSize(8);
  format.setBlueBufferSize(8);
  format.setAlphaBufferSize(8);
  format.setDepthBufferSize(24);
  format.setStencilBufferSize(8);
  // VTK multisamples its own framebuffer (vtkRenderWindow::SetMultiSamples); Qt's must not.
  format.setSamples(0);
  QSurfaceFormat::setDefaultFormat(format);
}

void QVTKOpenGLWidget::initializeGL()
{
  // Qt destroys and re-creates the context when the widget moves to another top-level window:
  // release VTK's GL objects while the old context still exists.
  QObject::disconnect(this->ContextDestroyed);
  this->ContextDestroyed = QObject::connect(
    this->context(), &QOpenGLContext::aboutToBeDestroyed, this,
    [this]() { this->releaseGraphics(); }, Qt::DirectConnection);

  this->RenderWindow->SetOwnContext(false);
  this->RenderWindow->SetReadyForRendering(true);
  this->RenderWindow->InitializeFromCurrentContext();
  const qreal ratio = this->devicePixelRatioF();
  this->RenderWindow->SetDPI(static_cast<int>(std::lround(72.0 * ratio)));
  this->Interactor->UpdateSize(static_cast<int>(std::lround(this->width() * ratio)),
                               static_cast<int>(std::lround(this->height() * ratio)));
  this->NeedsRender = true;
}

void QVTKOpenGLWidget::resizeGL(int width, int height)
{
  // Qt passes logical pixels; VTK renders device pixels (Documentation/platform-notes.md).
  const qreal ratio = this->devicePixelRatioF();
  this->RenderWindow->SetDPI(static_cast<int>(std::lround(72.0 * ratio)));
  this->Interactor->UpdateSize(static_cast<int>(std::lround(width * ratio)),
                               static_cast<int>(std::lround(height * ratio)));
  this->NeedsRender = true;
}

void QVTKOpenGLWidget::paintGL()
{
  if (!this->RenderWindow->GetReadyForRendering())
  {
    return;
  }
  QOpenGLFunctions* gl = this->context()->functions();
  vtkOpenGLState* state = this->RenderWindow->GetState();
  this->InPaint = true;
  bool newFrame = this->FramePending;
  if (this->NeedsRender)
  {
    // Qt changed GL state behind VTK's cache since the last frame: re-read it, and restore
    // Qt's after. Qt leaves GL_LESS; VTK's passes assume GL_LEQUAL
    // (Documentation/platform-notes.md).
    state->Reset();
    state->Push();
    gl->glDepthFunc(GL_LEQUAL);
    state->ResetGLDepthFuncState();
    this->RenderWindow->Render();
    state->Pop();
    this->NeedsRender = false;
    newFrame = true;
  }
  this->FramePending = false;

  vtkOpenGLFramebufferObject* display = this->RenderWindow->GetDisplayFramebuffer();
  if (display)
  {
    // The copy changes framebuffer bindings, scissor and masks behind VTK's state cache:
    // record Qt's state, copy, and put it back (Documentation/platform-notes.md).
    state->Reset();
    state->Push();
    const qreal ratio = this->devicePixelRatioF();
    const int width = static_cast<int>(std::lround(this->width() * ratio));
    const int height = static_cast<int>(std::lround(this->height() * ratio));
    int source[2] = { 0, 0 };
    display->GetLastSize(source);
    state->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, this->defaultFramebufferObject());
    state->vtkglDisable(GL_SCISSOR_TEST); // the scissor clips blits and clears
    state->vtkglViewport(0, 0, width, height);
    if (source[0] > 0 && source[1] > 0)
    {
      this->RenderWindow->BlitDisplayFramebuffer(0, 0, 0, source[0], source[1], 0, 0, width, height,
                                                 GL_COLOR_BUFFER_BIT, GL_NEAREST);
    }
    // VTK's background alpha is 0: without this, grabbed frames are transparent (black).
    state->vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
    state->vtkglClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    gl->glClear(GL_COLOR_BUFFER_BIT);
    state->Pop();
  }
  // Leave Qt's framebuffer bound, as paintGL found it, and tell VTK's cache.
  gl->glBindFramebuffer(GL_FRAMEBUFFER, this->defaultFramebufferObject());
  state->ResetFramebufferBindings();
  this->InPaint = false;

  if (newFrame && display)
  {
    ++this->FramesRendered;
    int size[2] = { 0, 0 };
    display->GetLastSize(size);
    emit this->frameRendered(QSize(size[0], size[1]));
  }
}

void QVTKOpenGLWidget::releaseGraphics()
{
  if (!this->RenderWindow->GetReadyForRendering() || !this->context())
  {
    return;
  }
  this->makeCurrent();
  this->RenderWindow->Finalize();
  this->RenderWindow->SetReadyForRendering(false);
  this->doneCurrent();
  this->NeedsRender = true;
}

void QVTKOpenGLWidget::onRenderWindowEvent(vtkObject*, unsigned long eventId, void* callData)
{
  switch (eventId)
  {
    case vtkCommand::WindowMakeCurrentEvent:
      // VTK asks for this many times within one render, after binding its own framebuffers;
      // QOpenGLWidget::makeCurrent would bind Qt's framebuffer behind VTK's state cache and
      // VTK would attach its textures to Qt's framebuffer. Only make current when it is not.
      if (this->context() && QOpenGLContext::currentContext() != this->context())
      {
        this->makeCurrent();
        if (this->RenderWindow->GetReadyForRendering())
        {
          // A render from outside paintGL (an interactor style): Qt has bound its framebuffer
          // and changed state since VTK last looked.
          this->RenderWindow->GetState()->Reset();
        }
      }
      break;
    case vtkCommand::WindowIsCurrentEvent:
    {
      // Unanswered, VTK takes "not current" and silently skips every frame
      // (Documentation/platform-notes.md).
      bool* current = static_cast<bool*>(callData);
      *current = this->context() && QOpenGLContext::currentContext() == this->context();
      break;
    }
    case vtkCommand::WindowFrameEvent:
      // A render started outside paintGL (an interactor style, a timer) has filled the display
      // framebuffer: have Qt show it. Inside paintGL the copy follows anyway, and with swap
      // buffers off VTK is rendering for itself (a selection, an offscreen capture).
      if (!this->InPaint && this->RenderWindow->GetSwapBuffers())
      {
        this->FramePending = true;
        this->update();
      }
      break;
    case vtkCommand::CursorChangedEvent:
      this->setCursor(CursorFor(*static_cast<int*>(callData)));
      break;
    default:
      break;
  }
}

void QVTKOpenGLWidget::onInteractorEvent(vtkObject*, unsigned long eventId, void*)
{
  if (eventId == vtkCommand::CreateTimerEvent)
  {
    const int platformId = this->NextTimerId++;
    auto* timer = new QTimer(this);
    timer->setSingleShot(this->Interactor->GetTimerEventType() ==
                         vtkRenderWindowInteractor::OneShotTimer);
    timer->setInterval(std::max(1, this->Interactor->GetTimerEventDuration()));
    QObject::connect(timer, &QTimer::timeout, this,
                     [this, platformId]() { this->onTimerFired(platformId); });
    this->Timers[platformId] = timer;
    timer->start();
    // A platform id of 0 tells VTK the timer could not be made.
    this->Interactor->SetTimerEventPlatformId(platformId);
  }
  else if (eventId == vtkCommand::DestroyTimerEvent)
  {
    auto found = this->Timers.find(this->Interactor->GetTimerEventPlatformId());
    if (found != this->Timers.end())
    {
      found->second->stop();
      found->second->deleteLater(); // may be inside that timer's own timeout
      this->Timers.erase(found);
    }
  }
}

void QVTKOpenGLWidget::onTimerFired(int platformId)
{
  auto found = this->Timers.find(platformId);
  if (found == this->Timers.end() || !this->Interactor->GetEnabled())
  {
    return;
  }
  const bool oneShot = found->second->isSingleShot();
  int timerId = this->Interactor->GetVTKTimerId(platformId);
  this->Interactor->InvokeEvent(vtkCommand::TimerEvent, &timerId);
  if (oneShot)
  {
    this->Interactor->DestroyTimer(timerId);
  }
}

void QVTKOpenGLWidget::setEventInformation(const QPointF& position, Qt::KeyboardModifiers modifiers,
                                           int repeat, char keyCode, const char* keySym)
{
  // Qt's positions are logical pixels from the top; VTK's are device pixels from the bottom.
  const qreal ratio = this->devicePixelRatioF();
  this->Interactor->SetEventInformationFlipY(
    static_cast<int>(std::lround(position.x() * ratio)),
    static_cast<int>(std::lround(position.y() * ratio)), (modifiers & Qt::ControlModifier) ? 1 : 0,
    (modifiers & Qt::ShiftModifier) ? 1 : 0, keyCode, repeat, keySym);
  this->Interactor->SetAltKey((modifiers & Qt::AltModifier) ? 1 : 0);
}

namespace
{
unsigned long PressEventFor(Qt::MouseButton button)
{
  switch (button)
  {
    case Qt::LeftButton:
      return vtkCommand::LeftButtonPressEvent;
    case Qt::MiddleButton:
      return vtkCommand::MiddleButtonPressEvent;
    case Qt::RightButton:
      return vtkCommand::RightButtonPressEvent;
    default:
      return vtkCommand::NoEvent;
  }
}

unsigned long ReleaseEventFor(Qt::MouseButton button)
{
  switch (button)
  {
    case Qt::LeftButton:
      return vtkCommand::LeftButtonReleaseEvent;
    case Qt::MiddleButton:
      return vtkCommand::MiddleButtonReleaseEvent;
    case Qt::RightButton:
      return vtkCommand::RightButtonReleaseEvent;
    default:
      return vtkCommand::NoEvent;
  }
}
}

void QVTKOpenGLWidget::mousePressEvent(QMouseEvent* event)
{
  const unsigned long vtkEvent = PressEventFor(event->button());
  if (vtkEvent == vtkCommand::NoEvent)
  {
    QOpenGLWidget::mousePressEvent(event);
    return;
  }
  this->setEventInformation(event->position(), event->modifiers());
  this->Interactor->InvokeEvent(vtkEvent, event);
  event->accept();
}

void QVTKOpenGLWidget::mouseDoubleClickEvent(QMouseEvent* event)
{
  const unsigned long vtkEvent = PressEventFor(event->button());
  if (vtkEvent == vtkCommand::NoEvent)
  {
    QOpenGLWidget::mouseDoubleClickEvent(event);
    return;
  }
  // VTK reports a double click as a press with a repeat count of 1.
  this->setEventInformation(event->position(), event->modifiers(), 1);
  this->Interactor->InvokeEvent(vtkEvent, event);
  event->accept();
}

void QVTKOpenGLWidget::mouseReleaseEvent(QMouseEvent* event)
{
  const unsigned long vtkEvent = ReleaseEventFor(event->button());
  if (vtkEvent == vtkCommand::NoEvent)
  {
    QOpenGLWidget::mouseReleaseEvent(event);
    return;
  }
  this->setEventInformation(event->position(), event->modifiers());
  this->Interactor->InvokeEvent(vtkEvent, event);
  event->accept();
}

void QVTKOpenGLWidget::mouseMoveEvent(QMouseEvent* event)
{
  this->setEventInformation(event->position(), event->modifiers());
  this->Interactor->InvokeEvent(vtkCommand::MouseMoveEvent, event);
  event->accept();
}

void QVTKOpenGLWidget::wheelEvent(QWheelEvent* event)
{
  // A mouse wheel notch is 120 eighths of a degree; touchpads send many small deltas. VTK
  // zooms a fixed step per event, so report one event per accumulated 120
  // (Documentation/platform-notes.md).
  const QPoint delta = event->angleDelta();
  this->WheelAccumulator += delta.y() != 0 ? delta.y() : delta.x();
  this->setEventInformation(event->position(), event->modifiers());
  while (this->WheelAccumulator >= 120)
  {
    this->WheelAccumulator -= 120;
    this->Interactor->InvokeEvent(vtkCommand::MouseWheelForwardEvent, event);
  }
  while (this->WheelAccumulator <= -120)
  {
    this->WheelAccumulator += 120;
    this->Interactor->InvokeEvent(vtkCommand::MouseWheelBackwardEvent, event);
  }
  event->accept();
}

char QVTKOpenGLWidget::setKeyEventInformation(QKeyEvent* event, int repeat)
{
  const QString text = event->text();
  const char keyCode =
    text.size() == 1 && text.at(0).unicode() < 128 ? static_cast<char>(text.at(0).unicode()) : 0;
  const char* keySym = KeySymFor(event->key());
  const QByteArray printable = text.toLatin1(); // keySym may point into it: VTK copies it
  if (!keySym && keyCode > 32)
  {
    keySym = printable.constData();
  }
  const QPointF position = this->mapFromGlobal(QCursor::pos());
  this->setEventInformation(position, event->modifiers(), repeat, keyCode, keySym);
  return keyCode;
}

void QVTKOpenGLWidget::keyPressEvent(QKeyEvent* event)
{
  const char keyCode = this->setKeyEventInformation(event, event->isAutoRepeat() ? 1 : 0);
  this->Interactor->InvokeEvent(vtkCommand::KeyPressEvent, event);
  if (keyCode)
  {
    this->Interactor->InvokeEvent(vtkCommand::CharEvent, event);
  }
  event->accept();
}

void QVTKOpenGLWidget::keyReleaseEvent(QKeyEvent* event)
{
  this->setKeyEventInformation(event, 0);
  this->Interactor->InvokeEvent(vtkCommand::KeyReleaseEvent, event);
  event->accept();
}

void QVTKOpenGLWidget::enterEvent(QEnterEvent* event)
{
  this->setEventInformation(event->position(), QGuiApplication::keyboardModifiers());
  this->Interactor->InvokeEvent(vtkCommand::EnterEvent, event);
  QOpenGLWidget::enterEvent(event);
}

void QVTKOpenGLWidget::leaveEvent(QEvent* event)
{
  this->Interactor->InvokeEvent(vtkCommand::LeaveEvent, event);
  QOpenGLWidget::leaveEvent(event);
}
}
