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
  std::size_t Index = 0;      ///< index of the corner in the (input) polyline
  double TurnDegrees = 0.0;   ///< how far the direction turns there, 0 = straight on
  Point2 TailDirection{ 0, 0 }; ///< unit direction of the short segment after the corner
};

/**
 * Looks for a corner in the last `tailFraction` of a stroke's length where the direction turns
 * by at least `minTurnDegrees`. Directions are measured over `window` pixels on either side so
 * that hand jitter is not mistaken for a corner. Returns the sharpest such corner.
 */
PVGCORE_EXPORT EndCorner DetectEndCorner(const Polyline2& points, double minTurnDegrees = 100.0,
  double tailFraction = 0.3, double window = 10.0);
}

#endif
