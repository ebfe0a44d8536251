// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgSolidRelations.h"

#include "pvgCGALTypes.h"

#include <CGAL/Polygon_mesh_processing/intersection.h>

namespace pvg
{
bool SurfacesIntersect(const SolidMesh& a, const SolidMesh& b)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  // Surfaces only: a solid wholly inside the other is not an intersection here.
  return PMP::do_intersect(a.Internal().Mesh, b.Internal().Mesh,
                           CGAL::parameters::do_overlap_test_of_bounded_sides(false),
                           CGAL::parameters::do_overlap_test_of_bounded_sides(false));
}
}
