// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Unit tests of the 2D stroke geometry: resampling, closed/open, orientation, crossings, corners.
#include "pvgStrokeGeometry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace
{
const double Pi = 3.14159265358979323846;

pvg::Polyline2 Circle(double cx, double cy, double r, int n, bool clockwise)
{
  pvg::Polyline2 points;
  for (int i = 0; i < n; ++i)
  {
    const double a = 2.0 * Pi * i / n * (clockwise ? -1.0 : 1.0);
    points.push_back({ cx + r * std::cos(a), cy + r * std::sin(a) });
  }
  return points;
}

double Distance(const pvg::Point2& a, const pvg::Point2& b)
{
  return std::hypot(a[0] - b[0], a[1] - b[1]);
}
}

TEST(StrokeGeometry, ResampleOpenKeepsEndsAndSpacing)
{
  const pvg::Polyline2 line{ { 0, 0 }, { 10, 0 }, { 10, 10 } };
  const auto resampled = pvg::ResampleEvenly(line, 3.0, false);
  ASSERT_GE(resampled.size(), 7u);
  EXPECT_DOUBLE_EQ(resampled.front()[0], 0.0);
  EXPECT_DOUBLE_EQ(resampled.back()[0], 10.0);
  EXPECT_DOUBLE_EQ(resampled.back()[1], 10.0);
  // Every interval but the last is the requested arc length; straight pieces keep it as chord.
  EXPECT_NEAR(Distance(resampled[0], resampled[1]), 3.0, 1e-9);
  EXPECT_NEAR(Distance(resampled[1], resampled[2]), 3.0, 1e-9);
  EXPECT_LE(Distance(resampled[resampled.size() - 2], resampled.back()), 3.0 + 1e-9);
}

TEST(StrokeGeometry, ResampleClosedIsEvenAroundTheLoop)
{
  const auto circle = Circle(100, 100, 50, 37, false);
  const double length = pvg::PolylineLength(circle, true);
  const auto resampled = pvg::ResampleEvenly(circle, 5.0, true);
  const double step = length / resampled.size();
  EXPECT_NEAR(step, 5.0, 0.2);
  for (std::size_t i = 0; i < resampled.size(); ++i)
  {
    const auto& a = resampled[i];
    const auto& b = resampled[(i + 1) % resampled.size()];
    EXPECT_NEAR(Distance(a, b), step, 0.1) << "interval " << i;
  }
}

TEST(StrokeGeometry, ResampleRejectsBadSpacingAndHandlesDuplicates)
{
  EXPECT_TRUE(pvg::ResampleEvenly({ { 0, 0 }, { 1, 1 } }, 0.0, false).empty());
  EXPECT_TRUE(pvg::ResampleEvenly({}, 1.0, false).empty());
  const auto single = pvg::ResampleEvenly({ { 3, 4 }, { 3, 4 }, { 3, 4 } }, 1.0, false);
  ASSERT_EQ(single.size(), 1u);
  EXPECT_DOUBLE_EQ(single[0][0], 3.0);
}

TEST(StrokeGeometry, ClosedWhenEndsWithinTwentyPixels)
{
  pvg::Polyline2 open{ { 0, 0 }, { 100, 0 }, { 100, 100 }, { 21, 0 } };
  EXPECT_FALSE(pvg::EndsMeet(open));
  open.back() = { 19.9, 0 };
  EXPECT_TRUE(pvg::EndsMeet(open));
  EXPECT_FALSE(pvg::EndsMeet({ { 0, 0 }, { 1, 0 } })) << "two points are never a loop";

  pvg::Stroke stroke;
  stroke.Points = open;
  EXPECT_TRUE(stroke.IsClosed());
  stroke.Closed = false;
  EXPECT_FALSE(stroke.IsClosed()) << "an explicit flag wins over the ends' distance";
}

TEST(StrokeGeometry, OrientationFollowsScreenWithYUp)
{
  EXPECT_TRUE(pvg::IsClockwise(Circle(0, 0, 10, 20, true)));
  EXPECT_FALSE(pvg::IsClockwise(Circle(0, 0, 10, 20, false)));
  EXPECT_NEAR(pvg::SignedArea(Circle(0, 0, 10, 400, false)), Pi * 100.0, 0.5);
}

