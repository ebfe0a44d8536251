// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgTopologyEnumerator.h
 * @brief Owada's topology enumerator (dissertation section 5.3): every way the contours of two
 * neighbouring slices can connect, by Morse operators on their contour trees, counted and
 * ranked without holding all candidates.
 *
 * A transformation of a slice's contour tree is a set of E0 marks (top-down, never the VHC; a
 * marked contour vanishes with all its descendants) and an index assignment of the surviving
 * contours: contours with one index merge through E1_SI (siblings) and E1_PC (parent and
 * child), repeated until no two neighbouring nodes share an index; an assignment leaving two
 * non-adjacent nodes with one index is invalid. The order of operators is not distinguished.
 * Every vanished contour is one e0 singular point and every merge one e1, so a transformation
 * of a tree of n contours to m nodes uses n - m singular points.
 *
 * A candidate of an interspace is a pair of transformations (one per slice) whose trees are
 * identical, with one node correspondence (an isomorphism of rooted trees), whose singular
 * points add up to the requested number. Merged nodes are told apart by the contours they
 * hold. For sibling-only slices: 3 and 3 contours, 0 singular points: 6 candidates; 3 and 4
 * with 1: 60; 4 and 2 with 2: 50; 3 and 6 with 3: 2,100.
 *
 * Ranking: fewer singular points first, then the smaller objective, the sum of the distances
 * between connected contours: for each node of the common tree the distance between the
 * area-weighted centroids of the contours it joins on either slice, plus for each e1 the gap
 * between the two contours it joins, plus for each e0 the radius of the vanishing contour.
 * Candidates are streamed; only the top K are kept (branch and bound over correspondences),
 * the rest are counted in closed form per tree shape.
 */
#ifndef pvgTopologyEnumerator_h
#define pvgTopologyEnumerator_h

