// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgCatcherPanel.h"

#include "pvgStudioKit.h"
#include "pvgWorkflowPanel.h"

#include <QCheckBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QRegularExpression>
#include <QSpinBox>
#include <QVBoxLayout>

#include <cmath>

namespace pvg
{
namespace
{
/// "{"sweep": 1.2, "silhouette": 3.4}" -> lines "sweep  1.2 ms" in the catcher's order.
QString TimingsText(const QString& json)
{
  static const QRegularExpression pair("\"([^\"]+)\"\\s*:\\s*([-+0-9.eE]+)");
  QStringList lines;
  for (const QRegularExpressionMatch& m : AllMatches(pair, json))
  {
    lines << QStringLiteral("%1: %2 ms")
               .arg(m.captured(1), QString::number(m.captured(2).toDouble(), 'f', 1));
  }
  return lines.join('\n');
}
}

CatcherPanel::CatcherPanel(QWidget* parent, double defaultQ)
  : QWidget(parent)
{
  QVBoxLayout* layout = SetUpWorkflowPanel(
    this, QStringLiteral("CatcherPanel"),
    QStringLiteral(
      "Draw around a structure with the <b>left</b> button: its 3D region is caught.<br>"
      "Later strokes add; <b>Shift</b>+drag subtracts.<br>"
      "Right drag rotates, wheel zooms, middle drag pans."));

  auto* settings = new QGroupBox(QStringLiteral("Segmentation"), this);
  auto* form = new QFormLayout(settings);
  this->QBox = new QSpinBox(settings);
  this->QBox->setObjectName(QStringLiteral("CatcherQ"));
  this->QBox->setRange(AutoQ, 256);
  this->QBox->setSpecialValueText(QStringLiteral("Auto"));
  this->QBox->setValue(defaultQ > 0.0 ? int(std::lround(defaultQ)) : AutoQ);
  this->QBox->setToolTip(QStringLiteral("Statistical region merging's Q: larger finds smaller "
                                        "regions. The default is the measured one "
                                        "(Documentation/volume-catcher.md); Auto chooses per "
                                        "stroke from 8 to 256."));
  form->addRow(QStringLiteral("Q"), this->QBox);
  this->ShowPath = new QCheckBox(QStringLiteral("Show the stroke's 3D path"), settings);
  form->addRow(this->ShowPath);
  layout->addWidget(settings);

  auto* figures = new QGroupBox(QStringLiteral("Region"), this);
  auto* grid = new QFormLayout(figures);
  for (auto [label, name] :
       { std::pair{ &this->Voxels, "Voxels" }, std::pair{ &this->MM3, "Volume (mm\u00b3)" },
         std::pair{ &this->ML, "Volume (mL)" }, std::pair{ &this->QUsed, "Q used" },
         std::pair{ &this->Stroke, "Last stroke" }, std::pair{ &this->Timings, "Time" } })
  {
    *label = CreateFigureLabel(figures);
    grid->addRow(QString::fromUtf8(name), *label);
  }
  layout->addWidget(figures);
  this->Warning = new QLabel(this);
  this->Warning->setObjectName(QStringLiteral("CatcherWarning"));
  this->Warning->setWordWrap(true);
  this->Warning->setStyleSheet(QStringLiteral("color: #c0392b; font-weight: bold"));
  this->Warning->hide();
  layout->addWidget(this->Warning);

  auto* edit = new QHBoxLayout();
  this->UndoButton = new QPushButton(QStringLiteral("Undo"), this);
  this->RedoButton = new QPushButton(QStringLiteral("Redo"), this);
  this->ClearButton = new QPushButton(QStringLiteral("Clear"), this);
  this->UndoButton->setToolTip(QStringLiteral("Ctrl+Z"));
  this->RedoButton->setToolTip(QStringLiteral("Ctrl+Shift+Z"));
  this->ClearButton->setToolTip(QStringLiteral("Empty the region: the next stroke replaces"));
  edit->addWidget(this->UndoButton);
  edit->addWidget(this->RedoButton);
  edit->addWidget(this->ClearButton);
  layout->addLayout(edit);
  this->SaveMask = new QPushButton(QStringLiteral("Save mask..."), this);
  this->SaveSurface = new QPushButton(QStringLiteral("Save surface..."), this);
  this->SaveStroke = new QPushButton(QStringLiteral("Save stroke..."), this);
  layout->addWidget(this->SaveMask);
  layout->addWidget(this->SaveSurface);
  layout->addWidget(this->SaveStroke);
  layout->addStretch(1);
}

double CatcherPanel::q() const
{
  const int value = this->QBox->value();
  return value <= AutoQ ? 0.0 : double(value);
}

bool CatcherPanel::showPath() const
{
  return this->ShowPath->isChecked();
}

void CatcherPanel::showFigures(const CatcherFigures& f)
{
  const QString none = QStringLiteral("-");
  this->Voxels->setText(f.Region ? QString::number(f.Voxels) : none);
  this->MM3->setText(f.Region ? QString::number(f.MM3, 'f', 0) : none);
  this->ML->setText(f.Region ? QString::number(f.MM3 / 1000.0, 'f', 2) : none);
  this->QUsed->setText(f.Region ? QString::number(f.QUsed, 'g', 4) : none);
  this->Stroke->setText(f.Stroke.isEmpty() ? none : f.Stroke);
  this->Timings->setText(f.Timings.isEmpty() ? none : TimingsText(f.Timings));
  this->UndoButton->setEnabled(f.CanUndo);
  this->RedoButton->setEnabled(f.CanRedo);
  this->ClearButton->setEnabled(f.Region);
  this->SaveMask->setEnabled(f.Region);
  this->SaveSurface->setEnabled(f.Region);
  this->SaveStroke->setEnabled(f.CanSaveStroke);
  this->Warning->setText(f.Warning);
  this->Warning->setVisible(!f.Warning.isEmpty());
}
}
