// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgPointInMesh.h"

#include <algorithm>
#include <cmath>

namespace pvg
{
namespace
{
// Woop, Benthin and Wald's watertight test: shear the triangle so that the ray runs along +z
// from the origin, then decide by the signs of the 2D edge functions. A zero edge function
// (the ray through an edge) counts for exactly one of the two triangles sharing the edge: the
// tie is broken by the edge's direction (a "top-left" rule), which both triangles see with
// opposite signs.
struct ShearedRay
{
  int Kx, Ky, Kz;
  double Sx, Sy, Sz;
  Vec3 Origin;
};

ShearedRay Prepare(const Vec3& origin, const Vec3& d)
{
  ShearedRay r;
  r.Kz = 0;
  for (int k = 1; k < 3; ++k)
  {
    if (std::abs(d[k]) > std::abs(d[r.Kz]))
    {
      r.Kz = k;
    }
  }
  r.Kx = (r.Kz + 1) % 3;
  r.Ky = (r.Kx + 1) % 3;
  if (d[r.Kz] < 0)
  {
    std::swap(r.Kx, r.Ky);
  }
  r.Sx = d[r.Kx] / d[r.Kz];
  r.Sy = d[r.Ky] / d[r.Kz];
  r.Sz = 1.0 / d[r.Kz];
  r.Origin = origin;
  return r;
}

bool Owns(double e, double ax, double ay, double bx, double by)
{
  // Edge a->b with edge function exactly 0: counted when the edge runs "up", or flat and
  // "left" (a consistent rule: the neighbouring triangle runs the edge b->a).
  if (e != 0.0)
  {
    return e > 0.0;
  }
  const double dx = bx - ax, dy = by - ay;
  return dy > 0.0 || (dy == 0.0 && dx < 0.0);
}

// Returns true with t when the ray crosses the triangle.
bool Cross(const ShearedRay& r, const Vec3& a, const Vec3& b, const Vec3& c, double& t)
{
  const Vec3 A = Sub(a, r.Origin), B = Sub(b, r.Origin), C = Sub(c, r.Origin);
  const double ax = A[r.Kx] - r.Sx * A[r.Kz], ay = A[r.Ky] - r.Sy * A[r.Kz];
  const double bx = B[r.Kx] - r.Sx * B[r.Kz], by = B[r.Ky] - r.Sy * B[r.Kz];
  const double cx = C[r.Kx] - r.Sx * C[r.Kz], cy = C[r.Ky] - r.Sy * C[r.Kz];
  double u = cx * by - cy * bx; // edge b->c
  double v = ax * cy - ay * cx; // edge c->a
  double w = bx * ay - by * ax; // edge a->b
  const double det = u + v + w;
  if (det == 0.0)
  {
    return false; // seen edge-on
  }
  if (det < 0.0) // orient so that the inside has positive edge functions
  {
    u = -u;
    v = -v;
    w = -w;
    if (!(Owns(u, cx, cy, bx, by) && Owns(v, ax, ay, cx, cy) && Owns(w, bx, by, ax, ay)))
    {
      return false;
    }
  }
  else if (!(Owns(u, bx, by, cx, cy) && Owns(v, cx, cy, ax, ay) && Owns(w, ax, ay, bx, by)))
  {
    return false;
  }
  const double az = r.Sz * A[r.Kz], bz = r.Sz * B[r.Kz], cz = r.Sz * C[r.Kz];
  // u, v, w are now the (non-negative) barycentric weights of a, b, c times |det|.
  t = (u * az + v * bz + w * cz) / (u + v + w);
  return t > 0.0;
}
}

std::vector<double> RayCrossings(const IndexedMesh& mesh, const Vec3& origin, const Vec3& direction,
                                 const std::vector<int>& triangles)
{
  std::vector<double> hits;
  if (Norm(direction) == 0.0)
  {
    return hits;
  }
  const ShearedRay r = Prepare(origin, direction);
  for (int t : triangles)
  {
    const auto& tri = mesh.Triangles[t];
    double at = 0.0;
    if (Cross(r, mesh.Points[tri[0]], mesh.Points[tri[1]], mesh.Points[tri[2]], at))
    {
      hits.push_back(at);
    }
  }
  std::sort(hits.begin(), hits.end());
  return hits;
}

std::vector<double> RayCrossings(const IndexedMesh& mesh, const Vec3& origin, const Vec3& direction)
{
  std::vector<double> hits;
  if (Norm(direction) == 0.0)
  {
    return hits;
  }
  const ShearedRay r = Prepare(origin, direction);
  for (const auto& tri : mesh.Triangles)
  {
    double t = 0.0;
    if (Cross(r, mesh.Points[tri[0]], mesh.Points[tri[1]], mesh.Points[tri[2]], t))
    {
      hits.push_back(t);
    }
  }
  std::sort(hits.begin(), hits.end());
  return hits;
}

bool PointInsideMesh(const IndexedMesh& mesh, const Vec3& point)
{
  // Off every axis, face diagonal and body diagonal, so that axis-aligned models (boxes,
  // prisms) do not put the ray along their faces.
  const Vec3 direction{ 0.5402, 0.3201, 0.7781 };
  return RayCrossings(mesh, point, direction).size() % 2 == 1;
}
}
