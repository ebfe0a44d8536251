// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgSketchPanel.h"

#include "pvgWorkflowPanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

namespace pvg
{
SketchPanel::SketchPanel(QWidget* parent)
  : QWidget(parent)
{
  QVBoxLayout* layout = SetUpWorkflowPanel(
    this, QStringLiteral("SketchPanel"),
    QStringLiteral(
      "<b>Left</b> drag draws: closed contours, then <b>Create</b> or <b>Extrude/Sweep</b>; "
      "an open stroke across the model cuts, one ending in a sharp corner deactivates. "
      "Click on empty space to reactivate. <b>Right</b> drag rotates, wheel zooms."));

  auto* model = new QGroupBox(QStringLiteral("Model"), this);
  auto* grid = new QGridLayout(model);
  this->SizeBox = new QComboBox(model);
  this->SizeBox->setObjectName(QStringLiteral("SketchSize"));
  this->SizeBox->addItem(QStringLiteral("128\u00b3"), 128);
  this->SizeBox->addItem(QStringLiteral("256\u00b3"), 256);
  this->SizeBox->setCurrentIndex(1);
  this->NewButton = new QPushButton(QStringLiteral("New"), model);
  this->CreateButton = new QPushButton(QStringLiteral("Create"), model);
  this->ExtrudeButton = new QPushButton(QStringLiteral("Extrude/Sweep"), model);
  this->UndoButton = new QPushButton(QStringLiteral("Undo"), model);
  this->RedoButton = new QPushButton(QStringLiteral("Redo"), model);
  this->ReactivateButton = new QPushButton(QStringLiteral("Reactivate"), model);
  this->PierceBox = new QCheckBox(QStringLiteral("Dig through (pierce)"), model);
  this->PierceBox->setToolTip(
    QStringLiteral("Let a dig go through the far wall; off, it stops 4 voxels short of it"));
  this->CreateButton->setToolTip(
    QStringLiteral("Inflate the closed contours drawn since the last operation"));
  this->ExtrudeButton->setToolTip(QStringLiteral(
    "Take the contours, turn the view edge-on, then draw the silhouette or sweep path"));
  this->UndoButton->setToolTip(QStringLiteral("Ctrl+Z"));
  this->RedoButton->setToolTip(QStringLiteral("Ctrl+Shift+Z"));
  grid->addWidget(this->SizeBox, 0, 0);
  grid->addWidget(this->NewButton, 0, 1);
  grid->addWidget(this->CreateButton, 1, 0);
  grid->addWidget(this->ExtrudeButton, 1, 1);
  grid->addWidget(this->UndoButton, 2, 0);
  grid->addWidget(this->RedoButton, 2, 1);
  grid->addWidget(this->ReactivateButton, 3, 0);
  grid->addWidget(this->PierceBox, 4, 0, 1, 2);
  layout->addWidget(model);

  auto* state = new QGroupBox(QStringLiteral("State"), this);
  auto* form = new QVBoxLayout(state);
  this->Figures = new QLabel(state);
  this->Figures->setTextInteractionFlags(Qt::TextSelectableByMouse);
  this->Next = new QLabel(state);
  this->Next->setWordWrap(true);
  form->addWidget(this->Figures);
  form->addWidget(this->Next);
  // Which operation a stroke ran (a closed stroke is a contour, an open one a cut, a corner at
  // its end a deactivation): said here, not only in the status bar.
  this->Last = new QLabel(state);
  this->Last->setObjectName(QStringLiteral("SketchLastOperation"));
  this->Last->setWordWrap(true);
  form->addWidget(this->Last);
  layout->addWidget(state);

  this->ExportButton = new QPushButton(QStringLiteral("Export surface..."), this);
  this->SaveButton = new QPushButton(QStringLiteral("Save script..."), this);
  this->SaveButton->setToolTip(
    QStringLiteral("Everything done since New, replayable with pvg sketch"));
  layout->addWidget(this->ExportButton);
  layout->addWidget(this->SaveButton);
  layout->addStretch(1);
}

int SketchPanel::size() const
{
  return this->SizeBox->currentData().toInt();
}

void SketchPanel::showState(const SketchPanelState& s)
{
  // (A "%1" followed by "³" would read as placeholder 13: the size goes in on its own.)
  this->Figures->setText(
    QString::number(s.Size) +
    QStringLiteral("\u00b3 voxels\n%1 active, %2 deactivated\n%3 undo steps, %4 operations "
                   "recorded")
      .arg(s.Active)
      .arg(s.Deactivated)
      .arg(s.UndoSteps)
      .arg(s.Operations));
  this->Next->setText(s.Next);
  this->Last->setText(s.Last.isEmpty() ? QString() : QStringLiteral("Last: ") + s.Last);
  this->CreateButton->setEnabled(s.CanCreate);
  this->ExtrudeButton->setEnabled(s.CanExtrude);
  this->ExtrudeButton->setText(s.WaitingSecond ? QStringLiteral("Cancel extrude/sweep")
                                               : QStringLiteral("Extrude/Sweep"));
  this->UndoButton->setEnabled(s.CanUndo);
  this->RedoButton->setEnabled(s.CanRedo);
  this->ReactivateButton->setEnabled(s.Deactivated > 0);
  const int index = this->SizeBox->findData(s.Size);
  if (index >= 0)
  {
    this->SizeBox->setCurrentIndex(index);
  }
}
}
