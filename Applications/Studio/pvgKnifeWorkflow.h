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
 */
#ifndef pvgKnifeWorkflow_h
#define pvgKnifeWorkflow_h

#include "pvgKnifeGestures.h"
#include "pvgStudioWorkflow.h"
#include "vtkPVGInteractorStyleKnife.h"

#include <QPointer>
#include <QString>

#include <vtkActor.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

#include <memory>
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

  // pvgKnifeWorkflowView.cxx: what is drawn.
  void setUpActors();
  void showPieces(bool animateDiscarded);
  void showKnife();
  void animateAway();

  StudioHost* Host = nullptr; // while active
  vtkNew<vtkPVGInteractorStyleKnife> Style;
  vtkNew<vtkRenderer> Main; // replaces the scene's renderer while the mode is active
  vtkNew<vtkActor> Kept, Gone, Blade, Plane;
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
  std::vector<std::size_t> CutEnds;            ///< events recorded when each cut was done
  std::vector<std::vector<KnifeEvent>> Undone; ///< the gestures of undone cuts, for redo
  std::size_t SavedEvents = 0;
  bool Animate = true;    ///< off while a script is sent
  bool Replaying = false; ///< inside rebuild(): recorded events are not fed twice
  QString Last;
};
}

#endif
