// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgKnifeCapTexture.h
 * @brief Textured cross-sections of the knife: every cap vertex coloured by what lies inside
 * the model there, the outer surface keeping its own colour.
 *
 * Owada, "Practical Volume Graphics", section 7.2 ("cross-sections show inner textures"): a
 * cap is coloured by the illustration module's section when the model is an illustration model
 * (pvgKnifeIllustration.h), or by sampling the volume a mesh was made from through a transfer
 * function (pvgKnifeVolumeColours.h). Both are a colour per 3D point (pvg::CapColourFunction).
 *
 * The caps the exact cut makes are polygons triangulated without inner vertices, so a colour
 * per vertex would only show the section's border. The caps are therefore refined first
 * (RefineCaps): the longest edge of every cap triangle, if longer than the sampling length,
 * is bisected, and so is the triangle across it (cap or surface): midpoints of straight
 * edges, so the geometry, the volume (up to rounding), closedness and manifoldness are
 * unchanged; repeated until no cap edge is longer (longest-edge bisection, Rivara 1984). The colours are then one per vertex (cap colour on every vertex of a cap,
 * the surface colour elsewhere) and one per triangle (the mean of a cap triangle's vertices,
 * the surface colour on the surface).
 */
#ifndef pvgKnifeCapTexture_h
#define pvgKnifeCapTexture_h

#include "PVGKnifeModule.h"
#include "pvgKnifeSession.h"

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace pvg
{
/// RGB in [0, 1].
using Colour3 = std::array<double, 3>;

/// The colour of the model's inside at a point of a cap (model coordinates).
using CapColourFunction = std::function<Colour3(const Vec3&)>;

struct KnifeCapTextureOptions
{
  /// Cap edges are bisected until none is longer than this (model units). The colour sources
  /// give their own: the volume's smallest voxel side, two section pixels.
  double EdgeLength = 0.0;
  /// The refinement stops (pvg::InputError) rather than make more triangles than this.
  std::size_t MaximumTriangles = 4000000;
  /// The colour of the outer surface (the knife's green, as `pvg knife --png` draws it).
  Colour3 SurfaceColour{ 0.55, 0.75, 0.35 };
};

/**
 * Bisects the longest edge of every cap triangle (pvg::CapPatch) longer than `edgeLength`,
 * and the triangles on both sides of it, repeatedly, until no cap edge is longer. Returns the number of passes; `origin`,
 * if given, gets per new triangle the index of the triangle it was cut from. Throws
 * pvg::InputError when `edgeLength` is not positive or the mesh would exceed
 * `maximumTriangles`.
 */
PVGKNIFE_EXPORT int RefineCaps(IndexedMesh& mesh, double edgeLength,
                               std::size_t maximumTriangles = 4000000,
                               std::vector<int>* origin = nullptr);

/**
 * Refines the caps of every piece of `outcome` and colours them (KnifePiece::PointColours,
 * CellColours): cap vertices by `colour`, evaluated at each vertex once, the rest by
 * options.SurfaceColour. Returns the number of cap vertices coloured. Throws pvg::InputError
 * as RefineCaps does.
 */
PVGKNIFE_EXPORT std::size_t TextureKnifeCaps(KnifeOutcome& outcome, const CapColourFunction& colour,
                                             const KnifeCapTextureOptions& options);

/// The same for one mesh (its Patches marking the caps); fills the two colour arrays.
PVGKNIFE_EXPORT std::size_t TextureCaps(IndexedMesh& mesh, const CapColourFunction& colour,
                                        const KnifeCapTextureOptions& options,
                                        std::vector<std::array<float, 3>>& pointColours,
                                        std::vector<std::array<float, 3>>& cellColours);
}

#endif
