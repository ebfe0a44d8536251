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
 * The freeform stroke cut (section 7.2, figure 7.3): with StrokeMode on, or Shift held at the
 * left press, a left drag draws a stroke instead (display pixels, the camera and window at the
 * press; the stroke JSON of `pvg knife --stroke`). Its events are not part of the knife script;
 * StrokeChangedEvent fires at each new point and StrokeEvent on release (two points or more),
 * for the application to cut with pvg::StrokeKnifeCut.
 *
 * Times come from a steady clock unless SetEventTime() gives the next events' time (tests,
 * replays of recorded input).
 *
 * @sa vtkPVGKnifeCut
 */
#ifndef vtkPVGInteractorStyleKnife_h
#define vtkPVGInteractorStyleKnife_h

#include "PVGInteractionModule.h"
#include "vtkCommand.h"
#include "vtkInteractorStyle.h"

#ifndef __VTK_WRAP__
namespace pvg
{
struct Camera;
struct KnifeScript;
struct Stroke;
}
#endif

#include <chrono>
#include <memory>
#include <string>

class PVGINTERACTION_EXPORT vtkPVGInteractorStyleKnife : public vtkInteractorStyle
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
  /// Fired on the release of a freeform stroke of two points or more (GetStroke()).
  static constexpr unsigned long StrokeEvent = vtkCommand::UserEvent + 713;
  /// Fired at each point a freeform stroke gains while it is drawn.
  static constexpr unsigned long StrokeChangedEvent = vtkCommand::UserEvent + 714;

  ///@{
  /// Whether a left drag draws a freeform stroke (true) or handles the knife (false, the
  /// default). Shift held at the left press draws a stroke in either case.
  vtkSetMacro(StrokeMode, bool);
  vtkGetMacro(StrokeMode, bool);
  vtkBooleanMacro(StrokeMode, bool);
  ///@}

  /// Whether a freeform stroke is being drawn (the left button is down).
  bool IsDrawingStroke();
  /// The last freeform stroke (being drawn, or finished) as stroke JSON; "" before any.
  std::string GetStrokeText();
  /// Points of the last freeform stroke.
  int GetNumberOfStrokePoints();

#ifndef __VTK_WRAP__
  /// The recording (empty before the first event).
  const pvg::KnifeScript& GetScript() const;
  /// Continues from `script` (redo restores a cut's gestures); the view for right drags is
  /// `view`, the view after its events.
  void SetScript(const pvg::KnifeScript& script, const pvg::Camera& view);
  /// The last freeform stroke (being drawn, or finished).
  const pvg::Stroke& GetStroke() const;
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
  bool StrokeMode = false;

private:
  void Record(int type, int button);
  void AddStrokePoint();
  struct Recording;
  std::unique_ptr<Recording> Data;
  vtkPVGInteractorStyleKnife(const vtkPVGInteractorStyleKnife&) = delete;
  void operator=(const vtkPVGInteractorStyleKnife&) = delete;
};

#endif
