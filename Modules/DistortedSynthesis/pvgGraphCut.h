// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgGraphCut.h
 * @brief Minimum s-t cut of an undirected graph with terminal links, by Boykov & Kolmogorov's
 *        max-flow ("An experimental comparison of min-cut/max-flow algorithms", PAMI 2004)
 *        from Boost.Graph (`boost::boykov_kolmogorov_max_flow`). Boost stays in pvgGraphCut.cxx.
 */
#ifndef pvgGraphCut_h
#define pvgGraphCut_h

#include "PVGDistortedSynthesisModule.h"

#include <cstddef>
#include <vector>

namespace pvg
{
/// An undirected edge: capacity in both directions.
struct PVGDISTORTEDSYNTHESIS_EXPORT CutEdge
{
  std::size_t A = 0;
  std::size_t B = 0;
  double Capacity = 0.0;
};

struct PVGDISTORTEDSYNTHESIS_EXPORT CutResult
{
  /// The cut's cost: the capacities of the edges and terminal links it severs. Infinity when
  /// every cut severs an infinite link (a node tied to both terminals, or a path of them).
  double Value = 0.0;
  /// Per node: 1 on the source side (reachable from the source in the residual graph).
  std::vector<unsigned char> SourceSide;
};

/**
 * The minimum cut. `source[i]` and `sink[i]` are node i's terminal links (0 for none,
 * infinity for a node tied to that terminal). Throws pvg::InputError for an edge naming a node
 * out of range, negative or NaN capacities, or terminal vectors of the wrong size.
 */
PVGDISTORTEDSYNTHESIS_EXPORT CutResult MinimumCut(std::size_t nodes,
                                                  const std::vector<CutEdge>& edges,
                                                  const std::vector<double>& source,
                                                  const std::vector<double>& sink);
}

#endif
