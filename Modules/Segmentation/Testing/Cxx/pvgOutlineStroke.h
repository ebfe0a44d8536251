// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgOutlineStroke.h
 * @brief Test strokes: the projected outline of a region, drawn as a hand would; and Dice.
 *
 * Tests of the volume catcher need a stroke a person would have drawn around a structure.
 * Here the structure's mask is projected through the view's camera, its outline traced on
 * screen, and the outline jittered by a smooth random offset of at most `jitter` pixels.
 */
#ifndef pvgOutlineStroke_h
#define pvgOutlineStroke_h

#include "pvgStrokeGeometry.h"

class vtkImageData;

namespace pvg
{
namespace testing
{
/// The outline of the projection of the non-zero voxels of `mask` seen through `camera`.
/// Throws pvg::Error if the mask projects to nothing in the window.
Stroke OutlineStroke(vtkImageData* mask, const Camera& camera, double jitter, unsigned seed,
                     bool clockwise = true, double spacing = 3.0);

/// Dice overlap 2|A n B| / (|A| + |B|) of the non-zero voxels of two masks (0 if `a` has no
/// scalars, as an empty result does).
double Dice(vtkImageData* a, vtkImageData* b);
}
}

#endif
