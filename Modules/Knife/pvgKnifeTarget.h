// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgKnifeTarget.h
 * @brief The cutting game's targets: named presets made from the model itself (a half, a
 * quarter, a wedge, a slab of its own box), and the score of a cut against one.
 *
 * Owada, "Practical Volume Graphics", section 7.2 ("a cutting game: a target shape is given
 * and the score is the overlap"). A preset target is the model intersected with a convex
 * region of its bounding box, the intersection of half-spaces n . x <= d:
 *  - "half":    x >= the box's centre;
 *  - "quarter": x >= and y >= the centre;
 *  - "wedge":   the 60-degree wedge about the box's z axis through its centre, opening
 *               towards +x (|angle from +x| <= 30 degrees);
 *  - "slab":    the middle third of the box along x.
 * The score is the intersection over union of volumes. For a preset it is computed exactly
 * without a second corefinement: |K ∩ T| = |K ∩ C| because the kept pieces K lie in the model,
 * so each kept piece is cut by the region's planes (pvg::CutSolids; a piece wholly on one side,
 * within 1e-9 of the model's size, is not cut) and the inside volumes summed. A cut that
 * makes the target exactly scores 1 (to rounding). Targets given as a mesh go through
 * pvg::ScoreOverlap (exact corefinement of each kept piece with the target).
 */
#ifndef pvgKnifeTarget_h
#define pvgKnifeTarget_h

#include "PVGKnifeModule.h"
#include "pvgSolidMesh.h"
#include "pvgSolidOverlap.h"

#include <array>
#include <string>
#include <vector>

namespace pvg
{
/// A half-space n . x <= d.
struct PVGKNIFE_EXPORT HalfSpace
{
  Vec3 Normal{ 1, 0, 0 }; ///< unit, pointing out of the region
  double Offset = 0.0;
};

struct PVGKNIFE_EXPORT KnifeTarget
{
  std::string Name;
  std::vector<HalfSpace> Region; ///< the target is the model inside all of them
};

/// The preset names, in the order above.
PVGKNIFE_EXPORT std::vector<std::string> KnifeTargetPresetNames();

/// Whether `name` names a preset.
PVGKNIFE_EXPORT bool IsKnifeTargetPreset(const std::string& name);

/// The preset `name` for a model of these bounds. Throws pvg::InputError listing the presets.
PVGKNIFE_EXPORT KnifeTarget KnifeTargetPreset(const std::string& name,
                                              const std::array<double, 6>& bounds);

/// The parts of the solids inside the target's region (exact cuts). `tolerance`: a solid
/// whose vertices all lie within it of one side is not cut.
PVGKNIFE_EXPORT std::vector<SolidMesh> ClipToRegion(const std::vector<const SolidMesh*>& solids,
                                                    const std::vector<HalfSpace>& region,
                                                    double tolerance);

/// The target solid(s) of a preset on the model (for display and for the studio's game).
PVGKNIFE_EXPORT std::vector<SolidMesh> KnifeTargetSolids(const SolidMesh& model,
                                                         const KnifeTarget& target);

/**
 * The game's score of the kept pieces (parts of `model`) against a preset target: Pieces,
 * Target and Intersection volumes and their intersection over union.
 */
PVGKNIFE_EXPORT OverlapScore ScoreKnifeTarget(const std::vector<const SolidMesh*>& kept,
                                              const SolidMesh& model, const KnifeTarget& target);
}

#endif
