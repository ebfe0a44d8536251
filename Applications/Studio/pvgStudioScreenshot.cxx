// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgStudioScreenshot.h"

#include "pvgAtomicFile.h"
#include "pvgError.h"
#include "pvgQVTKOpenGLWidget.h"
#include "pvgStudioMainWindow.h"

#include <QCoreApplication>
#include <QImage>
#include <QPixmap>
#include <QTimer>

#include <cstdlib>
#include <iostream>

namespace pvg
{
namespace
{
// Counts pixels of a region that differ clearly from a colour.
long CountDifferent(const QImage& image, const QRect& region, QRgb colour)
{
  long count = 0;
  const QRect r = region.intersected(image.rect());
  for (int y = r.top(); y <= r.bottom(); ++y)
  {
    for (int x = r.left(); x <= r.right(); ++x)
    {
      const QRgb p = image.pixel(x, y);
      if (std::abs(qRed(p) - qRed(colour)) + std::abs(qGreen(p) - qGreen(colour)) +
            std::abs(qBlue(p) - qBlue(colour)) >
          24)
      {
        ++count;
      }
    }
  }
  return count;
}
}

ScreenshotTaker::ScreenshotTaker(StudioMainWindow& window, QString path)
  : Window(window)
  , Path(std::move(path))
{
  QObject::connect(window.view(), &QVTKOpenGLWidget::frameRendered, this,
                   [this](const QSize& size) { this->frameRendered(size); });
  // A frame should come within seconds even on llvmpipe; never hang a batch run.
  QTimer::singleShot(120000, this, []() {
    std::cerr << "pvg-studio: no frame was rendered within 120 s (no X server with GLX?)"
              << std::endl;
    QCoreApplication::exit(1);
  });
}

void ScreenshotTaker::frameRendered(const QSize& size)
{
  const qreal ratio = this->Window.view()->devicePixelRatioF();
  const QSize expected(qRound(this->Window.view()->width() * ratio),
                       qRound(this->Window.view()->height() * ratio));
  if (this->Scheduled || size != expected)
  {
    return; // a frame of an earlier size: the layout is still settling
  }
  this->Scheduled = true;
  // Grab after paintGL has returned and Qt has composed the window.
  QTimer::singleShot(0, this, [this]() { QCoreApplication::exit(this->grabAndWrite()); });
}

int ScreenshotTaker::grabAndWrite()
{
  const QImage image = this->Window.grab().toImage().convertToFormat(QImage::Format_RGB32);
  QVTKOpenGLWidget* view = this->Window.view();
  const QRect viewRect(view->mapTo(&this->Window, QPoint(0, 0)), view->size());
  const qreal ratio = image.width() / static_cast<qreal>(this->Window.width());
  const QRect viewPixels(qRound(viewRect.x() * ratio), qRound(viewRect.y() * ratio),
                         qRound(viewRect.width() * ratio), qRound(viewRect.height() * ratio));
  // A view of nothing but background means the VTK frame did not reach the window.
  const QRgb background = image.pixel(viewPixels.left() + 2, viewPixels.top() + 2);
  if (CountDifferent(image, viewPixels, background) == 0)
  {
    std::cerr << "pvg-studio: warning: the view in the screenshot shows only background"
              << std::endl;
  }
  try
  {
    AtomicFile file(this->Path.toStdString());
    if (!image.save(QString::fromStdString(file.TemporaryPath()), "PNG"))
    {
      throw Error(this->Path.toStdString() + ": cannot write the PNG image");
    }
    file.Commit();
  }
  catch (const std::exception& e)
  {
    std::cerr << "pvg-studio: " << OneLine(e.what()) << std::endl;
    return 2;
  }
  return 0;
}
}
