// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgFeatureTree.h
 * @brief Exact k nearest neighbours among the pixels of an image in a low-dimensional feature
 *        space (a k-d tree, Friedman, Bentley & Finkel 1977), skipping pixels close in the image.
 *
 * Used to precompute the k-coherence candidate sets of Tong et al. (SIGGRAPH 2002): for each
 * reference pixel, the pixels whose neighbourhoods look most alike, excluding its own
 * surroundings (which look alike trivially).
 */
#ifndef pvgFeatureTree_h
#define pvgFeatureTree_h

#include "PVGTextureSynthesisModule.h"

#include <vector>

namespace pvg
{
class PVGTEXTURESYNTHESIS_EXPORT FeatureTree
{
public:
  /// `features`: `dimensions` floats per pixel of a width x height image, row by row.
  FeatureTree(const std::vector<float>& features, int dimensions, int width, int height);

  /**
   * The `k` pixels nearest to pixel `query` in feature space (squared Euclidean distance),
   * nearest first, among those more than `exclusion` pixels away from it in x or y. Ties are
   * broken by pixel index, so the answer does not depend on the order of the search. Fewer
   * than k when the image has fewer such pixels. Thread-safe (const).
   */
  std::vector<int> Nearest(int query, int k, int exclusion) const;

private:
  struct Node
  {
    int Begin, End;     // range in Order (leaves)
    int Axis = -1;      // split axis, -1 for a leaf
    float Split = 0.0f; // points with feature[Axis] < Split go left
    int Left = -1, Right = -1;
  };
  int Build(int begin, int end);
  void Search(int node, const float* query, int qx, int qy, int exclusion, float bound,
              float* offsets, void* best) const;

  const std::vector<float>& Features;
  int Dimensions;
  int Width;
  int Height;
  std::vector<int> Order;
  std::vector<float> Packed; // features in Order's sequence
  std::vector<Node> Nodes;
};
}

#endif
