// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgTopologyWorkflow.cxx
 * @brief The studio's contour-topology mode: trace contours on slices, pick how they connect.
 *
 * Owada's topology enumerator ("Practical Volume Graphics", chapter 5) as a studio workflow.
 * Contours come from a contour stack JSON (Load contours), from strokes drawn on slices of the
 * opened volume, or from a label volume (Extract from labels). Drawing: the main view shows the
 * chosen z slice of the volume (grey, window/level from the data range) seen down the z axis;
 * a closed left-button stroke (vtkPVGInteractorStyleStroke) is cast through the camera onto the
 * slice plane and becomes a contour of that slice.
 *
 * Enumerate runs vtkPVGContourTopology over the stack. A candidate of the whole stack is one
 * ranked candidate per interspace; the filter ranks them (pvg::RankStack: by the evidence in the
 * contours, as `pvg topology` does), and the best (6 by default) are listed in the panel and
 * drawn as small unsmoothed meshes in a strip of thumbnails along the bottom of the view.
 * Clicking a thumbnail (or a row of the list) picks a candidate: the main view shows its
 * smoothed mesh (Loop subdivision, or the subdivision that keeps the traced contours on the
 * surface) with the contours as lines. Errors go to the status bar and leave the state as it
 * was. The state, the view and the panel are pvgTopologyState.h, pvgTopologyView.h and
 * pvgTopologyPanel.h; this file joins them to the person's input and the command line
 * (--contours FILE, --choose I).
 */
#include "pvgTopologyWorkflow.h"

#include "pvgAtomicFile.h"
#include "pvgCamera.h"
#include "pvgContourGeometry.h"
#include "pvgError.h"
#include "pvgLabelContours.h"
#include "pvgMeshIO.h"
#include "pvgQVTKOpenGLWidget.h"
#include "pvgStrokeInput.h"
#include "pvgStudioDocument.h"
#include "pvgStudioKit.h"
#include "pvgStudioRegistry.h"
#include "pvgStudioScene.h"
#include "pvgTopologyPanel.h"
#include "pvgTopologyView.h"
#include "vtkPVGContourStackMesher.h"
#include "vtkPVGContourTopology.h"
#include "vtkPVGInteractorStyleStroke.h"
#include "vtkPVGStroke.h"

#include <QAction>
#include <QCheckBox>
#include <QFileInfo>
#include <QListWidget>
#include <QPointer>
#include <QPushButton>
#include <QSlider>

#include <vtkCallbackCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkImageData.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkWeakPointer.h>

#include <algorithm>
#include <cmath>

