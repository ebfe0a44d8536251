// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgAnatomicalView.h"

#include "pvgError.h"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace pvg
{
namespace
{
struct ViewSpec
{
  AnatomicalView View;
  const char* Name;
  Vec3 Toward; ///< where the camera stands, in LPS patient space
  Vec3 Up;     ///< screen up, in LPS patient space
};

// LPS: +x patient left, +y posterior, +z superior.
const ViewSpec Views[] = {
  { AnatomicalView::Left, "left", { 1, 0, 0 }, { 0, 0, 1 } },
  { AnatomicalView::Right, "right", { -1, 0, 0 }, { 0, 0, 1 } },
  { AnatomicalView::Anterior, "anterior", { 0, -1, 0 }, { 0, 0, 1 } },
  { AnatomicalView::Posterior, "posterior", { 0, 1, 0 }, { 0, 0, 1 } },
  { AnatomicalView::Superior, "superior", { 0, 0, 1 }, { 0, -1, 0 } },
  { AnatomicalView::Inferior, "inferior", { 0, 0, -1 }, { 0, -1, 0 } },
};

const ViewSpec& Spec(AnatomicalView view)
{
  for (const ViewSpec& spec : Views)
  {
    if (spec.View == view)
    {
      return spec;
    }
  }
  return Views[0];
}

// World direction of a patient direction: D^T p.
Vec3 ToWorld(const Direction3& d, const Vec3& p)
{
  return Normalized({ d[0] * p[0] + d[3] * p[1] + d[6] * p[2],
                      d[1] * p[0] + d[4] * p[1] + d[7] * p[2],
                      d[2] * p[0] + d[5] * p[1] + d[8] * p[2] });
}
}

AnatomicalView ParseAnatomicalView(const std::string& name)
{
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const ViewSpec& spec : Views)
  {
    if (lower == spec.Name)
    {
      return spec.View;
    }
  }
  throw InputError("unknown view '" + name +
                   "' (use left, right, anterior, posterior, superior or inferior)");
}

std::string AnatomicalViewName(AnatomicalView view)
{
  return Spec(view).Name;
}

std::vector<std::string> AnatomicalViewNames()
{
  std::vector<std::string> names;
  for (const ViewSpec& spec : Views)
  {
    names.emplace_back(spec.Name);
  }
  return names;
}

Camera AnatomicalCamera(AnatomicalView view, const double bounds[6], const Direction3& direction,
                        int width, int height, double viewAngle)
{
  const ViewSpec& spec = Spec(view);
  const Vec3 center{ 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
                     0.5 * (bounds[4] + bounds[5]) };
  const double radius = 0.5 *
    std::sqrt(std::pow(bounds[1] - bounds[0], 2) + std::pow(bounds[3] - bounds[2], 2) +
              std::pow(bounds[5] - bounds[4], 2));
  const Vec3 toward = ToWorld(direction, spec.Toward);
  const Vec3 up = Normalized(
    Sub(ToWorld(direction, spec.Up), Scale(toward, Dot(toward, ToWorld(direction, spec.Up)))));
  const Vec3 right = Cross(Scale(toward, -1.0), up);

  // The nearest distance at which every corner of the box is inside the view, with a margin:
  // a corner at height u, across r and nearer by z needs (d - z) tan(half angle) >= |u|, and
  // (d - z) tan(half angle) aspect >= |r|.
  const double pi = 3.14159265358979323846;
  const double tanHalf = std::tan(viewAngle * pi / 360.0);
  const double aspect = static_cast<double>(width) / std::max(1, height);
  const double margin = 1.08;
  double distance = 0.0;
  for (int c = 0; c < 8; ++c)
  {
    const Vec3 corner{ bounds[c & 1], bounds[2 + ((c >> 1) & 1)], bounds[4 + ((c >> 2) & 1)] };
    const Vec3 offset = Sub(corner, center);
    const double needed = std::max(std::abs(Dot(offset, up)) / tanHalf,
                                   std::abs(Dot(offset, right)) / (tanHalf * aspect)) *
        margin +
      Dot(offset, toward);
    distance = std::max(distance, needed);
  }
  distance = std::max(distance, 1.01 * radius + 1e-6);

  Camera camera;
  camera.FocalPoint = center;
  camera.Position = Add(center, Scale(toward, distance));
  camera.ViewUp = up;
  camera.ViewAngle = viewAngle;
  camera.ParallelScale = radius;
  camera.ClippingRange = { std::max(distance - 1.5 * radius, 1e-3 * distance),
                           distance + 1.5 * radius };
  camera.WindowSize = { width, height };
  return camera;
}
}
