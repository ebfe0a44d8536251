// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgWorkflowPanel.h
 * @brief The frame every workflow's dock panel starts from.
 */
#ifndef pvgWorkflowPanel_h
#define pvgWorkflowPanel_h

#include <QString>

class QLabel;
class QVBoxLayout;
class QWidget;

namespace pvg
{
/**
 * Makes `panel` a panel of a steady width (its figures change with every stroke; the view
 * beside it should not) with a word-wrapped help text (rich text) at the top. Returns the
 * panel's vertical layout, to which the workflow adds its groups.
 */
QVBoxLayout* SetUpWorkflowPanel(QWidget* panel, const QString& objectName, const QString& help,
                                int minimumWidth = 280);

/// A new panel set up as SetUpWorkflowPanel does; `layout` receives its layout.
QWidget* CreateWorkflowPanel(QWidget* parent, const QString& objectName, const QString& help,
                             QVBoxLayout*& layout, int minimumWidth = 280);

/// A read-only label for a figure ("-" until set), selectable and word-wrapped.
QLabel* CreateFigureLabel(QWidget* parent);
}

#endif
