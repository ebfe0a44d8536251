// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgAnatomicalView.h
 * @brief Cameras that look at a volume from a patient direction (left, anterior, ...).
 *
 * PVG keeps volumes in data coordinates (origin + index x spacing) and carries the file's
 * patient orientation as a direction matrix D (ITK's convention: columns are the index axes in
 * LPS patient space). A patient direction p is the world direction D^T p. "Left" puts the
 * camera on the patient's left looking right, head up; "superior" looks down from above the
 * head, the face (anterior) up on screen; and so on.
 */
#ifndef pvgAnatomicalView_h
#define pvgAnatomicalView_h

#include "PVGRenderingModule.h"
#include "pvgCamera.h"

#include <array>
#include <string>
#include <vector>

namespace pvg
{
enum class AnatomicalView
{
  Left,
  Right,
  Anterior,
  Posterior,
  Superior,
  Inferior
};

/// "left", "right", "anterior", "posterior", "superior", "inferior" (case-insensitive).
/// Throws pvg::InputError listing the names otherwise.
PVGRENDERING_EXPORT AnatomicalView ParseAnatomicalView(const std::string& name);
PVGRENDERING_EXPORT std::string AnatomicalViewName(AnatomicalView view);
PVGRENDERING_EXPORT std::vector<std::string> AnatomicalViewNames();

using Direction3 = std::array<double, 9>; ///< row-major 3x3

/**
 * A perspective camera looking at the centre of `bounds` from `view`, far enough that the
 * bounding sphere fills most of the window's height, with a clipping range that holds it.
 */
PVGRENDERING_EXPORT Camera AnatomicalCamera(AnatomicalView view, const double bounds[6],
                                            const Direction3& direction, int width, int height,
                                            double viewAngle = 30.0);
}

#endif
