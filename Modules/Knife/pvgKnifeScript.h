// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgKnifeScript.h
 * @brief The knife script: the mouse gestures of a knife session, as the studio records them.
 *
 * Owada, "Practical Volume Graphics", section 7.2: the knife is put by a click (or a press, a
 * wait and a drag that orients it), moved by a left drag, paused to snick and deform, and
 * released to complete the cut; the view is turned by a right drag. A script holds the camera
 * the gestures were made over and the events, so that a test replays exactly what a hand did:
 *
 *   {"camera": {...}, "events": [{"t": 0.0, "type": "press", "button": "left", "x": 310,
 *    "y": 240}, {"t": 0.02, "type": "move", "x": 312, "y": 240}, ...,
 *    {"t": 1.9, "type": "release", "button": "left", "x": 420, "y": 236}]}
 *
 * Times in seconds (non-decreasing), positions in VTK display pixels (origin bottom-left) of
 * the camera's window, buttons "left" or "right", optional booleans "shift" and "ctrl". A move
 * carries no button. Parsing checks every field (range-checked numbers, pvgJsonValue.h), that
 * presses and releases pair up per button, and throws pvg::InputError with one line naming the
 * source and the field (Documentation/formats.md, "Knife script").
 */
#ifndef pvgKnifeScript_h
#define pvgKnifeScript_h

#include "PVGKnifeModule.h"
#include "pvgCamera.h"

#include <string>
#include <vector>

namespace pvg
{
enum class KnifeEventType
{
  Press,
  Move,
  Release
};

enum class KnifeButton
{
  None, ///< a move
  Left,
  Right
};

struct KnifeEvent
{
  double T = 0.0; ///< seconds since the script began
  KnifeEventType Type = KnifeEventType::Move;
  KnifeButton Button = KnifeButton::None;
  double X = 0.0; ///< display pixels, origin bottom-left
  double Y = 0.0;
  bool Shift = false;
  bool Ctrl = false;
};

struct PVGKNIFE_EXPORT KnifeScript
{
  pvg::Camera Camera;
  std::vector<KnifeEvent> Events;
};

/// The most events a script may hold: a mouse at 1000 events a second for over 15 minutes.
constexpr std::size_t KnifeEventLimit = 1000000;

/// Parses script JSON text; `source` names it in errors (a file name).
PVGKNIFE_EXPORT KnifeScript ParseKnifeScript(const std::string& text, const std::string& source);
PVGKNIFE_EXPORT KnifeScript ReadKnifeScript(const std::string& path);
/// The JSON text of a script (what ParseKnifeScript reads back to the same script).
PVGKNIFE_EXPORT std::string FormatKnifeScript(const KnifeScript& script);
}

#endif
