// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgTopologyPanel.h
 * @brief The contour-topology workflow's dock panel: contours, topology, mesh.
 *
 * Widgets only: the workflow (pvgTopologyWorkflow.cxx) connects them and fills them. What the
 * workflow sets never comes back as the person's input (the setters block the widgets'
 * signals). The dock owns the widget; the workflow keeps a QPointer to it.
 */
#ifndef pvgTopologyPanel_h
#define pvgTopologyPanel_h

#include "pvgTopologyState.h"

#include <QString>
#include <QWidget>

#include <vector>

class QAction;
class QCheckBox;
class QLabel;
class QListWidget;
class QPushButton;
class QSlider;
class QSpinBox;

namespace pvg
{
class TopologyPanel : public QWidget
{
public:
  /// `defaultTopK` and `defaultSingular` are the topology filter's defaults.
  TopologyPanel(QWidget* parent, int defaultTopK, int defaultSingular);

  int topK() const;
  int singularPoints() const;
  int everyNthSlice() const;
  bool keepContours() const;

  /// The slider over `count` slices at `slice`, and the line under it.
  void showSlices(int count, int slice, const QString& line);
  void showStack(const QString& line, bool contours, bool mesh);
  void showCandidates(const std::vector<ListedCandidate>& candidates, int picked);
  void showPicked(int picked);
  void showMode(bool slice);

  QPushButton* LoadButton = nullptr;
  QPushButton* SaveButton = nullptr;
  QPushButton* ClearSliceButton = nullptr;
  QPushButton* ClearAllButton = nullptr;
  QPushButton* ExtractButton = nullptr;
  QPushButton* EnumerateButton = nullptr;
  QPushButton* SliceButton = nullptr;
  QPushButton* MeshButton = nullptr;
  QPushButton* ExportButton = nullptr;
  QSlider* SliceSlider = nullptr;
  QListWidget* List = nullptr;
  QCheckBox* KeepContours = nullptr;
  QAction* NextSlice = nullptr;
  QAction* PreviousSlice = nullptr;
  QAction* Enumerate = nullptr;

private:
  QLabel* SliceLabel = nullptr;
  QLabel* StackLabel = nullptr;
  QSpinBox* EveryBox = nullptr;
  QSpinBox* SingularBox = nullptr;
  QSpinBox* TopKBox = nullptr;
};
}

#endif
