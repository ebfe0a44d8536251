// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgKnifeTestSupport.h"

#include "pvgCuttingTestMeshes.h"
#include "pvgDataLocator.h"
#include "pvgKnifePath.h"
#include "pvgMeshCut.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pvg
{
namespace test
{
void Gestures::Add(KnifeEventType type, KnifeButton button, double x, double y)
{
  KnifeEvent e;
  e.T = std::round(this->Time * 1000.0) / 1000.0; // milliseconds, as a recorder keeps them
  e.Type = type;
  e.Button = type == KnifeEventType::Move ? KnifeButton::None : button;
  e.X = std::round(x * 100.0) / 100.0;
  e.Y = std::round(y * 100.0) / 100.0;
  this->Script.Events.push_back(e);
  this->Time += this->Step;
}

void Gestures::Click(double x, double y)
{
  this->Add(KnifeEventType::Press, KnifeButton::Left, x, y);
  this->Add(KnifeEventType::Release, KnifeButton::Left, x, y);
}

void Gestures::Drag(KnifeButton button, double x0, double y0, double x1, double y1, double pixels,
                    double hold)
{
  this->Add(KnifeEventType::Press, button, x0, y0);
  this->Time += hold;
  const int n = std::max(1, static_cast<int>(std::ceil(std::hypot(x1 - x0, y1 - y0) / pixels)));
  for (int k = 1; k <= n; ++k)
  {
    this->Add(KnifeEventType::Move, KnifeButton::None, x0 + (x1 - x0) * k / n,
              y0 + (y1 - y0) * k / n);
  }
  this->Add(KnifeEventType::Release, button, x1, y1);
}

void Gestures::DragPauseDrag(double x0, double y0, double x1, double y1, double x2, double y2,
                             double pause, double pixels)
{
  this->Add(KnifeEventType::Press, KnifeButton::Left, x0, y0);
  int n = std::max(1, static_cast<int>(std::ceil(std::hypot(x1 - x0, y1 - y0) / pixels)));
  for (int k = 1; k <= n; ++k)
  {
    this->Add(KnifeEventType::Move, KnifeButton::None, x0 + (x1 - x0) * k / n,
              y0 + (y1 - y0) * k / n);
  }
  this->Time += pause;
  n = std::max(1, static_cast<int>(std::ceil(std::hypot(x2 - x1, y2 - y1) / pixels)));
  for (int k = 1; k <= n; ++k)
  {
    this->Add(KnifeEventType::Move, KnifeButton::None, x1 + (x2 - x1) * k / n,
              y1 + (y2 - y1) * k / n);
  }
  this->Add(KnifeEventType::Release, KnifeButton::Left, x2, y2);
}

IndexedMesh ScenarioSphere()
{
  return Sphere(1.0, 48, 96);
}

Camera ScenarioCamera()
{
  return TopCamera({ 0, 0, 0 }, 1.5);
}

Point2 Display(const Camera& camera, const Vec3& world)
{
  const auto d = CameraFrame(camera).Project(world);
  return { d[0], d[1] };
}

namespace
{
/// Click at a point of the sphere's front, turn the view 90 degrees about its up (a right
/// drag of -270 pixels: azimuth +90), then drag the blade `length` along its y (to the right).
KnifeScript SphereScript(double px, double py, double length, double pause = 0.0,
                         double motion = 0.0, double stopAt = -1.0)
{
  const Camera camera = ScenarioCamera();
  const Vec3 front{ px, py, std::sqrt(std::max(0.0, 1.0 - px * px - py * py)) };
  Gestures g(camera);
  const Point2 click = Display(camera, front);
  g.Click(click[0], click[1]);
  g.Wait(0.3);
  g.Drag(KnifeButton::Right, 300, 300, 30, 300, 10.0);
  g.Wait(0.3);
  const Camera turned = RotateView(camera, -270.0, 0.0);
  const Point2 start = Display(turned, front);
  const double pixels = 300.0 / 1.5; // display pixels per world unit
  if (pause > 0.0)
  {
    const double x1 = start[0] + stopAt * pixels;
    g.DragPauseDrag(start[0], start[1], x1, start[1], x1 + motion * pixels, start[1], pause);
  }
  else
  {
    g.Drag(KnifeButton::Left, start[0], start[1], start[0] + length * pixels, start[1]);
  }
  return g.Script;
}
}

KnifeScript ViewSliceScript(const Camera& camera, const Vec3& front, double length,
                            double pause, double motion, double stopAt)
{
  Gestures g(camera);
  const Point2 click = Display(camera, front);
  g.Click(click[0], click[1]);
  g.Wait(0.3);
  const double w = camera.WindowSize[0], h = camera.WindowSize[1];
  // A right drag of -0.45 w pixels: azimuth +90 degrees (VTK's trackball: -200 dx / w).
  g.Drag(KnifeButton::Right, 0.5 * w, 0.5 * h, 0.05 * w, 0.5 * h, 10.0);
  g.Wait(0.3);
  const Camera turned = RotateView(camera, -0.45 * w, 0.0);
  const Point2 start = Display(turned, front);
  const double pixels = 0.5 * h / camera.ParallelScale; // display pixels per world unit
  if (pause > 0.0)
  {
    const double x1 = start[0] + stopAt * pixels;
    g.DragPauseDrag(start[0], start[1], x1, start[1], x1 + motion * pixels, start[1], pause);
  }
  else
  {
    g.Drag(KnifeButton::Left, start[0], start[1], start[0] + length * pixels, start[1]);
  }
  return g.Script;
}

IndexedMesh KiwiEllipsoid(double ax, double ay, double az)
{
  IndexedMesh mesh = Sphere(1.0, 48, 96);
  for (Vec3& p : mesh.Points)
  {
    p = { ax * p[0], ay * p[1], az * p[2] };
  }
  return mesh;
}

KnifeScript SpherePeelScript(double r, double length)
{
  const double px = 0.75 - r;
  return SphereScript(px, std::sqrt(0.75 * 0.75 - px * px), length);
}

KnifeScript SphereSliceScript()
{
  return SphereScript(0.4, 0.6, 2.5);
}

KnifeScript SphereFlapScript(double pause, double motion)
{
  if (pause <= 0.0)
  {
    return SphereScript(0.4, 0.6, 0.8); // the same drag to the same stop, no pause
  }
  return SphereScript(0.4, 0.6, 0.0, pause, motion, 0.8);
}

IndexedMesh LoadPepper()
{
  const std::string path = FindDataFile("pepper.ply");
  if (path.empty())
  {
    return IndexedMesh();
  }
  IndexedMesh mesh = ReadPLY(path);
  return CloseHoles(mesh, path);
}

KnifeScript PepperPeelScript(const IndexedMesh& pepper, double fraction, double length)
{
  double lo[3], hi[3];
  for (int k = 0; k < 3; ++k)
  {
    lo[k] = std::numeric_limits<double>::infinity();
    hi[k] = -lo[k];
  }
  for (const Vec3& p : pepper.Points)
  {
    for (int k = 0; k < 3; ++k)
    {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  }
  const Vec3 centre{ 0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2]) };
  const double size = std::max({ hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2] });
  const Camera camera = TopCamera(centre, 0.75 * size);
  // Scan the view for the click whose knife lies nearest `fraction` of the foreground's height
  // under the outline, in skin-peel mode.
  double best = std::numeric_limits<double>::infinity();
  Vec3 bestPoint{ 0, 0, 0 };
  KnifePathOptions options;
  for (int y = 30; y < 600; y += 30)
  {
    for (int x = 30; x < 600; x += 15)
    {
      const auto hit = PickMesh(pepper, camera, x, y);
      if (!hit)
      {
        continue;
      }
      const KnifePath path(pepper, ClickFrame(camera, *hit), options);
      if (path.Mode() != KnifeMode::SkinPeel)
      {
        continue;
      }
      const double score = std::abs(path.Radius() - fraction * size);
      if (score < best)
      {
        best = score;
        bestPoint = *hit;
      }
    }
  }
  Gestures g(camera);
  const Point2 click = Display(camera, bestPoint);
  g.Click(click[0], click[1]);
  g.Wait(0.3);
  g.Drag(KnifeButton::Right, 300, 300, 30, 300, 10.0);
  g.Wait(0.3);
  const Camera turned = RotateView(camera, -270.0, 0.0);
  const Point2 start = Display(turned, bestPoint);
  const double pixels = 300.0 / (0.75 * size);
  g.Drag(KnifeButton::Left, start[0], start[1], start[0] + length * size * pixels, start[1]);
  return g.Script;
}

