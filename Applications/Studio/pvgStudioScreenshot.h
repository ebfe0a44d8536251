// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgStudioScreenshot.h
 * @brief --screenshot: the whole window, once its view has drawn a frame at its final size.
 */
#ifndef pvgStudioScreenshot_h
#define pvgStudioScreenshot_h

#include <QObject>
#include <QSize>
#include <QString>

namespace pvg
{
class StudioMainWindow;

/**
 * Waits until the view has drawn a VTK frame at its final size, grabs the whole window
 * (QWidget::grab, which asks the QOpenGLWidget for its framebuffer), writes it to a temporary
 * name and renames it, then quits the application with 0 (or 2 when it cannot be written, 1
 * when no frame came within 120 s).
 */
class ScreenshotTaker : public QObject
{
public:
  ScreenshotTaker(StudioMainWindow& window, QString path);

private:
  void frameRendered(const QSize& size);
  int grabAndWrite();

  StudioMainWindow& Window;
  QString Path;
  bool Scheduled = false;
};
}

#endif