TEST(StrokeGeometry, SelfIntersection)
{
  EXPECT_FALSE(pvg::SelfIntersects(Circle(0, 0, 10, 50, false), true));
  const pvg::Polyline2 figureEight{ { 0, 0 }, { 10, 10 }, { 10, 0 }, { 0, 10 } };
  EXPECT_TRUE(pvg::SelfIntersects(figureEight, true));
  EXPECT_TRUE(pvg::SelfIntersects(figureEight, false)) << "segments 0 and 2 cross";
  const pvg::Polyline2 zigzag{ { 0, 0 }, { 10, 10 }, { 20, 0 }, { 30, 10 } };
  EXPECT_FALSE(pvg::SelfIntersects(zigzag, false));
  // Touching: a vertex lands on an earlier segment.
  const pvg::Polyline2 touch{ { 0, 0 }, { 10, 0 }, { 10, 10 }, { 5, 0 } };
  EXPECT_TRUE(pvg::SelfIntersects(touch, false));
  // Folding straight back onto itself.
  const pvg::Polyline2 fold{ { 0, 0 }, { 10, 0 }, { 4, 0 } };
  EXPECT_TRUE(pvg::SelfIntersects(fold, false));
  // Repeated points are not crossings.
  const pvg::Polyline2 repeated{ { 0, 0 }, { 0, 0 }, { 10, 0 }, { 10, 0 }, { 10, 10 } };
  EXPECT_FALSE(pvg::SelfIntersects(repeated, false));
}

TEST(StrokeGeometry, CornerAtTheEnd)
{
  // A long stroke to the right, then a short hook back and down: the deactivate gesture.
  pvg::Polyline2 stroke;
  for (int x = 0; x <= 200; x += 2)
  {
    stroke.push_back({ static_cast<double>(x), 100.0 });
  }
  for (int k = 1; k <= 15; ++k)
  {
    stroke.push_back({ 200.0 - 1.0 * k, 100.0 - 2.0 * k });
  }
  const pvg::EndCorner corner = pvg::DetectEndCorner(stroke);
  ASSERT_TRUE(corner.Found);
  EXPECT_EQ(corner.Index, 100u);
  EXPECT_NEAR(corner.TurnDegrees, 180.0 - std::atan2(2.0, 1.0) * 180.0 / Pi, 1.0);
  EXPECT_LT(corner.TailDirection[1], -0.8) << "the tail points down";

  // A smooth arc has no corner, and neither does a stroke whose turn is far from its end.
  EXPECT_FALSE(pvg::DetectEndCorner(Circle(0, 0, 100, 200, false)).Found);
  pvg::Polyline2 early{ { 0, 0 }, { 10, 0 } };
  for (int y = 1; y <= 100; ++y)
  {
    early.push_back({ 10.0, static_cast<double>(y) * 2.0 });
  }
  EXPECT_FALSE(pvg::DetectEndCorner(early).Found);
}

