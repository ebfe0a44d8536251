// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The Knife workflow's command line: sending a script's events to the view, saving the
// recording and the report, and the registration (see pvgKnifeWorkflow.h).
#include "pvgKnifeWorkflow.h"

#include "pvgAtomicFile.h"
#include "pvgCamera.h"
#include "pvgError.h"
#include "pvgMeshIO.h"
#include "pvgPolyDataMesh.h"
#include "pvgQVTKOpenGLWidget.h"
#include "pvgStudioKit.h"
#include "pvgStudioRegistry.h"

#include <QApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkCommand.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>

namespace pvg
{
/**
 * The script's events as VTK mouse events to the view, at the script's times, so that the
 * style records them as a hand's and the live gestures cut as they do. The script's camera is
 * the view's; positions are scaled about the centre by the ratio of the view's height to the
 * script's (the vertical view angle and the parallel scale fix the picture's height), rounded
 * to pixels as the interactor's are.
 */
bool KnifeWorkflow::sendScript(const QString& path, QString* error)
{
  if (!this->Host || !this->Model)
  {
    return Fail(error, QStringLiteral("the knife workflow has no closed model"));
  }
  KnifeScript script;
  try
  {
    script = ReadKnifeScript(path.toStdString());
  }
  catch (const std::exception& e)
  {
    return Fail(error, ErrorText(e));
  }
  vtkRenderWindowInteractor* interactor = this->Host->view()->renderWindow()->GetInteractor();
  const int* size = this->Host->view()->renderWindow()->GetSize();
  if (!interactor || size[0] < 1 || size[1] < 1)
  {
    return Fail(error, QStringLiteral("the view is not ready for the knife's events"));
  }
  this->forgetHistory();
  ApplyCamera(script.Camera, this->Main->GetActiveCamera());
  if (!this->rebuild(error))
  {
    return false;
  }
  const double scale = static_cast<double>(size[1]) / script.Camera.WindowSize[1];
  this->Animate = false;
  for (const KnifeEvent& e : script.Events)
  {
    const int x = static_cast<int>(
      std::lround((e.X - 0.5 * script.Camera.WindowSize[0]) * scale + 0.5 * size[0]));
    const int y = static_cast<int>(
      std::lround((e.Y - 0.5 * script.Camera.WindowSize[1]) * scale + 0.5 * size[1]));
    this->Style->SetEventTime(e.T);
    interactor->SetEventInformation(x, y, e.Ctrl ? 1 : 0, e.Shift ? 1 : 0);
    unsigned long id = vtkCommand::MouseMoveEvent;
    if (e.Type == KnifeEventType::Press)
    {
      id = e.Button == KnifeButton::Right ? vtkCommand::RightButtonPressEvent
                                          : vtkCommand::LeftButtonPressEvent;
    }
    else if (e.Type == KnifeEventType::Release)
    {
      id = e.Button == KnifeButton::Right ? vtkCommand::RightButtonReleaseEvent
                                          : vtkCommand::LeftButtonReleaseEvent;
    }
    interactor->InvokeEvent(id, nullptr);
  }
  this->Style->SetEventTime(-1.0);
  this->Animate = true;
  // A script may end with the knife put or moving (a picture of the blade): not an error.
  this->status(QStringLiteral("Sent %1 events of %2: %3 cut(s)")
                 .arg(script.Events.size())
                 .arg(path)
                 .arg(this->CutEnds.size()));
  return true;
}

bool KnifeWorkflow::saveScript(const QString& path, QString* error)
{
  try
  {
    AtomicFile file(path.toStdString());
    {
      std::ofstream out(file.TemporaryPath(), std::ios::binary);
      out << this->Style->GetScriptText();
      if (!out.good())
      {
        throw Error(path.toStdString() + ": cannot write the script");
      }
    }
    file.Commit();
  }
  catch (const std::exception& e)
  {
    this->status(ErrorText(e));
    return Fail(error, ErrorText(e));
  }
  this->SavedEvents = this->Style->GetScript().Events.size();
  this->status(QStringLiteral("Saved %1 events to %2").arg(this->SavedEvents).arg(path));
  return true;
}

/// The pieces shown: what `pvg knife --report` says of them, for comparing the two.
bool KnifeWorkflow::writeReport(const QString& path, QString* error)
{
  QJsonObject report;
  report.insert(QStringLiteral("original_volume"), this->Shown.OriginalVolume);
  report.insert(QStringLiteral("cuts"), static_cast<int>(this->Shown.Cuts.size()));
  QJsonArray modes;
  for (const KnifeCutRecord& cut : this->Shown.Cuts)
  {
    modes.append(QString::fromStdString(cut.Mode));
  }
  report.insert(QStringLiteral("modes"), modes);
  if (this->Target)
  {
    report.insert(QStringLiteral("target"), this->TargetName);
    report.insert(QStringLiteral("target_volume"), this->Target->Volume());
    if (this->Score)
    {
      report.insert(QStringLiteral("score"), this->Score->IntersectionOverUnion);
      report.insert(QStringLiteral("score_ms"), this->ScoreMs);
    }
    report.insert(QStringLiteral("panel_game"), this->gameFigures());
  }
  if (!this->PreviewMs.empty())
  {
    // The preview curve's time per move (finishing the path, the section, the polydata).
    std::vector<double> ms = this->PreviewMs;
    std::sort(ms.begin(), ms.end());
    QJsonObject preview;
    preview.insert(QStringLiteral("moves"), static_cast<int>(ms.size()));
    preview.insert(QStringLiteral("median_ms"), ms[ms.size() / 2]);
    preview.insert(QStringLiteral("p90_ms"), ms[ms.size() * 9 / 10]);
    preview.insert(QStringLiteral("max_ms"), ms.back());
    preview.insert(QStringLiteral("model_triangles"),
                   static_cast<qint64>(this->Model->ToIndexedMesh().Triangles.size()));
    {
      // A reference pass in the same run, for loaded machines: the model made into a
      // vtkPolyData (what every frame of it starts from), timed once.
      const auto start = std::chrono::steady_clock::now();
      vtkNew<vtkPolyData> reference;
      IndexedMeshToPolyData(this->Model->ToIndexedMesh(), reference);
      preview.insert(QStringLiteral("reference_polydata_ms"), MillisecondsSince(start));
    }
    report.insert(QStringLiteral("preview"), preview);
  }
  QJsonArray pieces;
  double kept = 0.0, gone = 0.0;
  for (const KnifePiece& piece : this->Shown.Pieces)
  {
    QJsonObject p;
    p.insert(QStringLiteral("kept"), piece.Kept);
    p.insert(QStringLiteral("volume"), piece.Volume);
    p.insert(QStringLiteral("closed"), piece.Closed);
    p.insert(QStringLiteral("triangles"), static_cast<qint64>(piece.Mesh.Triangles.size()));
    p.insert(QStringLiteral("deformed"), piece.Deformed);
    pieces.append(p);
    (piece.Kept ? kept : gone) += piece.Volume;
  }
  report.insert(QStringLiteral("pieces"), pieces);
  report.insert(QStringLiteral("kept_volume"), kept);
  report.insert(QStringLiteral("discarded_volume"), gone);
  try
  {
    AtomicFile file(path.toStdString());
    {
      std::ofstream out(file.TemporaryPath(), std::ios::binary);
      out << QJsonDocument(report).toJson().toStdString();
      if (!out.good())
      {
        throw Error(path.toStdString() + ": cannot write the report");
      }
    }
    file.Commit();
  }
  catch (const std::exception& e)
  {
    return Fail(error, ErrorText(e));
  }
  return true;
}

bool KnifeWorkflow::runArguments(StudioHost& host, const WorkflowArguments& arguments,
                                 QString* error)
{
  if (!this->Model && !this->startModel(error))
  {
    return false;
  }
  const auto target = arguments.find(QStringLiteral("--knife-target"));
  if (target != arguments.end() && !this->setTarget(target->second.last(), error))
  {
    return false;
  }
  const auto script = arguments.find(QStringLiteral("--knife-script"));
  if (script != arguments.end() && !this->sendScript(script->second.last(), error))
  {
    return false;
  }
  // Written when the studio quits (at once in --screenshot mode).
  for (const QString option : { QStringLiteral("--save-knife-script"),
                                QStringLiteral("--save-knife-stroke"),
                                QStringLiteral("--save-knife-target"),
                                QStringLiteral("--knife-report") })
  {
    const auto found = arguments.find(option);
    if (found == arguments.end())
    {
      continue;
    }
    const QString path = found->second.last();
    auto write = [this, path, option](QString* why) {
      if (option == QStringLiteral("--save-knife-script"))
      {
        return this->saveScript(path, why);
      }
      if (option == QStringLiteral("--save-knife-stroke"))
      {
        return this->saveStroke(path, why);
      }
      if (option == QStringLiteral("--save-knife-target"))
      {
        return this->saveTarget(path, why);
      }
      return this->writeReport(path, why);
    };
    if (host.batchMode())
    {
      if (!write(error))
      {
        return false;
      }
      continue;
    }
    QObject::connect(qApp, &QCoreApplication::aboutToQuit, [write]() {
      QString why;
      if (!write(&why))
      {
        std::cerr << "pvg-studio: " << why.toStdString() << std::endl;
      }
    });
  }
  return true;
}

namespace
{
void CheckJsonName(const QString& option, const QString& value)
{
  if (!value.endsWith(QStringLiteral(".json"), Qt::CaseInsensitive))
  {
    throw InputError(option.toStdString() + ": '" + value.toStdString() +
                     "' must name a .json file");
  }
}

const StudioWorkflowRegistration Registration({
  QStringLiteral("knife"),
  QStringLiteral("Knife"),
  QStringLiteral("cut, peel and snick a closed mesh with a virtual knife (chapter 7; with no\n"
                 "FILE a unit sphere)"),
  40,
  StudioStartData::Nothing,
  false,
  false,
  { { QStringLiteral("--knife-script"), QStringLiteral("FILE"),
      QStringLiteral("send a knife script's gestures (pvg knife's JSON) to the view as mouse\n"
                     "events, recorded again"),
      false,
      [](const QString& value) { CheckJsonName(QStringLiteral("--knife-script"), value); } },
    { QStringLiteral("--save-knife-script"), QStringLiteral("OUT"),
      QStringLiteral("write the recorded gestures to OUT (a knife script) when the studio\n"
                     "quits (after the screenshot with --screenshot)"),
      false,
      [](const QString& value) { CheckJsonName(QStringLiteral("--save-knife-script"), value); } },
    { QStringLiteral("--knife-report"), QStringLiteral("OUT"),
      QStringLiteral("write the pieces (kept, volume, closed) to OUT (JSON) when the studio\n"
                     "quits"),
      false,
      [](const QString& value) { CheckJsonName(QStringLiteral("--knife-report"), value); } },
    { QStringLiteral("--save-knife-stroke"), QStringLiteral("OUT"),
      QStringLiteral("write the last freeform stroke cut (Shift+left drag) to OUT (stroke JSON,\n"
                     "what `pvg knife MODEL --stroke OUT` replays) when the studio quits"),
      false,
      [](const QString& value) { CheckJsonName(QStringLiteral("--save-knife-stroke"), value); } },
    { QStringLiteral("--knife-target"), QStringLiteral("NAME|FILE"),
      QStringLiteral("play the cutting game: the target is a preset of the model (half, wedge)\n"
                     "or a closed mesh FILE, drawn as a ghost; the score is shown after each cut"),
      false,
      [](const QString&) {} },
    { QStringLiteral("--save-knife-target"), QStringLiteral("OUT"),
      QStringLiteral("write the game's target mesh to OUT (for `pvg knife --target`) when the\n"
                     "studio quits"),
      false,
      [](const QString& value) {
        if (!IsMeshPath(value.toStdString()))
        {
          throw InputError("--save-knife-target: '" + value.toStdString() +
                           "' must name a mesh file (" + MeshExtensionList() + ")");
        }
      } } },
  {},
  []() { return std::make_unique<KnifeWorkflow>(); },
});
}
}
