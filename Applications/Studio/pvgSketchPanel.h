// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgSketchPanel.h
 * @brief The sketch workflow's dock panel: model size, the operation buttons, the state.
 *
 * Widgets only: the workflow (pvgSketchWorkflow.cxx) connects the buttons and fills the state
 * with showState(). The dock owns the widget; the workflow keeps a QPointer to it.
 */
#ifndef pvgSketchPanel_h
#define pvgSketchPanel_h

#include <QString>
#include <QWidget>

class QCheckBox;
class QComboBox;
class QLabel;
class QPushButton;

namespace pvg
{
/// What the panel shows of the model and of what the next stroke does.
struct SketchPanelState
{
  int Size = 0;
  long long Active = 0;
  long long Deactivated = 0;
  int UndoSteps = 0;
  std::size_t Operations = 0;
  QString Next;
  QString Last; ///< what the last operation did ("cut: 1234 voxels changed"), "" before any
  bool CanCreate = false;
  bool CanExtrude = false;
  bool WaitingSecond = false;
  bool CanUndo = false;
  bool CanRedo = false;
};

class SketchPanel : public QWidget
{
public:
  explicit SketchPanel(QWidget* parent);

  void showState(const SketchPanelState& state);
  /// The size chosen for New.
  int size() const;

  QPushButton* NewButton = nullptr;
  QPushButton* CreateButton = nullptr;
  QPushButton* ExtrudeButton = nullptr;
  QPushButton* UndoButton = nullptr;
  QPushButton* RedoButton = nullptr;
  QPushButton* ReactivateButton = nullptr;
  QPushButton* ExportButton = nullptr;
  QPushButton* SaveButton = nullptr;
  QCheckBox* PierceBox = nullptr;

private:
  QComboBox* SizeBox = nullptr;
  QLabel* Figures = nullptr;
  QLabel* Next = nullptr;
  QLabel* Last = nullptr;
};
}

#endif
