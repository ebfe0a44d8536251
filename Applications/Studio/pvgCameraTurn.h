// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgCameraTurn.h
 * @brief Turns a VTK camera smoothly to a target view: the sketch workflow's animation assistance.
 *
 * Owada's modeler turns the view for the person after some operations (dissertation, section
 * 3.3.5): about 90 degrees so that a contour is seen edge-on before its silhouette is drawn,
 * and towards a cut face after a cut. A jump would lose the person's sense of where they are,
 * so the view turns over about half a second: the direction of projection rotates about the
 * axis between the two directions (not a straight line between positions, which would pass
 * close to the focal point), while the distance, focal point, view up and parallel scale are
 * blended, with ease-in-out timing. QTimer drives it; each frame calls the render callback.
 */
#ifndef pvgCameraTurn_h
#define pvgCameraTurn_h

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include <vtkNew.h>
#include <vtkWeakPointer.h>

#include <array>
#include <functional>

class vtkCamera;

namespace pvg
{
class CameraTurn : public QObject
{
public:
  /// `render` is called after every step (and at the end).
  explicit CameraTurn(std::function<void()> render, QObject* parent = nullptr);

  /// Turns `camera` to `target` over `seconds` (0 or less: at once). A turn in progress ends
  /// first at its target.
  void start(vtkCamera* camera, vtkCamera* target, double seconds = 0.5);
  /// Jumps to the end of a turn in progress.
  void finish();
  bool running() const { return this->Timer.isActive(); }

private:
  void step();
  void place(double t);

  std::function<void()> Render;
  QTimer Timer;
  QElapsedTimer Clock;
  double Seconds = 0.5;
  vtkWeakPointer<vtkCamera> Camera;
  vtkNew<vtkCamera> From;
  vtkNew<vtkCamera> To;
};
}

#endif
