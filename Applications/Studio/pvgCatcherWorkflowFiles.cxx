// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgCatcherWorkflowFiles.cxx
 * @brief What the volume-catcher workflow writes: the mask (on the grid of the volume shown),
 * the surface (in the volume's patient frame, as `pvg catch` writes it), the stroke, and the
 * autosaved session (the strokes that made the region, replayed on restore).
 */
#include "pvgCatcherWorkflow.h"

#include "pvgCamera.h"
#include "pvgCatcherPanel.h"
#include "pvgError.h"
#include "pvgFilterRun.h"
#include "pvgJsonFormats.h"
#include "pvgMeshIO.h"
#include "pvgPatientSpace.h"
#include "pvgQVTKOpenGLWidget.h"
#include "pvgStrokeInput.h"
#include "pvgStudioDocument.h"
#include "pvgStudioKit.h"
#include "pvgStudioRegistry.h"
#include "pvgStudioScene.h"
#include "pvgVolumeIO.h"
#include "vtkPVGInteractorStyleStroke.h"
#include "vtkPVGStroke.h"
#include "vtkPVGVolumeCatcher.h"
#include <QCheckBox>
#include <QJsonArray>
#include <QJsonDocument>
#include <QMessageBox>
#include <QPointer>
#include <QPushButton>
#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <algorithm>
#include <vector>

namespace pvg
{
void CatcherWorkflow::saveMask()
{
  if (!this->hasRegion() || !this->Host)
  {
    return;
  }
  vtkImageData* volume = this->Host->document().volume();
  if (!volume || this->current().Revision != this->Host->document().revision())
  {
    // documentChanged drops the region with its volume; never write one on another grid.
    this->report(QStringLiteral("The region does not belong to the volume shown: not saved"));
    return;
  }
  const QString path = AskSavePath(
    *this->Host, QStringLiteral("Save mask"),
    QStringLiteral("NIfTI (*.nii.gz *.nii);;NRRD (*.nrrd);;MetaImage (*.mha);;VTK image (*.vti)"));
  if (path.isEmpty())
  {
    return;
  }
  try
  {
    WriteVolume(path.toStdString(), this->current().Mask, volume);
    this->Saved = true;
    this->status(QStringLiteral("Saved the mask to %1").arg(path));
  }
  catch (const std::exception& e)
  {
    this->report(ErrorText(e));
  }
}

void CatcherWorkflow::saveSurface()
{
  if (!this->hasRegion() || !this->Host)
  {
    return;
  }
  const QString path = AskSavePath(*this->Host, QStringLiteral("Save surface"), MeshSaveFilters());
  if (path.isEmpty())
  {
    return;
  }
  try
  {
    // In the volume's patient frame, as `pvg catch --surface` writes it (3D Slicer overlays it).
    vtkImageData* volume = this->Host->document().volume();
    WriteMesh(path.toStdString(),
              volume ? MeshToSpace(this->current().Surface, volume, DefaultMeshSpace).GetPointer()
                     : this->current().Surface.GetPointer());
    this->Saved = true;
    this->status(QStringLiteral("Saved the surface to %1").arg(path));
  }
  catch (const std::exception& e)
  {
    this->report(ErrorText(e));
  }
}

void CatcherWorkflow::saveStroke()
{
  if (this->LastStroke->GetNumberOfPoints() < 2 || !this->Host)
  {
    return;
  }
  const QString path = AskSavePath(*this->Host, QStringLiteral("Save stroke"),
                                   QStringLiteral("PVG stroke JSON (*.json)"));
  if (path.isEmpty())
  {
    return;
  }
  if (this->LastStroke->Save(path.toUtf8().constData()))
  {
    this->status(QStringLiteral("Saved the stroke to %1").arg(path));
  }
  else
  {
    this->report(QString::fromUtf8(this->LastStroke->GetErrorMessage()));
  }
}

QJsonObject CatcherWorkflow::sessionState() const
{
  if (!this->hasRegion())
  {
    return {};
  }
  QJsonObject state;
  state.insert(QStringLiteral("strokes"), this->current().Steps);
  state.insert(QStringLiteral("saved"), this->Saved);
  return state;
}

bool CatcherWorkflow::restoreSession(StudioHost&, const QJsonObject& state, QString* error)
{
  const QJsonArray steps = state.value(QStringLiteral("strokes")).toArray();
  for (int i = 0; i < steps.size(); ++i)
  {
    const QJsonObject step = steps.at(i).toObject();
    vtkNew<vtkPVGStroke> stroke;
    this->Runner.watchErrors(stroke);
    try
    {
      const QByteArray text =
        QJsonDocument(step.value(QStringLiteral("stroke")).toObject()).toJson();
      stroke->SetStroke(
        ParseStroke(text.toStdString(), "the session's stroke " + std::to_string(i + 1)));
    }
    catch (const std::exception& e)
    {
      return Fail(error, ErrorText(e));
    }
    this->ReplayQ = std::max(0.0, step.value(QStringLiteral("q")).toDouble());
    const bool ok =
      this->catchStroke(stroke, step.value(QStringLiteral("subtract")).toBool(), error);
    this->ReplayQ = -1.0;
    if (!ok)
    {
      return false;
    }
  }
  this->Saved = this->hasRegion() && state.value(QStringLiteral("saved")).toBool();
  this->show();
  return true;
}
}
