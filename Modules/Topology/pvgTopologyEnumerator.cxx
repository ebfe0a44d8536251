// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgTopologyEnumerator.h"

#include "pvgError.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <queue>
#include <sstream>

namespace pvg
{
namespace
{
std::uint64_t SaturatingMultiply(std::uint64_t a, std::uint64_t b, bool& saturated)
{
  if (a != 0 && b > std::numeric_limits<std::uint64_t>::max() / a)
  {
    saturated = true;
    return std::numeric_limits<std::uint64_t>::max();
  }
  return a * b;
}

std::uint64_t SaturatingAdd(std::uint64_t a, std::uint64_t b, bool& saturated)
{
  if (a > std::numeric_limits<std::uint64_t>::max() - b)
  {
    saturated = true;
    return std::numeric_limits<std::uint64_t>::max();
  }
  return a + b;
}

std::string Thousands(double value)
{
  std::ostringstream text;
  text.precision(0);
  text << std::fixed << value;
  std::string digits = text.str();
  for (int i = int(digits.size()) - 3; i > 0; i -= 3)
  {
    digits.insert(std::size_t(i), ",");
  }
  return digits;
}
}

std::string DescribeMask(ContourMask mask)
{
  std::string text;
  for (int i = 0; i < 64; ++i)
  {
    if (mask & (ContourMask(1) << i))
    {
      text += (text.empty() ? "" : "+") + std::to_string(i);
    }
  }
  return text;
}

std::string DescribeOperator(const MorseOperator& op)
{
  switch (op.Type)
  {
    case MorseOperatorType::E0:
      return "E0(" + DescribeMask(op.First) + ")";
    case MorseOperatorType::E1_SI:
      return "E1_SI(" + DescribeMask(op.First) + "," + DescribeMask(op.Second) + ")";
    case MorseOperatorType::E1_PC:
      return "E1_PC(" + DescribeMask(op.First) + "," + DescribeMask(op.Second) + ")";
  }
  return "";
}

bool ApplyIndexing(const ContourTree& tree, ContourMask removed, const std::vector<int>& index,
                   TreeTransformation& out)
{
  const int n = tree.Size();
  out = TreeTransformation();
  out.Removed = removed;
  // E0 operators, innermost first.
  std::vector<int> removedContours;
  for (int i = 0; i < n; ++i)
  {
    if (removed & (ContourMask(1) << i))
    {
      removedContours.push_back(i);
    }
  }
  std::stable_sort(removedContours.begin(), removedContours.end(),
                   [&](int a, int b) { return tree.Depth(a) > tree.Depth(b); });
  for (int c : removedContours)
  {
    out.Operators.push_back({ MorseOperatorType::E0, ContourMask(1) << c, 0 });
  }

  // Working tree over contour slots: a merged node lives in the slot of its first contour.
  std::vector<int> parent(n, -2), label(n, -1);
  std::vector<ContourMask> mask(n, 0);
  for (int i = 0; i < n; ++i)
  {
    if (!(removed & (ContourMask(1) << i)))
    {
      parent[i] = tree.Parent[i];
      label[i] = index[i];
      mask[i] = ContourMask(1) << i;
    }
  }
  bool merged = true;
  while (merged)
  {
    merged = false;
    for (int u = 0; u < n && !merged; ++u)
    {
      if (parent[u] == -2)
      {
        continue;
      }
      for (int v = 0; v < n && !merged; ++v)
      {
        if (v == u || parent[v] == -2 || label[v] != label[u])
        {
          continue;
        }
        if (v > u && parent[v] == parent[u])
        {
          // E1_SI: the new node's children are the union of both.
          out.Operators.push_back({ MorseOperatorType::E1_SI, mask[u], mask[v] });
          for (int w = 0; w < n; ++w)
          {
            if (parent[w] == v)
            {
              parent[w] = u;
            }
          }
          mask[u] |= mask[v];
          parent[v] = -2;
          merged = true;
        }
        else if (parent[v] == u)
        {
          // E1_PC: the child's children become siblings of the new node.
          out.Operators.push_back({ MorseOperatorType::E1_PC, mask[u], mask[v] });
          for (int w = 0; w < n; ++w)
          {
            if (parent[w] == v)
            {
              parent[w] = parent[u];
            }
          }
          mask[u] |= mask[v];
          parent[v] = -2;
          merged = true;
        }
      }
    }
  }
  std::vector<int> slots;
  for (int i = 0; i < n; ++i)
  {
    if (parent[i] != -2)
    {
      for (int j : slots)
      {
        if (label[j] == label[i])
        {
          return false; // two nodes with one index that cannot join
        }
      }
      slots.push_back(i);
    }
  }
  std::vector<int> nodeOfSlot(n, -1);
  for (std::size_t k = 0; k < slots.size(); ++k)
  {
    nodeOfSlot[slots[k]] = int(k);
  }
  for (int slot : slots)
  {
    out.Nodes.push_back(mask[slot]);
    out.Parent.push_back(parent[slot] < 0 ? -1 : nodeOfSlot[parent[slot]]);
  }
  return true;
}

void EnumerateTransformations(const ContourTree& tree, int nodes,
                              const std::function<void(const TreeTransformation&)>& visit)
{
  const int n = tree.Size();
  if (n > 64)
  {
    throw InputError("more than 64 contours on a slice");
  }
  if (nodes < 0 || nodes > n)
  {
    return;
  }
  // Breadth-first order: parents before children (E0 marks are set top-down).
  std::vector<int> order;
  std::vector<int> frontier = tree.Children(-1);
  while (!frontier.empty())
  {
    std::vector<int> next;
    for (int node : frontier)
    {
      order.push_back(node);
      for (int child : tree.Children(node))
      {
        next.push_back(child);
      }
    }
    frontier = next;
  }
  const int maxRemoved = n - nodes;
  std::vector<int> index(n, -1);
  std::vector<int> survivors;
  TreeTransformation transformation;

  // Restricted growth strings over the survivors with exactly `nodes` blocks.
  std::function<void(std::size_t, int, ContourMask)> assign = [&](std::size_t k, int used,
                                                                  ContourMask removed) {
    const int left = int(survivors.size() - k);
    if (used + left < nodes)
    {
      return;
    }
    if (k == survivors.size())
    {
      if (used == nodes && ApplyIndexing(tree, removed, index, transformation))
      {
        visit(transformation);
      }
      return;
    }
    for (int label = 0; label <= std::min(used, nodes - 1); ++label)
    {
      index[survivors[k]] = label;
      assign(k + 1, std::max(used, label + 1), removed);
    }
    index[survivors[k]] = -1;
  };

  std::function<void(std::size_t, ContourMask, int)> mark = [&](std::size_t k, ContourMask removed,
                                                                int count) {
    if (k == order.size())
    {
      survivors.clear();
      for (int i = 0; i < n; ++i)
      {
        if (!(removed & (ContourMask(1) << i)))
        {
          survivors.push_back(i);
        }
      }
      assign(0, 0, removed);
      return;
    }
    const int node = order[k];
    const int p = tree.Parent[node];
    if (p >= 0 && (removed & (ContourMask(1) << p)))
    {
      // Vanishes with its marked ancestor.
      if (count + 1 <= maxRemoved)
      {
        mark(k + 1, removed | (ContourMask(1) << node), count + 1);
      }
      return;
    }
    mark(k + 1, removed, count);
    if (count + 1 <= maxRemoved)
    {
      mark(k + 1, removed | (ContourMask(1) << node), count + 1);
    }
  };
  mark(0, 0, 0);
}

double TransformationBound(int n, int m)
{
  if (m < 0 || m > n)
  {
    return 0.0;
  }
  // Stirling numbers of the second kind S(k, m) for k <= n, binomials C(n, j).
  std::vector<std::vector<double>> stirling(n + 1, std::vector<double>(m + 1, 0.0));
  stirling[0][0] = 1.0;
  for (int k = 1; k <= n; ++k)
  {
    for (int b = 1; b <= std::min(k, m); ++b)
    {
      stirling[k][b] = double(b) * stirling[k - 1][b] + stirling[k - 1][b - 1];
    }
  }
  double total = 0.0, binomial = 1.0;
  for (int j = 0; j <= n - m; ++j)
  {
    total += binomial * stirling[n - j][m];
    binomial = binomial * double(n - j) / double(j + 1);
  }
  return total;
}

TreeShape ShapeOf(const TreeTransformation& t)
{
  const int m = int(t.Nodes.size());
  TreeShape shape;
  shape.NodeCodes.assign(m, "");
  std::vector<std::vector<int>> children(m + 1);
  for (int i = 0; i < m; ++i)
  {
    children[t.Parent[i] < 0 ? m : t.Parent[i]].push_back(i);
  }
  std::uint64_t automorphisms = 1;
  std::function<std::string(int)> code = [&](int node) {
    std::vector<std::string> codes;
    for (int child : children[node])
    {
      codes.push_back(code(child));
    }
    std::sort(codes.begin(), codes.end());
    std::string text = "(";
    for (std::size_t i = 0; i < codes.size(); ++i)
    {
      text += codes[i];
      // Identical subtrees may be permuted: multiplicity factorials.
      std::size_t run = 1;
      while (i >= run && codes[i - run] == codes[i])
      {
        ++run;
      }
      automorphisms *= std::uint64_t(run);
    }
    text += ")";
    if (node < m)
    {
      shape.NodeCodes[node] = text;
    }
    return text;
  };
  shape.Code = code(m);
  shape.Automorphisms = automorphisms;
  return shape;
}

SliceGeometry SliceGeometry::FromContours(const std::vector<Polygon2>& contours)
{
  SliceGeometry g;
  const int n = int(contours.size());
  g.Gaps.assign(n, std::vector<double>(n, 0.0));
  for (int i = 0; i < n; ++i)
  {
    g.Centroids.push_back(AreaCentroid(contours[i]));
    g.Areas.push_back(std::abs(SignedArea(contours[i])));
    g.Radii.push_back(std::sqrt(g.Areas.back() / 3.141592653589793));
    for (int j = 0; j < i; ++j)
    {
      g.Gaps[i][j] = g.Gaps[j][i] = ClosestVertices(contours[i], contours[j]).Distance;
    }
  }
  return g;
}

SliceGeometry SliceGeometry::Neutral(int n)
{
  SliceGeometry g;
  g.Centroids.assign(n, Point2{ 0.0, 0.0 });
  g.Areas.assign(n, 1.0);
  g.Radii.assign(n, 0.0);
  g.Gaps.assign(n, std::vector<double>(n, 0.0));
  return g;
}

namespace
{
/// A transformation with what ranking needs.
struct Prepared
{
  TreeTransformation T;
  double Cost = 0.0;             ///< e0 radii and e1 gaps
  std::vector<Point2> Centroids; ///< per node
  std::vector<int> CodeIds;      ///< per node, shared dictionary
  std::vector<int> Order;        ///< nodes parents first
  std::uint64_t Automorphisms = 1;
  int ShapeId = 0;
};

struct Side
{
  std::vector<Prepared> Items;
  std::map<int, std::vector<int>> ByShape;
};

void CheckBound(const ContourTree& tree, int nodes, double limit)
{
  const double bound = TransformationBound(tree.Size(), nodes);
  if (bound > limit)
  {
    throw InputError("a slice with " + std::to_string(tree.Size()) + " contours has up to " +
                     Thousands(bound) + " transformations to " + std::to_string(nodes) +
                     " nodes, more than the limit " + Thousands(limit) +
                     "; give fewer singular points or fewer contours");
  }
}

Side Prepare(const ContourTree& tree, const SliceGeometry& geometry, int nodes,
             std::map<std::string, int>& codes, double limit, bool withGeometry)
{
  CheckBound(tree, nodes, limit);
  Side side;
  auto codeId = [&](const std::string& code) {
    auto it = codes.emplace(code, int(codes.size()));
    return it.first->second;
  };
  EnumerateTransformations(tree, nodes, [&](const TreeTransformation& t) {
    Prepared p;
    p.T = t;
    const TreeShape shape = ShapeOf(t);
    p.Automorphisms = shape.Automorphisms;
    p.ShapeId = codeId(shape.Code);
    const int m = int(t.Nodes.size());
    for (int k = 0; k < m; ++k)
    {
      p.CodeIds.push_back(codeId(shape.NodeCodes[k]));
    }
    if (withGeometry)
    {
      for (const MorseOperator& op : t.Operators)
      {
        if (op.Type == MorseOperatorType::E0)
        {
          p.Cost += geometry.Radii[__builtin_ctzll(op.First)];
        }
        else
        {
          double gap = std::numeric_limits<double>::infinity();
          for (int i = 0; i < tree.Size(); ++i)
          {
            for (int j = 0; j < tree.Size(); ++j)
            {
              if ((op.First >> i & 1) && (op.Second >> j & 1))
              {
                gap = std::min(gap, geometry.Gaps[i][j]);
              }
            }
          }
          p.Cost += gap;
        }
      }
      for (int k = 0; k < m; ++k)
      {
        double x = 0.0, y = 0.0, area = 0.0;
        for (int i = 0; i < tree.Size(); ++i)
        {
          if (t.Nodes[k] >> i & 1)
          {
            x += geometry.Areas[i] * geometry.Centroids[i][0];
            y += geometry.Areas[i] * geometry.Centroids[i][1];
            area += geometry.Areas[i];
          }
        }
        p.Centroids.push_back(area > 0.0 ? Point2{ x / area, y / area } : Point2{ 0.0, 0.0 });
      }
    }
    // Parents before children.
    std::vector<int> depth(m, 0);
    for (int k = 0; k < m; ++k)
    {
      for (int q = t.Parent[k]; q >= 0; q = t.Parent[q])
      {
        ++depth[k];
      }
      p.Order.push_back(k);
    }
    std::stable_sort(p.Order.begin(), p.Order.end(),
                     [&](int a, int b) { return depth[a] < depth[b]; });
    side.ByShape[p.ShapeId].push_back(int(side.Items.size()));
    side.Items.push_back(std::move(p));
  });
  return side;
}

bool NodesFor(int lowerCount, int upperCount, int singularPoints, int& nodes)
{
  const int twice = lowerCount + upperCount - singularPoints;
  if (singularPoints < 0 || twice < 0 || twice % 2 != 0)
  {
    return false;
  }
  nodes = twice / 2;
  return nodes <= std::min(lowerCount, upperCount);
}

std::uint64_t CountSides(const Side& a, const Side& b, bool& saturated)
{
  std::uint64_t total = 0;
  for (const auto& entry : a.ByShape)
  {
    auto other = b.ByShape.find(entry.first);
    if (other == b.ByShape.end())
    {
      continue;
    }
    const std::uint64_t automorphisms = a.Items[entry.second.front()].Automorphisms;
    std::uint64_t pairs = SaturatingMultiply(entry.second.size(), other->second.size(), saturated);
    total = SaturatingAdd(total, SaturatingMultiply(pairs, automorphisms, saturated), saturated);
  }
  return total;
}

double Distance(const Point2& a, const Point2& b)
{
  return std::hypot(a[0] - b[0], a[1] - b[1]);
}

/// Ranking key: objective, then the enumeration position (deterministic ties).
struct Key
{
  double Objective;
  int Lower;
  int Upper;
  std::vector<int> Mapping;
  bool operator<(const Key& other) const
  {
    if (this->Objective != other.Objective)
    {
      return this->Objective < other.Objective;
    }
    if (this->Lower != other.Lower)
    {
      return this->Lower < other.Lower;
    }
    if (this->Upper != other.Upper)
    {
      return this->Upper < other.Upper;
    }
    return this->Mapping < other.Mapping;
  }
};

/// Every isomorphism between two trees of one shape, parents first, with pruning.
/// `visit(mapping, objective)`; `bound()` returns the current pruning threshold (infinity: none).
void Isomorphisms(const Prepared& a, const Prepared& b, double base, bool withGeometry,
                  const std::function<double()>& threshold,
                  const std::function<void(const std::vector<int>&, double)>& visit)
{
  const int m = int(a.T.Nodes.size());
  std::vector<int> mapping(m, -1);
  std::vector<bool> used(m, false);
  // Lower bound of what each lower node still adds.
  std::vector<double> least(m, 0.0);
  double remaining = 0.0;
  if (withGeometry)
  {
    for (int x = 0; x < m; ++x)
    {
      double best = std::numeric_limits<double>::infinity();
      for (int y = 0; y < m; ++y)
      {
        if (b.CodeIds[y] == a.CodeIds[x])
        {
          best = std::min(best, Distance(a.Centroids[x], b.Centroids[y]));
        }
      }
      least[x] = best;
      remaining += best;
    }
  }
  std::function<void(int, double, double)> extend = [&](int position, double cost, double rest) {
    if (cost + rest > threshold() * (1.0 + 1e-12) + 1e-12)
    {
      return;
    }
    if (position == m)
    {
      visit(mapping, cost);
      return;
    }
    const int x = a.Order[position];
    const int px = a.T.Parent[x];
    const int target = px < 0 ? -1 : mapping[px];
    for (int y = 0; y < m; ++y)
    {
      if (used[y] || b.T.Parent[y] != target || b.CodeIds[y] != a.CodeIds[x])
      {
        continue;
      }
      used[y] = true;
      mapping[x] = y;
      const double d = withGeometry ? Distance(a.Centroids[x], b.Centroids[y]) : 0.0;
      extend(position + 1, cost + d, rest - least[x]);
      mapping[x] = -1;
      used[y] = false;
    }
  };
  extend(0, base, remaining);
}

TopologyCandidate MakeCandidate(const Prepared& a, const Prepared& b,
                                const std::vector<int>& mapping, double objective)
{
  TopologyCandidate candidate;
  candidate.Lower = a.T;
  candidate.Upper = b.T;
  candidate.Correspondence = mapping;
  candidate.Objective = objective;
  candidate.SingularPoints = a.T.SingularPoints() + b.T.SingularPoints();
  return candidate;
}

/// Every isomorphism between the lower side's and the upper side's trees of the same shape:
/// `visit(ia, ib, mapping, objective)` with the two trees' indices in their sides' Items.
void ForEachIsomorphism(
  const Side& a, const Side& b, const std::function<double()>& threshold,
  const std::function<void(int, int, const std::vector<int>&, double)>& visit)
{
  for (const auto& entry : a.ByShape)
  {
    auto other = b.ByShape.find(entry.first);
    if (other == b.ByShape.end())
    {
      continue;
    }
    for (int ia : entry.second)
    {
      for (int ib : other->second)
      {
        const Prepared& pa = a.Items[ia];
        const Prepared& pb = b.Items[ib];
        Isomorphisms(pa, pb, pa.Cost + pb.Cost, true, threshold,
                     [&](const std::vector<int>& mapping, double objective) {
                       visit(ia, ib, mapping, objective);
                     });
      }
    }
  }
}
}

int MinimumSingularPoints(const ContourTree& lower, const ContourTree& upper,
                          double maximumTransformations)
{
  const int na = lower.Size(), nb = upper.Size();
  for (int nodes = std::min(na, nb); nodes >= 0; --nodes)
  {
    const int s = na + nb - 2 * nodes;
    if (CountCandidates(lower, upper, s, maximumTransformations) > 0)
    {
      return s;
    }
  }
  return na + nb;
}

std::uint64_t CountCandidates(const ContourTree& lower, const ContourTree& upper,
                              int singularPoints, double maximumTransformations)
{
  int nodes = 0;
  if (!NodesFor(lower.Size(), upper.Size(), singularPoints, nodes))
  {
    return 0;
  }
  std::map<std::string, int> codes;
  const Side a = Prepare(lower, SliceGeometry::Neutral(lower.Size()), nodes, codes,
                         maximumTransformations, false);
  const Side b = Prepare(upper, SliceGeometry::Neutral(upper.Size()), nodes, codes,
                         maximumTransformations, false);
  bool saturated = false;
  return CountSides(a, b, saturated);
}

InterspaceCandidates EnumerateInterspace(const ContourTree& lower, const ContourTree& upper,
                                         const SliceGeometry& lowerGeometry,
                                         const SliceGeometry& upperGeometry,
                                         const EnumerationOptions& options)
{
  InterspaceCandidates result;
  result.LowerContours = lower.Size();
  result.UpperContours = upper.Size();
  result.SingularPoints = options.SingularPoints >= 0
    ? options.SingularPoints
    : MinimumSingularPoints(lower, upper, options.MaximumTransformations);
  int nodes = 0;
  if (!NodesFor(lower.Size(), upper.Size(), result.SingularPoints, nodes))
  {
    return result;
  }
  std::map<std::string, int> codes;
  const Side a =
    Prepare(lower, lowerGeometry, nodes, codes, options.MaximumTransformations, !options.CountOnly);
  const Side b =
    Prepare(upper, upperGeometry, nodes, codes, options.MaximumTransformations, !options.CountOnly);
  result.Count = CountSides(a, b, result.Saturated);
  if (options.CountOnly || options.TopK <= 0 || result.Count == 0)
  {
    return result;
  }
  if (result.Saturated || double(result.Count) > options.MaximumCandidates)
  {
    throw InputError(
      std::to_string(lower.Size()) + " and " + std::to_string(upper.Size()) + " contours with " +
      std::to_string(result.SingularPoints) + " singular points give " +
      (result.Saturated ? std::string("more than 2^64") : Thousands(double(result.Count))) +
      " candidates, more than the limit " + Thousands(options.MaximumCandidates) +
      " (raise the limit or give fewer singular points)");
  }

  // Keep the best K in a max-heap of keys.
  std::priority_queue<Key> heap;
  const std::size_t k = std::size_t(options.TopK);
  auto threshold = [&]() {
    return heap.size() < k ? std::numeric_limits<double>::infinity() : heap.top().Objective;
  };
  ForEachIsomorphism(a, b, threshold,
                     [&](int ia, int ib, const std::vector<int>& mapping, double objective) {
                       Key key{ objective, ia, ib, mapping };
                       if (heap.size() < k)
                       {
                         heap.push(std::move(key));
                       }
                       else if (key < heap.top())
                       {
                         heap.pop();
                         heap.push(std::move(key));
                       }
                     });
  std::vector<Key> keys;
  while (!heap.empty())
  {
    keys.push_back(heap.top());
    heap.pop();
  }
  std::reverse(keys.begin(), keys.end());
  for (const Key& key : keys)
  {
    result.Top.push_back(
      MakeCandidate(a.Items[key.Lower], b.Items[key.Upper], key.Mapping, key.Objective));
  }
  return result;
}

void VisitCandidates(const ContourTree& lower, const ContourTree& upper,
                     const SliceGeometry& lowerGeometry, const SliceGeometry& upperGeometry,
                     int singularPoints, const std::function<void(const TopologyCandidate&)>& visit)
{
  int nodes = 0;
  if (!NodesFor(lower.Size(), upper.Size(), singularPoints, nodes))
  {
    return;
  }
  std::map<std::string, int> codes;
  const Side a = Prepare(lower, lowerGeometry, nodes, codes, 2e7, true);
  const Side b = Prepare(upper, upperGeometry, nodes, codes, 2e7, true);
  auto none = []() { return std::numeric_limits<double>::infinity(); };
  ForEachIsomorphism(a, b, none,
                     [&](int ia, int ib, const std::vector<int>& mapping, double objective) {
                       visit(MakeCandidate(a.Items[ia], b.Items[ib], mapping, objective));
                     });
}
}
