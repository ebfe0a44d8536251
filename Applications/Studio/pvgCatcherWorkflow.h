// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgCatcherWorkflow.h
 * @brief The volume-catcher workflow's class, shared by its two sources (studio-private):
 * pvgCatcherWorkflow.cxx (strokes, the region, undo, the panel, registration) and
 * pvgCatcherWorkflowFiles.cxx (saving mask, surface and stroke; the autosaved session).
 */
#ifndef pvgCatcherWorkflow_h
#define pvgCatcherWorkflow_h

#include "pvgCatcherPanel.h"
#include "pvgFilterRun.h"
#include "pvgStrokeInput.h"
#include "pvgStudioWorkflow.h"
#include "vtkPVGInteractorStyleStroke.h"
#include "vtkPVGStroke.h"
#include "vtkPVGVolumeCatcher.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QPointer>
#include <QString>

#include <vtkActor.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <cstddef>
#include <vector>

namespace pvg
{
/// Figures and data of one state of the region (one entry of the undo stack).
struct RegionState
{
  vtkSmartPointer<vtkImageData> Mask;   ///< nullptr: no region
  vtkSmartPointer<vtkPolyData> Surface; ///< nullptr: no region
  vtkSmartPointer<vtkPolyData> Path;    ///< the 3D path and constraints of the last stroke
  long long Voxels = 0;
  double MM3 = 0.0;
  double QUsed = 0.0;
  QString Timings; ///< the catcher's JSON
  QString What;    ///< "replace", "add", "subtract", "clear"
  QString Stroke;  ///< the stroke that made this state ("24 points, closed"), "" for none
  double Coverage = -1.0; ///< share of the stroke's inside the region covers (pvgCatcherCoverage.h)
  QString Warning;        ///< set when the region looks wrong for its stroke
  unsigned long Revision = 0; ///< the document revision (the volume) the mask was caught on
  /// The strokes that made this state from no region, in order (the session's replay list):
  /// {"stroke": the stroke JSON with its camera, "subtract": bool, "q": the Q asked, 0 auto}.
  QJsonArray Steps;
};

/// Undo steps kept: a head mask is about 1 MB.
constexpr std::size_t MaxUndo = 24;

class CatcherWorkflow : public StudioWorkflow
{
public:
  CatcherWorkflow();
  ~CatcherWorkflow() override;

  QWidget* createPanel(QWidget* parent) override;
  vtkInteractorObserver* interactorStyle() override { return this->Style; }
  void activate(StudioHost& host) override;
  void deactivate(StudioHost& host) override;
  void documentChanged(StudioHost& host) override;
  bool hasUnsavedResults() const override { return this->hasRegion() && !this->Saved; }
  bool runArguments(StudioHost& host, const WorkflowArguments& arguments, QString* error) override;
  QJsonObject sessionState() const override;
  bool restoreSession(StudioHost& host, const QJsonObject& state, QString* error) override;

private:
  static void OnStroke(vtkObject*, unsigned long, void* clientData, void*);

  const RegionState& current() const { return this->History[this->Current]; }
  bool hasRegion() const { return this->current().Mask && this->current().Voxels > 0; }
  bool catchStroke(vtkPVGStroke* stroke, bool subtract, QString* error);
  bool run(vtkPVGStroke* stroke, bool subtract, QString* error);
  void push(RegionState state);
  void show();
  void reset();
  bool undo();
  bool redo();
  void clearRegion();
  void saveMask();
  void saveSurface();
  void saveStroke();
  void status(const QString& message);
  void report(const QString& message);

  StudioHost* Host = nullptr; // while active
  vtkNew<vtkPVGInteractorStyleStroke> Style;
  StrokeCompression Compression{ this->Style };
  vtkNew<vtkPVGVolumeCatcher> Catcher;
  FilterRun Runner;
  vtkNew<vtkPVGStroke> LastStroke; // the stroke run last (drawn or replayed)
  vtkNew<vtkRenderer> Overlay;     // layer 1: the region over the volume rendering
  vtkNew<vtkActor> RegionActor;
  vtkNew<vtkActor> PathActor;
  QPointer<CatcherPanel> Panel; // the dock owns it

  std::vector<RegionState> History{ RegionState{} }; // [0]: no region
  std::size_t Current = 0;
  bool Saved = true;     // the current region was saved (mask or surface) since it changed
  double ReplayQ = -1.0; // >= 0 while a session replays: the Q its stroke was caught with
};
}

#endif
