// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The Knife workflow's history: the freeform stroke cuts made (each with the gestures recorded
// before it), undo and redo of both kinds of cut (see pvgKnifeWorkflow.h). A knife cut is
// undone by dropping its gestures from the recording and replaying the rest; a stroke cut by
// going back to the model and recording it had before.
#include "pvgKnifeWorkflow.h"

namespace pvg
{
const SolidMesh& KnifeWorkflow::base() const
{
  return this->Stages.empty() ? *this->Model : *this->Stages.back().Result;
}

KnifeOutcome KnifeWorkflow::withStages(KnifeOutcome live) const
{
  if (this->Stages.empty())
  {
    return live;
  }
  const StrokeStage& last = this->Stages.back();
  KnifeOutcome out;
  out.OriginalVolume = this->Model->Volume();
  out.Camera = live.Camera;
  // Kept pieces first, then the discarded ones in cut order (as pvg::KnifeOutcome has them).
  for (const KnifePiece& piece : live.Pieces)
  {
    if (piece.Kept)
    {
      out.Pieces.push_back(piece);
    }
  }
  out.Pieces.insert(out.Pieces.end(), last.Discarded.begin(), last.Discarded.end());
  for (const KnifePiece& piece : live.Pieces)
  {
    if (!piece.Kept)
    {
      out.Pieces.push_back(piece);
    }
  }
  out.Cuts = last.Records;
  out.Cuts.insert(out.Cuts.end(), live.Cuts.begin(), live.Cuts.end());
  return out;
}

void KnifeWorkflow::forgetHistory()
{
  this->Live.reset(); // it may refer to a stage's model
  this->Previewer.reset();
  this->Style->ClearScript();
  this->CutEnds.clear();
  this->Undone.clear();
  this->Stages.clear();
  this->LastStroke.reset();
  this->Shown = KnifeOutcome();
  this->ShownDiscarded = 0;
  this->Score.reset(); // a new game: the clock starts again at the first cut
  this->Clock.invalidate();
}

void KnifeWorkflow::undo()
{
  if (!this->Live)
  {
    return;
  }
  std::vector<UndoneCut> undone = std::move(this->Undone);
  if (!this->CutEnds.empty())
  {
    const std::size_t end = this->CutEnds.back();
    this->CutEnds.pop_back();
    const std::size_t begin = this->CutEnds.empty() ? 0 : this->CutEnds.back();
    const auto& events = this->Style->GetScript().Events;
    UndoneCut cut;
    cut.Events.assign(events.begin() + static_cast<std::ptrdiff_t>(begin),
                      events.begin() + static_cast<std::ptrdiff_t>(end));
    undone.push_back(std::move(cut));
    this->Style->TruncateScript(static_cast<int>(begin));
  }
  else if (!this->Stages.empty())
  {
    StrokeStage& stage = this->Stages.back();
    UndoneCut cut;
    cut.IsStroke = true;
    cut.Cut = stage.Cut;
    undone.push_back(std::move(cut));
    this->Live.reset();
    this->Previewer.reset();
    const KnifeScript before = stage.Before;
    this->CutEnds = stage.CutEndsBefore;
    this->Stages.pop_back();
    this->Style->ClearScript();
    if (!before.Events.empty())
    {
      this->Style->SetScript(before, before.Camera); // rebuild() sets the view it leads to
    }
  }
  else
  {
    return;
  }
  const std::size_t cuts = this->Shown.Cuts.size();
  this->rebuild(nullptr);
  this->Undone = std::move(undone);
  this->scoreCut();
  this->status(QStringLiteral("Undid cut %1").arg(cuts));
}

void KnifeWorkflow::redo()
{
  if (this->Undone.empty() || !this->Live)
  {
    return;
  }
  std::vector<UndoneCut> undone = std::move(this->Undone);
  const UndoneCut cut = std::move(undone.back());
  undone.pop_back();
  if (cut.IsStroke)
  {
    QString error;
    if (!this->cutByStroke(cut.Cut, &error))
    {
      this->status(QStringLiteral("Knife: %1").arg(error));
      return;
    }
  }
  else
  {
    KnifeScript script = this->Style->GetScript();
    // Truncating keeps the recording's camera: the undone gestures' own.
    script.Events.resize(this->CutEnds.empty() ? 0 : this->CutEnds.back());
    script.Events.insert(script.Events.end(), cut.Events.begin(), cut.Events.end());
    this->CutEnds.push_back(script.Events.size());
    this->Style->SetScript(script, this->Live->View());
    this->rebuild(nullptr);
    this->scoreCut();
  }
  this->Undone = std::move(undone);
  this->status(QStringLiteral("Redid cut %1").arg(this->Shown.Cuts.size()));
}
}
