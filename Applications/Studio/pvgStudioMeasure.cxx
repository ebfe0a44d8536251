// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgStudioMeasure.h"

#include "pvgAtomicFile.h"
#include "pvgCamera.h"
#include "pvgError.h"
#include "pvgQVTKOpenGLWidget.h"
#include "pvgStrokeOverlay.h"
#include "pvgVolumeFrameCache.h"
#include "pvgStudioMainWindow.h"
#include "pvgStudioScene.h"
#include "vtkPVGInteractorStyleStroke.h"
#include "vtkPVGStroke.h"
#include "vtkPVGStrokeRepresentation.h"

#include <QApplication>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QMouseEvent>
#include <QStatusBar>
#include <QThread>
#include <QTimer>

#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

namespace pvg
{
namespace
{
constexpr double MoveInterval = 20.0; // ms between mouse moves, as a person's mouse sends them
constexpr double Settle = 300.0;      // ms of idle time between the phases
constexpr int RotationSteps = 15;     // moves of the right-button drag, 8 px each

// Median, 90th percentile and maximum of some milliseconds.
QJsonObject Spread(QVector<double> values)
{
  QJsonObject out;
  out.insert(QStringLiteral("count"), static_cast<int>(values.size()));
  if (values.isEmpty())
  {
    return out;
  }
  std::sort(values.begin(), values.end());
  auto at = [&values](double q) {
    return values[std::min<int>(values.size() - 1, static_cast<int>(q * (values.size() - 1) + 0.5))];
  };
  out.insert(QStringLiteral("median_ms"), at(0.5));
  out.insert(QStringLiteral("p90_ms"), at(0.9));
  out.insert(QStringLiteral("max_ms"), values.back());
  return out;
}

QJsonObject MachineState()
{
  QJsonObject machine;
  machine.insert(QStringLiteral("cores"), QThread::idealThreadCount());
  QFile load(QStringLiteral("/proc/loadavg"));
  if (load.open(QIODevice::ReadOnly))
  {
    machine.insert(QStringLiteral("load_average"), QString::fromUtf8(load.readAll()).section(' ', 0, 2));
  }
  machine.insert(QStringLiteral("platform"), QGuiApplication::platformName());
  return machine;
}
}

QElapsedTimer& StudioClock()
{
  static QElapsedTimer clock;
  return clock;
}

void StartStudioClock()
{
  StudioClock().start();
}

double MillisecondsSinceProcessStart()
{
  // Field 22 of /proc/self/stat: the start time in clock ticks after boot; /proc/uptime: now.
  std::ifstream stat("/proc/self/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  const std::size_t close = text.rfind(')'); // the command name may hold spaces
  std::ifstream uptime("/proc/uptime");
  double up = -1.0;
  if (close == std::string::npos || !(uptime >> up))
  {
    return -1.0;
  }
  std::istringstream fields(text.substr(close + 2));
  std::string field;
  for (int i = 3; i < 22 && fields >> field; ++i)
  {
  }
  unsigned long long ticks = 0;
  if (!(fields >> ticks))
  {
    return -1.0;
  }
  return 1000.0 * (up - static_cast<double>(ticks) / static_cast<double>(sysconf(_SC_CLK_TCK)));
}

ResponsivenessProbe::ResponsivenessProbe(StudioMainWindow& window, QString path,
                                         vtkSmartPointer<vtkPVGStroke> stroke)
  : Window(window)
  , Path(std::move(path))
  , Stroke(std::move(stroke))
{
  vtkGenericOpenGLRenderWindow* renderWindow = window.view()->renderWindow();
  this->Observers[0] = renderWindow->AddObserver(vtkCommand::StartEvent, this,
                                                 &ResponsivenessProbe::onRenderEvent);
  this->Observers[1] =
    renderWindow->AddObserver(vtkCommand::EndEvent, this, &ResponsivenessProbe::onRenderEvent);
  QObject::connect(window.view(), &QVTKOpenGLWidget::frameRendered, this,
                   [this](const QSize&) { this->onFrame(); });
  window.view()->installEventFilter(this);
  // The stroke drawn by Qt over the last frame (pvgStrokeOverlay.h) counts as shown when the
  // overlay has painted its point.
  if (StrokeOverlay* overlay = StrokeOverlay::forInteractor(window.view()->interactor()))
  {
    QObject::connect(overlay, &StrokeOverlay::painted, this, [this](int points) {
      if (this->Phase == 1)
      {
        this->strokeShown(points);
      }
    });
  }
  this->Ticker = new QTimer(this);
  this->Ticker->setTimerType(Qt::PreciseTimer);
  this->Ticker->setInterval(1);
  QTimer::singleShot(120000, this, []() {
    std::cerr << "pvg-studio: --measure-responsiveness: no frame within 120 s" << std::endl;
    QCoreApplication::exit(1);
  });
}

ResponsivenessProbe::~ResponsivenessProbe()
{
  for (unsigned long id : this->Observers)
  {
    this->Window.view()->renderWindow()->RemoveObserver(id);
  }
}

double ResponsivenessProbe::now() const
{
  return static_cast<double>(StudioClock().nsecsElapsed()) / 1e6;
}

void ResponsivenessProbe::mark(const QString& name, double milliseconds)
{
  this->Startup.insert(name + QStringLiteral("_ms"), milliseconds);
}

bool ResponsivenessProbe::eventFilter(QObject* watched, QEvent* event)
{
  if (event->type() == QEvent::MouseMove && this->Phase == 1 &&
      (static_cast<QMouseEvent*>(event)->buttons() & Qt::LeftButton))
  {
    ++this->MovesReceived;
  }
  return QObject::eventFilter(watched, event);
}

int ResponsivenessProbe::shownStrokePoints()
{
  auto* style = vtkPVGInteractorStyleStroke::SafeDownCast(
    this->Window.view()->interactor()->GetInteractorStyle());
  return style && style->IsDrawing() ? style->GetRepresentation()->GetNumberOfPoints() : -1;
}

void ResponsivenessProbe::onRenderEvent(vtkObject*, unsigned long event, void*)
{
  if (event == vtkCommand::StartEvent)
  {
    Render render;
    render.Start = this->now();
    render.StrokePoints = this->shownStrokePoints();
    render.HasData = this->Window.scene().info().What != StudioScene::Kind::None;
    render.Full = this->Window.view()->renderWindow()->GetDesiredUpdateRate() < 1.0;
    this->Renders.push_back(render);
  }
  else if (!this->Renders.isEmpty())
  {
    // The render's commands are queued; llvmpipe runs them on its own threads. Wait for them,
    // as the copy to the screen that follows would, so the time is the whole frame's.
    this->Window.view()->renderWindow()->WaitForCompletion();
    this->Renders.back().End = this->now();
    VolumeFrameCache* cache = this->Window.view()->findChild<VolumeFrameCache*>();
    this->Renders.back().Reused = cache && cache->lastRenderReused();
  }
}

void ResponsivenessProbe::strokeShown(int points)
{
  const double t = this->now();
  // Move i added point i + 1 (the press is point 0).
  for (int i = 0; i < this->Moves.size() && i + 1 < points; ++i)
  {
    if (this->Moves[i].Sent >= 0.0 && this->Moves[i].Shown < 0.0)
    {
      this->Moves[i].Shown = t;
    }
  }
}

void ResponsivenessProbe::onFrame()
{
  const double t = this->now();
  this->FrameTimes.push_back(t);
  // A frame shows full quality when a full-quality render came since the last frame (a frame
  // drawn from the kept image of that render shows it too).
  bool full = false;
  for (int i = this->RendersAtLastFrame; i < this->Renders.size(); ++i)
  {
    full = full || this->Renders[i].Full;
  }
  this->RendersAtLastFrame = static_cast<int>(this->Renders.size());
  if (this->Phase == 0)
  {
    QVTKOpenGLWidget* view = this->Window.view();
    const qreal ratio = view->devicePixelRatioF();
    const QSize expected(qRound(view->width() * ratio), qRound(view->height() * ratio));
    if (view->renderWindow()->GetSize()[0] != expected.width() ||
        view->renderWindow()->GetSize()[1] != expected.height() || this->Renders.isEmpty() ||
        !this->Renders.back().HasData)
    {
      return; // the layout is still settling, or the data is not open yet
    }
    if (this->FirstFrame < 0.0)
    {
      this->FirstFrame = t;
    }
    if (!full)
    {
      return; // a quick frame: the full-quality one follows when the view is idle
    }
    this->FirstFullFrame = t;
    this->Phase = 1;
    QTimer::singleShot(static_cast<int>(Settle), this, [this]() { this->startStroke(); });
    return;
  }
  if (this->Phase == 1 && !this->Renders.isEmpty() && this->Renders.back().StrokePoints >= 0)
  {
    this->strokeShown(this->Renders.back().StrokePoints);
  }
  if (this->Phase == 2 && this->ResultShown < 0.0 && !this->Renders.isEmpty() &&
      this->Renders.back().Start >= this->ReleaseReturned)
  {
    this->ResultShown = t;
    this->Status = this->Window.statusBar()->currentMessage();
    QTimer::singleShot(static_cast<int>(Settle), this, [this]() { this->startRotation(); });
  }
}

QVector<QPointF> ResponsivenessProbe::strokeInView()
{
  QVTKOpenGLWidget* view = this->Window.view();
  const int* size = view->renderWindow()->GetSize();
  const double w = size[0], h = size[1];
  QVector<QPointF> display; // VTK display pixels, origin bottom-left
  if (this->Stroke && this->Stroke->GetNumberOfPoints() >= 2)
  {
    // Where the stroke's camera puts its points in this window: scaled about the centre by the
    // ratio of the heights (as vtkPVGStrokeRepresentation draws it).
    int drawn[2];
    this->Stroke->GetWindowSize(drawn);
    const double scale = drawn[1] > 0 ? h / drawn[1] : 1.0;
    for (int i = 0; i < this->Stroke->GetNumberOfPoints(); ++i)
    {
      double p[2];
      this->Stroke->GetPoint(i, p);
      display.push_back(QPointF(w / 2 + (p[0] - drawn[0] / 2.0) * scale,
                                h / 2 + (p[1] - drawn[1] / 2.0) * scale));
    }
  }
  else
  {
    // An ellipse around the centre, a third of the view wide, 3 px between points.
    const double rx = w / 6, ry = h / 4;
    const int n = static_cast<int>(2 * M_PI * std::sqrt((rx * rx + ry * ry) / 2) / 3.0);
    for (int i = 0; i <= n; ++i)
    {
      const double a = 2 * M_PI * i / n;
      display.push_back(QPointF(w / 2 + rx * std::cos(a), h / 2 + ry * std::sin(a)));
    }
  }
  // Qt's logical pixels, origin top-left; points closer than 2 device pixels are one position
  // (the stroke style keeps points 1 px apart, so each sent move adds a point).
  const qreal ratio = view->devicePixelRatioF();
  QVector<QPointF> positions;
  QPointF last(-1e9, -1e9);
  for (const QPointF& p : display)
  {
    const QPointF device(std::round(p.x()), std::round(h - 1 - p.y()));
    if (std::hypot(device.x() - last.x(), device.y() - last.y()) >= 2.0)
    {
      positions.push_back(device / ratio);
      last = device;
    }
  }
  return positions;
}

void ResponsivenessProbe::sendMouse(int type, const QPointF& position, int button, int buttons)
{
  QWidget* view = this->Window.view();
  QMouseEvent event(static_cast<QEvent::Type>(type), position, view->mapToGlobal(position),
                    static_cast<Qt::MouseButton>(button), Qt::MouseButtons(buttons),
                    Qt::NoModifier);
  QApplication::sendEvent(view, &event);
}

void ResponsivenessProbe::startStroke()
{
  if (this->Stroke && this->Stroke->GetStroke().Camera.WindowSize[0] > 0)
  {
    vtkRenderer* renderer = this->Window.scene().renderer();
    ApplyCamera(this->Stroke->GetStroke().Camera, renderer->GetActiveCamera());
    renderer->ResetCameraClippingRange();
    // Draw on the stroke's view: render it once, then begin.
    this->Window.view()->render();
  }
  QTimer::singleShot(static_cast<int>(Settle), this, [this]() {
    const QVector<QPointF> positions = this->strokeInView();
    this->Moves.clear();
    this->PressAt = this->now();
    for (int i = 1; i < positions.size(); ++i)
    {
      Move move;
      move.Position = positions[i];
      move.Due = this->PressAt + MoveInterval * i;
      this->Moves.push_back(move);
    }
    this->RendersBeforeRelease = static_cast<int>(this->Renders.size());
    this->FramesBeforeRelease = static_cast<int>(this->FrameTimes.size());
    this->sendMouse(QEvent::MouseButtonPress, positions.front(), Qt::LeftButton, Qt::LeftButton);
    QObject::disconnect(this->Ticker, nullptr, this, nullptr);
    QObject::connect(this->Ticker, &QTimer::timeout, this, [this]() { this->tick(); });
    this->Ticker->start();
  });
}

void ResponsivenessProbe::tick()
{
  const double t = this->now();
  int next = 0;
  while (next < this->Moves.size() && this->Moves[next].Sent >= 0.0)
  {
    ++next;
  }
  // Every move that fell due is sent now (a blocked loop delivers them late, as X would).
  while (next < this->Moves.size() && this->Moves[next].Due <= t)
  {
    this->Moves[next].Sent = this->now();
    this->sendMouse(QEvent::MouseMove, this->Moves[next].Position, Qt::NoButton, Qt::LeftButton);
    ++next;
  }
  if (next == this->Moves.size() && t >= this->PressAt + MoveInterval * (this->Moves.size() + 1))
  {
    this->Ticker->stop();
    this->release();
  }
}

void ResponsivenessProbe::release()
{
  auto* style = vtkPVGInteractorStyleStroke::SafeDownCast(
    this->Window.view()->interactor()->GetInteractorStyle());
  this->PointsRecorded = style ? style->GetStroke()->GetNumberOfPoints() : -1;
  this->Phase = 2;
  const QPointF at = this->Moves.isEmpty() ? QPointF() : this->Moves.back().Position;
  this->ReleaseSent = this->now();
  this->ReleaseReturned = 1e300; // frames painted inside the handler do not show the result
  this->sendMouse(QEvent::MouseButtonRelease, at, Qt::LeftButton, Qt::NoButton);
  this->ReleaseReturned = this->now();
}

void ResponsivenessProbe::startRotation()
{
  this->Phase = 3;
  this->RendersBeforeRotation = static_cast<int>(this->Renders.size());
  QWidget* view = this->Window.view();
  const QPointF centre(view->width() / 2.0, view->height() / 2.0);
  this->sendMouse(QEvent::MouseButtonPress, centre, Qt::RightButton, Qt::RightButton);
  this->RotationMoves = 0;
  QObject::disconnect(this->Ticker, nullptr, this, nullptr);
  this->Ticker->setInterval(static_cast<int>(MoveInterval));
  QObject::connect(this->Ticker, &QTimer::timeout, this, [this]() { this->rotationTick(); });
  this->Ticker->start();
}

void ResponsivenessProbe::rotationTick()
{
  QWidget* view = this->Window.view();
  const QPointF centre(view->width() / 2.0, view->height() / 2.0);
  if (this->RotationMoves < RotationSteps)
  {
    ++this->RotationMoves;
    this->sendMouse(QEvent::MouseMove, centre + QPointF(8.0 * this->RotationMoves, 0.0),
                    Qt::NoButton, Qt::RightButton);
    return;
  }
  this->Ticker->stop();
  this->RendersAfterRotation = static_cast<int>(this->Renders.size());
  this->RotationReleased = this->now();
  this->sendMouse(QEvent::MouseButtonRelease, centre + QPointF(8.0 * RotationSteps, 0.0),
                  Qt::RightButton, Qt::NoButton);
  // The full-quality render comes once the view is idle (pvgVolumeFrameCache.h).
  QTimer::singleShot(static_cast<int>(2 * Settle), this, [this]() { this->finish(); });
}

void ResponsivenessProbe::finish()
{
  this->Phase = 4;
  QJsonObject out;
  QVTKOpenGLWidget* view = this->Window.view();
  vtkGenericOpenGLRenderWindow* renderWindow = view->renderWindow();
  out.insert(QStringLiteral("window"),
             QJsonArray{ this->Window.width(), this->Window.height() });
  out.insert(QStringLiteral("view"),
             QJsonArray{ renderWindow->GetSize()[0], renderWindow->GetSize()[1] });
  out.insert(QStringLiteral("machine"), MachineState());

  QJsonObject startup = this->Startup;
  startup.insert(QStringLiteral("first_frame_ms"), this->FirstFrame);
  startup.insert(QStringLiteral("first_full_frame_ms"), this->FirstFullFrame);
  const Render* first = nullptr;
  for (const Render& render : this->Renders)
  {
    if (render.End > 0.0 && render.End <= this->FirstFrame)
    {
      first = &render; // the render that made the first frame at the final size
    }
  }
  for (const Render& render : this->Renders)
  {
    if (render.Full && render.End > 0.0 && render.End <= this->FirstFullFrame)
    {
      startup.insert(QStringLiteral("first_full_render_ms"), render.End - render.Start);
    }
  }
  startup.insert(QStringLiteral("first_render_ms"), first ? first->End - first->Start : -1.0);
  startup.insert(QStringLiteral("first_frame_since_process_start_ms"),
                 this->FirstFrame + startup.value(QStringLiteral("before_main_ms")).toDouble());
  out.insert(QStringLiteral("startup"), startup);

  QJsonObject stroke;
  QVector<double> latency;
  int shown = 0;
  for (const Move& move : this->Moves)
  {
    if (move.Shown >= 0.0)
    {
      latency.push_back(move.Shown - move.Due);
      ++shown;
    }
  }
  stroke.insert(QStringLiteral("moves_sent"), static_cast<int>(this->Moves.size()));
  stroke.insert(QStringLiteral("moves_received"), this->MovesReceived);
  stroke.insert(QStringLiteral("moves_shown"), shown);
  stroke.insert(QStringLiteral("points_recorded"), this->PointsRecorded);
  stroke.insert(QStringLiteral("move_interval_ms"), MoveInterval);
  stroke.insert(QStringLiteral("due_to_painted"), Spread(latency));
  QVector<double> lateSends;
  for (const Move& move : this->Moves)
  {
    lateSends.push_back(move.Sent - move.Due);
  }
  stroke.insert(QStringLiteral("due_to_delivered"), Spread(lateSends));
  QVector<double> drawingRenders;
  for (int i = this->RendersBeforeRelease; i < this->Renders.size(); ++i)
  {
    if (this->Renders[i].Start < this->ReleaseSent && this->Renders[i].End > 0.0)
    {
      drawingRenders.push_back(this->Renders[i].End - this->Renders[i].Start);
    }
  }
  stroke.insert(QStringLiteral("view_renders_while_drawing"), Spread(drawingRenders));
  out.insert(QStringLiteral("stroke"), stroke);

  QJsonObject result;
  double inHandler = 0.0;
  double resultRender = -1.0;
  for (int i = this->RendersBeforeRelease; i < this->Renders.size(); ++i)
  {
    const Render& r = this->Renders[i];
    if (r.Start >= this->ReleaseSent && r.End <= this->ReleaseReturned && r.End > 0.0)
    {
      inHandler += r.End - r.Start;
    }
    if (resultRender < 0.0 && r.Start >= this->ReleaseReturned && r.End > 0.0)
    {
      resultRender = r.End - r.Start;
    }
  }
  result.insert(QStringLiteral("shown"), this->ResultShown >= 0.0);
  result.insert(QStringLiteral("release_to_result_ms"),
                this->ResultShown >= 0.0 ? this->ResultShown - this->ReleaseSent : -1.0);
  result.insert(QStringLiteral("release_handler_ms"), this->ReleaseReturned - this->ReleaseSent);
  result.insert(QStringLiteral("catch_ms"),
                this->ReleaseReturned - this->ReleaseSent - inHandler);
  result.insert(QStringLiteral("renders_in_handler_ms"), inHandler);
  result.insert(QStringLiteral("result_render_ms"), resultRender);
  result.insert(QStringLiteral("status"), this->Status);
  out.insert(QStringLiteral("release"), result);

  QJsonObject rotation;
  QVector<double> interactive;
  for (int i = this->RendersBeforeRotation; i < this->Renders.size(); ++i)
  {
    const Render& r = this->Renders[i];
    if (r.End > 0.0 && r.Start < this->RotationReleased)
    {
      interactive.push_back(r.End - r.Start);
    }
  }
  double still = -1.0;
  for (int i = this->RendersAfterRotation; i < this->Renders.size(); ++i)
  {
    if (this->Renders[i].Start >= this->RotationReleased && this->Renders[i].End > 0.0 &&
        this->Renders[i].Full)
    {
      still = this->Renders[i].End - this->Renders[i].Start; // the last one: full quality
    }
  }
  rotation.insert(QStringLiteral("moves"), this->RotationMoves);
  rotation.insert(QStringLiteral("interactive_renders"), Spread(interactive));
  rotation.insert(QStringLiteral("still_render_ms"), still);
  out.insert(QStringLiteral("rotation"), rotation);

  // The reference: full-quality renders of the same scene (no kept frame reused), in this run.
  QVector<double> plain;
  VolumeFrameCache* cache = view->findChild<VolumeFrameCache*>();
  for (int i = 0; i < 1; ++i) // one: a full render takes seconds on a loaded llvmpipe
  {
    const double start = this->now();
    if (cache)
    {
      cache->renderFull();
    }
    else
    {
      renderWindow->Render();
      renderWindow->WaitForCompletion();
    }
    plain.push_back(this->now() - start);
  }
  out.insert(QStringLiteral("reference_render_ms"), plain[0]);
  view->render();

  // Every render of the run: [start, milliseconds, full quality, kept frame reused].
  QJsonArray renders;
  for (const Render& r : this->Renders)
  {
    if (r.End > 0.0)
    {
      renders.append(QJsonArray{ qRound(r.Start), qRound(r.End - r.Start), QJsonValue(r.Full ? true : false),
                                 QJsonValue(r.Reused ? true : false) });
    }
  }
  out.insert(QStringLiteral("renders"), renders);

  int code = 0;
  try
  {
    AtomicFile file(this->Path.toStdString());
    {
      std::ofstream stream(file.TemporaryPath(), std::ios::binary);
      stream << QJsonDocument(out).toJson().toStdString();
      if (!stream)
      {
        throw Error(this->Path.toStdString() + ": cannot write the measurements");
      }
    }
    file.Commit();
  }
  catch (const std::exception& e)
  {
    std::cerr << "pvg-studio: " << OneLine(e.what()) << std::endl;
    code = 2;
  }
  QCoreApplication::exit(code);
}
}