namespace
{
// Deterministic pseudo-random numbers in [0, 1) (a linear congruential generator), so the
// jittered strokes are the same on every machine.
struct Jitter
{
  unsigned long long State;
  double Next()
  {
    this->State = this->State * 6364136223846793005ULL + 1442695040888963407ULL;
    return double(this->State >> 11) / double(1ULL << 53);
  }
};

// A hand-drawn "L" or hook: `body` pixels upward from (300, 100), then the direction turns
// right by `turn` degrees for `tail` pixels. Points every 2-4 pixels as a mouse reports them.
// With a seed, the hand trembles (a slow sideways wave of 0.5-1.5 px over 40-80 px) and every
// point is rounded to whole pixels, as window systems report them.
pvg::Polyline2 HandCorner(double turn, double body, double tail, unsigned seed = 0,
                          bool wholePixels = true)
{
  Jitter random{ seed * 7919ULL + 17ULL };
  const double a = turn * Pi / 180.0;
  const double tx = std::sin(a), ty = std::cos(a); // the tail's direction; the body goes (0, 1)
  const double amplitude = seed ? 0.5 + random.Next() : 0.0,
               wavelength = 40.0 + 40.0 * random.Next();
  const double phase = 2.0 * Pi * random.Next();
  pvg::Polyline2 points;
  double s = 0.0;
  const double total = body + tail;
  while (s <= total)
  {
    double x = 300.0, y = 100.0, nx = 1.0, ny = 0.0;
    if (s <= body)
    {
      y += s;
    }
    else
    {
      x += (s - body) * tx;
      y += body + (s - body) * ty;
      nx = ty;
      ny = -tx;
    }
    if (seed)
    {
      const double wobble = amplitude * std::sin(2.0 * Pi * s / wavelength + phase);
      x += wobble * nx;
      y += wobble * ny;
      if (wholePixels)
      {
        x = std::round(x);
        y = std::round(y);
      }
    }
    if (points.empty() || points.back()[0] != x || points.back()[1] != y)
    {
      points.push_back({ x, y });
    }
    s += seed ? 2.0 + 2.0 * random.Next() : 2.0;
  }
  return points;
}

// The largest turn between the chords of the 5 px before and after any point: the measure of
// "no turn over 30 degrees within any 10 px window".
double LargestTurnIn10Pixels(const pvg::Polyline2& points)
{
  std::vector<double> cumulative(points.size(), 0.0);
  for (std::size_t i = 1; i < points.size(); ++i)
  {
    cumulative[i] = cumulative[i - 1] + Distance(points[i - 1], points[i]);
  }
  auto at = [&](double s) {
    std::size_t i = 1;
    while (i + 1 < points.size() && cumulative[i] < s)
    {
      ++i;
    }
    const double len = cumulative[i] - cumulative[i - 1];
    const double t = len > 0.0 ? std::clamp((s - cumulative[i - 1]) / len, 0.0, 1.0) : 0.0;
    return pvg::Point2{ points[i - 1][0] + t * (points[i][0] - points[i - 1][0]),
                        points[i - 1][1] + t * (points[i][1] - points[i - 1][1]) };
  };
  double largest = 0.0;
  for (double s = 5.0; s + 5.0 <= cumulative.back(); s += 0.5)
  {
    const pvg::Point2 a = at(s - 5.0), b = at(s), c = at(s + 5.0);
    const double ux = b[0] - a[0], uy = b[1] - a[1], vx = c[0] - b[0], vy = c[1] - b[1];
    const double cosTurn = (ux * vx + uy * vy) / (std::hypot(ux, uy) * std::hypot(vx, vy));
    largest = std::max(largest, std::acos(std::clamp(cosTurn, -1.0, 1.0)) * 180.0 / Pi);
  }
  return largest;
}
}

TEST(StrokeGeometry, EndCornersAsHandsDrawThem)
{
  // Corners of 60, 90, 120 and 160 degrees with tails from a 12 px hook to a 110 px "L" leg
  // (the case: a vertical line, then 64 px to the side), drawn exactly.
  for (double turn : { 60.0, 90.0, 120.0, 160.0 })
  {
    for (double tail : { 12.0, 20.0, 64.0, 110.0 })
    {
      const pvg::Polyline2 stroke = HandCorner(turn, 300.0, tail);
      const pvg::EndCorner corner = pvg::DetectEndCorner(stroke);
      ASSERT_TRUE(corner.Found) << turn << " degrees, tail " << tail << " px";
      EXPECT_NEAR(corner.TurnDegrees, turn, 1.0);
      EXPECT_NEAR(corner.TailPixels, tail, 1.0);
      EXPECT_NEAR(stroke[corner.Index][1], 400.0, 2.0) << "the corner is where the body ends";
      const double a = turn * Pi / 180.0;
      EXPECT_GT(corner.TailDirection[0] * std::sin(a) + corner.TailDirection[1] * std::cos(a),
                0.99);
    }
  }
}

