/**
 * @file pvgCatcherWorkflow.h
 * @brief The studio's volume-catcher mode: draw around a structure, get its 3D region.
 *
 * Owada's volume catcher ("Practical Volume Graphics", chapter 6) as a studio workflow. The
 * view takes vtkPVGInteractorStyleStroke: a left drag draws a stroke (hatched on its inside),
 * the right button rotates, the wheel zooms, the middle button pans. Each completed stroke runs
 * vtkPVGVolumeCatcher on the shown volume with the view's transfer function, synchronously
 * (well under a second on a head, behind a busy cursor), and the caught region is drawn as a
 * red semi-opaque surface over the rendering (in a renderer layer above the volume, so it is
 * seen through the skin), optionally with the stroke's 3D path.
 *
 * Strokes: the first one (or the first after Clear) replaces the region; later ones add to it;
 * strokes begun with Shift or Ctrl held subtract from it (correction strokes). Every result is
 * kept on a small undo stack of masks (Ctrl+Z undo, Ctrl+Shift+Z or Ctrl+Y redo). The panel
 * holds the Q control (Auto, or 8 to 256), the figures of the current region (voxels, mm3, mL,
 * Q used, milliseconds per stage), and Save mask / Save surface / Save stroke. A stroke that
 * fails (misses the volume, camera inside it, ...) reports in the status bar and leaves the
 * region as it was.
 */
#ifndef pvgCatcherWorkflow_h
#define pvgCatcherWorkflow_h

#include "pvgStudioWorkflow.h"

#include <QString>

#include <memory>

class vtkPVGStroke;

namespace pvg
{
class CatcherWorkflow : public StudioWorkflow
{
public:
  CatcherWorkflow();
  ~CatcherWorkflow() override;
  CatcherWorkflow(const CatcherWorkflow&) = delete;
  CatcherWorkflow& operator=(const CatcherWorkflow&) = delete;

  /// "Volume catcher".
  static QString workflowName();

  QString name() const override { return workflowName(); }
  QWidget* createPanel(QWidget* parent) override;
  vtkInteractorObserver* interactorStyle() override;
  void activate(StudioHost& host) override;
  void deactivate(StudioHost& host) override;
  void dataChanged(StudioHost& host) override;

  /**
   * Runs a stroke exactly as if it had been drawn in the view (the code path of a drawn
   * stroke): the view takes the stroke's camera first, so the stroke's overlay and the region
   * line up with the rendering. Returns false and sets `error` (one line) on failure, with the
   * region unchanged. Needs the workflow to be active.
   */
  bool catchStroke(vtkPVGStroke* stroke, bool subtract, QString* error = nullptr);
  /// Reads a stroke JSON file and runs it as catchStroke does.
  bool catchStrokeFile(const QString& path, bool subtract, QString* error = nullptr);

  /// Undo / redo the last change of the region; false when there is nothing to undo / redo.
  bool undo();
  bool redo();
  /// Empties the region (undoable): the next stroke replaces.
  void clearRegion();

  /// Figures of the current region (0 when there is none).
  long long voxelCount() const;
  double volumeMM3() const;

private:
  struct Private;
  std::unique_ptr<Private> d;
};
}

#endif
