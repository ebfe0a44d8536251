// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgDepthPath.h
 * @brief The depth of a stroke as the optimal path through the silhouette matrix.
 *
 * Owada, "Practical Volume Graphics", section 6.3.1, step 5: on the sweep lattice, find the
 * path x = f(y), one x per column y, from the first to the last column, that maximises the sum
 * of the silhouette coefficients S(f(y), y), subject to |f(y_i) - f(y_i+1)| <= c and, for a
 * closed stroke, |f(y_1) - f(y_max)| <= c. Solved exactly by dynamic programming; the closed
 * case by a branch and bound over the start row whose bound is the open optimum from each
 * start (one backward pass), so it usually costs a few open passes, not X_max of them.
 */
#ifndef pvgDepthPath_h
#define pvgDepthPath_h

#include "PVGSegmentationModule.h"

#include <vector>

namespace pvg
{
struct DepthPath
{
  std::vector<int> Rows; ///< f(y): the lattice row (depth index) chosen in each column
  double Score = 0.0;    ///< the sum of S along the path
};

/**
 * Optimal path through a silhouette matrix stored column by column: S(x, y) is
 * scores[x + rows * y], rows = X_max (depth samples), columns = Y_max (stroke samples).
 * `continuity` is c (>= 0). Returns an empty path when rows or columns is 0.
 */
PVGSEGMENTATION_EXPORT DepthPath OptimalDepthPath(const std::vector<float>& scores, int rows,
                                                  int columns, int continuity, bool closed);

/// Exhaustive search over every admissible path (tests only: exponential in columns).
PVGSEGMENTATION_EXPORT DepthPath BruteForceDepthPath(const std::vector<float>& scores, int rows,
                                                     int columns, int continuity, bool closed);
}

#endif
