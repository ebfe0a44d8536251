// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgCameraTurn.h"

#include <vtkCamera.h>
#include <vtkMath.h>

#include <algorithm>
#include <cmath>

namespace pvg
{
namespace
{
using V3 = std::array<double, 3>;

V3 Sub(const double a[3], const double b[3])
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}

/// Rodrigues' rotation of v about the unit axis k by angle (radians).
V3 Rotate(const V3& v, const V3& k, double angle)
{
  double kxv[3];
  vtkMath::Cross(k.data(), v.data(), kxv);
  const double kv = vtkMath::Dot(k.data(), v.data());
  const double c = std::cos(angle), s = std::sin(angle);
  return { v[0] * c + kxv[0] * s + k[0] * kv * (1 - c), v[1] * c + kxv[1] * s + k[1] * kv * (1 - c),
           v[2] * c + kxv[2] * s + k[2] * kv * (1 - c) };
}
}

CameraTurn::CameraTurn(std::function<void()> render, QObject* parent)
  : QObject(parent)
  , Render(std::move(render))
{
  this->Timer.setInterval(16);
  QObject::connect(&this->Timer, &QTimer::timeout, this, [this]() { this->step(); });
}

void CameraTurn::start(vtkCamera* camera, vtkCamera* target, double seconds)
{
  this->finish();
  if (!camera || !target)
  {
    return;
  }
  this->Camera = camera;
  this->From->DeepCopy(camera);
  this->To->DeepCopy(target);
  this->Seconds = seconds;
  if (seconds <= 0.0)
  {
    this->place(1.0);
    return;
  }
  this->Clock.start();
  this->Timer.start();
}

void CameraTurn::finish()
{
  if (this->Timer.isActive())
  {
    this->Timer.stop();
    this->place(1.0);
  }
}

void CameraTurn::step()
{
  const double t = std::min(1.0, this->Clock.elapsed() / (1000.0 * this->Seconds));
  if (t >= 1.0)
  {
    this->Timer.stop();
  }
  this->place(t);
}

void CameraTurn::place(double t)
{
  vtkCamera* camera = this->Camera;
  if (!camera)
  {
    this->Timer.stop();
    return;
  }
  if (t >= 1.0)
  {
    camera->DeepCopy(this->To);
  }
  else
  {
    const double s = t * t * (3.0 - 2.0 * t); // ease in and out
    V3 d0 = Sub(this->From->GetPosition(), this->From->GetFocalPoint());
    V3 d1 = Sub(this->To->GetPosition(), this->To->GetFocalPoint());
    const double r0 = vtkMath::Normalize(d0.data());
    const double r1 = vtkMath::Normalize(d1.data());
    V3 axis;
    vtkMath::Cross(d0.data(), d1.data(), axis.data());
    double angle = std::atan2(vtkMath::Norm(axis.data()), vtkMath::Dot(d0.data(), d1.data()));
    if (vtkMath::Normalize(axis.data()) < 1e-9)
    {
      // Same or opposite directions: turn about the view up (no turn when they are the same).
      const double* up = this->From->GetViewUp();
      axis = { up[0], up[1], up[2] };
    }
    const V3 direction = Rotate(d0, axis, s * angle);
    const V3 turnedUp =
      Rotate({ this->From->GetViewUp()[0], this->From->GetViewUp()[1], this->From->GetViewUp()[2] },
             axis, s * angle);
    const double* up1 = this->To->GetViewUp();
    const double* f0 = this->From->GetFocalPoint();
    const double* f1 = this->To->GetFocalPoint();
    const double r = r0 + s * (r1 - r0);
    double focal[3], up[3];
    for (int i = 0; i < 3; ++i)
    {
      focal[i] = f0[i] + s * (f1[i] - f0[i]);
      up[i] = turnedUp[i] + s * (up1[i] - turnedUp[i]);
    }
    camera->SetFocalPoint(focal);
    camera->SetPosition(focal[0] + r * direction[0], focal[1] + r * direction[1],
                        focal[2] + r * direction[2]);
    camera->SetViewUp(up);
    camera->OrthogonalizeViewUp();
    camera->SetParallelScale(this->From->GetParallelScale() +
                             s * (this->To->GetParallelScale() - this->From->GetParallelScale()));
  }
  if (this->Render)
  {
    this->Render();
  }
}
}
