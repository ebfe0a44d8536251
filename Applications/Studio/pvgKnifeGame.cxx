// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The cutting game's targets and score (see pvgKnifeGame.h).
#include "pvgKnifeGame.h"

#include "pvgError.h"
#include "pvgMeshCut.h"
#include "pvgMeshIO.h"
#include "pvgPolyDataMesh.h"
#include "pvgSolidOverlap.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include <vtkPolyData.h>

namespace pvg
{
namespace
{
/// A square of side 4 x `size` through `centre` with normal `n` (two triangles facing n).
IndexedMesh Plane(const Vec3& centre, int axis, double size)
{
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  IndexedMesh plane;
  for (int k = 0; k < 4; ++k)
  {
    Vec3 p = centre;
    p[u] += ((k & 1) ? 2.0 : -2.0) * size;
    p[v] += ((k & 2) ? 2.0 : -2.0) * size;
    plane.Points.push_back(p);
  }
  // (u, v, axis) is right-handed: counter-clockwise in (u, v) faces +axis.
  plane.Triangles = { { 0, 1, 3 }, { 0, 3, 2 } };
  return plane;
}

/// The pieces of `solids` below the plane through `centre` perpendicular to `axis`.
std::vector<SolidMesh> Below(const std::vector<SolidMesh>& solids, const Vec3& centre, int axis,
                             double size)
{
  std::vector<const SolidMesh*> in;
  for (const SolidMesh& s : solids)
  {
    in.push_back(&s);
  }
  const CutResult cut = CutSolids(in, Plane(centre, axis, size), "the target's plane");
  std::vector<SolidMesh> out;
  for (const CutPiece& piece : cut.Pieces)
  {
    if (piece.Side == NegativeSide)
    {
      out.push_back(piece.Solid);
    }
  }
  return out;
}

/// The plane's place along `axis`: `at`, or, when a vertex of the model lies within 10^-6 of
/// the box from it (a ring of vertices there, as a UV sphere's equator or meridians), halfway
/// from `at` to the nearest vertex coordinate above that: a plane through or grazing vertices
/// leaves slivers that do not survive rounding to doubles (and a symmetric mesh would bring
/// the midpoint of the neighbours on both sides back onto the ring).
double OffVertices(const IndexedMesh& model, int axis, double at, double size)
{
  const double eps = 1e-6 * size;
  double above = 1e300; // the nearest coordinate above at + eps
  bool near = false;
  for (const Vec3& p : model.Points)
  {
    const double d = p[axis] - at;
    near = near || std::abs(d) <= eps;
    if (d > eps)
    {
      above = std::min(above, p[axis]);
    }
  }
  return near && above < 1e300 ? 0.5 * (at + above) : at;
}

/// One solid from disjoint pieces (their triangles side by side).
SolidMesh Union(const std::vector<SolidMesh>& pieces, const std::string& name)
{
  if (pieces.size() == 1)
  {
    return pieces[0]; // exact, as cut
  }
  IndexedMesh all;
  for (const SolidMesh& piece : pieces)
  {
    const IndexedMesh m = piece.ToIndexedMesh();
    const int offset = static_cast<int>(all.Points.size());
    all.Points.insert(all.Points.end(), m.Points.begin(), m.Points.end());
    for (const auto& t : m.Triangles)
    {
      all.Triangles.push_back({ t[0] + offset, t[1] + offset, t[2] + offset });
    }
  }
  SolidOptions options;
  options.CheckSelfIntersection = false; // disjoint pieces of an exact cut
  return SolidMesh::FromIndexedMesh(all, name, options);
}
}

std::vector<std::string> KnifeTargetPresets()
{
  return { "half", "wedge" };
}

SolidMesh KnifeGameTarget(const std::string& nameOrFile, const SolidMesh& model)
{
  const std::vector<std::string> presets = KnifeTargetPresets();
  if (std::find(presets.begin(), presets.end(), nameOrFile) == presets.end())
  {
    if (nameOrFile.find('.') == std::string::npos)
    {
      throw InputError("the knife's target '" + nameOrFile +
                       "' is neither a preset (half, wedge) nor a mesh file");
    }
    return SolidMesh::FromIndexedMesh(
      IndexedMeshFromPolyData(ReadMesh(nameOrFile), nameOrFile), nameOrFile);
  }
  const std::array<double, 6> b = model.Bounds();
  const Vec3 centre{ 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  std::array<int, 3> axes{ 0, 1, 2 }; // longest side first
  std::stable_sort(axes.begin(), axes.end(), [&](int i, int j) { // ties: x, y, z
    return b[2 * i + 1] - b[2 * i] > b[2 * j + 1] - b[2 * j];
  });
  const double size = std::max({ b[1] - b[0], b[3] - b[2], b[5] - b[4] });
  const IndexedMesh mesh = model.ToIndexedMesh();
  Vec3 at = centre;
  for (int k : { axes[0], axes[1] })
  {
    at[k] = OffVertices(mesh, k, centre[k], size);
  }
  std::vector<SolidMesh> pieces = Below({ model }, at, axes[0], size);
  if (nameOrFile == "wedge")
  {
    pieces = Below(pieces, at, axes[1], size);
  }
  if (pieces.empty())
  {
    throw InputError("the knife's target '" + nameOrFile + "' leaves nothing of the model");
  }
  return Union(pieces, "the " + nameOrFile + " target");
}

OverlapScore KnifeGameScore(const KnifeOutcome& outcome, const SolidMesh& target)
{
  std::vector<SolidMesh> kept;
  for (const KnifePiece& piece : outcome.Pieces)
  {
    if (piece.Kept)
    {
      kept.push_back(SolidMesh::FromIndexedMesh(piece.Mesh, "a kept piece"));
    }
  }
  std::vector<const SolidMesh*> solids;
  for (const SolidMesh& s : kept)
  {
    solids.push_back(&s);
  }
  return ScoreOverlap(solids, target);
}
}
