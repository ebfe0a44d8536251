// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The knife frame, gestures that put it, the view's trackball rotation (see pvgKnifeFrame.h).
#include "pvgKnifeFrame.h"

#include <cmath>
#include <limits>

namespace pvg
{
namespace
{
const double Pi = 3.14159265358979323846;
}

Vec3 KnifeFrame::ToLocal(const Vec3& world) const
{
  const Vec3 d = Sub(world, this->Origin);
  return { Dot(d, this->X), Dot(d, this->Y), Dot(d, this->Z) };
}

Vec3 KnifeFrame::ToWorld(double x, double y, double z) const
{
  return Add(this->Origin, Add(Scale(this->X, x), Add(Scale(this->Y, y), Scale(this->Z, z))));
}

Vec3 Rotate(const Vec3& v, const Vec3& axis, double angle)
{
  const double c = std::cos(angle), s = std::sin(angle);
  const Vec3 k = Normalized(axis);
  return Add(Add(Scale(v, c), Scale(Cross(k, v), s)), Scale(k, Dot(k, v) * (1.0 - c)));
}

KnifeFrame ClickFrame(const Camera& camera, const Vec3& point)
{
  const CameraFrame view(camera);
  KnifeFrame frame;
  frame.Origin = point;
  frame.X = view.Up();
  frame.Y = view.ViewDirection();
  frame.Z = Normalized(Cross(frame.X, frame.Y));
  return frame;
}

KnifeFrame OrientedFrame(const Camera& camera, const Vec3& point, double dx, double dy,
                         const KnifeFrameOptions& options)
{
  KnifeFrame frame = ClickFrame(camera, point);
  const double length = std::hypot(dx, dy);
  if (length <= 0.0)
  {
    return frame;
  }
  const CameraFrame view(camera);
  // A drag along screen direction d turns the frame about the screen axis perpendicular to it,
  // in the sense that carries the view direction towards d (a trackball rolled by the mouse).
  const Vec3 drag = Normalized(Add(Scale(view.Right(), dx), Scale(view.Up(), dy)));
  const Vec3 axis = Normalized(Cross(view.ViewDirection(), drag));
  const double angle = length * options.RadiansPerPixel;
  frame.X = Normalized(Rotate(frame.X, axis, angle));
  frame.Y = Normalized(Rotate(frame.Y, axis, angle));
  frame.Z = Normalized(Cross(frame.X, frame.Y));
  return frame;
}

Camera RotateView(const Camera& camera, double dx, double dy)
{
  Camera out = camera;
  const double azimuth = -200.0 * dx / camera.WindowSize[0] * Pi / 180.0;
  const double elevation = -200.0 * dy / camera.WindowSize[1] * Pi / 180.0;
  // vtkCamera::Azimuth: the position turns about the view up through the focal point.
  Vec3 offset = Sub(out.Position, out.FocalPoint);
  offset = Rotate(offset, Normalized(out.ViewUp), azimuth);
  out.Position = Add(out.FocalPoint, offset);
  // vtkCamera::Elevation: about the cross product of the view plane normal and view up.
  const Vec3 forward = Normalized(Sub(out.FocalPoint, out.Position));
  const Vec3 axis = Normalized(Cross(Scale(forward, -1.0), out.ViewUp));
  offset = Rotate(Sub(out.Position, out.FocalPoint), axis, elevation);
  out.Position = Add(out.FocalPoint, offset);
  // OrthogonalizeViewUp.
  const Vec3 f = Normalized(Sub(out.FocalPoint, out.Position));
  Vec3 up = Sub(out.ViewUp, Scale(f, Dot(out.ViewUp, f)));
  if (Norm(up) < 1e-9)
  {
    up = Rotate(out.ViewUp, axis, elevation);
  }
  out.ViewUp = Normalized(up);
  return out;
}

std::optional<Vec3> PickMesh(const IndexedMesh& mesh, const Camera& camera, double displayX,
                             double displayY)
{
  const Ray ray = CameraFrame(camera).RayThrough(displayX, displayY);
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : mesh.Triangles)
  {
    // Möller–Trumbore ray/triangle intersection.
    const Vec3& a = mesh.Points[t[0]];
    const Vec3 e1 = Sub(mesh.Points[t[1]], a), e2 = Sub(mesh.Points[t[2]], a);
    const Vec3 p = Cross(ray.Direction, e2);
    const double det = Dot(e1, p);
    if (std::abs(det) < 1e-300)
    {
      continue;
    }
    const Vec3 s = Sub(ray.Origin, a);
    const double u = Dot(s, p) / det;
    if (u < 0.0 || u > 1.0)
    {
      continue;
    }
    const Vec3 q = Cross(s, e1);
    const double v = Dot(ray.Direction, q) / det;
    if (v < 0.0 || u + v > 1.0)
    {
      continue;
    }
    const double t2 = Dot(e2, q) / det;
    if (t2 > 0.0 && t2 < best)
    {
      best = t2;
    }
  }
  if (!std::isfinite(best))
  {
    return std::nullopt;
  }
  return Add(ray.Origin, Scale(ray.Direction, best));
}

std::array<double, 2> ScreenVector(const Camera& camera, const Vec3& point, const Vec3& direction)
{
  const CameraFrame view(camera);
  // A step of one pixel's worth keeps the perspective projection's derivative accurate.
  const double step = std::max(view.WorldPerPixel(view.Depth(point)), 1e-12);
  const auto a = view.Project(point);
  const auto b = view.Project(Add(point, Scale(direction, step)));
  return { (b[0] - a[0]) / step, (b[1] - a[1]) / step };
}

double MotionAlong(const Camera& camera, const Vec3& point, const Vec3& direction, double dx,
                   double dy)
{
  const auto s = ScreenVector(camera, point, direction);
  const double length2 = s[0] * s[0] + s[1] * s[1];
  const CameraFrame view(camera);
  const double pixelsPerWorld = 1.0 / std::max(view.WorldPerPixel(view.Depth(point)), 1e-300);
  if (std::sqrt(length2) < 1e-3 * pixelsPerWorld)
  {
    return 0.0;
  }
  return (dx * s[0] + dy * s[1]) / length2;
}
}
