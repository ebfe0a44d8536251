// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgKnifeGestures.h
 * @brief The knife's gesture state machine, one event at a time: what pvg::ReplayKnifeScript
 * runs over a whole script and what the studio's Knife workflow feeds as the mouse moves.
 *
 * Owada, "Practical Volume Graphics", section 7.2 (the gestures are listed in
 * pvgKnifeSession.h). Because the studio and `pvg knife --script` drive this same object with
 * the same events, a recording replays to the same pieces by construction. Between events the
 * live state can be read: where the knife lies, the blade's path so far, the frame an orienting
 * drag would give, and, after the snick, the flap turned by the motion so far.
 */
#ifndef pvgKnifeGestures_h
#define pvgKnifeGestures_h

#include "PVGKnifeModule.h"
#include "pvgKnifeSession.h"

#include <memory>
#include <string>
#include <vector>

namespace pvg
{
class PVGKNIFE_EXPORT KnifeGestures
{
public:
  enum class Phase
  {
    Idle,
    Missed,    ///< the press missed the model: nothing until release
    Pressed,   ///< on the model, not moved yet
    Orienting, ///< held, then dragged: the knife turns
    Put,       ///< the knife lies on the model
    Moving,    ///< the blade moves
    Deforming  ///< after the snick
  };

  /// `camera` is the view at the first event; `source` names the gestures in errors.
  KnifeGestures(const SolidMesh& model, const Camera& camera, const std::string& source,
                const KnifeOptions& options = KnifeOptions());
  ~KnifeGestures();
  KnifeGestures(const KnifeGestures&) = delete;
  KnifeGestures& operator=(const KnifeGestures&) = delete;

  /// One event; throws pvg::InputError (one line, naming the source) when a cut fails.
  void Handle(const KnifeEvent& event);
  /// The result so far; throws pvg::InputError when nothing was cut yet.
  KnifeOutcome Outcome() const;

  Phase Now() const;
  /// The view after the events so far.
  const Camera& View() const;
  /// The knife's path while a knife is put (Put, Moving, Deforming), else nullptr.
  const KnifePath* Path() const;
  /// The point the left press hit (Pressed, Orienting).
  const Vec3& PressPoint() const;
  /// While orienting: the frame a release at (x, y) would give.
  KnifeFrame OrientingFrame(double x, double y) const;
  /// The kept solids as one mesh (what the next press picks).
  const IndexedMesh& ModelMesh() const;
  /// Cuts completed so far.
  std::size_t NumberOfCuts() const;
  /// After the snick: the pieces with the flap turned by the motion so far (the cut at the
  /// snick is made once and kept for the release); empty in other phases.
  std::vector<KnifePiece> DeformationPreview();

private:
  class Impl;
  std::unique_ptr<Impl> State;
};
}

#endif
