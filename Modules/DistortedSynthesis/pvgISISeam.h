// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgISISeam.h
 * @brief Stitching two ISIs along a minimum-cost seam: the graph cut of Kwatra et al.'s
 *        "Graphcut Textures" (SIGGRAPH 2003) extended to point sets (dissertation, appendix
 *        A.2.3, A.2.5 and A.2.6).
 *
 * - Overlap: a point of one ISI is in the overlap when it lies in the other's alpha shape.
 * - Nodes: the overlap points of the denser ISI (the one with more points in the overlap, which
 *   covers the same region with more samples); edges: its alpha-shape edges between them.
 * - Node cost: the squared colour difference (summed over channels) to the nearest point of the
 *   other ISI (0-order interpolation, as the appendix prescribes); edge cost: the sum of its two
 *   nodes' costs.
 * - Terminals: a node with an alpha-shape edge to a point of its own ISI outside the overlap is
 *   tied to its own ISI's terminal; a node on its ISI's outer boundary where the other ISI lies
 *   beyond it (the point half alpha outside the boundary edge is in the other's shape) to the
 *   other's; optionally the nodes near a centre to the new ISI (Kwatra's
 *   constraint for patches placed wholly inside the synthesized region). Infinite links; a
 *   node both ways keeps its own side.
 * - Merging: nodes on the other's side of the cut are removed; the kept region of the node ISI
 *   is the alpha shape of its remaining points, and every point of the other ISI inside it is
 *   removed. Seam nodes (midpoints of the cut edges, with the edge's cost) are thinned to every
 *   other one by keeping a node only when no kept one lies within the mean cut-edge length.
 */
#ifndef pvgISISeam_h
#define pvgISISeam_h

#include "PVGDistortedSynthesisModule.h"
#include "pvgISI.h"

#include <cstddef>
#include <vector>

namespace pvg
{
struct PVGDISTORTEDSYNTHESIS_EXPORT SeamNode
{
  double X = 0.0;
  double Y = 0.0;
  double Cost = 0.0; ///< the cut edge's cost (squared colour differences of its two nodes)
};

struct PVGDISTORTEDSYNTHESIS_EXPORT StitchOptions
{
  double Alpha = 1.0; ///< alpha radius of both ISIs' shapes (pixels)
  /// When CentreRadius > 0, nodes within it of (CentreX, CentreY) are tied to the new ISI.
  double CentreX = 0.0;
  double CentreY = 0.0;
  double CentreRadius = 0.0;
  /// Points (x, y interleaved) asked about: does the merged result take them from the new ISI?
  const std::vector<double>* Queries = nullptr;
};

struct PVGDISTORTEDSYNTHESIS_EXPORT StitchResult
{
  std::vector<unsigned char> KeepOld; ///< per point of the old ISI
  std::vector<unsigned char> KeepNew; ///< per point of the new ISI
  std::vector<SeamNode> Seam;         ///< thinned seam nodes
  std::vector<unsigned char> QueriesInNew; ///< per query point
  std::vector<std::size_t> NewTriangles;   ///< the new ISI's alpha-shape triangles
  double CutCost = 0.0;        ///< the minimum cut's value (0 without overlap)
  bool NewIsDenser = false;    ///< whose points the graph's nodes are
  std::size_t OverlapOld = 0;  ///< old points in the new ISI's shape
  std::size_t OverlapNew = 0;  ///< new points in the old ISI's shape
  std::size_t GraphNodes = 0;
  std::size_t GraphEdges = 0;
  bool DualCut = false; ///< the cut was the dual graph's shortest path (pvg::MinimumCutPlanar)
};

/**
 * Stitches `patch` (new) onto `old`. Both must have the same channel count (else
 * pvg::InputError). Without overlap both are kept whole.
 */
PVGDISTORTEDSYNTHESIS_EXPORT StitchResult StitchISIs(const ISI& old, const ISI& patch,
                                                     const StitchOptions& options);

/// The merged ISI: the kept old points then the kept new ones.
PVGDISTORTEDSYNTHESIS_EXPORT ISI MergeISIs(const ISI& old, const ISI& patch,
                                           const StitchResult& stitch);
}

#endif
