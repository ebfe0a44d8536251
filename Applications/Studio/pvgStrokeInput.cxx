// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgStrokeInput.h"

#include "pvgStrokeOverlay.h"
#include "vtkPVGInteractorStyleStroke.h"
#include "vtkPVGStrokeRepresentation.h"

#include <QCoreApplication>

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>

namespace pvg
{
StrokeCompression::StrokeCompression(vtkPVGInteractorStyleStroke* style)
  : Style(style)
{
  this->Observer->SetCallback(&StrokeCompression::OnInteraction);
  this->Observer->SetClientData(this);
  style->AddObserver(vtkCommand::StartInteractionEvent, this->Observer);
  style->AddObserver(vtkCommand::EndInteractionEvent, this->Observer);
  style->AddObserver(vtkCommand::InteractionEvent, this->Observer);
}

StrokeCompression::~StrokeCompression()
{
  if (this->CompressionOff)
  {
    QCoreApplication::setAttribute(Qt::AA_CompressHighFrequencyEvents, this->CompressionWas);
  }
  this->Style->RemoveObserver(this->Observer);
}

void StrokeCompression::OnInteraction(vtkObject*, unsigned long event, void* clientData, void*)
{
  auto* self = static_cast<StrokeCompression*>(clientData);
  vtkPVGInteractorStyleStroke* style = self->Style;
  if (event == vtkCommand::StartInteractionEvent && style->IsDrawing() && !self->CompressionOff)
  {
    self->CompressionWas = QCoreApplication::testAttribute(Qt::AA_CompressHighFrequencyEvents);
    QCoreApplication::setAttribute(Qt::AA_CompressHighFrequencyEvents, false);
    self->CompressionOff = true;
    StrokeOverlay* overlay = StrokeOverlay::forInteractor(style->GetInteractor());
    self->Overlay = overlay;
    style->SetRenderWhileDrawing(overlay == nullptr);
    if (overlay)
    {
      vtkPVGStrokeRepresentation* look = style->GetRepresentation();
      overlay->begin(style->GetSubtract() ? look->GetSubtractColor() : look->GetAddColor());
      overlay->update(style->GetStroke());
    }
  }
  else if (event == vtkCommand::InteractionEvent && self->CompressionOff && self->Overlay)
  {
    self->Overlay->update(style->GetStroke());
  }
  else if (event == vtkCommand::EndInteractionEvent && self->CompressionOff)
  {
    QCoreApplication::setAttribute(Qt::AA_CompressHighFrequencyEvents, self->CompressionWas);
    self->CompressionOff = false;
    if (self->Overlay)
    {
      self->Overlay->update(style->GetStroke());
      self->Overlay->complete();
    }
  }
}
}
