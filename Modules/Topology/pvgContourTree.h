// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgContourTree.h
 * @brief The contour tree of a slice (Owada, dissertation section 5.3): each contour is a
 * node, a contour's parent is the smallest contour enclosing it, and a virtual hollow contour
 * (VHC, index -1 here) encloses everything and is the root.
 */
#ifndef pvgContourTree_h
#define pvgContourTree_h

#include "PVGTopologyModule.h"
#include "pvgContourGeometry.h"

#include <string>
#include <vector>

namespace pvg
{
struct PVGTOPOLOGY_EXPORT ContourTree
{
  /// Parent of each contour; -1 is the VHC.
  std::vector<int> Parent;

  int Size() const { return int(this->Parent.size()); }
  /// Children of contour `node` (-1: the VHC's children), in increasing index.
  std::vector<int> Children(int node) const;
  /// 1 for the VHC's children, 2 for theirs, ...
  int Depth(int node) const;
  /// e.g. "(0 (1) 2)": the VHC's children with their children in parentheses.
  std::string Describe() const;

  /// A tree from parent indices; throws std::invalid_argument on a cycle or a bad index.
  static ContourTree FromParents(const std::vector<int>& parents);
  /// The tree of `contours` (valid: simple, not crossing each other).
  static ContourTree FromContours(const std::vector<Polygon2>& contours);
};
}

#endif
