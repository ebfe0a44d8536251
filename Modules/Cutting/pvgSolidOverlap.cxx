// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The exact overlap of solids (see pvgSolidOverlap.h).
#include "pvgSolidOverlap.h"

#include "pvgCGALTypes.h"
#include "pvgError.h"

#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/measure.h>

namespace PMP = CGAL::Polygon_mesh_processing;

namespace pvg
{
double IntersectionVolume(const SolidMesh& a, const SolidMesh& b)
{
  cgal::Mesh first = a.Internal().Mesh;
  cgal::Mesh second = b.Internal().Mesh;
  cgal::Mesh both;
  bool done = false;
  try
  {
    done = PMP::corefine_and_compute_intersection(first, second, both);
  }
  catch (const std::exception&)
  {
    done = false;
  }
  if (!done)
  {
    throw InputError("the overlap of " + a.Name() + " and " + b.Name() +
                     " cannot be computed (a solid intersects itself)");
  }
  return both.is_empty() ? 0.0 : CGAL::to_double(PMP::volume(both));
}

OverlapScore ScoreOverlap(const std::vector<const SolidMesh*>& pieces, const SolidMesh& target)
{
  OverlapScore score;
  score.Target = target.Volume();
  for (const SolidMesh* piece : pieces)
  {
    score.Pieces += piece->Volume();
    score.Intersection += IntersectionVolume(*piece, target);
  }
  const double join = score.Pieces + score.Target - score.Intersection;
  score.IntersectionOverUnion = join > 0.0 ? score.Intersection / join : 0.0;
  return score;
}
}
