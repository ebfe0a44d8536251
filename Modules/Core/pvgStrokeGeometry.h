// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgStrokeGeometry.h
 * @brief A freeform stroke in display pixels and the 2D geometry PVG asks of it.
 *
 * Strokes are polylines in VTK display coordinates (pixels, origin bottom-left) of the window
 * their camera rendered. The thresholds follow Owada's dissertation: a stroke whose ends lie
 * within 20 pixels is closed (section 6.2); the right-hand side of the drawing direction is the
 * inside (section 6.3.2), so orientation decides which side is foreground.
 */
#ifndef pvgStrokeGeometry_h
#define pvgStrokeGeometry_h

#include "PVGCoreModule.h"
#include "pvgCamera.h"

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

namespace pvg
{
using Point2 = std::array<double, 2>;
using Polyline2 = std::vector<Point2>;

/// Ends closer than this (pixels) make a stroke closed (dissertation, section 6.2).
constexpr double ClosedStrokeTolerance = 20.0;

/// A stroke with the camera it was drawn over: self-contained, replays anywhere.
struct PVGCORE_EXPORT Stroke
{
  pvg::Camera Camera;
  Polyline2 Points;
  std::optional<bool> Closed; ///< unset: decided by the distance of the ends

  /// The explicit flag if set, else EndsMeet(Points).
  bool IsClosed() const;
};

/// Length of a polyline; a closed one includes the segment from the last point to the first.
PVGCORE_EXPORT double PolylineLength(const Polyline2& points, bool closed);

/// True when the two ends are within `tolerance` pixels (and there are at least 3 points).
PVGCORE_EXPORT bool EndsMeet(const Polyline2& points, double tolerance = ClosedStrokeTolerance);

/**
 * Resamples a polyline to points `spacing` apart along its length, keeping the first point;
 * an open polyline also keeps its last point (the final interval may be shorter). A closed
 * polyline is resampled around the loop without repeating the first point. Duplicate input
 * points are harmless. Requires spacing > 0.
 */
PVGCORE_EXPORT Polyline2 ResampleEvenly(const Polyline2& points, double spacing, bool closed);

/// Shoelace signed area of the closed polygon; positive when counter-clockwise (y up).
PVGCORE_EXPORT double SignedArea(const Polyline2& points);

/// True when the closed polygon runs clockwise on screen (display y up): its inside is then on
/// the right-hand side of the drawing direction.
PVGCORE_EXPORT bool IsClockwise(const Polyline2& points);

/// True when two non-adjacent segments cross or touch. A closed polyline includes its closing
/// segment. O(n^2), fine for hand-drawn strokes (hundreds of points).
PVGCORE_EXPORT bool SelfIntersects(const Polyline2& points, bool closed);

/// A sharp corner near the end of a stroke (the sketch modeler's "deactivate" gesture).
struct EndCorner
{
  bool Found = false;
  std::size_t Index = 0;        ///< index of the input vertex nearest to the corner
  double TurnDegrees = 0.0;     ///< how far the direction turns there, 0 = straight on
  double TailPixels = 0.0;      ///< length of the stroke after the corner
  Point2 TailDirection{ 0, 0 }; ///< unit direction from the corner to the stroke's end
};

/// How DetectEndCorner() tells a hand-drawn end corner from a smooth or wobbly stroke.
struct EndCornerOptions
{
  /// The turn (degrees) between the chords of the ConfirmWindow pixels before and after the
  /// corner is at least this: 45, halfway between the 30 degrees a wobbly stroke may turn
  /// within 10 pixels and the 60 degrees of the flattest corner hands draw as a gesture.
  double MinTurnDegrees = 45.0;
  /// Half-window (pixels) of that turn: long chords, so whole-pixel mouse positions move it by a
  /// few degrees only (20).
  double ConfirmWindow = 20.0;
  /// ...and within LocalSlack pixels of the corner, the turn between the chords of the
  /// LocalWindow pixels before and after a point exceeds WobbleDegrees: the turn is sharp, not
  /// spread along a bend. LocalWindow 5 (its chords span a 10 pixel window), WobbleDegrees 30,
  /// LocalSlack 3.
  double LocalWindow = 5.0;
  double WobbleDegrees = 30.0;
  double LocalSlack = 3.0;
  /// The corner lies within this many pixels of the end (the tail a hand draws: a hook of
  /// 10-20 pixels or an "L" leg of 60-120 pixels).
  double MaxTailPixels = 120.0;
  /// ...and within this fraction of the stroke's length from its end, so the body is longer.
  double MaxTailFraction = 0.5;
  /// A tail shorter than this (pixels) is not measurable: the stroke's last twitch.
  double MinTailPixels = 8.0;
};

/**
 * Looks for a corner near the end of a stroke: a point within the last MaxTailPixels pixels
 * (and MaxTailFraction of the length, and at least MinTailPixels before the end) where the
 * direction turns by at least MinTurnDegrees between the long chords on either side, and
 * sharply (see EndCornerOptions). Returns the corner with the largest such turn.
 *
 * Guarantee: a stroke that nowhere turns by more than 30 degrees within a 10 pixel window
 * (between the chords of the 5 pixels before and after any point) has no corner, whatever its
 * length or how its bends add up. A chord's direction lies between the directions of the pieces
 * it spans, so the measured turn never exceeds the stroke's own turn within the window.
 */
PVGCORE_EXPORT EndCorner DetectEndCorner(const Polyline2& points,
                                         const EndCornerOptions& options = EndCornerOptions());
}

#endif
