// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The knife's path: modes, contour following, finishing rule, swept surface (pvgKnifePath.h).
#include "pvgKnifePath.h"

#include "pvgError.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pvg
{
namespace
{
const double Pi = 3.14159265358979323846;

Point2 Plus(const Point2& a, const Point2& b, double s = 1.0)
{
  return { a[0] + s * b[0], a[1] + s * b[1] };
}

double Distance(const Point2& a, const Point2& b)
{
  return std::hypot(a[0] - b[0], a[1] - b[1]);
}

Point2 Unit(const Point2& a)
{
  const double n = std::hypot(a[0], a[1]);
  return n > 0 ? Point2{ a[0] / n, a[1] / n } : Point2{ 1.0, 0.0 };
}

/// Direction in which a polyline leaves its end, from a point at least `reach` back.
Point2 EndDirection(const Polyline2& path, bool atStart, double reach)
{
  const std::size_t n = path.size();
  const Point2& end = atStart ? path.front() : path.back();
  Point2 from = atStart ? path[1] : path[n - 2];
  for (std::size_t k = 1; k < n; ++k)
  {
    from = atStart ? path[k] : path[n - 1 - k];
    if (Distance(from, end) >= reach)
    {
      break;
    }
  }
  return Unit({ end[0] - from[0], end[1] - from[1] });
}
}

const char* KnifeModeName(KnifeMode mode)
{
  return mode == KnifeMode::SkinPeel ? "skin-peel" : "normal";
}

KnifePath::KnifePath(const IndexedMesh& model, const KnifeFrame& frame,
                     const KnifePathOptions& options)
  : Options(options)
  , KnifeFrameValue(frame)
  , Picture(model, frame, options.Image)
{
  this->XMin = std::numeric_limits<double>::infinity();
  this->XMax = -this->XMin;
  for (const Vec3& p : model.Points)
  {
    const double x = Dot(Sub(p, frame.Origin), frame.X);
    this->XMin = std::min(this->XMin, x);
    this->XMax = std::max(this->XMax, x);
  }
  this->Points.push_back({ 0.0, 0.0 });

  // Step 3: the bounds of the foreground run that holds the blade, in the knife's column.
  const KnifeImage& image = this->Picture;
  const double pixel = image.PixelSize();
  const int i = static_cast<int>(std::lround(-image.U(0) / pixel));
  int j = static_cast<int>(std::lround(-image.W(0) / pixel));
  // The blade lies on the model's surface: its own pixel may be just outside the rasterised
  // foreground; take the nearest foreground pixel within two.
  int found = -1;
  for (int d = 0; d <= 2 && found < 0; ++d)
  {
    for (int s : { j - d, j + d })
    {
      if (found < 0 && i >= 0 && i < image.Width() && s >= 0 && s < image.Height() &&
          image.Foreground(i, s))
      {
        found = s;
      }
    }
  }
  if (found < 0)
  {
    return; // the blade is outside the model's image: normal mode, r = 0
  }
  j = found;
  int top = j, bottom = j;
  while (top + 1 < image.Height() && image.Foreground(i, top + 1))
  {
    ++top;
  }
  while (bottom - 1 >= 0 && image.Foreground(i, bottom - 1))
  {
    --bottom;
  }
  const double upper = image.W(top) + 0.5 * pixel;
  const double lower = image.W(bottom) - 0.5 * pixel;
  const double up = std::max(upper, 0.0), down = std::max(-lower, 0.0);
  this->Side = up <= down ? 1 : -1;
  this->R = std::min(up, down);
  // Below two pixels the image cannot resolve a layer; above the threshold it is no peel.
  if (this->R >= 2.0 * pixel && this->R <= this->Options.PeelFraction * (upper - lower))
  {
    this->PathMode = KnifeMode::SkinPeel;
  }
}

double KnifePath::Field(const Point2& p) const
{
  // The outline lies half a pixel beyond the last foreground pixel centre.
  return this->Picture.SampleDistance(p[0], p[1]) - 0.5 * this->Picture.PixelSize() - this->R;
}

Point2 KnifePath::ProjectOntoOutline(Point2 p) const
{
  const double h = 0.5 * this->Picture.PixelSize();
  for (int iteration = 0; iteration < 4; ++iteration)
  {
    const double f = this->Field(p);
    const double gx = (this->Field({ p[0] + h, p[1] }) - this->Field({ p[0] - h, p[1] })) / (2 * h);
    const double gy = (this->Field({ p[0], p[1] + h }) - this->Field({ p[0], p[1] - h })) / (2 * h);
    const double g2 = gx * gx + gy * gy;
    if (g2 < 1e-6)
    {
      break;
    }
    p = { p[0] - f * gx / g2, p[1] - f * gy / g2 };
    if (std::abs(f) < 1e-3 * h)
    {
      break;
    }
  }
  return p;
}

void KnifePath::AdvanceTo(double distance)
{
  const double pixel = this->Picture.PixelSize();
  const double step = std::max(this->Options.StepPixels, 0.05) * pixel;
  const auto e = this->Picture.Extent();
  // Nothing is gained beyond a few image diagonals: the finishing rule takes over there.
  distance = std::min(distance, 4.0 * std::hypot(e[1] - e[0], e[3] - e[2]));
  while (this->Length < distance - 1e-12 * pixel)
  {
    const double h = std::min(step, distance - this->Length);
    const Point2 p = this->Points.back();
    Point2 q = Plus(p, this->Heading, h);
    if (this->PathMode == KnifeMode::SkinPeel)
    {
      if (!this->Following && this->Field(q) >= 0.0)
      {
        this->Following = true; // the blade touches the eroded outline
      }
      if (this->Following)
      {
        q = this->ProjectOntoOutline(q);
      }
    }
    const double d = Distance(p, q);
    if (d < 0.05 * h)
    {
      break; // stuck (a corner of the eroded outline): the blade stops
    }
    if (this->Following)
    {
      this->Heading = Unit({ q[0] - p[0], q[1] - p[1] });
    }
    this->Length += d;
    this->Points.push_back(q);
  }
}

Polyline2 KnifePath::Finished(bool* straight) const
{
  Polyline2 path = this->Points;
  if (straight)
  {
    *straight = true;
  }
  if (this->PathMode == KnifeMode::Normal)
  {
    return path; // straight ahead, extended past the model by CuttingSurface
  }
  const KnifeImage& image = this->Picture;
  const double step = 0.5 * image.PixelSize();
  const Point2 blade = path.back();
  const Point2 t = this->Heading;
  // Straight ahead, if the blade leaves the model within FinishReach * r.
  for (double s = step; s <= this->Options.FinishReach * this->R + 1e-12; s += step)
  {
    const Point2 q = Plus(blade, t, s);
    if (!image.InForeground(q[0], q[1]))
    {
      path.push_back(q);
      return path;
    }
  }
  if (straight)
  {
    *straight = false;
  }
  // Otherwise an arc of radius r turning towards the outline (the side where the field
  // falls), then straight on along its end.
  const double h = step;
  const double gx =
    (this->Field({ blade[0] + h, blade[1] }) - this->Field({ blade[0] - h, blade[1] }));
  const double gy =
    (this->Field({ blade[0], blade[1] + h }) - this->Field({ blade[0], blade[1] - h }));
  Point2 perpendicular{ -t[1], t[0] };
  const double towardsOutline = -(gx * perpendicular[0] + gy * perpendicular[1]);
  if (towardsOutline < 0.0 || (gx == 0.0 && gy == 0.0 && perpendicular[1] * this->Side < 0.0))
  {
    perpendicular = { t[1], -t[0] };
  }
  const Point2 centre = Plus(blade, perpendicular, this->R);
  const int steps = std::max(8, static_cast<int>(std::ceil(0.5 * Pi * this->R / step)));
  for (int k = 1; k <= steps; ++k)
  {
    const double phi = 0.5 * Pi * k / steps;
    const Point2 q =
      Plus(Plus(centre, perpendicular, -this->R * std::cos(phi)), t, this->R * std::sin(phi));
    path.push_back(q);
    if (!image.InForeground(q[0], q[1]))
    {
      return path;
    }
  }
  // Straight on along the arc's end until the blade is out of the model's image.
  const Point2 end = path.back();
  for (double s = step;; s += step)
  {
    const Point2 q = Plus(end, perpendicular, s);
    const auto e = image.Extent();
    if (!image.InForeground(q[0], q[1]) || q[0] < e[0] || q[0] > e[1] || q[1] < e[2] || q[1] > e[3])
    {
      path.push_back(q);
      return path;
    }
  }
}

Point2 KnifePath::PointAt(const Polyline2& path, double s)
{
  for (std::size_t k = 1; k < path.size(); ++k)
  {
    const double d = Distance(path[k - 1], path[k]);
    if (s <= d && d > 0)
    {
      return Plus(path[k - 1], { path[k][0] - path[k - 1][0], path[k][1] - path[k - 1][1] }, s / d);
    }
    s -= d;
  }
  return path.back();
}

IndexedMesh KnifePath::CuttingSurface(const Polyline2& finished, Polyline2* swept) const
{
  const KnifeImage& image = this->Picture;
  const double pixel = image.PixelSize();
  Polyline2 path;
  for (const Point2& p : finished)
  {
    if (path.empty() || Distance(path.back(), p) > 1e-9 * pixel)
    {
      path.push_back(p);
    }
  }
  if (path.size() < 2)
  {
    path.push_back(Plus(path.front(), this->Heading, pixel));
  }
  const Point2 startDirection = EndDirection(path, true, 2.0 * pixel);
  const Point2 endDirection = EndDirection(path, false, 2.0 * pixel);
  path = ResampleEvenly(path, std::max(this->Options.SurfacePixels, 0.5) * pixel, false);
  if (path.size() < 2)
  {
    path = { finished.front(), finished.back() };
  }
  const auto e = image.Extent();
  const double reach = 2.0 * std::hypot(e[1] - e[0], e[3] - e[2]);
  path.insert(path.begin(), Plus(path.front(), startDirection, reach));
  path.push_back(Plus(path.back(), endDirection, reach));
  if (SelfIntersects(path, false))
  {
    throw InputError("knife: the blade's path crosses itself (a cut must not meet itself)");
  }
  if (swept)
  {
    *swept = path;
  }

  const double margin = 0.1 * (this->XMax - this->XMin) + 2.0 * pixel;
  const double x0 = this->XMin - margin, x1 = this->XMax + margin;
  const int segments = std::max(this->Options.XSegments, 1);
  const int n = static_cast<int>(path.size());
  IndexedMesh surface;
  surface.Points.reserve(std::size_t(n) * (segments + 1));
  for (const Point2& p : path)
  {
    for (int k = 0; k <= segments; ++k)
    {
      surface.Points.push_back(
        this->KnifeFrameValue.ToWorld(x0 + (x1 - x0) * k / segments, p[0], p[1]));
    }
  }
  const int stride = segments + 1;
  for (int i = 0; i + 1 < n; ++i)
  {
    for (int k = 0; k < segments; ++k)
    {
      const int a = i * stride + k, b = a + 1, c = a + stride, d = c + 1;
      // (P_i^k, P_i^k+1, P_i+1^k) and (P_i^k+1, P_i+1^k+1, P_i+1^k): normals along X × t.
      surface.Triangles.push_back({ a, b, c });
      surface.Triangles.push_back({ b, d, c });
    }
  }
  surface.Patches.assign(surface.Triangles.size(), CapPatch);
  return surface;
}
}
