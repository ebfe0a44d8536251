// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgKnifeTarget.h"

#include "pvgCamera.h"
#include "pvgError.h"
#include "pvgMeshCut.h"

#include <algorithm>
#include <cmath>

namespace pvg
{
namespace
{
Vec3 Unit(const Vec3& v)
{
  return Normalized(v);
}

/// The centroid of a closed mesh's solid (signed tetrahedra about the origin of its first
/// vertex): it lies in the convex hull of the solid, so on the side of a plane the solid lies on.
Vec3 SolidCentroid(const IndexedMesh& mesh)
{
  const Vec3 o = mesh.Points.front();
  double volume = 0.0;
  Vec3 sum{ 0, 0, 0 };
  for (const auto& t : mesh.Triangles)
  {
    Vec3 p[3];
    for (int k = 0; k < 3; ++k)
    {
      const Vec3& q = mesh.Points[t[k]];
      p[k] = { q[0] - o[0], q[1] - o[1], q[2] - o[2] };
    }
    const double v = Dot(p[0], Cross(p[1], p[2])) / 6.0;
    volume += v;
    for (int k = 0; k < 3; ++k)
    {
      sum[k] += v * (p[0][k] + p[1][k] + p[2][k]) / 4.0;
    }
  }
  if (volume == 0.0)
  {
    return o;
  }
  return { o[0] + sum[0] / volume, o[1] + sum[1] / volume, o[2] + sum[2] / volume };
}

/// A square in the plane of `h`, its normal along h's (out of the region), `reach` across.
IndexedMesh PlaneSurface(const HalfSpace& h, const Vec3& near, double reach)
{
  const Vec3 n = Unit(h.Normal);
  const double s = Dot(n, near) - h.Offset;
  const Vec3 c{ near[0] - s * n[0], near[1] - s * n[1], near[2] - s * n[2] };
  const Vec3 helper = std::abs(n[0]) < 0.9 ? Vec3{ 1, 0, 0 } : Vec3{ 0, 1, 0 };
  const Vec3 u = Unit(Cross(n, helper));
  const Vec3 v = Cross(n, u); // (u, v, n) right-handed: counter-clockwise about n
  IndexedMesh plane;
  for (const auto& [a, b] : { std::pair{ -1, -1 }, { 1, -1 }, { 1, 1 }, { -1, 1 } })
  {
    plane.Points.push_back({ c[0] + reach * (a * u[0] + b * v[0]),
                             c[1] + reach * (a * u[1] + b * v[1]),
                             c[2] + reach * (a * u[2] + b * v[2]) });
  }
  plane.Triangles = { { 0, 1, 2 }, { 0, 2, 3 } };
  return plane;
}
}

std::vector<std::string> KnifeTargetPresetNames()
{
  return { "half", "quarter", "wedge", "slab" };
}

bool IsKnifeTargetPreset(const std::string& name)
{
  const auto names = KnifeTargetPresetNames();
  return std::find(names.begin(), names.end(), name) != names.end();
}

KnifeTarget KnifeTargetPreset(const std::string& name, const std::array<double, 6>& b)
{
  const Vec3 c{ 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  KnifeTarget target;
  target.Name = name;
  auto add = [&](const Vec3& n, const Vec3& through) {
    const Vec3 u = Unit(n);
    HalfSpace h;
    h.Normal = u;
    h.Offset = Dot(u, through);
    target.Region.push_back(h);
  };
  if (name == "half" || name == "quarter")
  {
    add({ -1, 0, 0 }, c); // x >= cx
    if (name == "quarter")
    {
      add({ 0, -1, 0 }, c); // y >= cy
    }
  }
  else if (name == "wedge")
  {
    const double a = 3.14159265358979323846 / 6.0; // half the 60-degree opening
    add({ -std::sin(a), std::cos(a), 0 }, c);       // angle <= +30 degrees
    add({ -std::sin(a), -std::cos(a), 0 }, c);      // angle >= -30 degrees
  }
  else if (name == "slab")
  {
    const double w = (b[1] - b[0]) / 6.0;
    add({ 1, 0, 0 }, { c[0] + w, c[1], c[2] });
    add({ -1, 0, 0 }, { c[0] - w, c[1], c[2] });
  }
  else
  {
    std::string list;
    for (const std::string& n : KnifeTargetPresetNames())
    {
      list += (list.empty() ? "" : ", ") + n;
    }
    throw InputError("unknown knife target '" + name + "' (presets: " + list +
                     "; or a closed mesh file)");
  }
  return target;
}

std::vector<SolidMesh> ClipToRegion(const std::vector<const SolidMesh*>& solids,
                                    const std::vector<HalfSpace>& region, double tolerance)
{
  std::vector<SolidMesh> current;
  for (const SolidMesh* s : solids)
  {
    current.push_back(*s);
  }
  for (const HalfSpace& h : region)
  {
    std::vector<SolidMesh> next;
    for (const SolidMesh& solid : current)
    {
      const IndexedMesh mesh = solid.ToIndexedMesh();
      double lo = 1e300, hi = -1e300;
      for (const Vec3& p : mesh.Points)
      {
        const double s = Dot(h.Normal, p) - h.Offset;
        lo = std::min(lo, s);
        hi = std::max(hi, s);
      }
      if (hi <= tolerance)
      {
        next.push_back(solid); // inside
        continue;
      }
      if (lo >= -tolerance)
      {
        continue; // outside
      }
      const auto b = solid.Bounds();
      const Vec3 centre{ 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
      const double reach =
        2.0 * std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
                        (b[5] - b[4]) * (b[5] - b[4])) + 1.0;
      const CutResult cut = CutSolids({ &solid }, PlaneSurface(h, centre, reach), "target plane");
      for (const CutPiece& piece : cut.Pieces)
      {
        const Vec3 g = SolidCentroid(piece.Solid.ToIndexedMesh());
        if (Dot(h.Normal, g) - h.Offset <= 0.0)
        {
          next.push_back(piece.Solid);
        }
      }
    }
    current.swap(next);
  }
  return current;
}

std::vector<SolidMesh> KnifeTargetSolids(const SolidMesh& model, const KnifeTarget& target)
{
  const auto b = model.Bounds();
  const double size = std::max({ b[1] - b[0], b[3] - b[2], b[5] - b[4] });
  return ClipToRegion({ &model }, target.Region, 1e-9 * size);
}

OverlapScore ScoreKnifeTarget(const std::vector<const SolidMesh*>& kept, const SolidMesh& model,
                              const KnifeTarget& target)
{
  const auto b = model.Bounds();
  const double size = std::max({ b[1] - b[0], b[3] - b[2], b[5] - b[4] });
  OverlapScore score;
  for (const SolidMesh* piece : kept)
  {
    score.Pieces += piece->Volume();
  }
  for (const SolidMesh& part : KnifeTargetSolids(model, target))
  {
    score.Target += part.Volume();
  }
  for (const SolidMesh& part : ClipToRegion(kept, target.Region, 1e-9 * size))
  {
    score.Intersection += part.Volume();
  }
  const double united = score.Pieces + score.Target - score.Intersection;
  score.IntersectionOverUnion = united > 0.0 ? score.Intersection / united : 0.0;
  return score;
}
}
