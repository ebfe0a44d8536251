// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgKnifeGame.h
 * @brief The cutting game of Owada's dissertation (section 7.2, "a cutting game"): a target
 *        shape, a timer, and the score of the kept pieces against the target.
 *
 * The target is a closed mesh file, or a named preset made from the model itself, so that a
 * perfect cut scores 1:
 *  - "half": the part of the model below the plane through its bounding box's centre,
 *    perpendicular to the box's longest side (one straight cut makes it);
 *  - "wedge": the part of the model in the right-angled wedge about the box's shortest side
 *    through its centre, below the centre along each of the two longer sides (two cuts).
 * Sides of equal length are taken in the order x, y, z. Both are cut exactly (pvg::CutSolids
 * with planes larger than the box), so they are closed solids like the knife's own pieces.
 * A plane that would pass within 10^-6 of the box of a vertex (a ring of vertices at the
 * centre) is moved halfway to the next vertex coordinate above: slivers would not survive
 * rounding. The score is pvg::ScoreOverlap, the one `pvg knife
 * --target` prints: the intersection over union of the volumes, exact.
 */
#ifndef pvgKnifeGame_h
#define pvgKnifeGame_h

#include "pvgKnifeSession.h"
#include "pvgSolidMesh.h"
#include "pvgSolidOverlap.h"

#include <string>
#include <vector>

namespace pvg
{
/// The names of the target presets ("half", "wedge").
std::vector<std::string> KnifeTargetPresets();

/// The target `nameOrFile` names for `model`: a preset, else a closed mesh file. Throws
/// pvg::InputError (one line) for an unknown name, an unreadable or open mesh.
SolidMesh KnifeGameTarget(const std::string& nameOrFile, const SolidMesh& model);

/// The kept pieces of `outcome` (or `model` itself when nothing was cut) against `target`.
OverlapScore KnifeGameScore(const KnifeOutcome& outcome, const SolidMesh& target);
}

#endif
