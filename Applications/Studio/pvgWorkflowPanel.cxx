// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgWorkflowPanel.h"

#include <QLabel>
#include <QVBoxLayout>
#include <QWidget>

namespace pvg
{
QVBoxLayout* SetUpWorkflowPanel(QWidget* panel, const QString& objectName, const QString& help,
                                int minimumWidth)
{
  panel->setObjectName(objectName);
  panel->setMinimumWidth(minimumWidth);
  panel->setMaximumWidth(480);
  auto* layout = new QVBoxLayout(panel);
  auto* text = new QLabel(help, panel);
  text->setWordWrap(true);
  layout->addWidget(text);
  return layout;
}

QWidget* CreateWorkflowPanel(QWidget* parent, const QString& objectName, const QString& help,
                             QVBoxLayout*& layout, int minimumWidth)
{
  auto* panel = new QWidget(parent);
  layout = SetUpWorkflowPanel(panel, objectName, help, minimumWidth);
  return panel;
}

QLabel* CreateFigureLabel(QWidget* parent)
{
  auto* label = new QLabel(QStringLiteral("-"), parent);
  label->setTextInteractionFlags(Qt::TextSelectableByMouse);
  label->setWordWrap(true);
  return label;
}
}