bool LineMeetsMesh(const IndexedMesh& mesh, const KnifeFrame& frame, double y, double z)
{
  for (const auto& t : mesh.Triangles)
  {
    double u[3], w[3];
    for (int c = 0; c < 3; ++c)
    {
      const Vec3 l = frame.ToLocal(mesh.Points[t[c]]);
      u[c] = l[1] - y;
      w[c] = l[2] - z;
    }
    const double a = u[0] * w[1] - u[1] * w[0];
    const double b = u[1] * w[2] - u[2] * w[1];
    const double c = u[2] * w[0] - u[0] * w[2];
    if ((a >= 0 && b >= 0 && c >= 0) || (a <= 0 && b <= 0 && c <= 0))
    {
      if (a != 0 || b != 0 || c != 0)
      {
        return true;
      }
    }
  }
  return false;
}

double LayerThickness(const IndexedMesh& piece, const KnifeFrame& frame, const Point2& p,
                      const Point2& n, double reach)
{
  double thickness = 0.0;
  for (int k = 1; k <= 200; ++k)
  {
    const double d = reach * k / 200.0;
    if (LineMeetsMesh(piece, frame, p[0] + d * n[0], p[1] + d * n[1]))
    {
      thickness = d;
    }
  }
  return thickness;
}

double VolumeOverArea(const IndexedMesh& mesh)
{
  double area = 0.0;
  for (const auto& t : mesh.Triangles)
  {
    area += 0.5 *
      Norm(Cross(Sub(mesh.Points[t[1]], mesh.Points[t[0]]),
                 Sub(mesh.Points[t[2]], mesh.Points[t[0]])));
  }
  return MeshVolume(mesh) / area;
}
}
}
