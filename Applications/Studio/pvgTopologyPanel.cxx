// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgTopologyPanel.h"

#include "pvgWorkflowPanel.h"

#include <QAction>
#include <QButtonGroup>
#include <QCheckBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>

namespace pvg
{
namespace
{
QString CandidateText(int index, const ListedCandidate& c)
{
  // "sp": singular points; the ranks are the candidate chosen in each interspace.
  QStringList ranks;
  for (int r : c.Ranks)
  {
    ranks << QString::number(r);
  }
  return QStringLiteral("#%1  %2 sp  objective %3  [%4]")
    .arg(index)
    .arg(c.SingularPoints)
    .arg(c.Objective, 0, 'f', 2)
    .arg(ranks.join(','));
}

QHBoxLayout* Row(QVBoxLayout* parent, std::initializer_list<QWidget*> widgets)
{
  auto* row = new QHBoxLayout();
  for (QWidget* w : widgets)
  {
    row->addWidget(w);
  }
  parent->addLayout(row);
  return row;
}
}

TopologyPanel::TopologyPanel(QWidget* parent, int defaultTopK, int defaultSingular)
  : QWidget(parent)
{
  QVBoxLayout* layout = SetUpWorkflowPanel(
    this, QStringLiteral("TopologyPanel"),
    QStringLiteral(
      "Trace closed contours on slices with the <b>left</b> button (or load a stack), then "
      "<b>Enumerate</b>. Click a thumbnail to pick a candidate.<br>"
      "Right drag rotates, wheel zooms, middle drag pans; PgUp/PgDn change the slice."),
    300);

  auto* contours = new QGroupBox(QStringLiteral("Contours"), this);
  auto* contoursLayout = new QVBoxLayout(contours);
  this->LoadButton = new QPushButton(QStringLiteral("Load contours..."), contours);
  this->SaveButton = new QPushButton(QStringLiteral("Save contours..."), contours);
  Row(contoursLayout, { this->LoadButton, this->SaveButton });
  this->SliceSlider = new QSlider(Qt::Horizontal, contours);
  this->SliceSlider->setObjectName(QStringLiteral("TopologySlice"));
  this->SliceSlider->setToolTip(QStringLiteral("The z slice of the volume to draw on"));
  contoursLayout->addWidget(this->SliceSlider);
  this->SliceLabel = new QLabel(contours);
  contoursLayout->addWidget(this->SliceLabel);
  this->ClearSliceButton = new QPushButton(QStringLiteral("Clear slice"), contours);
  this->ClearAllButton = new QPushButton(QStringLiteral("Clear all"), contours);
  Row(contoursLayout, { this->ClearSliceButton, this->ClearAllButton });
  this->ExtractButton = new QPushButton(QStringLiteral("Extract from labels"), contours);
  this->ExtractButton->setToolTip(
    QStringLiteral("Outline the non-zero voxels of the volume (a label map) on every N-th slice"));
  this->EveryBox = new QSpinBox(contours);
  this->EveryBox->setRange(1, 100);
  this->EveryBox->setValue(5);
  this->EveryBox->setPrefix(QStringLiteral("every "));
  Row(contoursLayout, { this->ExtractButton, this->EveryBox });
  this->StackLabel = new QLabel(contours);
  contoursLayout->addWidget(this->StackLabel);
  layout->addWidget(contours);

  auto* topology = new QGroupBox(QStringLiteral("Topology"), this);
  auto* topologyLayout = new QVBoxLayout(topology);
  auto* form = new QFormLayout();
  this->SingularBox = new QSpinBox(topology);
  this->SingularBox->setRange(-1, 64);
  this->SingularBox->setValue(defaultSingular);
  this->SingularBox->setSpecialValueText(QStringLiteral("auto"));
  this->SingularBox->setToolTip(QStringLiteral(
    "Singular points per interspace; auto: the fewest with which the contours connect"));
  this->TopKBox = new QSpinBox(topology);
  this->TopKBox->setRange(1, 12);
  this->TopKBox->setValue(std::clamp(defaultTopK, 1, 12));
  form->addRow(QStringLiteral("Singular points"), this->SingularBox);
  form->addRow(QStringLiteral("Candidates shown"), this->TopKBox);
  topologyLayout->addLayout(form);
  this->EnumerateButton = new QPushButton(QStringLiteral("Enumerate"), topology);
  this->EnumerateButton->setToolTip(QStringLiteral("Ctrl+Return"));
  topologyLayout->addWidget(this->EnumerateButton);
  this->List = new QListWidget(topology);
  this->List->setObjectName(QStringLiteral("TopologyCandidates"));
  this->List->setMinimumHeight(120);
  this->List->setToolTip(QStringLiteral(
    "Rank, singular points (sp), objective (sum of distances), and the rank chosen in each "
    "interspace"));
  topologyLayout->addWidget(this->List);
  layout->addWidget(topology);

  auto* meshBox = new QGroupBox(QStringLiteral("Mesh"), this);
  auto* meshLayout = new QVBoxLayout(meshBox);
  this->KeepContours =
    new QCheckBox(QStringLiteral("Keep the traced contours on the surface"), meshBox);
  this->KeepContours->setToolTip(
    QStringLiteral("Interpolating subdivision through the contours instead of Loop subdivision"));
  meshLayout->addWidget(this->KeepContours);
  this->SliceButton = new QPushButton(QStringLiteral("Slices"), meshBox);
  this->MeshButton = new QPushButton(QStringLiteral("Mesh"), meshBox);
  this->SliceButton->setCheckable(true);
  this->MeshButton->setCheckable(true);
  auto* group = new QButtonGroup(meshBox);
  group->setExclusive(true);
  group->addButton(this->SliceButton);
  group->addButton(this->MeshButton);
  this->SliceButton->setChecked(true);
  Row(meshLayout,
      { new QLabel(QStringLiteral("Show"), meshBox), this->SliceButton, this->MeshButton });
  this->ExportButton = new QPushButton(QStringLiteral("Export mesh..."), meshBox);
  meshLayout->addWidget(this->ExportButton);
  layout->addWidget(meshBox);
  layout->addStretch(1);

  this->NextSlice = new QAction(QStringLiteral("Next slice"), this);
  this->NextSlice->setShortcut(QKeySequence(Qt::Key_PageUp));
  this->PreviousSlice = new QAction(QStringLiteral("Previous slice"), this);
  this->PreviousSlice->setShortcut(QKeySequence(Qt::Key_PageDown));
  this->Enumerate = new QAction(QStringLiteral("Enumerate"), this);
  this->Enumerate->setShortcut(QKeySequence(QStringLiteral("Ctrl+Return")));
  for (QAction* action : { this->NextSlice, this->PreviousSlice, this->Enumerate })
  {
    action->setShortcutContext(Qt::WindowShortcut);
    this->addAction(action);
  }
}

int TopologyPanel::topK() const
{
  return this->TopKBox->value();
}

int TopologyPanel::singularPoints() const
{
  return this->SingularBox->value();
}

int TopologyPanel::everyNthSlice() const
{
  return this->EveryBox->value();
}

bool TopologyPanel::keepContours() const
{
  return this->KeepContours->isChecked();
}

void TopologyPanel::showSlices(int count, int slice, const QString& line)
{
  const QSignalBlocker block(this->SliceSlider);
  this->SliceSlider->setEnabled(count > 0);
  this->SliceSlider->setRange(0, std::max(0, count - 1));
  this->SliceSlider->setValue(slice);
  this->SliceLabel->setText(line);
}

void TopologyPanel::showStack(const QString& line, bool contours, bool mesh)
{
  this->StackLabel->setText(line);
  this->SaveButton->setEnabled(contours);
  this->ExportButton->setEnabled(mesh);
  this->MeshButton->setEnabled(mesh);
}

void TopologyPanel::showCandidates(const std::vector<ListedCandidate>& candidates, int picked)
{
  const QSignalBlocker block(this->List);
  this->List->clear();
  for (std::size_t i = 0; i < candidates.size(); ++i)
  {
    this->List->addItem(CandidateText(int(i), candidates[i]));
  }
  if (picked >= 0)
  {
    this->List->setCurrentRow(picked);
  }
}

void TopologyPanel::showPicked(int picked)
{
  if (this->List->currentRow() != picked)
  {
    const QSignalBlocker block(this->List);
    this->List->setCurrentRow(picked);
  }
}

void TopologyPanel::showMode(bool slice)
{
  const QSignalBlocker blockSlice(this->SliceButton);
  const QSignalBlocker blockMesh(this->MeshButton);
  this->SliceButton->setChecked(slice);
  this->MeshButton->setChecked(!slice);
}
}
