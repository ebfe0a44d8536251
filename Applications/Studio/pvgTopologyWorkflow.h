/**
 * @file pvgTopologyWorkflow.h
 * @brief The studio's contour-topology mode: trace contours on slices, pick how they connect.
 *
 * Owada's topology enumerator ("Practical Volume Graphics", chapter 5) as a studio workflow.
 * Contours come from a contour stack JSON (Load contours), from strokes drawn on slices of the
 * opened volume, or from a label volume (Extract from labels). Drawing: the main view shows the
 * chosen z slice of the volume (grey, window/level from the data range) seen down the z axis;
 * a closed left-button stroke (vtkPVGInteractorStyleStroke) is cast through the camera onto the
 * slice plane and becomes a contour of that slice.
 *
 * Enumerate runs vtkPVGContourTopology over the stack. A candidate of the whole stack is one
 * ranked candidate per interspace; they are ranked by the sum of singular points, then the sum
 * of objectives, and the best TopK (6) are listed in the panel and drawn as small unsmoothed
 * meshes in a strip of thumbnail viewports along the bottom of the view. Clicking a thumbnail
 * (or a row of the list) picks a candidate: the main view shows its smoothed mesh (Loop
 * subdivision, or the subdivision that keeps the traced contours on the surface) with the
 * contours as lines. Errors (a self-crossing contour, an interspace past the candidate guard)
 * go to the status bar and leave the state as it was.
 */
#ifndef pvgTopologyWorkflow_h
#define pvgTopologyWorkflow_h

#include "pvgStudioWorkflow.h"

#include <QString>

#include <memory>
#include <vector>

namespace pvg
{
class TopologyWorkflow : public StudioWorkflow
{
public:
  TopologyWorkflow();
  ~TopologyWorkflow() override;
  TopologyWorkflow(const TopologyWorkflow&) = delete;
  TopologyWorkflow& operator=(const TopologyWorkflow&) = delete;

  /// "Contour topology".
  static QString workflowName();

  QString name() const override { return workflowName(); }
  QWidget* createPanel(QWidget* parent) override;
  vtkInteractorObserver* interactorStyle() override;
  void activate(StudioHost& host) override;
  void deactivate(StudioHost& host) override;
  void dataChanged(StudioHost& host) override;

  /// Replaces the stack by a contour stack JSON file. False and `error` (one line) on failure,
  /// with the stack unchanged.
  bool loadContours(const QString& path, QString* error = nullptr);
  /// Enumerates the stack's topologies and shows the candidates, picking the best. False and
  /// `error` on failure, with the candidates shown before kept.
  bool enumerate(QString* error = nullptr);
  /// Shows candidate `index` (0: the best) smoothed in the main view. False and `error` when
  /// there is no such candidate or it cannot be meshed.
  bool choose(int index, QString* error = nullptr);

  /// The candidates listed by the last enumeration.
  int candidateCount() const;

private:
  struct Private;
  std::unique_ptr<Private> d;
};
}

#endif
