// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgStackRanking.h
 * @brief The one entry point of contour topology for a whole stack: every interspace
 * enumerated (pvgStackTopology.h), the candidates ranked by the evidence in the traced
 * contours, and the stack-wide candidates (one choice per interspace) ranked, for the CLI,
 * the filters and the studio alike.
 *
 * Ranking by evidence (the default). Owada (dissertation section 5.3.3) ranks by the fewest
 * singular points, then the smallest sum of distances between connected contours; on whole
 * organs that lets sections that visibly continue into the next slice end instead (a cap)
 * because a join and a cap cost one singular point each. The evidence ranking weighs, per
 * interspace of height h, only the traced contours (their areas and positions, never what
 * lies between the slices):
 * - a connection of the lower contours L with the upper contours U costs
 *   h/2 * (area(L) + area(U) - 2 overlap(L, U)), the area of their projections' symmetric
 *   difference times half the spacing: the volume a linear morph between them leaves
 *   uncertain (0 for identical projections). A node's region is the alternating sum of its
 *   contours' interiors (a contour merged with its hole is the material between them);
 * - a contour of area A that vanishes (an E0 cap, on either side) costs h/2 * A: the volume of
 *   the section that must end within one spacing;
 * so a contour that overlaps its neighbour is joined to it (an E1) rather than capped. The
 * auto number of singular points also tries the smallest number plus two (a split and a cap
 * instead of a forced connection). Stack-wide, the candidates are ordered by the number of
 * connected components of the whole object (fewer first: an organ is one piece), then the
 * summed cost, then Owada's criteria (singular points, then the sum of distances) as the last
 * ties. The components are counted exactly over the kept per-interspace candidates by a
 * dynamic programme whose state is how the current slice's contours are connected below.
 * Between components and cost comes the number of interspaces whose part of the initial mesh
 * (meshed from the two slices' contours alone, uncapped) intersects itself (CGAL).
 * Among the best candidates with the fewest components, the first whose initial mesh does not
 * intersect itself (CGAL) is put first (EmbeddingChecks).
 *
 * Ranking "dissertation": per interspace Owada's order; stack-wide the smallest total of
 * singular points, then of the distances (as the studio ranked before).
 */
#ifndef pvgStackRanking_h
#define pvgStackRanking_h

#include "PVGTopologyModule.h"
#include "pvgContourStack.h"
#include "pvgStackTopology.h"

#include <string>
#include <vector>

namespace pvg
{
enum class TopologyRanking
{
  Evidence,    ///< overlap and cap costs, then components (see above)
  Dissertation ///< fewest singular points, then the sum of distances (Owada)
};

/// "evidence" or "dissertation"; throws pvg::InputError for anything else.
PVGTOPOLOGY_EXPORT TopologyRanking ParseTopologyRanking(const std::string& text);
PVGTOPOLOGY_EXPORT const char* TopologyRankingName(TopologyRanking ranking);

struct StackRankingOptions
{
  StackTopologyOptions Topology; ///< per interspace (TopK: the candidates kept per interspace)
  TopologyRanking Ranking = TopologyRanking::Evidence;
  int StackTopK = 20; ///< stack-wide candidates listed
  /// Evidence: an interspace with at most this many candidates at a level is scored in full;
  /// above it, Owada's best 256 of that level are re-scored.
  double ScoreAllLimit = 2e5;
  /// Evidence: dynamic-programme states kept per interspace.
  int MaximumStates = 400;
  /// Evidence: per interspace the best this many candidates' part of the initial mesh is
  /// checked for self-intersection (the others count as intersecting); then the initial meshes
  /// of up to this many of the best stack candidates (with the fewest components), and the
  /// first that does not intersect itself is moved to the front (0: no check). The meshes are
  /// made from the contours alone, so the ranking still sees nothing else.
  int EmbeddingChecks = 8;
};

/// One choice per interspace.
struct StackCandidate
{
  std::vector<int> Ranks; ///< rank in each interspace's Top
  int Components = 0;     ///< connected components of the whole object
  double Cost = 0.0;      ///< summed evidence cost (0 for the dissertation ranking)
  int SingularPoints = 0;
  double Objective = 0.0; ///< summed distances (Owada's objective)
  /// Whether its initial mesh intersects itself: 1 yes, 0 no, -1 not checked.
  int SelfIntersecting = -1;
};

struct StackTopology
{
  TopologyRanking Ranking = TopologyRanking::Evidence;
  std::vector<InterspaceCandidates> Interspaces; ///< Top ordered by the ranking
  std::vector<StackCandidate> Candidates;        ///< best first
};

/// Enumerates and ranks the whole stack (validated). Throws pvg::InputError as EnumerateStack.
/// With Topology.Enumeration.CountOnly only the counts are filled.
PVGTOPOLOGY_EXPORT StackTopology RankStack(const ContourStack& stack,
                                           const StackRankingOptions& options);

/// The per-interspace candidates of stack candidate `index`.
PVGTOPOLOGY_EXPORT std::vector<TopologyCandidate> ChosenCandidates(const StackTopology& topology,
                                                                   std::size_t index);
/// The per-interspace candidates of explicit ranks (one per interspace). Throws
/// pvg::InputError naming the interspace when a rank is not listed.
PVGTOPOLOGY_EXPORT std::vector<TopologyCandidate> ChosenCandidates(const StackTopology& topology,
                                                                   const std::vector<int>& ranks);

/// Connected components of the object a choice per interspace makes (the mesh's components).
PVGTOPOLOGY_EXPORT int CountStackComponents(const ContourStack& stack,
                                            const std::vector<TopologyCandidate>& chosen);

/// The evidence cost of one candidate of the interspace between `lower` and `upper`.
PVGTOPOLOGY_EXPORT double EvidenceCost(const TopologyCandidate& candidate,
                                       const ContourSlice& lower, const ContourSlice& upper,
                                       const struct SliceOverlap& overlap);

/// The report JSON of TopologyReportJSON plus "ranking" and "stack_candidates":
/// [{"rank":k,"components":c,"cost":x,"singular_points":s,"objective":d,"ranks":[...]}].
PVGTOPOLOGY_EXPORT std::string StackTopologyReportJSON(const ContourStack& stack,
                                                       const StackTopology& topology,
                                                       const std::vector<int>& chosen,
                                                       std::size_t listed);

/// Encodes a choice as one integer per contour entry: for interspace i, the contours of slice
/// i then of slice i+1, each the index of the node it belongs to in the common tree, -1 when
/// it vanishes (E0). DecodeChoice rebuilds the candidates (operators included) from it.
PVGTOPOLOGY_EXPORT std::vector<int> EncodeChoice(const ContourStack& stack,
                                                 const std::vector<TopologyCandidate>& chosen);
PVGTOPOLOGY_EXPORT int EncodedChoiceSize(const ContourStack& stack);
PVGTOPOLOGY_EXPORT std::vector<TopologyCandidate> DecodeChoice(const ContourStack& stack,
                                                               const std::vector<int>& code);
}

#endif