#include "PVGTopologyModule.h"
#include "pvgContourGeometry.h"
#include "pvgContourTree.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace pvg
{
/// A set of the original contours of a slice (bit i: contour i). At most 64 contours.
using ContourMask = std::uint64_t;

enum class MorseOperatorType
{
  E0,    ///< a contour vanishes (a peak or a pit)
  E1_SI, ///< two sibling contours join
  E1_PC  ///< a parent contour joins one of its children
};

struct MorseOperator
{
  MorseOperatorType Type = MorseOperatorType::E0;
  ContourMask First = 0;  ///< E0: the contour; E1_SI: one sibling; E1_PC: the parent
  ContourMask Second = 0; ///< E1_SI: the other sibling; E1_PC: the child; E0: 0
};

/// "E0(2)", "E1_SI(0,1)", "E1_PC(0+3,4)": contours by index, merged nodes joined with '+'.
PVGTOPOLOGY_EXPORT std::string DescribeOperator(const MorseOperator& op);
PVGTOPOLOGY_EXPORT std::string DescribeMask(ContourMask mask);

struct PVGTOPOLOGY_EXPORT TreeTransformation
{
  ContourMask Removed = 0;              ///< vanished contours
  std::vector<ContourMask> Nodes;       ///< the resulting tree's nodes: the contours each joins
  std::vector<int> Parent;              ///< parent node per node, -1: the VHC
  std::vector<MorseOperator> Operators; ///< E0 (innermost first), then E1 in an order that applies
  int SingularPoints() const { return int(this->Operators.size()); }
};

/// Applies E0 marks (`removed`, closed under descendants) and an index assignment (one index
/// per contour; ignored for removed ones). Returns false when the assignment is invalid.
PVGTOPOLOGY_EXPORT bool ApplyIndexing(const ContourTree& tree, ContourMask removed,
                                      const std::vector<int>& index, TreeTransformation& out);

/// Streams every transformation of `tree` to exactly `nodes` nodes (n - nodes singular points).
PVGTOPOLOGY_EXPORT void EnumerateTransformations(
  const ContourTree& tree, int nodes, const std::function<void(const TreeTransformation&)>& visit);

/// Upper bound of how many transformations of n contours to m nodes exist (exact for
/// siblings: the sum over j of C(n, j) S(n - j, m)).
PVGTOPOLOGY_EXPORT double TransformationBound(int n, int m);

/// Canonical code of a transformation's tree (AHU) and the number of its automorphisms.
struct TreeShape
{
  std::string Code;
  std::vector<std::string> NodeCodes; ///< the subtree code of each node
  std::uint64_t Automorphisms = 1;
};
PVGTOPOLOGY_EXPORT TreeShape ShapeOf(const TreeTransformation& transformation);

/// Per-contour measures of a slice that the objective uses.
struct PVGTOPOLOGY_EXPORT SliceGeometry
{
  std::vector<Point2> Centroids;
  std::vector<double> Areas;
  std::vector<double> Radii;             ///< sqrt(area / pi)
  std::vector<std::vector<double>> Gaps; ///< closest distance between contours
  static SliceGeometry FromContours(const std::vector<Polygon2>& contours);
  /// n contours at the origin with unit areas and zero gaps (trees without geometry).
  static SliceGeometry Neutral(int n);
};

struct PVGTOPOLOGY_EXPORT TopologyCandidate
{
  int SingularPoints = 0;
  double Objective = 0.0;
  /// The evidence cost (pvgStackRanking.h); 0 until a ranking by evidence fills it.
  double Cost = 0.0;
  /// Whether this interspace's part of the initial mesh intersects itself (evidence ranking;
  /// -1: not checked).
  int SelfIntersecting = -1;
  TreeTransformation Lower; ///< the transformation of the lower slice (smaller z)
  TreeTransformation Upper;
  std::vector<int> Correspondence; ///< Lower node i joins Upper node Correspondence[i]
};

struct EnumerationOptions
{
  int SingularPoints = -1;             ///< -1: the smallest number with a candidate
  int TopK = 20;                       ///< candidates kept, best first
  bool CountOnly = false;              ///< count, list none
  double MaximumCandidates = 1e8;      ///< more candidates than this: refused (not CountOnly)
  double MaximumTransformations = 2e7; ///< per slice; beyond this the interspace is refused
};

struct PVGTOPOLOGY_EXPORT InterspaceCandidates
{
  int LowerContours = 0;
  int UpperContours = 0;
  int SingularPoints = 0;
  std::uint64_t Count = 0; ///< number of candidates (saturates at 2^64-1)
  bool Saturated = false;
  std::vector<TopologyCandidate> Top; ///< best first
};

/// The smallest number of singular points for which a candidate exists (always exists: every
/// contour may vanish). Throws pvg::InputError when a slice is beyond the limits.
PVGTOPOLOGY_EXPORT int MinimumSingularPoints(const ContourTree& lower, const ContourTree& upper,
                                             double maximumTransformations = 2e7);
/// Number of candidates with `singularPoints` singular points (saturating).
PVGTOPOLOGY_EXPORT std::uint64_t CountCandidates(const ContourTree& lower, const ContourTree& upper,
                                                 int singularPoints,
                                                 double maximumTransformations = 2e7);
/// Counts and ranks the candidates of an interspace. Throws pvg::InputError (naming the count
/// and the limit) when there are more than options.MaximumCandidates and not CountOnly.
PVGTOPOLOGY_EXPORT InterspaceCandidates EnumerateInterspace(const ContourTree& lower,
                                                            const ContourTree& upper,
                                                            const SliceGeometry& lowerGeometry,
                                                            const SliceGeometry& upperGeometry,
                                                            const EnumerationOptions& options);
/// Streams every candidate, unranked (for tests and exports); memory independent of the count.
PVGTOPOLOGY_EXPORT void VisitCandidates(const ContourTree& lower, const ContourTree& upper,
                                        const SliceGeometry& lowerGeometry,
                                        const SliceGeometry& upperGeometry, int singularPoints,
                                        const std::function<void(const TopologyCandidate&)>& visit);
}

#endif
