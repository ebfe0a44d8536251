// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgIllustrationPanel.h
 * @brief The Illustration workflow's dock panel: the model, the section, the selected region's
 *        texture (type, image with its rectangle and layered bounds, reference cube), and what
 *        the view's stroke does.
 */
#ifndef pvgIllustrationPanel_h
#define pvgIllustrationPanel_h

#include "pvgStrokeGeometry.h"

#include <QImage>
#include <QString>
#include <QWidget>

#include <array>
#include <functional>

class QComboBox;
class QMimeData;
class QLabel;
class QPushButton;

namespace pvg
{
/// What the panel shows (pvgIllustrationWorkflowModel.cxx fills it).
struct IllustrationPanelState
{
  QString Model, Problem, Section, Times;
  bool Unsaved = false;
  int Actions = 0;
  QString Region, Type, Image, Upper, Lower;
  std::array<int, 4> Rect{};
  bool HasRect = false;
  Polyline2 ImageUpper, ImageLower;
  int Arrows = 0;
  QImage Picture; ///< the region's reference image (null when none)
};

/**
 * The reference image, scaled to the panel's width, with the rectangle (red) and the layered
 * bounds (upper green, lower blue) drawn over it. A left drag rubber-bands a rectangle or draws
 * a bound, as the mode says; the callbacks get image pixels (origin top-left).
 */
class IllustrationImageView : public QWidget
{
public:
  enum class Mode
  {
    Rectangle,
    Upper,
    Lower
  };
  explicit IllustrationImageView(QWidget* parent);
  void setImage(const QImage& image);
  void setMarks(const std::array<int, 4>* rect, const Polyline2& upper, const Polyline2& lower);
  void setMode(Mode mode) { this->Drawing = mode; }
  Mode mode() const { return this->Drawing; }
  QSize sizeHint() const override;
  /// Image pixel of a widget point, and back.
  QPointF toImage(const QPointF& p) const;
  QPointF toWidget(const QPointF& p) const;

  std::function<void(const QRect&)> onRectangle;
  std::function<void(const Polyline2&, bool upper)> onStroke;
  /// A local image file (.png or .pat) dropped on the view: the region's new reference.
  std::function<void(const QString& path)> onImageDropped;
  /// The local .png or .pat file a drop carries, or "" when it carries none.
  static QString DroppedImage(const QMimeData* data);

protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

private:
  double scale() const;
  QImage Image;
  bool HasRect = false;
  std::array<int, 4> Rect{};
  Polyline2 Upper, Lower;
  Mode Drawing = Mode::Rectangle;
  bool Pressed = false;
  QPointF Start, Now;
  Polyline2 Drawn; // image pixels
};

class IllustrationPanel : public QWidget
{
public:
  explicit IllustrationPanel(QWidget* parent);
  void showState(const IllustrationPanelState& state);
  void showMessage(const QString& message);
  void showCube(const QImage& image);

  QComboBox* StrokeMode = nullptr; ///< IllustrationStrokeMode, in its order
  QComboBox* TypeBox = nullptr;    ///< isotropic, layered, oriented
  QComboBox* ImageMode = nullptr;  ///< what a drag on the image draws
  QPushButton* ImageButton = nullptr;
  QPushButton* CubeButton = nullptr;
  QPushButton* SaveButton = nullptr;
  QPushButton* ScriptButton = nullptr;
  IllustrationImageView* Picture = nullptr;
  QLabel* ModelLabel = nullptr;
  QLabel* SectionLabel = nullptr;
  QLabel* RegionLabel = nullptr;
  QLabel* GuidanceLabel = nullptr;
  QLabel* MessageLabel = nullptr;
  QLabel* CubeLabel = nullptr;
};
}

#endif
