// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgGraphCut.h
 * @brief Minimum s-t cut of an undirected graph with terminal links, by Boykov & Kolmogorov's
 *        max-flow ("An experimental comparison of min-cut/max-flow algorithms", PAMI 2004):
 *        PVG's own implementation on flat arrays (pvgGraphCut.cxx), and Boost.Graph's
 *        `boost::boykov_kolmogorov_max_flow` as the reference it is tested and timed against
 *        (pvgGraphCutBoost.cxx, the one file that includes Boost.Graph).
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

/**
 * The minimum cut of a seam graph drawn in the plane: `xy` holds each node's position (x, y),
 * and the edges, taken in the angular order around each node, must form a planar embedding
 * (checked by Euler's formula on the faces they trace, V - E + F = 2). When every tied node lies
 * once on the outer face, the source-tied ones in one run along it and the sink-tied ones in
 * another, and every link is 0 or infinite, the cut is a shortest path in the dual graph
 * between the two stretches of the outer face that separate the runs (Reif 1983; Hassin
 * 1981), found by Dijkstra; the partition is the source nodes' side of the path's edges.
 * Otherwise, or if a check fails, the cut is pvg::MinimumCut's. `dual` (optional) says which
 * was used. Throws as MinimumCut does, and for `xy` of the wrong size.
 */
PVGDISTORTEDSYNTHESIS_EXPORT CutResult MinimumCutPlanar(std::size_t nodes,
                                                        const std::vector<double>& xy,
                                                        const std::vector<CutEdge>& edges,
                                                        const std::vector<double>& source,
                                                        const std::vector<double>& sink,
                                                        bool* dual = nullptr);

/**
 * The same cut by Boost.Graph's boykov_kolmogorov_max_flow (same value; where several minimum
 * cuts exist the partition may differ). The reference for tests and benchmarks: about 5 times
 * slower on the seam graphs (its adjacency list and property maps; see benchmarks.md).
 */
PVGDISTORTEDSYNTHESIS_EXPORT CutResult MinimumCutBoost(std::size_t nodes,
                                                       const std::vector<CutEdge>& edges,
                                                       const std::vector<double>& source,
                                                       const std::vector<double>& sink);
}

#endif
