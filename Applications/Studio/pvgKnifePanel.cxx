// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgKnifePanel.h"

#include "pvgWorkflowPanel.h"

#include <QCheckBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

namespace pvg
{
KnifePanel::KnifePanel(QWidget* parent)
  : QWidget(parent)
{
  QVBoxLayout* layout = SetUpWorkflowPanel(
    this, QStringLiteral("knifePanel"),
    QStringLiteral("Click on the model to put the knife (x up the screen, y into it), or press, "
                   "hold half a second and drag to orient it. Left drag moves the blade; stop "
                   "while dragging to snick and then turn the flap; release to cut. Right drag "
                   "turns the view. Shift+left drag draws a freeform stroke: the part on its "
                   "left is cut off. The part thrown away slides off."));
  this->StrokeBox = new QCheckBox(QStringLiteral("Freeform stroke (left drag cuts along it)"), this);
  this->StrokeBox->setObjectName(QStringLiteral("knifeStrokeMode"));
  layout->addWidget(this->StrokeBox);
  this->Now = new QLabel(this);
  this->Now->setWordWrap(true);
  this->Now->setObjectName(QStringLiteral("knifeNow"));
  layout->addWidget(this->Now);
  this->Figures = CreateFigureLabel(this);
  this->Figures->setObjectName(QStringLiteral("knifeFigures"));
  layout->addWidget(this->Figures);
  this->Game = CreateFigureLabel(this);
  this->Game->setObjectName(QStringLiteral("knifeGame"));
  layout->addWidget(this->Game);
  auto* history = new QHBoxLayout();
  this->UndoButton = new QPushButton(QStringLiteral("Undo cut"), this);
  this->RedoButton = new QPushButton(QStringLiteral("Redo cut"), this);
  history->addWidget(this->UndoButton);
  history->addWidget(this->RedoButton);
  layout->addLayout(history);
  this->ExportButton = new QPushButton(QStringLiteral("Export kept pieces..."), this);
  this->SaveButton = new QPushButton(QStringLiteral("Save script..."), this);
  layout->addWidget(this->ExportButton);
  layout->addWidget(this->SaveButton);
  layout->addStretch(1);
}

void KnifePanel::showState(const KnifePanelState& state)
{
  this->Now->setText(state.Now);
  this->Figures->setText(state.Figures);
  this->Game->setText(state.Game);
  this->Game->setVisible(!state.Game.isEmpty());
  this->UndoButton->setEnabled(state.CanUndo);
  this->RedoButton->setEnabled(state.CanRedo);
}
}
