// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgContourOverlap.h
 * @brief How much the contours of two neighbouring slices overlap when projected onto each
 * other: the area of the intersection of every lower contour's interior with every upper
 * contour's interior, the evidence the contour-topology ranking weighs (pvgStackRanking.h).
 *
 * Integrated by rows: each row's interiors are exact unions of intervals (the even-odd
 * crossings of the polygon's edges with the row's centre line), intersected exactly; the rows
 * are `rows` strips over the common height (the midpoint rule in y, error O(1/rows^2) on
 * smooth outlines).
 */
#ifndef pvgContourOverlap_h
#define pvgContourOverlap_h

#include "PVGTopologyModule.h"
#include "pvgContourGeometry.h"

#include <vector>

namespace pvg
{
struct SliceOverlap
{
  std::vector<double> LowerAreas; ///< the interior area of each lower contour
  std::vector<double> UpperAreas;
  std::vector<std::vector<double>> Overlap; ///< [lower][upper]: area of the interiors' intersection
  /// +1 for a contour bounding material (odd depth in its slice's contour tree), -1 for a hole.
  std::vector<int> LowerSigns, UpperSigns;
};

/// Overlap of every pair; `rows` strips over the common extent in y (at least 16).
PVGTOPOLOGY_EXPORT SliceOverlap ComputeOverlap(const std::vector<Polygon2>& lower,
                                               const std::vector<Polygon2>& upper, int rows = 512);
}

#endif
