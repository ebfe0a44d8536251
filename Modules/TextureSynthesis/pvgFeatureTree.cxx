// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgFeatureTree.h"

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <utility>

namespace pvg
{
namespace
{
constexpr int LeafSize = 12;

struct Best
{
  // A bounded max-heap of (distance, index); ordering by (distance, index) makes ties stable.
  std::vector<std::pair<float, int>> Heap;
  std::size_t K;
  float Worst() const
  {
    return this->Heap.size() < this->K ? std::numeric_limits<float>::infinity()
                                       : this->Heap.front().first;
  }
  void Offer(float d, int index)
  {
    const std::pair<float, int> item(d, index);
    if (this->Heap.size() < this->K)
    {
      this->Heap.push_back(item);
      std::push_heap(this->Heap.begin(), this->Heap.end());
    }
    else if (item < this->Heap.front())
    {
      std::pop_heap(this->Heap.begin(), this->Heap.end());
      this->Heap.back() = item;
      std::push_heap(this->Heap.begin(), this->Heap.end());
    }
  }
};
}

FeatureTree::FeatureTree(const std::vector<float>& features, int dimensions, int width, int height)
  : Features(features)
  , Dimensions(dimensions)
  , Width(width)
  , Height(height)
{
  const int n = width * height;
  this->Order.resize(n);
  for (int i = 0; i < n; ++i)
  {
    this->Order[i] = i;
  }
  this->Nodes.reserve(static_cast<std::size_t>(2 * n / LeafSize + 2));
  if (n > 0)
  {
    this->Build(0, n);
  }
  // The features again in tree order, so that a leaf's points lie side by side in memory.
  this->Packed.resize(static_cast<std::size_t>(n) * dimensions);
  for (int i = 0; i < n; ++i)
  {
    std::copy(features.begin() + static_cast<std::size_t>(this->Order[i]) * dimensions,
              features.begin() + static_cast<std::size_t>(this->Order[i] + 1) * dimensions,
              this->Packed.begin() + static_cast<std::size_t>(i) * dimensions);
  }
}

int FeatureTree::Build(int begin, int end)
{
  const int id = static_cast<int>(this->Nodes.size());
  this->Nodes.push_back(Node{ begin, end });
  if (end - begin <= LeafSize)
  {
    return id;
  }
  // Split the axis of largest spread at its median.
  int axis = 0;
  float spread = -1.0f;
  for (int d = 0; d < this->Dimensions; ++d)
  {
    float lo = std::numeric_limits<float>::infinity(), hi = -lo;
    for (int i = begin; i < end; ++i)
    {
      const float v =
        this->Features[static_cast<std::size_t>(this->Order[i]) * this->Dimensions + d];
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    if (hi - lo > spread)
    {
      spread = hi - lo;
      axis = d;
    }
  }
  if (spread <= 0.0f)
  {
    return id; // all points equal: one leaf
  }
  const int mid = (begin + end) / 2;
  const auto value = [this, axis](int p) {
    return std::make_pair(this->Features[static_cast<std::size_t>(p) * this->Dimensions + axis], p);
  };
  std::nth_element(this->Order.begin() + begin, this->Order.begin() + mid,
                   this->Order.begin() + end,
                   [&value](int a, int b) { return value(a) < value(b); });
  const float split = value(this->Order[mid]).first;
  // Points equal to the split value may lie on both sides; the search visits both when needed.
  const int left = this->Build(begin, mid);
  const int right = this->Build(mid, end);
  Node& node = this->Nodes[id];
  node.Axis = axis;
  node.Split = split;
  node.Left = left;
  node.Right = right;
  return id;
}

// Depth-first search with the incremental distance bound of Arya & Mount (1993): `bound` is the
// squared distance from the query to the node's cell, `offsets` its per-axis parts.
void FeatureTree::Search(int id, const float* q, int qx, int qy, int exclusion, float bound,
                         float* offsets, void* bestPointer) const
{
  Best& best = *static_cast<Best*>(bestPointer);
  const Node& node = this->Nodes[id];
  if (node.Axis < 0)
  {
    for (int i = node.Begin; i < node.End; ++i)
    {
      const int p = this->Order[i];
      if (std::abs(p % this->Width - qx) <= exclusion &&
          std::abs(p / this->Width - qy) <= exclusion)
      {
        continue;
      }
      const float* f = this->Packed.data() + static_cast<std::size_t>(i) * this->Dimensions;
      float d = 0.0f;
      for (int j = 0; j < this->Dimensions; ++j)
      {
        const float t = f[j] - q[j];
        d += t * t;
      }
      best.Offer(d, p);
    }
    return;
  }
  const float diff = q[node.Axis] - node.Split;
  this->Search(diff < 0.0f ? node.Left : node.Right, q, qx, qy, exclusion, bound, offsets,
               bestPointer);
  const float old = offsets[node.Axis];
  const float farBound = bound - old * old + diff * diff;
  if (farBound <= best.Worst())
  {
    offsets[node.Axis] = diff;
    this->Search(diff < 0.0f ? node.Right : node.Left, q, qx, qy, exclusion, farBound, offsets,
                 bestPointer);
    offsets[node.Axis] = old;
  }
}

std::vector<int> FeatureTree::Nearest(int query, int k, int exclusion) const
{
  Best best{ {}, static_cast<std::size_t>(std::max(k, 0)) };
  if (k <= 0 || this->Nodes.empty())
  {
    return {};
  }
  const float* q = this->Features.data() + static_cast<std::size_t>(query) * this->Dimensions;
  std::vector<float> offsets(this->Dimensions, 0.0f);
  this->Search(0, q, query % this->Width, query / this->Width, exclusion, 0.0f, offsets.data(),
               &best);
  std::sort(best.Heap.begin(), best.Heap.end());
  std::vector<int> result;
  result.reserve(best.Heap.size());
  for (const auto& item : best.Heap)
  {
    result.push_back(item.second);
  }
  return result;
}
}
