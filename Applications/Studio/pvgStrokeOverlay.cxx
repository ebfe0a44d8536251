// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgStrokeOverlay.h"

#include "pvgQVTKOpenGLWidget.h"
#include "vtkPVGStroke.h"

#include <QEvent>
#include <QPaintEvent>
#include <QPainter>
#include <QPainterPath>

#include <vtkGenericRenderWindowInteractor.h>

#include <map>

namespace pvg
{
namespace
{
std::map<vtkRenderWindowInteractor*, StrokeOverlay*>& Overlays()
{
  static std::map<vtkRenderWindowInteractor*, StrokeOverlay*> overlays;
  return overlays;
}
}

StrokeOverlay::StrokeOverlay(QVTKOpenGLWidget* view)
  : QWidget(view)
  , View(view)
{
  this->setObjectName(QStringLiteral("StrokeOverlay"));
  this->setAttribute(Qt::WA_TransparentForMouseEvents);
  this->setAttribute(Qt::WA_NoSystemBackground);
  this->setFocusPolicy(Qt::NoFocus);
  this->setGeometry(view->rect());
  view->installEventFilter(this); // follows the view's size
  QObject::connect(view, &QVTKOpenGLWidget::frameRendered, this, [this](const QSize&) {
    if (this->Completed)
    {
      this->clear(); // the new frame has the completed stroke (or what replaced it)
    }
  });
  this->Interactor = view->interactor();
  Overlays()[this->Interactor] = this;
  this->hide();
}

StrokeOverlay::~StrokeOverlay()
{
  Overlays().erase(this->Interactor); // the view's members may be gone already
}

StrokeOverlay* StrokeOverlay::forInteractor(vtkRenderWindowInteractor* interactor)
{
  const auto found = Overlays().find(interactor);
  return found == Overlays().end() ? nullptr : found->second;
}

QPointF StrokeOverlay::toWidget(double x, double y) const
{
  // VTK display pixels are device pixels with the origin bottom-left (the view's adapter
  // flips Y and multiplies by the device pixel ratio the other way).
  const qreal ratio = this->View->devicePixelRatioF();
  const double height = this->View->height() * ratio;
  return QPointF(x / ratio, (height - 1 - y) / ratio);
}

void StrokeOverlay::begin(const double colour[3])
{
  this->Points.clear();
  this->Completed = false;
  this->Colour = QColor::fromRgbF(static_cast<float>(colour[0]), static_cast<float>(colour[1]),
                                  static_cast<float>(colour[2]));
  this->setGeometry(this->View->rect());
  this->raise();
  this->show();
}

void StrokeOverlay::update(vtkPVGStroke* stroke)
{
  const int n = stroke->GetNumberOfPoints();
  if (n < this->Points.size())
  {
    this->Points.clear();
  }
  QRectF changed;
  for (int i = static_cast<int>(this->Points.size()); i < n; ++i)
  {
    double p[2];
    stroke->GetPoint(i, p);
    const QPointF point = this->toWidget(p[0], p[1]);
    const QPointF previous = this->Points.isEmpty() ? point : this->Points.back();
    changed = changed.united(QRectF(previous, point).normalized());
    this->Points.push_back(point);
  }
  // Only the new segments' bounds (with the pen's width) are repainted.
  QWidget::update(changed.toAlignedRect().adjusted(-3, -3, 3, 3));
}

void StrokeOverlay::complete()
{
  this->Completed = true;
  QWidget::update();
}

void StrokeOverlay::clear()
{
  this->Points.clear();
  this->Completed = false;
  this->Painted = 0;
  this->hide();
}

void StrokeOverlay::paintEvent(QPaintEvent*)
{
  QPainter painter(this);
  painter.setRenderHint(QPainter::Antialiasing);
  painter.setPen(QPen(this->Colour, 2.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
  if (this->Points.size() >= 2)
  {
    painter.drawPolyline(this->Points.constData(), static_cast<int>(this->Points.size()));
  }
  this->Painted = static_cast<int>(this->Points.size());
  emit this->painted(this->Painted);
}

bool StrokeOverlay::eventFilter(QObject* watched, QEvent* event)
{
  if (watched == this->View && event->type() == QEvent::Resize)
  {
    this->setGeometry(this->View->rect());
  }
  return QWidget::eventFilter(watched, event);
}
}
