// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgStrokeOverlay.h
 * @brief The stroke being drawn, painted by Qt above the last rendered image of the view.
 *
 * A volume rendering on llvmpipe takes seconds at the studio's window size; a stroke drawn as a
 * VTK prop appears only with the next render, and mouse moves wait behind it (issue 10). A
 * pvg::StrokeOverlay is a transparent child widget over the VTK view (pvg::QVTKOpenGLWidget)
 * that paints the stroke's polyline with QPainter: a mouse move costs a 2D repaint of the
 * stroke's widget, the volume is not rendered again, and the last VTK frame stays underneath.
 * It ignores the mouse (the view gets every event).
 *
 * The window makes one per view; pvg::StrokeCompression (pvgStrokeInput.h), which every stroke
 * workflow (catcher, topology, sketch) already has on its vtkPVGInteractorStyleStroke, finds it
 * through the view's interactor (forInteractor) when a stroke starts, turns the style's own
 * rendering off while drawing (vtkPVGInteractorStyleStroke::RenderWhileDrawingOff) and feeds
 * the overlay each new point. After the release the overlay keeps the stroke until the view
 * shows a new VTK frame, which has the completed (hatched) stroke in it.
 */
#ifndef pvgStrokeOverlay_h
#define pvgStrokeOverlay_h

#include <QColor>
#include <QPointF>
#include <QVector>
#include <QWidget>

class vtkPVGStroke;
class vtkRenderWindowInteractor;

namespace pvg
{
class QVTKOpenGLWidget;

class StrokeOverlay : public QWidget
{
  Q_OBJECT

public:
  explicit StrokeOverlay(QVTKOpenGLWidget* view);
  ~StrokeOverlay() override;

  /// The overlay of the view that `interactor` belongs to, or nullptr.
  static StrokeOverlay* forInteractor(vtkRenderWindowInteractor* interactor);

  /// Starts a stroke in `colour` (RGB 0..1 as VTK holds it).
  void begin(const double colour[3]);
  /// Shows the stroke's points (VTK display pixels, origin bottom-left): those not shown yet are
  /// added. Schedules a repaint of the new segments' bounds only.
  void update(vtkPVGStroke* stroke);
  /// The stroke was released: kept until the view's next VTK frame, then cleared.
  void complete();
  /// Drops the stroke now.
  void clear();

  /// Points shown by the last paint.
  int paintedPoints() const { return this->Painted; }

signals:
  /// After each paint: how many of the stroke's points it showed.
  void painted(int points);

protected:
  void paintEvent(QPaintEvent* event) override;
  bool eventFilter(QObject* watched, QEvent* event) override;

private:
  QPointF toWidget(double x, double y) const;

  QVTKOpenGLWidget* View;
  vtkRenderWindowInteractor* Interactor; // the key of forInteractor
  QVector<QPointF> Points; // widget coordinates
  QColor Colour;
  bool Completed = false;
  int Painted = 0;
};
}

#endif
