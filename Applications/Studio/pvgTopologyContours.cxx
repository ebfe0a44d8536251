// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The contour-topology workflow's contours (drawn, loaded, extracted, cleared, saved) and its
// panel's connections. See pvgTopologyWorkflow.cxx.
#include "pvgTopologyWorkflow.h"

#include "pvgCamera.h"
#include "pvgContourGeometry.h"
#include "pvgError.h"
#include "pvgLabelContours.h"
#include "pvgMeshIO.h"
#include "pvgQVTKOpenGLWidget.h"
#include "pvgStudioKit.h"
#include "pvgTopologyPanel.h"
#include "vtkPVGContourTopology.h"
#include "vtkPVGStroke.h"

#include <QAction>
#include <QCheckBox>
#include <QFileInfo>
#include <QListWidget>
#include <QMessageBox>
#include <QPushButton>
#include <QSlider>

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>

namespace pvg
{
void TopologyWorkflow::OnStroke(vtkObject*, unsigned long, void* clientData, void*)
{
  auto* self = static_cast<TopologyWorkflow*>(clientData);
  QString error;
  if (!self->addStroke(self->Style->GetStroke(), &error))
  {
    self->status(error);
  }
  self->Style->ClearStroke(); // the contour (or nothing) is shown in its place
  self->render();
}

/// A closed stroke in display pixels becomes a contour of the current slice.
bool TopologyWorkflow::addStroke(vtkPVGStroke* stroke, QString* error)
{
  if (!this->Volume)
  {
    return Fail(error, QStringLiteral("Drawing needs a volume to draw on: open one (File > Open)"));
  }
  if (this->View.mode() != TopologyView::Mode::Slice)
  {
    return Fail(error, QStringLiteral("Switch to the slice view to draw contours"));
  }
  const Stroke& drawn = stroke->GetStroke();
  if (drawn.Points.size() < 3 || !drawn.IsClosed())
  {
    return Fail(error,
                QStringLiteral("The stroke is open: end it near where it began to draw "
                               "a closed contour"));
  }
  // The stroke is in window pixels; the camera covers the main renderer's viewport only.
  const int* origin = this->View.main()->GetOrigin();
  const int* size = this->View.main()->GetSize();
  Camera camera = drawn.Camera;
  camera.WindowSize = { std::max(1, size[0]), std::max(1, size[1]) };
  const double z = this->sliceZ();
  Polygon2 contour;
  double worldPerPixel = 0.0;
  try
  {
    const CameraFrame frame(camera);
    for (const auto& p : drawn.Points)
    {
      const Ray ray = frame.RayThrough(p[0] - origin[0], p[1] - origin[1]);
      if (std::abs(ray.Direction[2]) < 1e-6)
      {
        return Fail(error,
                    QStringLiteral("The view looks along the slice: reset the slice "
                                   "view to draw"));
      }
      const double t = (z - ray.Origin[2]) / ray.Direction[2];
      contour.push_back(
        { ray.Origin[0] + t * ray.Direction[0], ray.Origin[1] + t * ray.Direction[1] });
    }
    worldPerPixel = frame.WorldPerPixel(frame.Depth({ contour[0][0], contour[0][1], z }));
  }
  catch (const std::exception& e)
  {
    return Fail(error, ErrorText(e));
  }
  // A hand-drawn stroke has a point every pixel or so: half a pixel is as exact as the hand.
  contour = SimplifyPolygon(RemoveDuplicateVertices(contour), 0.5 * worldPerPixel);
  if (contour.size() < 3)
  {
    return Fail(error, QStringLiteral("The contour is too small"));
  }
  if (!this->State.addContour(z, this->zTolerance(), contour, error))
  {
    return false;
  }
  this->setStack(this->State.stack());
  this->Unsaved = true;
  this->status(QStringLiteral("Contour added to slice %1 (z %2): %3 points")
                 .arg(this->Slice)
                 .arg(z, 0, 'g', 5)
                 .arg(contour.size()));
  return true;
}

/// A new stack: the candidates no longer belong to it.
void TopologyWorkflow::setStack(ContourStack stack)
{
  this->State.setStack(std::move(stack));
  this->Picked = -1;
  this->PickedMesh = nullptr;
  this->View.setCandidates({}, this->Host ? this->Host->view()->renderWindow() : nullptr);
  this->View.setMesh(nullptr, this->State.stack(), QString(), false);
  if (this->Panel)
  {
    this->Panel->showCandidates({}, -1);
  }
  this->setMode(TopologyView::Mode::Slice);
}

QJsonObject TopologyWorkflow::sessionState() const
{
  if (this->State.contourCount() == 0)
  {
    return {};
  }
  QJsonObject state;
  state.insert(QStringLiteral("contours"),
               QString::fromStdString(FormatContourStack(this->State.stack())));
  state.insert(QStringLiteral("unsaved"), this->Unsaved);
  state.insert(QStringLiteral("slice"), this->Slice);
  return state;
}

bool TopologyWorkflow::restoreSession(StudioHost&, const QJsonObject& state, QString* error)
{
  ContourStack stack;
  try
  {
    stack = ParseContourStack(state.value(QStringLiteral("contours")).toString().toStdString(),
                              "the session's contours");
  }
  catch (const std::exception& e)
  {
    return Fail(error, ErrorText(e));
  }
  this->setStack(std::move(stack));
  this->Unsaved = state.value(QStringLiteral("unsaved")).toBool(true);
  const int slice = state.value(QStringLiteral("slice")).toInt(this->Slice);
  if (slice >= 0 && slice < this->sliceCount())
  {
    this->setSlice(slice);
  }
  this->status(QStringLiteral("Restored %1 contours").arg(this->State.contourCount()));
  this->render();
  return true;
}

bool TopologyWorkflow::loadContours(const QString& path, QString* error)
{
  ContourStack stack;
  try
  {
    stack = ReadContourStackFile(path.toStdString());
  }
  catch (const std::exception& e)
  {
    return Fail(error, ErrorText(e));
  }
  this->setStack(std::move(stack));
  this->Unsaved = false;
  this->status(QStringLiteral("Loaded %1: %2 slices, %3 contours")
                 .arg(QFileInfo(path).fileName())
                 .arg(this->State.stack().Slices.size())
                 .arg(this->State.contourCount()));
  this->render();
  return true;
}

void TopologyWorkflow::clearSlice()
{
  const int at = this->State.sliceAt(this->sliceZ(), this->zTolerance());
  if (at < 0 || !this->Volume)
  {
    this->status(QStringLiteral("This slice has no contours"));
    return;
  }
  ContourStack next = this->State.stack();
  next.Slices.erase(next.Slices.begin() + at);
  this->setStack(std::move(next));
  this->Unsaved = true;
  this->status(QStringLiteral("Cleared slice %1").arg(this->Slice));
  this->render();
}

void TopologyWorkflow::clearAll()
{
  this->setStack(ContourStack());
  this->Unsaved = false;
  this->status(QStringLiteral("Cleared every contour"));
  this->render();
}

void TopologyWorkflow::extractFromLabels()
{
  if (!this->Volume)
  {
    this->status(QStringLiteral("Extract from labels needs a label volume: open one"));
    return;
  }
  try
  {
    BusyCursor busy;
    const int step = this->Panel ? this->Panel->everyNthSlice() : 5;
    ContourStack stack = ContoursFromLabels(this->Volume, EveryNthSlice(this->Volume, step));
    std::size_t contours = 0;
    for (const ContourSlice& s : stack.Slices)
    {
      contours += s.Contours.size();
    }
    if (contours == 0)
    {
      this->status(QStringLiteral("The volume has no labelled voxels"));
      return;
    }
    const std::size_t replaced = this->State.contourCount();
    // Traced contours are work: replacing them asks first (never in batch mode).
    if (replaced > 0 && this->Host && !this->Host->batchMode() &&
        QMessageBox::question(
          this->Host->dialogParent(), QStringLiteral("Contour topology"),
          QStringLiteral("Replace the %1 traced contours with the %2 extracted from the labels?")
            .arg(replaced)
            .arg(contours),
          QMessageBox::Yes | QMessageBox::Cancel, QMessageBox::Cancel) != QMessageBox::Yes)
    {
      this->status(QStringLiteral("Kept the %1 traced contours").arg(replaced));
      return;
    }
    this->setStack(std::move(stack));
    this->Unsaved = true;
    this->status(
      QStringLiteral("Extracted %1 contours on %2 slices (every %3)%4")
        .arg(contours)
        .arg(this->State.stack().Slices.size())
        .arg(step)
        .arg(replaced > 0 ? QStringLiteral(", replacing %1 traced").arg(replaced) : QString()));
  }
  catch (const std::exception& e)
  {
    this->status(ErrorText(e));
  }
  this->render();
}

void TopologyWorkflow::saveContours()
{
  const QString path = this->Host ? AskSavePath(*this->Host, QStringLiteral("Save contours"),
                                                QStringLiteral("Contour stack JSON (*.json)"))
                                  : QString();
  if (path.isEmpty())
  {
    return;
  }
  try
  {
    WriteContourStackFile(path.toStdString(), this->State.stack());
    this->Unsaved = false;
    this->status(QStringLiteral("Saved the contours to %1").arg(path));
  }
  catch (const std::exception& e)
  {
    this->status(ErrorText(e));
  }
}

void TopologyWorkflow::exportMesh()
{
  if (!this->PickedMesh || !this->Host)
  {
    return;
  }
  const QString path = AskSavePath(*this->Host, QStringLiteral("Export mesh"), MeshSaveFilters());
  if (path.isEmpty())
  {
    return;
  }
  try
  {
    WriteMesh(path.toStdString(), this->PickedMesh);
    this->status(QStringLiteral("Exported the mesh to %1").arg(path));
  }
  catch (const std::exception& e)
  {
    this->status(ErrorText(e));
  }
}

QWidget* TopologyWorkflow::createPanel(QWidget* parent)
{
  auto* panel = new TopologyPanel(parent, CandidatesShown,
                                  vtkNew<vtkPVGContourTopology>()->GetSingularPoints());
  this->Panel = panel;
  this->connectPanel(panel);
  panel->showCandidates(this->State.candidates(), this->Picked);
  panel->showMode(this->View.mode() == TopologyView::Mode::Slice);
  this->updatePanel();
  return panel;
}

void TopologyWorkflow::connectPanel(TopologyPanel* panel)
{
  auto runEnumerate = [this]() {
    QString error;
    if (!this->enumerate(&error))
    {
      this->status(error);
    }
    this->render();
  };
  auto rechoose = [this](int row) {
    QString error;
    if (row >= 0 && !this->choose(row, &error))
    {
      this->status(error);
    }
  };
  QObject::connect(panel->NextSlice, &QAction::triggered, panel,
                   [this]() { this->setSlice(this->Slice + 1); });
  QObject::connect(panel->PreviousSlice, &QAction::triggered, panel,
                   [this]() { this->setSlice(this->Slice - 1); });
  QObject::connect(panel->Enumerate, &QAction::triggered, panel, runEnumerate);
  QObject::connect(panel->EnumerateButton, &QPushButton::clicked, panel, runEnumerate);
  QObject::connect(panel->LoadButton, &QPushButton::clicked, panel, [this]() {
    const QString path = this->Host
      ? AskOpenPath(*this->Host, QStringLiteral("Load contours"),
                    QStringLiteral("Contour stack JSON (*.json);;All files (*)"))
      : QString();
    QString error;
    if (!path.isEmpty() && !this->loadContours(path, &error))
    {
      this->status(error);
    }
  });
  QObject::connect(panel->SaveButton, &QPushButton::clicked, panel,
                   [this]() { this->saveContours(); });
  QObject::connect(panel->ExportButton, &QPushButton::clicked, panel,
                   [this]() { this->exportMesh(); });
  QObject::connect(panel->ClearSliceButton, &QPushButton::clicked, panel,
                   [this]() { this->clearSlice(); });
  QObject::connect(panel->ClearAllButton, &QPushButton::clicked, panel,
                   [this]() { this->clearAll(); });
  QObject::connect(panel->ExtractButton, &QPushButton::clicked, panel,
                   [this]() { this->extractFromLabels(); });
  QObject::connect(panel->SliceSlider, &QSlider::valueChanged, panel,
                   [this](int value) { this->setSlice(value); });
  QObject::connect(panel->List, &QListWidget::currentRowChanged, panel, rechoose);
  QObject::connect(panel->KeepContours, &QCheckBox::toggled, panel,
                   [this, rechoose]() { rechoose(this->Picked); });
  QObject::connect(panel->SliceButton, &QPushButton::clicked, panel, [this]() {
    this->setMode(TopologyView::Mode::Slice);
    this->render();
  });
  QObject::connect(panel->MeshButton, &QPushButton::clicked, panel, [this]() {
    if (this->PickedMesh)
    {
      this->setMode(TopologyView::Mode::Mesh);
      this->render();
    }
  });
}
}
