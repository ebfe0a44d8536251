// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgIllustrationPanel.h"

#include "pvgWorkflowPanel.h"

#include <QComboBox>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QGroupBox>
#include <QLabel>
#include <QMimeData>
#include <QMouseEvent>
#include <QPainter>
#include <QPushButton>
#include <QUrl>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace pvg
{
IllustrationImageView::IllustrationImageView(QWidget* parent)
  : QWidget(parent)
{
  this->setMinimumHeight(96);
  this->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
  this->setAcceptDrops(true);
}

QString IllustrationImageView::DroppedImage(const QMimeData* data)
{
  if (!data || !data->hasUrls() || data->urls().size() != 1 || !data->urls().front().isLocalFile())
  {
    return QString();
  }
  const QString path = data->urls().front().toLocalFile();
  const bool image = path.endsWith(QStringLiteral(".png"), Qt::CaseInsensitive) ||
    path.endsWith(QStringLiteral(".pat"), Qt::CaseInsensitive);
  return image ? path : QString();
}

void IllustrationImageView::dragEnterEvent(QDragEnterEvent* event)
{
  if (this->onImageDropped && !DroppedImage(event->mimeData()).isEmpty())
  {
    event->acceptProposedAction();
  }
}

void IllustrationImageView::dropEvent(QDropEvent* event)
{
  const QString path = DroppedImage(event->mimeData());
  if (this->onImageDropped && !path.isEmpty())
  {
    event->acceptProposedAction();
    this->onImageDropped(path);
  }
}

void IllustrationImageView::setImage(const QImage& image)
{
  if (image.cacheKey() != this->Image.cacheKey())
  {
    this->Image = image;
    this->updateGeometry();
  }
  this->update();
}

void IllustrationImageView::setMarks(const std::array<int, 4>* rect, const Polyline2& upper,
                                     const Polyline2& lower)
{
  this->HasRect = rect != nullptr;
  if (rect)
  {
    this->Rect = *rect;
  }
  this->Upper = upper;
  this->Lower = lower;
  this->update();
}

double IllustrationImageView::scale() const
{
  if (this->Image.isNull())
  {
    return 1.0;
  }
  return std::min(static_cast<double>(std::max(this->width(), 20)) / this->Image.width(),
                  static_cast<double>(std::max(this->height(), 20)) / this->Image.height());
}

QSize IllustrationImageView::sizeHint() const
{
  return QSize(240, 120);
}

QPointF IllustrationImageView::toImage(const QPointF& p) const
{
  const double s = this->scale();
  return QPointF(std::clamp(p.x() / s, 0.0, static_cast<double>(this->Image.width())),
                 std::clamp(p.y() / s, 0.0, static_cast<double>(this->Image.height())));
}

QPointF IllustrationImageView::toWidget(const QPointF& p) const
{
  const double s = this->scale();
  return QPointF(p.x() * s, p.y() * s);
}

void IllustrationImageView::paintEvent(QPaintEvent*)
{
  QPainter painter(this);
  if (this->Image.isNull())
  {
    painter.drawText(this->rect(), Qt::AlignCenter, QStringLiteral("no reference image"));
    return;
  }
  const double s = this->scale();
  painter.drawImage(QRectF(0, 0, this->Image.width() * s, this->Image.height() * s), this->Image);
  painter.setRenderHint(QPainter::Antialiasing);
  auto line = [&](const Polyline2& points, const QColor& colour) {
    QPolygonF polygon;
    for (const Point2& p : points)
    {
      polygon << this->toWidget(QPointF(p[0], p[1]));
    }
    painter.setPen(QPen(colour, 2));
    painter.drawPolyline(polygon);
  };
  if (this->HasRect)
  {
    painter.setPen(QPen(Qt::red, 2));
    painter.drawRect(QRectF(this->toWidget(QPointF(this->Rect[0], this->Rect[1])),
                            this->toWidget(QPointF(this->Rect[2], this->Rect[3]))));
  }
  line(this->Upper, QColor(40, 200, 60));
  line(this->Lower, QColor(40, 90, 230));
  if (this->Pressed)
  {
    if (this->Drawing == Mode::Rectangle)
    {
      painter.setPen(QPen(Qt::yellow, 1, Qt::DashLine));
      painter.drawRect(QRectF(this->Start, this->Now).normalized());
    }
    else
    {
      line(this->Drawn, Qt::yellow);
    }
  }
}

void IllustrationImageView::mousePressEvent(QMouseEvent* event)
{
  if (this->Image.isNull() || event->button() != Qt::LeftButton)
  {
    return;
  }
  this->Pressed = true;
  this->Start = this->Now = event->position();
  this->Drawn = { { this->toImage(this->Start).x(), this->toImage(this->Start).y() } };
}

void IllustrationImageView::mouseMoveEvent(QMouseEvent* event)
{
  if (!this->Pressed)
  {
    return;
  }
  this->Now = event->position();
  const QPointF p = this->toImage(this->Now);
  const Point2& last = this->Drawn.back();
  if (std::hypot(p.x() - last[0], p.y() - last[1]) >= 1.0)
  {
    this->Drawn.push_back({ p.x(), p.y() });
  }
  this->update();
}

void IllustrationImageView::mouseReleaseEvent(QMouseEvent* event)
{
  if (!this->Pressed || event->button() != Qt::LeftButton)
  {
    return;
  }
  this->Pressed = false;
  this->Now = event->position();
  if (this->Drawing == Mode::Rectangle)
  {
    const QPointF a = this->toImage(this->Start), b = this->toImage(this->Now);
    const int x0 = static_cast<int>(std::floor(std::min(a.x(), b.x())));
    const int y0 = static_cast<int>(std::floor(std::min(a.y(), b.y())));
    const int x1 = static_cast<int>(std::ceil(std::max(a.x(), b.x())));
    const int y1 = static_cast<int>(std::ceil(std::max(a.y(), b.y())));
    if (x1 - x0 >= 2 && y1 - y0 >= 2 && this->onRectangle)
    {
      this->onRectangle(QRect(x0, y0, x1 - x0, y1 - y0));
    }
  }
  else if (this->Drawn.size() >= 2 && this->onStroke)
  {
    this->onStroke(this->Drawn, this->Drawing == Mode::Upper);
  }
  this->update();
}

IllustrationPanel::IllustrationPanel(QWidget* parent)
  : QWidget(parent)
{
  QVBoxLayout* layout = SetUpWorkflowPanel(
    this, QStringLiteral("IllustrationPanel"),
    QStringLiteral("<b>Left</b> stroke across the model cuts it; the part left of the stroke "
                   "opens and the section fills in, coarse then fine. <b>Click</b> the section "
                   "to select a region, empty space to close. <b>Right</b> drag on the model "
                   "rotates, elsewhere translates; the wheel zooms."),
    300);

  auto* model = new QGroupBox(QStringLiteral("Model"), this);
  auto* modelLayout = new QVBoxLayout(model);
  this->ModelLabel = CreateFigureLabel(model);
  this->SectionLabel = CreateFigureLabel(model);
  modelLayout->addWidget(this->ModelLabel);
  modelLayout->addWidget(this->SectionLabel);
  auto* strokeRow = new QLabel(QStringLiteral("On the open section, a stroke or click:"), model);
  modelLayout->addWidget(strokeRow);
  this->StrokeMode = new QComboBox(model);
  this->StrokeMode->addItems({ QStringLiteral("cuts again / selects a region"),
                               QStringLiteral("draws the upper bound (3D polyline)"),
                               QStringLiteral("draws the lower bound (3D polyline)"),
                               QStringLiteral("draws a flow arrow"),
                               QStringLiteral("clicks the upper bound's surface"),
                               QStringLiteral("clicks the lower bound's surface") });
  modelLayout->addWidget(this->StrokeMode);
  layout->addWidget(model);

  auto* region = new QGroupBox(QStringLiteral("Region"), this);
  auto* regionLayout = new QVBoxLayout(region);
  this->RegionLabel = CreateFigureLabel(region);
  regionLayout->addWidget(this->RegionLabel);
  this->TypeBox = new QComboBox(region);
  this->TypeBox->addItems(
    { QStringLiteral("isotropic"), QStringLiteral("layered"), QStringLiteral("oriented") });
  regionLayout->addWidget(this->TypeBox);
  this->ImageButton = new QPushButton(QStringLiteral("Open reference image..."), region);
  regionLayout->addWidget(this->ImageButton);
  this->ImageMode = new QComboBox(region);
  this->ImageMode->addItems({ QStringLiteral("drag on the image: rectangle"),
                              QStringLiteral("drag on the image: upper bound (depth 0)"),
                              QStringLiteral("drag on the image: lower bound (depth 1)") });
  regionLayout->addWidget(this->ImageMode);
  this->Picture = new IllustrationImageView(region);
  regionLayout->addWidget(this->Picture);
  QObject::connect(
    this->ImageMode, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
    [this](int index) { this->Picture->setMode(static_cast<IllustrationImageView::Mode>(index)); });
  this->GuidanceLabel = CreateFigureLabel(region);
  regionLayout->addWidget(this->GuidanceLabel);
  this->CubeButton = new QPushButton(QStringLiteral("Reference cube"), region);
  regionLayout->addWidget(this->CubeButton);
  this->CubeLabel = new QLabel(region);
  this->CubeLabel->setAlignment(Qt::AlignCenter);
  regionLayout->addWidget(this->CubeLabel);
  layout->addWidget(region);

  this->SaveButton = new QPushButton(QStringLiteral("Save model..."), this);
  this->ScriptButton = new QPushButton(QStringLiteral("Save script..."), this);
  layout->addWidget(this->SaveButton);
  layout->addWidget(this->ScriptButton);
  this->MessageLabel = CreateFigureLabel(this);
  layout->addWidget(this->MessageLabel);
  layout->addStretch(1);
}

void IllustrationPanel::showState(const IllustrationPanelState& s)
{
  QString model = s.Model;
  if (!s.Problem.isEmpty())
  {
    model += QStringLiteral("\n%1").arg(s.Problem);
  }
  if (s.Unsaved)
  {
    model += QStringLiteral("\n(edited, not saved)");
  }
  this->ModelLabel->setText(model);
  this->SectionLabel->setText(s.Section.isEmpty()
                                ? QStringLiteral("Section: none (draw a stroke across the model)")
                                : QStringLiteral("Section %1\n%2").arg(s.Section, s.Times));
  const bool selected = !s.Region.isEmpty();
  this->RegionLabel->setText(selected
                               ? QStringLiteral("%1: %2, image %3").arg(s.Region, s.Type, s.Image)
                               : QStringLiteral("none selected (click a region on the section)"));
  for (QWidget* w : std::initializer_list<QWidget*>{
         this->TypeBox, this->ImageButton, this->ImageMode, this->Picture, this->CubeButton })
  {
    w->setEnabled(selected);
  }
  const int type = this->TypeBox->findText(s.Type);
  if (type >= 0)
  {
    this->TypeBox->setCurrentIndex(type);
  }
  this->Picture->setImage(s.Picture);
  this->Picture->setMarks(s.HasRect && s.Type != QStringLiteral("layered") ? &s.Rect : nullptr,
                          s.ImageUpper, s.ImageLower);
  QString guidance;
  if (s.Type == QStringLiteral("layered"))
  {
    guidance = QStringLiteral("Image bounds: upper %1 points, lower %2 points\nOn the model: "
                              "upper %3, lower %4")
                 .arg(s.ImageUpper.size())
                 .arg(s.ImageLower.size())
                 .arg(s.Upper, s.Lower);
  }
  else if (s.HasRect)
  {
    guidance = QStringLiteral("Rectangle [%1, %2, %3, %4]")
                 .arg(s.Rect[0])
                 .arg(s.Rect[1])
                 .arg(s.Rect[2])
                 .arg(s.Rect[3]);
    if (s.Type == QStringLiteral("oriented"))
    {
      guidance += QStringLiteral("; %1 flow arrows").arg(s.Arrows);
    }
  }
  this->GuidanceLabel->setText(selected ? guidance : QString());
  this->ScriptButton->setText(QStringLiteral("Save script (%1 actions)...").arg(s.Actions));
}

void IllustrationPanel::showMessage(const QString& message)
{
  this->MessageLabel->setText(message);
}

void IllustrationPanel::showCube(const QImage& image)
{
  this->CubeLabel->setPixmap(QPixmap::fromImage(
    image.scaledToWidth(std::min(image.width(), 280), Qt::SmoothTransformation)));
}
}