TEST(StrokeGeometry, JitteredEndCornersAreFound)
{
  // The same gestures with a trembling hand and whole-pixel positions, 25 hands each.
  for (double turn : { 60.0, 90.0, 120.0, 160.0 })
  {
    for (double tail : { 15.0, 64.0, 110.0 })
    {
      int found = 0;
      for (unsigned seed = 1; seed <= 25; ++seed)
      {
        const pvg::EndCorner corner = pvg::DetectEndCorner(HandCorner(turn, 250.0, tail, seed));
        if (corner.Found && std::abs(corner.TailPixels - tail) < 6.0)
        {
          ++found;
        }
      }
      EXPECT_EQ(found, 25) << turn << " degrees, tail " << tail << " px";
    }
  }
}

TEST(StrokeGeometry, SmoothAndWobblyStrokesAreCuts)
{
  std::vector<pvg::Polyline2> strokes;
  // Straight and gently bent cuts, exact and trembling (without whole-pixel rounding, which
  // alone can turn 5 px chords by more than 30 degrees; those are checked below).
  for (unsigned seed = 0; seed <= 10; ++seed)
  {
    strokes.push_back(HandCorner(0.0, 250.0, 100.0, seed, false));
    strokes.push_back(HandCorner(20.0, 250.0, 64.0, seed, false)); // a kink under 30 degrees
  }
  // An arc of radius 20 px turns 28.6 degrees in every 10 px; the stroke's end bends by 90
  // degrees over 40 px; a wave of amplitude 3 px and wavelength 60 px.
  pvg::Polyline2 arc, bend, wave;
  for (double s = 0.0; s <= 100.0; s += 1.0)
  {
    arc.push_back({ 20.0 * std::cos(s / 20.0), 20.0 * std::sin(s / 20.0) });
  }
  for (double y = 0.0; y <= 200.0; y += 2.0)
  {
    bend.push_back({ 0.0, y });
  }
  for (double s = 2.0; s <= 40.0; s += 2.0)
  {
    const double a = s / 40.0 * Pi / 2.0, r = 80.0 / Pi;
    bend.push_back({ r - r * std::cos(a), 200.0 + r * std::sin(a) });
  }
  for (double x = 0.0; x <= 400.0; x += 2.0)
  {
    wave.push_back({ x, 3.0 * std::sin(2.0 * Pi * x / 60.0) });
  }
  strokes.push_back(arc);
  strokes.push_back(bend);
  strokes.push_back(wave);
  for (std::size_t i = 0; i < strokes.size(); ++i)
  {
    ASSERT_LE(LargestTurnIn10Pixels(strokes[i]), 30.0) << "stroke " << i << " is not wobbly only";
    const pvg::EndCorner corner = pvg::DetectEndCorner(strokes[i]);
    EXPECT_FALSE(corner.Found) << "stroke " << i << ": a corner of " << corner.TurnDegrees
                               << " degrees";
  }
  // As the window system reports them (whole pixels): still cuts, and so is a 30 degree kink.
  for (unsigned seed = 1; seed <= 25; ++seed)
  {
    for (double turn : { 0.0, 20.0, 30.0 })
    {
      const pvg::EndCorner corner = pvg::DetectEndCorner(HandCorner(turn, 250.0, 64.0, seed));
      EXPECT_FALSE(corner.Found) << turn << " degrees, hand " << seed << ": " << corner.TurnDegrees;
    }
  }
}

TEST(StrokeGeometry, EndCornersOnlyNearTheEnd)
{
  // A right angle 200 px before the end is a bend of the cut, not the gesture; so is one in the
  // first half of the stroke; a tail of 5 px is the hand's last twitch.
  EXPECT_FALSE(pvg::DetectEndCorner(HandCorner(90.0, 300.0, 200.0)).Found);
  EXPECT_FALSE(pvg::DetectEndCorner(HandCorner(90.0, 60.0, 80.0)).Found);
  EXPECT_FALSE(pvg::DetectEndCorner(HandCorner(90.0, 300.0, 5.0)).Found);
  // Options move those limits.
  pvg::EndCornerOptions longer;
  longer.MaxTailPixels = 250.0;
  EXPECT_TRUE(pvg::DetectEndCorner(HandCorner(90.0, 300.0, 200.0), longer).Found);
  EXPECT_FALSE(pvg::DetectEndCorner({ { 0, 0 }, { 1, 1 } }).Found);
}
