// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgStudioMeasure.h
 * @brief --measure-responsiveness: drive the studio with synthesized mouse events, time it.
 *
 * Issue 10 asks for the studio to answer a person on llvmpipe: the stroke under the cursor
 * within a frame, no lost mouse moves, the result ≤ 1 s after release, the first frame ≤ 3 s
 * after start. pvg::ResponsivenessProbe measures exactly that, from inside the process, through
 * Qt's event loop as a person's mouse would reach it:
 *  - start-up: from process start (and from main()) to the first VTK frame at the view's final
 *    size, split into what came before main(), Qt and the window, reading the file, setting up
 *    the volume rendering, and the first render;
 *  - the stroke: its points turned into QMouseEvents (press, moves 20 ms apart, release) sent
 *    to the VTK view at their scheduled times; a move that falls due while the event loop is
 *    blocked (a render) is sent as soon as the loop runs again, as the X server's queue would
 *    deliver it. Per move: the time from when it was due to when a painted frame of the view
 *    or of the stroke overlay showed its point; how many moves the view received;
 *  - the release: the time until the frame that shows the result, split into the time the
 *    release handler took (the catch) and the renders inside it and after it;
 *  - camera interaction: a right-button drag (rotation) and the render times while it moves
 *    (interactive) and after it stopped (still);
 *  - a reference: one plain vtkRenderWindow::Render of the same scene, in the same run, so
 *    figures from a loaded machine can be compared.
 * It writes them as JSON and quits (0; 2 when the JSON cannot be written, 1 when no frame came).
 * It is a benchmark: it asserts nothing about the times.
 */
#ifndef pvgStudioMeasure_h
#define pvgStudioMeasure_h

#include <QElapsedTimer>
#include <QJsonObject>
#include <QObject>
#include <QPointF>
#include <QString>
#include <QVector>

#include <vtkSmartPointer.h>

#include <memory>

class QTimer;
class vtkObject;
class vtkPVGStroke;

namespace pvg
{
class StudioMainWindow;

/// The clock the measurements read: started at the top of main() (StartStudioClock).
QElapsedTimer& StudioClock();
void StartStudioClock();
/// Milliseconds from the process's start (kernel start time) to now; -1 where unknown.
double MillisecondsSinceProcessStart();

class ResponsivenessProbe : public QObject
{
public:
  /// `stroke` (may be null: an ellipse around the view's centre is drawn) is replayed in the
  /// active workflow, with its own camera when it has one.
  ResponsivenessProbe(StudioMainWindow& window, QString path, vtkSmartPointer<vtkPVGStroke> stroke);
  ~ResponsivenessProbe() override;

  /// Start-up checkpoints from main(): milliseconds on StudioClock() (`name`: "qt", "read", ...).
  void mark(const QString& name, double milliseconds);

protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

private:
  struct Render
  {
    double Start = 0.0;
    double End = 0.0;
    int StrokePoints = -1; ///< points of the stroke the frame drew (-1: no stroke drawn)
    bool HasData = false;  ///< the scene held the opened data
    bool Full = false;     ///< rendered at the still (full-quality) update rate
    bool Reused = false;   ///< showed the kept frame of the volume (pvgVolumeFrameCache.h)
  };
  struct Move
  {
    QPointF Position;
    double Due = 0.0;
    double Sent = -1.0;
    double Shown = -1.0;
  };

  double now() const;
  void onRenderEvent(vtkObject*, unsigned long event, void*);
  void onFrame();
  void strokeShown(int points);
  void startStroke();
  void tick();
  void release();
  void startRotation();
  void rotationTick();
  void finish();
  QVector<QPointF> strokeInView();
  int shownStrokePoints();
  void sendMouse(int type, const QPointF& position, int button, int buttons);

  StudioMainWindow& Window;
  QString Path;
  vtkSmartPointer<vtkPVGStroke> Stroke;
  QJsonObject Startup;
  QVector<Render> Renders;
  QVector<Move> Moves;
  QVector<double> FrameTimes; ///< when the view showed a new frame
  QTimer* Ticker = nullptr;
  unsigned long Observers[2] = { 0, 0 };
  int Phase = 0; // 0 waiting for the first frame, 1 stroke, 2 release, 3 rotation, 4 done
  double FirstFrame = -1.0;
  double FirstFullFrame = -1.0;
  double PressAt = 0.0;
  int MovesReceived = 0;
  int PointsRecorded = 0;
  double ReleaseSent = 0.0, ReleaseReturned = 0.0, ResultShown = -1.0;
  int RendersAtLastFrame = 0;
  int RendersBeforeRelease = 0;
  int FramesBeforeRelease = 0;
  int RotationMoves = 0;
  int RendersBeforeRotation = 0, RendersAfterRotation = 0;
  double RotationReleased = 0.0;
  QString Status;
};
}

#endif
