// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgKnifeWorkflow.h
 * @brief The studio's Knife mode: put, orient, move, pause and release the knife of
 *        Owada's dissertation (section 7.2) on a closed mesh; undo and redo; recording.
 *
 * The view takes vtkPVGInteractorStyleKnife, which records every gesture as a knife script;
 * each recorded event is handed at once to a live pvg::KnifeGestures, the same state machine
 * `pvg knife --script` replays, so what the person sees is what the replay computes. Drawn:
 * the kept pieces (caps orange), the blade (a thin box along the knife's x at the blade's
 * point, its body behind the edge along -y), the translucent x-y plane while the knife is
 * oriented, the flap turning after the snick, and the part thrown away sliding off and fading
 * (0.6 s) before it is dropped. Undo drops the last cut's gestures from the recording and
 * replays the rest (memory: the recorded events and one set of pieces); redo puts them back.
 * Command line: --knife-script FILE sends a script's events to the view as VTK mouse events
 * (recorded again), --save-knife-script OUT writes the recording and --knife-report OUT the
 * pieces (volumes, closedness) when the studio quits (at once with --screenshot).
 * The model: the opened mesh (closed and manifold), or a unit sphere when no FILE is given.
 *
 * Also (pvgKnifeWorkflowStroke.cxx, pvgKnifeWorkflowGame.cxx):
 *  - the freeform stroke cut (section 7.2): a Shift+left drag, or any left drag with the
 *    panel's "Freeform stroke" on, draws a stroke; on release the stroke swept along the view
 *    splits what is kept and the part left of the stroke is thrown away (pvg::StrokeKnifeCut,
 *    the core of `pvg knife --stroke`); --save-knife-stroke OUT writes the last stroke, which
 *    `pvg knife MODEL --stroke OUT` replays (on MODEL as it was before that stroke). Knife
 *    gestures after a stroke cut what the stroke kept (their recording starts there);
 *  - the preview curve: while the knife is put or moving, the curve where the finished path's
 *    surface meets the model (pvg::KnifePreview), timed per move (the report's "preview");
 *  - the game: --knife-target NAME|FILE (pvgKnifeGame.h) shows the target as a translucent
 *    ghost, starts a clock at the first cut and shows the score after each cut in the panel.
 */
#ifndef pvgKnifeWorkflow_h
#define pvgKnifeWorkflow_h

#include "pvgKnifeGestures.h"
#include "pvgKnifePreview.h"
#include "pvgSolidOverlap.h"
#include "pvgStudioWorkflow.h"
#include "vtkPVGInteractorStyleKnife.h"

#include <QElapsedTimer>
#include <QPointer>
#include <QString>

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

#include <memory>
#include <optional>
#include <vector>

class QTimer;

namespace pvg
{
class KnifePanel;

class KnifeWorkflow : public StudioWorkflow
{
public:
  KnifeWorkflow();
  ~KnifeWorkflow() override;

  QWidget* createPanel(QWidget* parent) override;
  vtkInteractorObserver* interactorStyle() override { return this->Style; }
  void activate(StudioHost& host) override;
  void deactivate(StudioHost& host) override;
  void documentChanged(StudioHost& host) override;
  bool hasUnsavedResults() const override;
  bool runArguments(StudioHost& host, const WorkflowArguments& arguments, QString* error) override;

  /// What is shown: the kept pieces and those thrown away, every cut (tests read it).
  const KnifeOutcome& outcome() const { return this->Shown; }
  /// The last freeform stroke that cut (an empty stroke before any).
  Stroke lastStroke() const { return this->LastStroke.value_or(Stroke()); }
  /// The game's score after the last cut, if a target is set and a cut was made.
  const std::optional<OverlapScore>& score() const { return this->Score; }
  /// The last status message.
  const QString& lastStatus() const { return this->Last; }

private:
  // pvgKnifeWorkflow.cxx: the model, the gestures, undo and redo, files.
  bool startModel(QString* error);
  bool rebuild(QString* error);
  void recorded();
  void undo();
  void redo();
  bool sendScript(const QString& path, QString* error);
  bool saveScript(const QString& path, QString* error);
  bool writeReport(const QString& path, QString* error);
  void updatePanel();
  void status(const QString& message);
  void render();
  static void OnRecorded(vtkObject*, unsigned long, void* clientData, void*);
  /// The model the live gestures cut: the original, or what the last stroke cut kept.
  const SolidMesh& base() const;
  /// The live outcome with the pieces thrown away and the cuts made before the last stroke.
  KnifeOutcome withStages(KnifeOutcome live) const;
  void forgetHistory();

  // pvgKnifeWorkflowStroke.cxx: the freeform stroke cut.
  void stroked();
  bool cutByStroke(const Stroke& stroke, QString* error);
  bool saveStroke(const QString& path, QString* error);
  static void OnStroke(vtkObject*, unsigned long, void* clientData, void*);
  static void OnStrokeChanged(vtkObject*, unsigned long, void* clientData, void*);

  // pvgKnifeWorkflowGame.cxx: the game's target, clock and score.
  bool setTarget(const QString& nameOrFile, QString* error);
  void startClock();
  void scoreCut();
  QString gameFigures() const;
  bool saveTarget(const QString& path, QString* error);

  // pvgKnifeWorkflowView.cxx: what is drawn.
  void setUpActors();
  void showPieces(bool animateDiscarded);
  void showKnife();
  void showPreview(const KnifePath& path);
  void showStroke();
  void showTarget();
  void animateAway();

  StudioHost* Host = nullptr; // while active
  vtkNew<vtkPVGInteractorStyleKnife> Style;
  vtkNew<vtkRenderer> Main; // replaces the scene's renderer while the mode is active
  vtkNew<vtkActor> Kept, Gone, Blade, Plane, Curve, Ghost;
  vtkNew<vtkActor2D> StrokeLine;
  QPointer<KnifePanel> Panel;
  QTimer* Fade = nullptr;
  QTimer* Pause = nullptr;
  double FadeStep = 0.0;

  std::unique_ptr<SolidMesh> Model;
  QString ModelName;
  double Size = 1.0; ///< the model's bounding-box diagonal
  std::unique_ptr<KnifeGestures> Live;
  KnifeOutcome Shown; ///< the pieces shown (the outcome after the last cut)
  std::size_t ShownDiscarded = 0;
  std::vector<std::size_t> CutEnds; ///< events recorded when each cut since the last stroke was done
  /// A freeform stroke cut and what it needs for undo: the gestures recorded before it.
  struct StrokeStage
  {
    Stroke Cut;
    KnifeScript Before;
    std::vector<std::size_t> CutEndsBefore;
    std::unique_ptr<SolidMesh> Result;  ///< what it kept (the next gestures' model)
    std::vector<KnifePiece> Discarded;  ///< every piece thrown away up to and with it
    std::vector<KnifeCutRecord> Records; ///< every cut up to and with it
  };
  std::vector<StrokeStage> Stages;
  /// An undone cut, for redo: a stroke, or the gestures of a knife cut.
  struct UndoneCut
  {
    bool IsStroke = false;
    Stroke Cut;
    std::vector<KnifeEvent> Events;
  };
  std::vector<UndoneCut> Undone;
  std::size_t SavedEvents = 0;
  bool Animate = true;    ///< off while a script is sent
  bool Replaying = false; ///< inside rebuild(): recorded events are not fed twice
  QString Last;

  // The preview curve: the model's vertices in the knife's frame, made once per put.
  std::unique_ptr<KnifePreview> Previewer;
  const KnifeGestures* PreviewLive = nullptr;
  std::size_t PreviewCuts = 0;
  Vec3 PreviewOrigin{ 0, 0, 0 };
  std::vector<double> PreviewMs; ///< the preview's time per move (finishing, section, drawing)

  // The game.
  std::unique_ptr<SolidMesh> Target;
  QString TargetName;
  QElapsedTimer Clock; ///< started at the first cut's first gesture
  std::optional<OverlapScore> Score;
  double ScoreSeconds = 0.0;
  double ScoreMs = 0.0;
  QTimer* Tick = nullptr;
  std::optional<Stroke> LastStroke; ///< the last freeform stroke that cut
};
}

#endif
