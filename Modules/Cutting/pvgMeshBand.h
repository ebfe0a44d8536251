// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgMeshBand.h
 * @brief Private to PVG::Cutting: the band of a solid that a cutting surface can split.
 *
 * Corefinement only changes the triangles whose bounding boxes meet a triangle of the cutting
 * surface; pvg::CutSolids corefines that band alone and carries the rest of the solid over.
 */
#ifndef pvgMeshBand_h
#define pvgMeshBand_h

#include "pvgCGALTypes.h"

#include <cstdint>
#include <vector>

namespace pvg
{
namespace cgal
{
/// One flag per face of `solid`: its box meets the box of a triangle of `surface`.
std::vector<char> BandFaces(const Mesh& solid, const Mesh& surface);

/**
 * A tighter band (what pvg::CutSolids uses): of the face pairs whose boxes meet, only those
 * that a plane does not separate (the plane of either triangle, tested in doubles with a
 * tolerance far above their rounding), so every face corefinement can split is in it and few
 * others. Then, wherever the band's faces around a solid vertex would form more than one fan
 * (ExtractBand would refuse), the vertex's whole star is added, until none is left: the band
 * stays small for long oblique cutting triangles, whose boxes take in much of the solid.
 */
std::vector<char> TightBandFaces(const Mesh& solid, const Mesh& surface);

/**
 * Copies the band's triangles into `band` (patch labels included); `bandToFull` maps its
 * vertices to the solid's. Returns false when they do not form a surface whose every vertex is
 * a single fan (the band then cannot be corefined alone).
 */
bool ExtractBand(const Mesh& full, const std::vector<char>& inBand, Mesh& band,
                 std::vector<std::uint32_t>& bandToFull);

/// Parts of the solid outside the band, connected across edges; returns their number.
std::size_t LabelRest(const Mesh& full, const std::vector<char>& inBand, std::vector<int>& label);
}
}

#endif
