// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The Knife workflow's cutting game (section 7.2): the target shown as a translucent ghost, a
// clock started at the first cut's first gesture, the score after each cut (pvgKnifeGame.h;
// the score `pvg knife --target` prints), see pvgKnifeWorkflow.h.
#include "pvgKnifeWorkflow.h"

#include "pvgError.h"
#include "pvgKnifeGame.h"
#include "pvgMeshIO.h"
#include "pvgPolyDataMesh.h"
#include "pvgStudioKit.h"

#include <QTimer>

#include <vtkNew.h>
#include <vtkPolyData.h>

#include <chrono>

namespace pvg
{
bool KnifeWorkflow::setTarget(const QString& nameOrFile, QString* error)
{
  this->TargetName = nameOrFile;
  if (!this->Model)
  {
    return true; // made when the model is
  }
  try
  {
    BusyCursor busy;
    this->Target = std::make_unique<SolidMesh>(KnifeGameTarget(nameOrFile.toStdString(), *this->Model));
  }
  catch (const std::exception& e)
  {
    this->Target.reset();
    this->TargetName.clear();
    this->showTarget();
    return Fail(error, ErrorText(e));
  }
  this->Clock.invalidate();
  this->Score.reset();
  if (!this->Tick)
  {
    this->Tick = new QTimer();
    this->Tick->setInterval(200);
    QObject::connect(this->Tick, &QTimer::timeout, [this]() { this->updatePanel(); });
  }
  this->showTarget();
  this->scoreCut();
  this->updatePanel();
  this->render();
  return true;
}

void KnifeWorkflow::startClock()
{
  if (this->Target && !this->Clock.isValid())
  {
    this->Clock.start();
    if (this->Tick)
    {
      this->Tick->start();
    }
  }
}

/// The score of what is kept now (after a cut, an undo or a redo); none before the first cut.
void KnifeWorkflow::scoreCut()
{
  this->Score.reset();
  if (!this->Target || this->Shown.Cuts.empty())
  {
    return;
  }
  const auto start = std::chrono::steady_clock::now();
  try
  {
    BusyCursor busy;
    this->Score = KnifeGameScore(this->Shown, *this->Target);
  }
  catch (const std::exception& e)
  {
    this->status(QStringLiteral("Knife: the score: %1").arg(ErrorText(e)));
    return;
  }
  this->ScoreMs = MillisecondsSince(start);
  this->ScoreSeconds = this->Clock.isValid() ? this->Clock.elapsed() / 1000.0 : 0.0;
}

QString KnifeWorkflow::gameFigures() const
{
  if (!this->Target)
  {
    return QString();
  }
  QString text = QStringLiteral("Target: %1 (volume %2)\nTime: %3 s")
                   .arg(this->TargetName)
                   .arg(this->Target->Volume(), 0, 'g', 6)
                   .arg(this->Clock.isValid() ? this->Clock.elapsed() / 1000.0 : 0.0, 0, 'f', 1);
  if (this->Score)
  {
    // Six decimals: the figure the test compares with `pvg knife --target`.
    text += QStringLiteral("\nScore: %1 after %2 cut(s), at %3 s (scored in %4 ms)")
              .arg(this->Score->IntersectionOverUnion, 0, 'f', 6)
              .arg(this->Shown.Cuts.size())
              .arg(this->ScoreSeconds, 0, 'f', 1)
              .arg(this->ScoreMs, 0, 'f', 0);
  }
  else
  {
    text += QStringLiteral("\nScore: - (cut to play)");
  }
  return text;
}

bool KnifeWorkflow::saveTarget(const QString& path, QString* error)
{
  if (!this->Target)
  {
    return Fail(error, QStringLiteral("%1: no target (--knife-target)").arg(path));
  }
  try
  {
    vtkNew<vtkPolyData> mesh;
    IndexedMeshToPolyData(this->Target->ToIndexedMesh(), mesh);
    WriteMesh(path.toStdString(), mesh);
  }
  catch (const std::exception& e)
  {
    return Fail(error, ErrorText(e));
  }
  return true;
}
}
