// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The knife's deformation of a snicked flap (see pvgKnifeDeformation.h).
#include "pvgKnifeDeformation.h"

#include "pvgError.h"

#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkStaticPointLocator.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pvg
{
namespace
{
/// Arc-length parameter and distance of the point of `path` nearest to `p`.
std::pair<double, double> NearestOnPath(const Polyline2& path, const Point2& p)
{
  double best = std::numeric_limits<double>::infinity(), parameter = 0.0, along = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k)
  {
    const Point2& a = path[k - 1];
    const Point2& b = path[k];
    const double ex = b[0] - a[0], ey = b[1] - a[1];
    const double length2 = ex * ex + ey * ey;
    const double length = std::sqrt(length2);
    double u = length2 > 0 ? ((p[0] - a[0]) * ex + (p[1] - a[1]) * ey) / length2 : 0.0;
    u = std::clamp(u, 0.0, 1.0);
    const double d = std::hypot(a[0] + u * ex - p[0], a[1] + u * ey - p[1]);
    if (d < best)
    {
      best = d;
      parameter = along + u * length;
    }
    along += length;
  }
  return { parameter, best };
}
}

KnifeDeformation::KnifeDeformation(const IndexedMesh& part, const KnifeFrame& frame,
                                   const Polyline2& path, const Point2& blade, int side,
                                   const KnifeDeformationOptions& options)
  : Part(part)
  , Options(options)
  , X(frame.X)
{
  const double bladeDistance = NearestOnPath(path, blade).first;
  this->Blade = frame.ToWorld(0.0, blade[0], blade[1]);
  // Opening the flap: points behind the blade (along -t) move towards side * (X × t), which
  // is a positive turn about -side * X (section 7.2.1).
  this->Direction = Scale(frame.X, side > 0 ? -1.0 : 1.0);

  double scale = 0.0;
  for (const Vec3& p : part.Points)
  {
    scale = std::max(scale, Norm(Sub(p, this->Blade)));
  }
  const double tolerance = 1e-7 * std::max(scale, 1e-12);
  std::vector<char> isCap(part.Points.size(), 0);
  for (std::size_t t = 0; t < part.Triangles.size(); ++t)
  {
    if (!part.Patches.empty() && part.Patches[t] == CapPatch)
    {
      for (int v : part.Triangles[t])
      {
        isCap[v] = 1;
      }
    }
  }
  for (std::size_t v = 0; v < part.Points.size(); ++v)
  {
    if (!isCap[v])
    {
      continue;
    }
    const Vec3 local = frame.ToLocal(part.Points[v]);
    const auto nearest = NearestOnPath(path, { local[1], local[2] });
    // On this cut's surface (not an earlier cap), behind the blade.
    if (nearest.second <= tolerance && nearest.first <= bladeDistance + tolerance)
    {
      this->Section.push_back(static_cast<int>(v));
    }
  }
  if (this->Section.empty())
  {
    throw InputError("knife: the snick has no cross-section behind the blade to turn");
  }
  for (int v : this->Section)
  {
    const double d = this->AxisDistance(part.Points[v]);
    this->Distances.push_back(d);
    this->MaxDistance = std::max(this->MaxDistance, d);
  }

  // Every vertex follows its nearest cross-section vertex, found once.
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (int v : this->Section)
  {
    points->InsertNextPoint(part.Points[v].data());
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(points);
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(cloud);
  locator->BuildLocator();
  this->Follows.resize(part.Points.size());
  for (std::size_t v = 0; v < part.Points.size(); ++v)
  {
    this->Follows[v] = static_cast<int>(locator->FindClosestPoint(part.Points[v].data()));
  }
}

double KnifeDeformation::AxisDistance(const Vec3& point) const
{
  const Vec3 d = Sub(point, this->Blade);
  return Norm(Sub(d, Scale(this->X, Dot(d, this->X))));
}

double KnifeDeformation::KappaForMotion(double motion) const
{
  if (this->MaxDistance <= 0.0)
  {
    return 0.0;
  }
  const double tip = std::min(std::abs(motion) / this->MaxDistance, this->Options.MaximumAngle);
  return tip / this->MaxDistance;
}

IndexedMesh KnifeDeformation::Apply(double kappa) const
{
  IndexedMesh out = this->Part;
  // One rotation per cross-section vertex, then one per vertex (independent: SMP).
  const std::size_t sections = this->Section.size();
  std::vector<double> cosines(sections), sines(sections);
  for (std::size_t s = 0; s < sections; ++s)
  {
    cosines[s] = std::cos(kappa * this->Distances[s]);
    sines[s] = std::sin(kappa * this->Distances[s]);
  }
  const Vec3 k = this->Direction;
  vtkSMPTools::For(
    0, static_cast<vtkIdType>(out.Points.size()), [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType v = begin; v < end; ++v)
      {
        const int s = this->Follows[v];
        const double c = cosines[s], sn = sines[s];
        const Vec3 r = Sub(this->Part.Points[v], this->Blade);
        // Rodrigues' formula about the blade's line.
        const Vec3 turned =
          Add(Add(Scale(r, c), Scale(Cross(k, r), sn)), Scale(k, Dot(k, r) * (1.0 - c)));
        out.Points[v] = Add(this->Blade, turned);
      }
    });
  return out;
}
}
