// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgEvaluationViews.h"

#include "pvgAnatomicalView.h"
#include "pvgError.h"
#include "pvgVolumeIO.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>

#include <algorithm>
#include <cmath>

namespace pvg
{
namespace testing
{
namespace
{
// v rotated by `angle` in the plane of the orthonormal pair (a, b), from a towards b.
Vec3 RotateInPlane(const Vec3& v, const Vec3& a, const Vec3& b, double angle)
{
  const double va = Dot(v, a), vb = Dot(v, b), c = std::cos(angle), s = std::sin(angle);
  Vec3 out = v;
  for (int i = 0; i < 3; ++i)
  {
    out[i] += (c - 1.0) * (va * a[i] + vb * b[i]) + s * (va * b[i] - vb * a[i]);
  }
  return out;
}
}

Camera ObliqueCamera(vtkImageData* volume, const std::string& from, const std::string& to,
                     double degrees, int width, int height)
{
  double bounds[6];
  volume->GetBounds(bounds);
  const Direction3 direction = PatientDirection(volume);
  const Camera a = AnatomicalCamera(ParseAnatomicalView(from), bounds, direction, width, height);
  const Camera b = AnatomicalCamera(ParseAnatomicalView(to), bounds, direction, width, height);
  const Vec3 da = Normalized(Sub(a.Position, a.FocalPoint));
  Vec3 db = Sub(b.Position, b.FocalPoint);
  db = Sub(db, Scale(da, Dot(db, da)));
  if (Norm(db) < 1e-9 * Norm(Sub(b.Position, b.FocalPoint)))
  {
    throw Error("oblique view: " + from + " and " + to + " are opposite views");
  }
  db = Normalized(db);
  const double distance =
    std::max(Norm(Sub(a.Position, a.FocalPoint)), Norm(Sub(b.Position, b.FocalPoint)));
  const double angle = degrees * 3.14159265358979323846 / 180.0;
  Camera camera = a;
  camera.Position = Add(a.FocalPoint, Scale(RotateInPlane(da, da, db, angle), distance));
  camera.ViewUp = Normalized(RotateInPlane(a.ViewUp, da, db, angle));
  const double radius = a.ParallelScale;
  camera.ClippingRange = { std::max(distance - 1.5 * radius, 1e-3 * distance),
                           distance + 1.5 * radius };
  return camera;
}

std::vector<EvaluationView> EvaluationViews(vtkImageData* volume, int width, int height)
{
  std::vector<EvaluationView> views;
  double bounds[6];
  volume->GetBounds(bounds);
  for (const std::string& name : AnatomicalViewNames())
  {
    views.push_back({ name,
                      AnatomicalCamera(ParseAnatomicalView(name), bounds, PatientDirection(volume),
                                       width, height) });
  }
  const struct
  {
    const char* From;
    const char* To;
    double Degrees;
  } oblique[] = { { "left", "anterior", 30 },
                  { "anterior", "superior", 60 },
                  { "right", "posterior", 30 },
                  { "posterior", "inferior", 60 } };
  for (const auto& o : oblique)
  {
    views.push_back({ std::string(o.From) + ">" + o.To + " " + std::to_string(int(o.Degrees)),
                      ObliqueCamera(volume, o.From, o.To, o.Degrees, width, height) });
  }
  return views;
}

Overlap CompareMasks(vtkImageData* result, vtkImageData* truth)
{
  vtkDataArray* x = result ? result->GetPointData()->GetScalars() : nullptr;
  vtkDataArray* y = truth ? truth->GetPointData()->GetScalars() : nullptr;
  Overlap o;
  if (!x || !y)
  {
    return o;
  }
  double both = 0, nx = 0, ny = 0;
  for (vtkIdType i = 0, n = std::min(x->GetNumberOfTuples(), y->GetNumberOfTuples()); i < n; ++i)
  {
    const bool p = x->GetComponent(i, 0) != 0, q = y->GetComponent(i, 0) != 0;
    nx += p;
    ny += q;
    both += p && q;
  }
  o.Dice = nx + ny > 0 ? 2 * both / (nx + ny) : 1.0;
  o.Precision = nx > 0 ? both / nx : 1.0;
  o.Recall = ny > 0 ? both / ny : 1.0;
  return o;
}
}
}
