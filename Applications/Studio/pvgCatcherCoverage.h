// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgCatcherCoverage.h
 * @brief How much of a closed stroke's inside the caught region covers, seen along the view.
 *
 * Issue 10: "a rough loop around the brain caught 212 mL where the brain is about 1500 mL,
 * with no warning". A person traces the outline of what they want (Owada, "Practical Volume
 * Graphics", 6.2: the stroke is the silhouette of the target), so the region's projection onto
 * the view should fill most of the stroked polygon. StrokeCoverage projects every voxel of the
 * mask through the stroke's camera onto its window, marks the cells of a grid of `cell`-pixel
 * squares it falls in, and returns the share of the polygon's cells (cell centres inside the
 * closed stroke) that are marked. A voxel marks the cells its projected spacing covers, so a
 * coarse mask does not leave holes between its voxels. The studio warns below 0.4.
 */
#ifndef pvgCatcherCoverage_h
#define pvgCatcherCoverage_h

class vtkImageData;
class vtkPVGStroke;

namespace pvg
{
/// Coverage in [0, 1] of a closed stroke's inside by the mask's projection; -1 when the stroke
/// is open or encloses no cell, or there is no mask.
double StrokeCoverage(vtkImageData* mask, vtkPVGStroke* stroke, double cell = 4.0);

/// The share below which the catcher warns that the region looks too small for its stroke.
constexpr double LowCoverage = 0.4;
}

#endif
