// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgSketchStrokes.h"

#include <cmath>

namespace pvg
{
namespace sketchtest
{
Camera ViewFrom(const Vec3& eye, const Vec3& up, bool perspective)
{
  Camera camera;
  camera.Position = Scale(Normalized(eye), 5.0);
  camera.FocalPoint = { 0.0, 0.0, 0.0 };
  camera.ViewUp = up;
  camera.ParallelProjection = !perspective;
  camera.ParallelScale = 1.2;
  camera.ViewAngle = 2.0 * std::atan(1.2 / 5.0) * 180.0 / M_PI;
  camera.ClippingRange = { 0.1, 20.0 };
  camera.WindowSize = { 600, 600 };
  return camera;
}

Camera Front()
{
  return ViewFrom({ 0.0, 0.0, 1.0 });
}
Camera Side()
{
  return ViewFrom({ 1.0, 0.0, 0.0 });
}

Stroke Project(const Camera& camera, const std::vector<Vec3>& points, bool closed)
{
  const CameraFrame frame(camera);
  Stroke stroke;
  stroke.Camera = camera;
  stroke.Closed = closed;
  for (const Vec3& p : points)
  {
    const auto screen = frame.Project(p);
    stroke.Points.push_back(
      { std::round(screen[0] * 10.0) / 10.0, std::round(screen[1] * 10.0) / 10.0 });
  }
  return stroke;
}

Stroke Ellipse(const Camera& camera, const Vec3& centre, double right, double up, int points)
{
  const CameraFrame frame(camera);
  std::vector<Vec3> world;
  for (int i = 0; i < points; ++i)
  {
    const double a = 2.0 * M_PI * i / points;
    world.push_back(Add(
      centre, Add(Scale(frame.Right(), right * std::cos(a)), Scale(frame.Up(), up * std::sin(a)))));
  }
  return Project(camera, world, true);
}

Stroke Circle(const Camera& camera, const Vec3& centre, double radius, int points)
{
  return Ellipse(camera, centre, radius, radius, points);
}

namespace
{
SketchOperation Op(const std::string& name)
{
  SketchOperation op;
  op.Op = name;
  return op;
}

SketchOperation CreateSphere(double radius)
{
  SketchOperation op = Op("create");
  op.Strokes = { Circle(Front(), { 0.0, 0.0, 0.0 }, radius) };
  return op;
}
}

SketchScript TorusScript(int size, bool perspective)
{
  const Camera camera = ViewFrom({ 0.0, 0.0, 1.0 }, { 0.0, 1.0, 0.0 }, perspective);
  SketchScript script;
  script.Size = size;
  SketchOperation op = Op("create");
  op.Strokes = { Circle(camera, { 0, 0, 0 }, 0.7), Circle(camera, { 0, 0, 0 }, 0.3) };
  script.Operations.push_back(op);
  return script;
}

SketchScript HollowSphereScript(int size, double radius, double cornerDegrees)
{
  SketchScript script;
  script.Size = size;
  script.Operations.push_back(CreateSphere(radius));
  // Deactivate the +x half: down the middle, then a tail of 64 px turning by cornerDegrees
  // towards +x (90: an "L", 150: a hook back up).
  SketchOperation deactivate = Op("deactivate");
  std::vector<Vec3> line;
  for (int i = 0; i <= 40; ++i)
  {
    line.push_back({ 0.0, 1.1 - 2.2 * i / 40.0, 0.0 });
  }
  const double turn = cornerDegrees * M_PI / 180.0, tail = 64.0 / 250.0;
  for (int i = 1; i <= 8; ++i)
  {
    line.push_back(
      { std::sin(turn) * tail * i / 8.0, -1.1 - std::cos(turn) * tail * i / 8.0, 0.0 });
  }
  deactivate.First = Project(Front(), line, false);
  script.Operations.push_back(deactivate);
  // A contour on the cut face (seen from +x), then a loop around it seen from the front.
  const double r = radius / 0.6;
  SketchOperation loop = Op("extrude");
  loop.First = Circle(Side(), { 0, 0, 0 }, 0.3 * r);
  loop.Second = Ellipse(Front(), { 0, 0, 0 }, 0.3 * r, 0.36 * r);
  script.Operations.push_back(loop);
  script.Operations.push_back(Op("reactivate"));
  return script;
}

SketchScript TubeScript(int size)
{
  SketchScript script;
  script.Size = size;
  script.Operations.push_back(CreateSphere(0.6));
  SketchOperation sweep = Op("sweep");
  sweep.Strokes = { Circle(Front(), { 0, 0, 0 }, 0.25), Circle(Front(), { 0, 0, 0 }, 0.15) };
  std::vector<Vec3> path;
  for (int i = 0; i <= 40; ++i)
  {
    path.push_back({ 0.0, 0.0, 0.6 - 1.5 * i / 40.0 });
  }
  sweep.First = Project(Side(), path, false);
  script.Operations.push_back(sweep);
  return script;
}

SketchScript ExtrudeScript(int size, bool dig, double depth, bool pierce)
{
  SketchScript script;
  script.Size = size;
  script.Operations.push_back(CreateSphere(0.5));
  SketchOperation extrude = Op("extrude");
  extrude.First = Circle(Front(), { 0, 0, 0 }, 0.15);
  const double z0 = std::sqrt(0.25 - 0.15 * 0.15);
  const double s = dig ? -1.0 : 1.0;
  std::vector<Vec3> silhouette;
  for (int i = 0; i <= 32; ++i)
  {
    // Half an ellipse from (y -0.15) out to depth and back to (y +0.15).
    const double a = M_PI * i / 32.0;
    silhouette.push_back({ 0.0, -0.15 * std::cos(a), z0 + s * depth * std::sin(a) });
  }
  extrude.Second = Project(Side(), silhouette, false);
  extrude.Pierce = pierce;
  script.Operations.push_back(extrude);
  return script;
}

SketchScript CutScript(int size)
{
  SketchScript script;
  script.Size = size;
  script.Operations.push_back(CreateSphere(0.6));
  SketchOperation cut = Op("cut");
  // Upwards through x = 0.2: the left (x < 0.2) is removed.
  cut.First = Project(Front(), { { 0.2, -1.0, 0.0 }, { 0.2, 0.0, 0.0 }, { 0.2, 1.0, 0.0 } }, false);
  script.Operations.push_back(cut);
  return script;
}
}
}