namespace pvg
{
TopologyWorkflow::TopologyWorkflow()
{
  vtkNew<vtkCallbackCommand> onStroke;
  onStroke->SetCallback(&TopologyWorkflow::OnStroke);
  onStroke->SetClientData(this);
  this->Style->AddObserver(vtkPVGInteractorStyleStroke::StrokeCompletedEvent, onStroke);
  this->Press->SetCallback(&TopologyWorkflow::OnPress);
  this->Press->SetClientData(this);
}

TopologyWorkflow::~TopologyWorkflow()
{
  this->Style->RemoveAllObservers();
  if (this->PressInteractor)
  {
    this->PressInteractor->RemoveObserver(this->PressObserver);
  }
}

void TopologyWorkflow::status(const QString& message)
{
  if (this->Host)
  {
    this->Host->showStatus(message);
  }
}

void TopologyWorkflow::render()
{
  if (this->Host)
  {
    this->Host->requestRender();
  }
}

int TopologyWorkflow::sliceCount() const
{
  vtkImageData* v = this->Volume;
  return v ? v->GetExtent()[5] - v->GetExtent()[4] + 1 : 0;
}

double TopologyWorkflow::sliceZ() const
{
  vtkImageData* v = this->Volume;
  return v ? v->GetOrigin()[2] + (v->GetExtent()[4] + this->Slice) * v->GetSpacing()[2] : 0.0;
}

double TopologyWorkflow::zTolerance() const
{
  return this->Volume ? 1e-3 * std::abs(this->Volume->GetSpacing()[2]) : 1e-6;
}

bool TopologyWorkflow::enumerate(QString* error)
{
  QString summary;
  const int topK = this->Panel ? this->Panel->topK() : CandidatesShown;
  const int singular = this->Panel ? this->Panel->singularPoints()
                                   : vtkNew<vtkPVGContourTopology>()->GetSingularPoints();
  if (!this->State.enumerate(topK, singular, this->Host, &summary, error))
  {
    return false;
  }
  this->Picked = -1;
  this->ResetMeshCamera = true;
  this->View.setCandidates(this->State.candidates(),
                           this->Host ? this->Host->view()->renderWindow() : nullptr);
  if (this->Panel)
  {
    this->Panel->showCandidates(this->State.candidates(), -1);
  }
  if (!this->choose(0, error))
  {
    return false;
  }
  this->status(summary);
  return true;
}

bool TopologyWorkflow::choose(int index, QString* error)
{
  const std::vector<ListedCandidate>& candidates = this->State.candidates();
  if (index < 0 || index >= int(candidates.size()))
  {
    return Fail(error,
                candidates.empty()
                  ? QStringLiteral("No candidates: enumerate first")
                  : QStringLiteral("No candidate %1: the enumeration listed %2 (0 to %3)")
                      .arg(index)
                      .arg(candidates.size())
                      .arg(candidates.size() - 1));
  }
  const bool keep = this->Panel && this->Panel->keepContours();
  vtkSmartPointer<vtkPolyData> smoothed = this->State.mesh(
    std::size_t(index),
    keep ? vtkPVGContourStackMesher::INTERPOLATING : vtkPVGContourStackMesher::LOOP, this->Host,
    error);
  if (!smoothed)
  {
    return false;
  }
  this->Picked = index;
  this->PickedMesh = smoothed;
  const ListedCandidate& c = candidates[index];
  this->View.setMesh(smoothed, this->State.stack(),
                     QStringLiteral("Candidate %1 of %2: %3 singular point%4, objective %5 (%6)")
                       .arg(index)
                       .arg(candidates.size())
                       .arg(c.SingularPoints)
                       .arg(c.SingularPoints == 1 ? "" : "s")
                       .arg(c.Objective, 0, 'f', 2)
                       .arg(keep ? "contours kept" : "Loop subdivision"),
                     this->ResetMeshCamera);
  this->ResetMeshCamera = false;
  this->View.markPicked(index);
  if (this->Panel)
  {
    this->Panel->showPicked(index);
  }
  this->setMode(TopologyView::Mode::Mesh);
  this->status(QStringLiteral("Candidate %1: %2 singular points, objective %3, Euler "
                              "characteristic %4")
                 .arg(index)
                 .arg(c.SingularPoints)
                 .arg(c.Objective, 0, 'f', 2)
                 .arg(this->State.eulerCharacteristic()));
  this->render();
  return true;
}

void TopologyWorkflow::OnPress(vtkObject* caller, unsigned long, void* clientData, void*)
{
  auto* self = static_cast<TopologyWorkflow*>(clientData);
  const int* p = vtkRenderWindowInteractor::SafeDownCast(caller)->GetEventPosition();
  const int thumb = self->View.thumbnailAt(p[0], p[1]);
  if (thumb >= 0)
  {
    self->Press->SetAbortFlag(1); // neither a stroke nor a rotation starts
    QString error;
    if (!self->choose(thumb, &error))
    {
      self->status(error);
    }
  }
}

void TopologyWorkflow::setMode(TopologyView::Mode mode)
{
  this->View.setMode(mode, this->Volume != nullptr);
  const bool slice = this->View.mode() == TopologyView::Mode::Slice;
  if (slice)
  {
    this->showSlice();
  }
  else
  {
    this->Style->ClearStroke();
  }
  if (this->Host)
  {
    // Drawing needs the stroke style; the mesh is turned with the left button.
    this->Host->view()->interactor()->SetInteractorStyle(
      slice ? static_cast<vtkInteractorObserver*>(this->Style)
            : static_cast<vtkInteractorObserver*>(this->MeshStyle));
  }
  if (this->Panel)
  {
    this->Panel->showMode(slice);
  }
  this->updatePanel();
}

void TopologyWorkflow::showSlice()
{
  const double z = this->sliceZ();
  const int at = this->State.sliceAt(z, this->zTolerance());
  const std::size_t n = at >= 0 ? this->State.stack().Slices[at].Contours.size() : 0;
  const QString caption = this->Volume
    ? QStringLiteral("Slice %1 of %2, z %3: %4 contour%5. Draw closed contours with the left "
                     "button.")
        .arg(this->Slice)
        .arg(this->sliceCount())
        .arg(z, 0, 'g', 5)
        .arg(n)
        .arg(n == 1 ? "" : "s")
    : QStringLiteral("No volume to draw on: load contours, or open a volume");
  this->View.showSlice(this->Volume, this->Slice, z, this->State.stack(), at, caption);
}

void TopologyWorkflow::setSlice(int slice)
{
  const int n = this->sliceCount();
  if (n == 0)
  {
    return;
  }
  this->Slice = std::clamp(slice, 0, n - 1);
  if (this->View.mode() != TopologyView::Mode::Slice)
  {
    this->setMode(TopologyView::Mode::Slice);
  }
  this->showSlice();
  this->updatePanel();
  this->render();
}

void TopologyWorkflow::updatePanel()
{
  if (!this->Panel)
  {
    return;
  }
  const int n = this->sliceCount();
  const int at = this->State.sliceAt(this->sliceZ(), this->zTolerance());
  this->Panel->showSlices(n, this->Slice,
                          n > 0
                            ? QStringLiteral("slice %1 of %2, z %3, %4 contours")
                                .arg(this->Slice)
                                .arg(n)
                                .arg(this->sliceZ(), 0, 'g', 5)
                                .arg(at >= 0 ? this->State.stack().Slices[at].Contours.size() : 0)
                            : QStringLiteral("no volume to draw on"));
  const std::size_t contours = this->State.contourCount();
  this->Panel->showStack(
    QStringLiteral("%1 slices, %2 contours").arg(this->State.stack().Slices.size()).arg(contours),
    contours > 0, this->PickedMesh != nullptr);
}

void TopologyWorkflow::activate(StudioHost& host)
{
  this->Host = &host;
  this->Volume = host.document().volume();
  vtkRenderWindow* window = host.view()->renderWindow();
  // The workflow has its own views (the slice or mesh, and the thumbnails): the scene's
  // volume rendering goes away while it is active and comes back in deactivate.
  window->RemoveRenderer(host.scene().renderer());
  this->View.attach(window);
  this->PressInteractor = host.view()->interactor();
  this->PressObserver =
    this->PressInteractor->AddObserver(vtkCommand::LeftButtonPressEvent, this->Press, 10.0);
  if (this->Slice >= this->sliceCount())
  {
    this->Slice = this->sliceCount() / 2;
  }
  this->setMode(this->View.mode());
  this->render();
}

void TopologyWorkflow::deactivate(StudioHost& host)
{
  this->Style->ClearStroke();
  vtkRenderWindow* window = host.view()->renderWindow();
  this->View.detach(window);
  window->AddRenderer(host.scene().renderer());
  if (this->PressInteractor)
  {
    this->PressInteractor->RemoveObserver(this->PressObserver);
    this->PressInteractor = nullptr;
  }
  this->Host = nullptr;
}

void TopologyWorkflow::documentChanged(StudioHost& host)
{
  // A new volume (opened by any workflow): the contours are in world units and stay; the
  // slice starts in the middle, and the slice view is placed afresh.
  this->Volume = host.document().volume();
  this->Slice = this->sliceCount() / 2;
  this->View.forgetSliceCamera();
  if (this->View.mode() == TopologyView::Mode::Slice)
  {
    this->setMode(TopologyView::Mode::Slice);
  }
  this->updatePanel();
}

bool TopologyWorkflow::runArguments(StudioHost&, const WorkflowArguments& arguments, QString* error)
{
  // --contours: load, enumerate and show a candidate as the panel's buttons would.
  const auto contours = arguments.find(QStringLiteral("--contours"));
  if (contours == arguments.end())
  {
    return true;
  }
  const auto choice = arguments.find(QStringLiteral("--choose"));
  const int index = choice == arguments.end() ? 0 : choice->second.last().toInt();
  if (!(this->loadContours(contours->second.last(), error) && this->enumerate(error) &&
        (index <= 0 || this->choose(index, error))))
  {
    return false;
  }
  const auto out = arguments.find(QStringLiteral("--candidates-out"));
  if (out != arguments.end())
  {
    try
    {
      WriteTextFile(out->second.last().toStdString(), this->State.candidatesJSON());
    }
    catch (const Error& e)
    {
      return Fail(error, ErrorText(e));
    }
  }
  return true;
}

namespace
{
const StudioWorkflowRegistration Registration({
  QStringLiteral("topology"),
  QStringLiteral("Contour topology"),
  QStringLiteral("trace contours on slices, choose how they connect (chapter 5)"),
  20,
  StudioStartData::OptionalHead,
  false,
  false,
  { { QStringLiteral("--contours"),
      QStringLiteral("FILE"),
      QStringLiteral("load a contour stack JSON, enumerate its topologies and show the best"),
      false,
      {} },
    { QStringLiteral("--choose"), QStringLiteral("I"),
      QStringLiteral("with --contours: show candidate I instead (0 is the best)"), false,
      [](const QString& value) {
        bool ok = false;
        const int index = value.toInt(&ok);
        if (!ok || index < 0)
        {
          throw InputError("--choose: '" + value.toStdString() +
                           "' must be a candidate number, 0 or more (0 is the best)");
        }
      } },
    { QStringLiteral("--candidates-out"),
      QStringLiteral("FILE"),
      QStringLiteral(
        "with --contours: write the listed candidates as JSON (as pvg topology's report)"),
      false,
      {} } },
  [](const WorkflowArguments& arguments) {
    for (const char* option : { "--choose", "--candidates-out" })
    {
      if (arguments.count(QString::fromLatin1(option)) &&
          !arguments.count(QStringLiteral("--contours")))
      {
        throw InputError(std::string(option) + ": needs --contours STACK.json");
      }
    }
  },
  []() { return std::make_unique<TopologyWorkflow>(); },
});
}
}
