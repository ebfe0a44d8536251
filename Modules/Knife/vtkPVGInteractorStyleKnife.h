// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPVGInteractorStyleKnife
 * @brief   records the knife's gestures as a knife script and turns the view as the replay does
 *
 * The knife of Owada's "Practical Volume Graphics", section 7.2: the person puts the knife by a
 * left click (or press, wait, drag), moves it by a left drag, pauses to snick, releases; a right
 * drag turns the view. This style records every press, move and release with its time (seconds
 * since the first event) and display position, and the camera and window size at the first
 * event, as the knife script of Documentation/formats.md; pvg::ReplayKnifeScript (`pvg knife
 * --script`, vtkPVGKnifeCut) replays it. A right drag turns the renderer's camera with
 * pvg::RotateView, the function the replay uses, so that what the person saw is what the
 * replay computes. The knife's own drawing (blade, translucent plane, preview) is the
 * application's: it can replay the script so far after every event.
 *
 * Times come from a steady clock unless SetEventTime() gives the next events' time (tests,
 * replays of recorded input).
 *
 * @sa vtkPVGKnifeCut
 */
#ifndef vtkPVGInteractorStyleKnife_h
#define vtkPVGInteractorStyleKnife_h

#include "PVGKnifeModule.h"
#include "vtkCommand.h"
#include "vtkInteractorStyle.h"

#ifndef __VTK_WRAP__
namespace pvg
{
struct Camera;
struct KnifeScript;
}
#endif

#include <chrono>
#include <memory>
#include <string>

class PVGKNIFE_EXPORT vtkPVGInteractorStyleKnife : public vtkInteractorStyle
{
public:
  static vtkPVGInteractorStyleKnife* New();
  vtkTypeMacro(vtkPVGInteractorStyleKnife, vtkInteractorStyle);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void OnLeftButtonDown() override;
  void OnLeftButtonUp() override;
  void OnRightButtonDown() override;
  void OnRightButtonUp() override;
  void OnMouseMove() override;

  /// The script recorded so far, as JSON text ("" before the first event).
  std::string GetScriptText();
  /// Number of events recorded.
  int GetNumberOfEvents();
  /// Forgets the recording; the next event starts a new script with the camera of that time.
  void ClearScript();
  /// Keeps the first `numberOfEvents` events only (undo in the studio drops a cut's gestures).
  void TruncateScript(int numberOfEvents);

  /// Fired after each event was recorded (the studio feeds it to its live pvg::KnifeGestures).
  static constexpr unsigned long RecordedEvent = vtkCommand::UserEvent + 712;

#ifndef __VTK_WRAP__
  /// The recording (empty before the first event).
  const pvg::KnifeScript& GetScript() const;
  /// Continues from `script` (redo restores a cut's gestures); the view for right drags is
  /// `view`, the view after its events.
  void SetScript(const pvg::KnifeScript& script, const pvg::Camera& view);
#endif

  ///@{
  /// The time (seconds since the first event) given to the next events; negative (the
  /// default, -1) uses the steady clock.
  vtkSetMacro(EventTime, double);
  vtkGetMacro(EventTime, double);
  ///@}

protected:
  vtkPVGInteractorStyleKnife();
  ~vtkPVGInteractorStyleKnife() override;

  double EventTime = -1.0;

private:
  void Record(int type, int button);
  struct Recording;
  std::unique_ptr<Recording> Data;
  vtkPVGInteractorStyleKnife(const vtkPVGInteractorStyleKnife&) = delete;
  void operator=(const vtkPVGInteractorStyleKnife&) = delete;
};

#endif
