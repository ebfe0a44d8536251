// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgCamera.h"

#include "pvgError.h"

#include <vtkCamera.h>

#include <cmath>
#include <string>

namespace pvg
{
double Norm(const Vec3& a)
{
  return std::sqrt(Dot(a, a));
}

Vec3 Normalized(const Vec3& a)
{
  const double n = Norm(a);
  return n > 0.0 ? Scale(a, 1.0 / n) : a;
}

namespace
{
bool Finite(const Vec3& v)
{
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}
}

bool CheckCamera(const Camera& camera, std::string& field, std::string& problem)
{
  auto fail = [&](const char* f, const char* p) {
    field = f;
    problem = p;
    return false;
  };
  if (!Finite(camera.Position))
  {
    return fail("position", "must be a finite point");
  }
  if (!Finite(camera.FocalPoint))
  {
    return fail("focal_point", "must be a finite point");
  }
  if (!Finite(camera.ViewUp) || Norm(camera.ViewUp) == 0.0)
  {
    return fail("view_up", "must be a non-zero vector");
  }
  const Vec3 forward = Sub(camera.FocalPoint, camera.Position);
  if (!(Norm(forward) > 0.0))
  {
    return fail("focal_point", "coincides with the position");
  }
  if (Norm(Cross(Normalized(forward), Normalized(camera.ViewUp))) < 1e-6)
  {
    return fail("view_up", "is parallel to the view direction");
  }
  if (!camera.ParallelProjection && !(camera.ViewAngle > 0.0 && camera.ViewAngle < 180.0))
  {
    return fail("view_angle", "must lie between 0 and 180 degrees");
  }
  if (camera.ParallelProjection && !(camera.ParallelScale > 0.0))
  {
    return fail("parallel_scale", "must be positive");
  }
  if (!(camera.ClippingRange[0] > 0.0 && camera.ClippingRange[1] > camera.ClippingRange[0]))
  {
    return fail("clipping_range", "must be [near, far] with 0 < near < far");
  }
  if (camera.WindowSize[0] <= 0 || camera.WindowSize[1] <= 0 ||
      camera.WindowSize[0] > MaximumWindowSize || camera.WindowSize[1] > MaximumWindowSize)
  {
    return fail("window_size", "must be 2 pixel counts in [1, 8192]");
  }
  return true;
}

void Camera::Validate() const
{
  std::string field, problem;
  if (!CheckCamera(*this, field, problem))
  {
    throw InputError("camera." + field + " " + problem);
  }
}

void ApplyCamera(const Camera& camera, vtkCamera* target)
{
  target->SetPosition(camera.Position.data());
  target->SetFocalPoint(camera.FocalPoint.data());
  target->SetViewUp(camera.ViewUp.data());
  target->SetViewAngle(camera.ViewAngle);
  target->SetParallelProjection(camera.ParallelProjection);
  target->SetParallelScale(camera.ParallelScale);
  target->SetClippingRange(camera.ClippingRange.data());
}

Camera CameraFromVTK(vtkCamera* source, int width, int height)
{
  Camera camera;
  source->GetPosition(camera.Position.data());
  source->GetFocalPoint(camera.FocalPoint.data());
  source->GetViewUp(camera.ViewUp.data());
  camera.ViewAngle = source->GetViewAngle();
  camera.ParallelProjection = source->GetParallelProjection() != 0;
  camera.ParallelScale = source->GetParallelScale();
  source->GetClippingRange(camera.ClippingRange.data());
  camera.WindowSize = { width, height };
  return camera;
}

CameraFrame::CameraFrame(const Camera& camera)
{
  camera.Validate();
  this->EyePosition = camera.Position;
  this->Forward = Normalized(Sub(camera.FocalPoint, camera.Position));
  // Same construction as vtkCamera's view transform: right = forward x up, up = right x forward.
  this->RightAxis = Normalized(Cross(this->Forward, camera.ViewUp));
  this->UpAxis = Cross(this->RightAxis, this->Forward);
  this->Parallel = camera.ParallelProjection;
  const double pi = 3.14159265358979323846;
  this->HalfHeightPerDepth = std::tan(camera.ViewAngle * pi / 360.0);
  this->HalfHeight = camera.ParallelScale;
  this->Width = camera.WindowSize[0];
  this->Height = camera.WindowSize[1];
}

Ray CameraFrame::RayThrough(double displayX, double displayY) const
{
  // Normalised device coordinates in [-1, 1]; VTK maps display x to x / width.
  const double nx = 2.0 * displayX / this->Width - 1.0;
  const double ny = 2.0 * displayY / this->Height - 1.0;
  const double aspect = this->Width / this->Height;
  Ray ray;
  if (this->Parallel)
  {
    ray.Origin = Add(this->EyePosition,
                     Add(Scale(this->RightAxis, nx * this->HalfHeight * aspect),
                         Scale(this->UpAxis, ny * this->HalfHeight)));
    ray.Direction = this->Forward;
  }
  else
  {
    ray.Origin = this->EyePosition;
    ray.Direction =
      Normalized(Add(this->Forward,
                     Add(Scale(this->RightAxis, nx * this->HalfHeightPerDepth * aspect),
                         Scale(this->UpAxis, ny * this->HalfHeightPerDepth))));
  }
  return ray;
}

double CameraFrame::Depth(const Vec3& world) const
{
  return Dot(Sub(world, this->EyePosition), this->Forward);
}

Vec3 CameraFrame::PointAtDepth(double displayX, double displayY, double depth) const
{
  const Ray ray = this->RayThrough(displayX, displayY);
  const double along = Dot(ray.Direction, this->Forward); // 1 for parallel
  return Add(ray.Origin, Scale(ray.Direction, depth / along));
}

double CameraFrame::WorldPerPixel(double depth) const
{
  const double halfHeight = this->Parallel ? this->HalfHeight : depth * this->HalfHeightPerDepth;
  return 2.0 * halfHeight / this->Height;
}

std::array<double, 2> CameraFrame::Project(const Vec3& world) const
{
  const Vec3 d = Sub(world, this->EyePosition);
  return this->ProjectCameraCoordinates(Dot(d, this->RightAxis), Dot(d, this->UpAxis),
                                        Dot(d, this->Forward));
}

std::array<double, 2> CameraFrame::ProjectCameraCoordinates(double right, double up,
                                                            double depth) const
{
  const double halfHeight = this->Parallel ? this->HalfHeight : depth * this->HalfHeightPerDepth;
  const double aspect = this->Width / this->Height;
  const double nx = right / (halfHeight * aspect);
  const double ny = up / halfHeight;
  return { (nx + 1.0) * 0.5 * this->Width, (ny + 1.0) * 0.5 * this->Height };
}
}
