// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgKnifePanel.h
 * @brief The Knife workflow's dock panel: what the knife does now, the cuts so far, the game's
 *        score and clock, the freeform-stroke switch, undo, redo and saving the recorded
 *        gestures as a knife script.
 */
#ifndef pvgKnifePanel_h
#define pvgKnifePanel_h

#include <QString>
#include <QWidget>

class QCheckBox;
class QLabel;
class QPushButton;

namespace pvg
{
struct KnifePanelState
{
  QString Now;     ///< what the knife does now / what the next gesture does
  QString Figures; ///< cuts, volumes, mode and r of the last cut
  QString Game;    ///< the game's target, clock and score ("" without a target)
  bool CanUndo = false;
  bool CanRedo = false;
};

class KnifePanel : public QWidget
{
public:
  explicit KnifePanel(QWidget* parent);
  void showState(const KnifePanelState& state);

  QPushButton* UndoButton = nullptr;
  QPushButton* RedoButton = nullptr;
  QPushButton* SaveButton = nullptr;
  QPushButton* ExportButton = nullptr;
  QCheckBox* StrokeBox = nullptr; ///< a left drag draws a freeform stroke (Shift does too)

private:
  QLabel* Now = nullptr;
  QLabel* Figures = nullptr;
  QLabel* Game = nullptr;
};
}

#endif
