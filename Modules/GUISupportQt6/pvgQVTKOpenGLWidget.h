// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgQVTKOpenGLWidget.h
 * @brief A Qt6 QOpenGLWidget that hosts a VTK render window.
 *
 * Debian's VTK::GUISupportQt is built against Qt5, and Qt5 and Qt6 must never share a process
 * (Documentation/platform-notes.md, "Qt 6 next to VTK"). pvg::QVTKOpenGLWidget is PVG's own small
 * adapter: it owns a vtkGenericOpenGLRenderWindow that draws with Qt's OpenGL context, and a
 * vtkGenericRenderWindowInteractor that receives Qt's mouse, wheel, key, enter/leave and
 * resize events, so VTK interactor styles and widgets work as in a native VTK window.
 *
 * Usage:
 * @code
 *   pvg::QVTKOpenGLWidget::setDefaultSurfaceFormat(); // in main(), before QApplication
 *   QApplication app(argc, argv);
 *   pvg::QVTKOpenGLWidget view;
 *   view.renderWindow()->AddRenderer(renderer);
 *   view.show();
 * @endcode
 * Ask for a new frame with render() (or interactor()->Render(), or renderWindow()->Render());
 * frames are drawn in paintGL, which emits frameRendered() after each new VTK frame.
 */
#ifndef pvgQVTKOpenGLWidget_h
#define pvgQVTKOpenGLWidget_h

#include "PVGGUISupportQt6Module.h"

#include <QImage>
#include <QOpenGLWidget>

#include <vtkSmartPointer.h>

#include <map>

class QTimer;
class vtkGenericOpenGLRenderWindow;
class vtkGenericRenderWindowInteractor;
class vtkObject;

namespace pvg
{
class PVGGUISUPPORTQT6_EXPORT QVTKOpenGLWidget : public QOpenGLWidget
{
  Q_OBJECT

public:
  explicit QVTKOpenGLWidget(QWidget* parent = nullptr, Qt::WindowFlags flags = Qt::WindowFlags());
  ~QVTKOpenGLWidget() override;
  QVTKOpenGLWidget(const QVTKOpenGLWidget&) = delete;
  QVTKOpenGLWidget& operator=(const QVTKOpenGLWidget&) = delete;

  /// The render window that draws into this widget (never null).
  vtkGenericOpenGLRenderWindow* renderWindow() const;
  /// The interactor that receives this widget's events (never null). Set its interactor style
  /// to choose the interaction; the default is whatever VTK's interactor creates.
  vtkGenericRenderWindowInteractor* interactor() const;

  /// Schedules a VTK render of the scene in the next paintGL.
  void render();

  /// The last frame as shown on screen, rendered now if needed (alpha is 1 everywhere).
  QImage grabFrame();

  /// Whether at least one VTK frame has been drawn into the widget since it was shown.
  bool hasRenderedFrame() const { return this->FramesRendered > 0; }
  /// Number of VTK frames drawn so far (renders in paintGL, not plain re-blits).
  int framesRendered() const { return this->FramesRendered; }

  /**
   * Sets QSurfaceFormat::setDefaultFormat to what VTK 9.1 needs: OpenGL 3.2 core profile,
   * RGBA8, 24-bit depth, 8-bit stencil, double buffered, no multisampling (ask the render window
   * for multisamples instead). Call in main() before constructing QApplication.
   */
  static void setDefaultSurfaceFormat();

signals:
  /// Emitted after paintGL drew a VTK frame (not after plain re-blits of the last one).
  /// `size` is the frame's size in device pixels.
  void frameRendered(const QSize& size);

protected:
  void initializeGL() override;
  void resizeGL(int width, int height) override;
  void paintGL() override;

  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void keyReleaseEvent(QKeyEvent* event) override;
  void enterEvent(QEnterEvent* event) override;
  void leaveEvent(QEvent* event) override;

private:
  void onRenderWindowEvent(vtkObject* caller, unsigned long eventId, void* callData);
  void onInteractorEvent(vtkObject* caller, unsigned long eventId, void* callData);
  void onTimerFired(int platformId);
  void releaseGraphics(); // the context is going away (destroyed, reparented, or exit)
  void setEventInformation(const QPointF& position, Qt::KeyboardModifiers modifiers, int repeat = 0,
                           char keyCode = 0, const char* keySym = nullptr);
  /// Key code and symbol of a Qt key event into the interactor (with the cursor's position);
  /// returns the key code (0 for keys without a character).
  char setKeyEventInformation(QKeyEvent* event, int repeat);

  vtkSmartPointer<vtkGenericOpenGLRenderWindow> RenderWindow;
  vtkSmartPointer<vtkGenericRenderWindowInteractor> Interactor;
  unsigned long RenderWindowObservers[4] = { 0, 0, 0, 0 };
  unsigned long InteractorObservers[2] = { 0, 0 };
  QMetaObject::Connection ContextDestroyed;

  bool NeedsRender = true;   // render in the next paintGL rather than re-blit the last frame
  bool InPaint = false;      // inside paintGL: frame events must not ask for another update
  bool FramePending = false; // VTK rendered outside paintGL; paintGL only copies the frame
  int FramesRendered = 0;
  int WheelAccumulator = 0; // angle delta in eighths of a degree, reported per +-120

  std::map<int, QTimer*> Timers; // platform id -> timer
  int NextTimerId = 1;           // VTK treats platform id 0 as "no timer"
};
}

#endif
