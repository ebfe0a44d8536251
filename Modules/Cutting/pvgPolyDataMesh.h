// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgPolyDataMesh.h
 * @brief Meshes of the cutting cores to and from vtkPolyData, with the pieces' arrays.
 *
 * The arrays the cutting filters write (and read back, so that a piece can be cut again):
 * cell data "PieceId" (int, the piece's index), "Cap" (unsigned char, 1 on a cut face),
 * "Side" (signed char: -1 left of the stroke / behind the surface, 0 not reached, 1 right /
 * in front), "Source" (int, the input mesh it came from); field data "PieceVolume" (double),
 * "PieceSide" (int), "PieceSource" (int), one value per piece, and "SourceVolume" (double),
 * one per input mesh.
 */
#ifndef pvgPolyDataMesh_h
#define pvgPolyDataMesh_h

#include "PVGCuttingModule.h"
#include "pvgMeshCut.h"
#include "pvgSolidMesh.h"

#include <string>

class vtkPolyData;

namespace pvg
{
namespace arrays
{
constexpr const char* PieceId = "PieceId";
constexpr const char* Cap = "Cap";
constexpr const char* Side = "Side";
constexpr const char* Source = "Source";
constexpr const char* PieceVolume = "PieceVolume";
constexpr const char* PieceSide = "PieceSide";
constexpr const char* PieceSource = "PieceSource";
constexpr const char* SourceVolume = "SourceVolume";
}

/**
 * The triangles of `data` (its polygons; a "Cap" cell array, if present, gives the patch
 * labels). Throws pvg::InputError naming `name` when it has no polygons, or has vertices,
 * lines, strips or polygons other than triangles (run vtkTriangleFilter first).
 */
PVGCUTTING_EXPORT IndexedMesh IndexedMeshFromPolyData(vtkPolyData* data, const std::string& name);

/// Points and triangles into `output` (replacing its content), with the "Cap" cell array.
PVGCUTTING_EXPORT void IndexedMeshToPolyData(const IndexedMesh& mesh, vtkPolyData* output);

/// Every piece into one polydata (its own points per piece) with the arrays listed above.
PVGCUTTING_EXPORT void CutResultToPolyData(const CutResult& result, vtkPolyData* output);
}

#endif
