// Unit tests of the 2D stroke geometry: resampling, closed/open, orientation, crossings, corners.
#include "pvgStrokeGeometry.h"

#include <gtest/gtest.h>

#include <cmath>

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
  // A long stroke to the right, then a short hook downwards: the deactivate gesture.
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
  EXPECT_GT(corner.TurnDegrees, 100.0);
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
