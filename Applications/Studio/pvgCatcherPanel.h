// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgCatcherPanel.h
 * @brief The volume catcher's dock panel: the Q control, the region's figures, the buttons.
 *
 * Widgets only: the workflow (pvgCatcherWorkflow.cxx) connects the buttons and fills the
 * figures with show(). The dock owns the widget; the workflow keeps a QPointer to it.
 */
#ifndef pvgCatcherPanel_h
#define pvgCatcherPanel_h

#include <QString>
#include <QWidget>

class QCheckBox;
class QLabel;
class QPushButton;
class QSpinBox;

namespace pvg
{
/// What the panel shows of the current region.
struct CatcherFigures
{
  bool Region = false; ///< a region is caught
  long long Voxels = 0;
  double MM3 = 0.0;
  double QUsed = 0.0;
  QString Stroke;  ///< "24 points, closed, add" or ""
  QString Timings; ///< the catcher's JSON ("" when none)
  QString Warning; ///< why the region looks wrong and what to do ("" when it looks right)
  bool CanUndo = false;
  bool CanRedo = false;
  bool CanSaveStroke = false;
};

class CatcherPanel : public QWidget
{
public:
  /// The SpinBox value that stands for automatic Q.
  static constexpr int AutoQ = 7;

  /// `defaultQ` is the catcher filter's default (vtkPVGVolumeCatcher::GetQ, 0 for automatic).
  CatcherPanel(QWidget* parent, double defaultQ);

  /// The Q asked for: 0 for automatic.
  double q() const;
  bool showPath() const;
  void showFigures(const CatcherFigures& figures);

  QCheckBox* ShowPath = nullptr;
  QPushButton* UndoButton = nullptr;
  QPushButton* RedoButton = nullptr;
  QPushButton* ClearButton = nullptr;
  QPushButton* SaveMask = nullptr;
  QPushButton* SaveSurface = nullptr;
  QPushButton* SaveStroke = nullptr;

private:
  QSpinBox* QBox = nullptr;
  QLabel* Voxels = nullptr;
  QLabel* MM3 = nullptr;
  QLabel* ML = nullptr;
  QLabel* QUsed = nullptr;
  QLabel* Stroke = nullptr;
  QLabel* Timings = nullptr;

public:
  QLabel* Warning = nullptr; ///< shown only while there is a warning
};
}

#endif
