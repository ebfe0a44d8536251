// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgSketchMarch.h
 * @brief Marching cubes over one brick's box of field values, without a VTK pipeline.
 *
 * Owada polygonises the sketch model with Marching Cubes (dissertation, section 3.4). A brick
 * of the model is small (17^3 points), and the thousands of bricks an edit re-extracts spent
 * much of their time in vtkFlyingEdges3D's pipeline, its allocations and its own threading
 * (issue 15). This is Lorensen and Cline's algorithm over a plain array, with VTK's case table
 * (vtkMarchingCubesTriangleCases, the table vtkMarchingCubes and vtkFlyingEdges3D use, whose
 * triangulations of neighbouring cubes agree on their shared faces, so the surface closes):
 * one vertex per crossed lattice edge, linear interpolation along it.
 */
#ifndef pvgSketchMarch_h
#define pvgSketchMarch_h

#include "PVGSketchModule.h"

#include <cstdint>
#include <vector>

namespace pvg
{
/// The triangles of a box's level set.
struct MarchedBox
{
  std::vector<double> Points;         ///< x, y, z in box point coordinates (0 .. D - 1)
  std::vector<std::int32_t> Triangles; ///< three point ids each
};

/**
 * The `level` set of `values` over a box of d[0] x d[1] x d[2] points (x fastest): cubes whose
 * corners are at or above `level` on some corners and below on others get the triangles of
 * their case. `out` is cleared first; its memory is reused between calls.
 */
PVGSKETCH_EXPORT void MarchBox(const float* values, const int d[3], float level, MarchedBox& out);
}

#endif
