// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// StudioMainWindow's menus and status bar labels (split from pvgStudioMainWindow.cxx to keep
// each file to one job: this one builds and updates what the window shows around the view).
#include "pvgStudioMainWindow.h"

#include "pvgAnatomicalView.h"
#include "pvgStudioScene.h"
#include "pvgTransferFunctionPresetFile.h"

#include <QAction>
#include <QActionGroup>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>

namespace pvg
{
namespace
{
QString Capitalized(const std::string& text)
{
  QString result = QString::fromStdString(text);
  if (!result.isEmpty())
  {
    result[0] = result[0].toUpper();
  }
  return result;
}

QString Number(double value)
{
  return QString::number(value, 'g', 4);
}
}

void StudioMainWindow::createMenus()
{
  QMenu* file = this->menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&Open..."), QKeySequence::Open, this, &StudioMainWindow::openFileDialog);
  file->addAction(tr("Save &screenshot..."), QKeySequence(tr("Ctrl+Shift+S")), this,
                  &StudioMainWindow::saveScreenshotDialog);
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

  this->PresetMenu = this->menuBar()->addMenu(tr("&Transfer function"));
  this->PresetGroup = new QActionGroup(this);
  for (const std::string& name : ShippedPresetNames())
  {
    QAction* action = this->PresetMenu->addAction(QString::fromStdString(name));
    action->setCheckable(true);
    action->setData(QString::fromStdString(name));
    this->PresetGroup->addAction(action);
    QObject::connect(action, &QAction::triggered, this,
                     [this, name]() { this->setPreset(QString::fromStdString(name)); });
  }
  this->PresetMenu->addSeparator();
  this->PresetMenu->addAction(tr("&Load preset file..."), this,
                              &StudioMainWindow::loadPresetFileDialog);

  QMenu* view = this->menuBar()->addMenu(tr("&View"));
  this->ViewGroup = new QActionGroup(this);
  int shortcut = 1;
  for (const std::string& name : AnatomicalViewNames())
  {
    QAction* action = view->addAction(Capitalized(name));
    action->setCheckable(true);
    action->setData(QString::fromStdString(name));
    action->setShortcut(QKeySequence(QStringLiteral("Ctrl+%1").arg(shortcut++)));
    this->ViewGroup->addAction(action);
    QObject::connect(action, &QAction::triggered, this,
                     [this, name]() { this->setView(QString::fromStdString(name)); });
  }
  view->addSeparator();
  view->addAction(tr("&Reset view"), QKeySequence(tr("Ctrl+0")), this, [this]() {
    const QSize size = this->viewPixelSize();
    this->Scene->resetView(size.width(), size.height());
    this->requestRender();
  });

  this->WorkflowMenu = this->menuBar()->addMenu(tr("&Workflow"));
  this->WorkflowGroup = new QActionGroup(this);
}

void StudioMainWindow::updatePresetMenu()
{
  const QString current = QString::fromStdString(this->Scene->presetName());
  for (QAction* action : this->PresetGroup->actions())
  {
    action->setChecked(action->data().toString() == current);
  }
}

void StudioMainWindow::updateStatus()
{
  const StudioScene::Info& info = this->Scene->info();
  if (info.What == StudioScene::Kind::None)
  {
    this->FileLabel->setText(tr("No data: File > Open, or drop a file here"));
    for (QLabel* label :
         { this->DimensionsLabel, this->SpacingLabel, this->RangeLabel, this->PresetLabel })
    {
      label->clear();
      label->hide();
    }
    return;
  }
  this->FileLabel->setText(QFileInfo(QString::fromStdString(info.Path)).fileName());
  this->FileLabel->setToolTip(QString::fromStdString(info.Path));
  this->DimensionsLabel->setText(QString::fromStdString(DescribeDimensions(info)));
  this->DimensionsLabel->show();
  const bool volume = info.What == StudioScene::Kind::Volume;
  this->SpacingLabel->setVisible(volume);
  this->RangeLabel->setVisible(volume);
  this->PresetLabel->setVisible(volume);
  if (volume)
  {
    this->SpacingLabel->setText(
      tr("spacing %1 x %2 x %3")
        .arg(Number(info.Spacing[0]), Number(info.Spacing[1]), Number(info.Spacing[2])));
    this->RangeLabel->setText(
      tr("range %1 .. %2").arg(Number(info.ScalarRange[0]), Number(info.ScalarRange[1])));
    this->PresetLabel->setText(
      tr("preset %1").arg(QString::fromStdString(this->Scene->presetName())));
  }
  this->updatePresetMenu();
}

}
