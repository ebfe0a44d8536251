// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgStackTopology.h
 * @brief The enumerator over a whole contour stack: one ranked candidate list per interspace,
 * errors naming the interspace, and the report JSON shared by the CLI and the filters.
 *
 * Report: {"slices":[{"z":z,"contours":n,"tree":"(0 (1) 2)"}],
 *          "interspaces":[{"index":i,"z":[z0,z1],"contours":[n0,n1],"singular_points":s,
 *            "candidates":count,"chosen":rank,"top":[{"rank":r,"singular_points":s,
 *            "objective":d,"operators":{"lower":["E0(2)",...],"upper":[...]},
 *            "correspondence":[["0+1","0"],...]}]}]}
 * Contours are named by their index in the slice; merged nodes join indices with '+'.
 */
#ifndef pvgStackTopology_h
#define pvgStackTopology_h

#include "PVGTopologyModule.h"
#include "pvgContourStack.h"
#include "pvgTopologyEnumerator.h"

#include <string>
#include <vector>

namespace pvg
{
struct StackTopologyOptions
{
  EnumerationOptions Enumeration;
  /// Per interspace: singular points (-1: auto); shorter than the interspaces: Enumeration's.
  std::vector<int> SingularPoints;
};

/// Ranks every interspace; throws pvg::InputError "interspace I (z A to B): ...".
PVGTOPOLOGY_EXPORT std::vector<InterspaceCandidates> EnumerateStack(
  const ContourStack& stack, const StackTopologyOptions& options);
/// The report JSON; `chosen` (rank per interspace, may be empty) fills "chosen".
PVGTOPOLOGY_EXPORT std::string TopologyReportJSON(const ContourStack& stack,
                                                  const std::vector<InterspaceCandidates>& results,
                                                  const std::vector<int>& chosen);
/// The correspondence as text, "0+1>0 2>1" (lower node > upper node).
PVGTOPOLOGY_EXPORT std::string DescribeCorrespondence(const TopologyCandidate& candidate);
/// Operators of both sides, "lower: E0(2) E1_SI(0,1); upper: -".
PVGTOPOLOGY_EXPORT std::string DescribeOperators(const TopologyCandidate& candidate);
}

#endif
