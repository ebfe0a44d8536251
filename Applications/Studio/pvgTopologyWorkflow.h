// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgTopologyWorkflow.h
 * @brief The contour-topology workflow's class, private to its .cxx files.
 *
 * pvgTopologyWorkflow.cxx: the mode (activation, data, command line), enumerating and choosing.
 * pvgTopologyContours.cxx: the contours (drawn, loaded, extracted, cleared, saved) and the panel.
 */
#ifndef pvgTopologyWorkflow_h
#define pvgTopologyWorkflow_h

#include "pvgStrokeInput.h"
#include "pvgStudioWorkflow.h"
#include "pvgTopologyState.h"
#include "pvgTopologyView.h"
#include "vtkPVGInteractorStyleStroke.h"

#include <QPointer>

#include <vtkCallbackCommand.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkImageData.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkWeakPointer.h>

class vtkPVGStroke;

namespace pvg
{
class TopologyPanel;

/// Candidates listed and drawn as thumbnails unless the panel asks for another number: what
/// fits the strip under a 1100-pixel-wide view.
constexpr int CandidatesShown = 6;

/// See pvgTopologyWorkflow.cxx.
class TopologyWorkflow : public StudioWorkflow
{
public:
  TopologyWorkflow();
  ~TopologyWorkflow() override;

  QWidget* createPanel(QWidget* parent) override;
  vtkInteractorObserver* interactorStyle() override { return this->Style; }
  void activate(StudioHost& host) override;
  void deactivate(StudioHost& host) override;
  void documentChanged(StudioHost& host) override;
  bool hasUnsavedResults() const override { return this->Unsaved; }
  bool runArguments(StudioHost& host, const WorkflowArguments& arguments, QString* error) override;
  /// The session: the traced contours (a contour stack), whether they were saved, the slice.
  QJsonObject sessionState() const override;
  bool restoreSession(StudioHost& host, const QJsonObject& state, QString* error) override;

private:
  static void OnStroke(vtkObject*, unsigned long, void* clientData, void*);
  static void OnPress(vtkObject* caller, unsigned long, void* clientData, void*);

  void status(const QString& message);
  void render();
  int sliceCount() const;
  double sliceZ() const;
  double zTolerance() const;
  bool addStroke(vtkPVGStroke* stroke, QString* error);
  void setStack(ContourStack stack);
  bool loadContours(const QString& path, QString* error);
  bool enumerate(QString* error);
  bool choose(int index, QString* error);
  void setMode(TopologyView::Mode mode);
  void setSlice(int slice);
  void showSlice();
  void updatePanel();
  void clearSlice();
  void clearAll();
  void extractFromLabels();
  void saveContours();
  void exportMesh();
  void connectPanel(TopologyPanel* panel);

  StudioHost* Host = nullptr;           // while active
  vtkSmartPointer<vtkImageData> Volume; // the document's volume (follows documentChanged)
  vtkNew<vtkPVGInteractorStyleStroke> Style;
  StrokeCompression Compression{ this->Style };
  vtkNew<vtkInteractorStyleTrackballCamera> MeshStyle;
  vtkNew<vtkCallbackCommand> Press; // clicks on thumbnails, before the style sees them
  unsigned long PressObserver = 0;
  vtkWeakPointer<vtkGenericRenderWindowInteractor> PressInteractor;
  TopologyState State;
  TopologyView View;
  QPointer<TopologyPanel> Panel; // the dock owns it

  int Slice = 0;
  int Picked = -1;
  vtkSmartPointer<vtkPolyData> PickedMesh;
  bool ResetMeshCamera = true;
  bool Unsaved = false; // contours drawn since the stack was loaded or saved
};
}

#endif
