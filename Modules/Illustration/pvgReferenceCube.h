// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgReferenceCube.h
 * @brief The reference cube: what synthesis makes of a region's reference on a cube's faces.
 *
 * Owada, "Practical Volume Graphics", sections 4.3.4-4.3.7 (Figures 4.6, 4.7, 4.9): an
 * intermediate representation that shows the designer how a 2D reference is mapped into 3D.
 * - isotropic: every face synthesized from the rectangle;
 * - layered: the side faces synthesized with a vertical depth ramp as target control map
 *   (depth 0 at the top, 1 at the bottom), the top face at depth 0 (the upper bound's layer);
 * - oriented: the top face synthesized from the rectangle and the side faces made by sweeping
 *   it vertically (the dissertation's reference volume, section 4.4.3: each side column repeats
 *   the top face's edge pixel).
 * Faces are seeded from the model's digest and the region, so the cube is reproducible.
 */
#ifndef pvgReferenceCube_h
#define pvgReferenceCube_h

#include "PVGIllustrationModule.h"
#include "pvgIllustrationSection.h"

namespace pvg
{
struct PVGILLUSTRATION_EXPORT ReferenceCube
{
  SynthesisImage Top, Front, Side; ///< RGB 0-255, rows top first; Front and Side share an edge
  double Seconds = 0.0;
};

/// The cube of a region, faces `size` pixels square (12 to 1024). Throws pvg::InputError.
PVGILLUSTRATION_EXPORT ReferenceCube MakeReferenceCube(const PreparedIllustration& prepared,
                                                       std::size_t region, int size = 128);

/**
 * A picture of the reference image (left, with the part used outlined in red: the rectangle or
 * the carved polygon) and the cube drawn in cabinet projection (right): front face, top face
 * above it and side face to its right, both receding at 45 degrees at half depth. RGB, rows top
 * first, white background.
 */
PVGILLUSTRATION_EXPORT SynthesisImage DrawReferenceCube(const ReferenceCube& cube,
                                                        const RegionTexture& texture);
}

#endif
