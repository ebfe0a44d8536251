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
  return Normalized({ d[0] * p[0] + d[3] * p[1] + d[6] * p[2], d[1] * p[0] + d[4] * p[1] + d[7] * p[2],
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
  const double pi = 3.14159265358979323846;
  // The sphere fits the smaller of the window's two angular extents.
  const double halfVertical = viewAngle * pi / 360.0;
  const double aspect = static_cast<double>(width) / std::max(1, height);
  const double halfSmallest = aspect >= 1.0 ? halfVertical : std::atan(std::tan(halfVertical) * aspect);
  const double distance = std::max(radius, 1e-6) / std::sin(halfSmallest);

  Camera camera;
  const Vec3 toward = ToWorld(direction, spec.Toward);
  camera.FocalPoint = center;
  camera.Position = Add(center, Scale(toward, distance));
  camera.ViewUp = ToWorld(direction, spec.Up);
  camera.ViewAngle = viewAngle;
  camera.ParallelScale = radius;
  camera.ClippingRange = { std::max(distance - 1.5 * radius, 1e-3 * distance), distance + 1.5 * radius };
  camera.WindowSize = { width, height };
  return camera;
}
}
