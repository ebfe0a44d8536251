// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The Knife workflow's freeform stroke cut (section 7.2, figure 7.3): the stroke swept along
// the view splits what is kept and the part on the stroke's left is thrown away, by
// pvg::StrokeKnifeCut, the core of `pvg knife --stroke` (see pvgKnifeWorkflow.h).
#include "pvgKnifeWorkflow.h"

#include "pvgAtomicFile.h"
#include "pvgError.h"
#include "pvgJsonFormats.h"
#include "pvgStudioKit.h"

#include <fstream>

namespace pvg
{
namespace
{
/// One solid from the kept pieces of a cut (disjoint, each closed: no new check needed).
std::unique_ptr<SolidMesh> KeptSolid(const KnifeOutcome& outcome)
{
  IndexedMesh all;
  for (const KnifePiece& piece : outcome.Pieces)
  {
    if (!piece.Kept)
    {
      continue;
    }
    const int offset = static_cast<int>(all.Points.size());
    all.Points.insert(all.Points.end(), piece.Mesh.Points.begin(), piece.Mesh.Points.end());
    for (const auto& t : piece.Mesh.Triangles)
    {
      all.Triangles.push_back({ t[0] + offset, t[1] + offset, t[2] + offset });
    }
    std::vector<int> patches = piece.Mesh.Patches;
    patches.resize(piece.Mesh.Triangles.size(), SurfacePatch);
    all.Patches.insert(all.Patches.end(), patches.begin(), patches.end());
  }
  SolidOptions options;
  options.CheckSelfIntersection = false; // pieces of an exact cut
  return std::make_unique<SolidMesh>(SolidMesh::FromIndexedMesh(all, "the kept pieces", options));
}
}

void KnifeWorkflow::OnStroke(vtkObject*, unsigned long, void* clientData, void*)
{
  static_cast<KnifeWorkflow*>(clientData)->stroked();
}

void KnifeWorkflow::OnStrokeChanged(vtkObject*, unsigned long, void* clientData, void*)
{
  auto* self = static_cast<KnifeWorkflow*>(clientData);
  if (self->Style->GetNumberOfStrokePoints() == 1)
  {
    self->startClock(); // the game's clock runs from the first gesture of the first cut
  }
  self->showStroke();
  self->render();
}

void KnifeWorkflow::stroked()
{
  if (!this->Live)
  {
    return;
  }
  QString error;
  const Stroke stroke = this->Style->GetStroke();
  if (this->Live->Now() != KnifeGestures::Phase::Idle)
  {
    error = QStringLiteral("finish the knife's gesture before drawing a stroke");
  }
  else if (this->cutByStroke(stroke, &error))
  {
    this->Undone.clear();
  }
  if (!error.isEmpty())
  {
    this->status(QStringLiteral("Knife: %1").arg(error));
  }
  this->showStroke();
  this->render();
}

/// Cuts what is kept by `stroke`: a new stage whose kept part the next gestures cut.
bool KnifeWorkflow::cutByStroke(const Stroke& stroke, QString* error)
{
  if (!this->Live)
  {
    return Fail(error, QStringLiteral("the knife has no model"));
  }
  StrokeStage stage;
  KnifeOutcome cut;
  try
  {
    BusyCursor busy;
    const std::unique_ptr<SolidMesh> kept =
      this->Live->NumberOfCuts() > 0 ? KeptSolid(this->Live->Outcome()) : nullptr;
    cut = StrokeKnifeCut(kept ? *kept : this->base(), stroke, "the stroke");
    stage.Result = KeptSolid(cut);
  }
  catch (const std::exception& e)
  {
    return Fail(error, ErrorText(e));
  }
  stage.Cut = stroke;
  stage.Before = this->Style->GetScript();
  stage.CutEndsBefore = this->CutEnds;
  const KnifeOutcome before = this->Shown;
  for (const KnifePiece& piece : before.Pieces)
  {
    if (!piece.Kept)
    {
      stage.Discarded.push_back(piece);
    }
  }
  for (const KnifePiece& piece : cut.Pieces)
  {
    if (!piece.Kept)
    {
      stage.Discarded.push_back(piece);
    }
  }
  stage.Records = before.Cuts;
  stage.Records.insert(stage.Records.end(), cut.Cuts.begin(), cut.Cuts.end());
  this->Live.reset();
  this->Previewer.reset();
  this->Stages.push_back(std::move(stage));
  this->LastStroke = stroke;
  this->Style->ClearScript(); // the next gestures are recorded on what the stroke kept
  this->CutEnds.clear();
  const std::size_t discardedBefore = this->ShownDiscarded;
  this->rebuild(nullptr);
  this->ShownDiscarded = discardedBefore; // the stroke's discarded part slides off
  this->showPieces(this->Animate);
  this->scoreCut();
  this->status(QStringLiteral("Cut %1 (stroke): %2 ms")
                 .arg(this->Shown.Cuts.size())
                 .arg(cut.Cuts.back().CutMs, 0, 'f', 0));
  return true;
}

bool KnifeWorkflow::saveStroke(const QString& path, QString* error)
{
  if (!this->LastStroke)
  {
    return Fail(error, QStringLiteral("%1: no freeform stroke cut was made").arg(path));
  }
  try
  {
    WriteStrokeFile(path.toStdString(), *this->LastStroke);
  }
  catch (const std::exception& e)
  {
    return Fail(error, ErrorText(e));
  }
  return true;
}
}
