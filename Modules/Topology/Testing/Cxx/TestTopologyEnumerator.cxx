// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The enumerator: the sibling counts of the issue, an independent brute-force enumerator
// (operator sequences applied and deduplicated) on random nested trees, ranking, the guard.
#include "pvgContourTree.h"
#include "pvgError.h"
#include "pvgTopologyEnumerator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>

namespace
{
using pvg::ContourMask;
using pvg::ContourTree;

ContourTree Siblings(int n)
{
  return ContourTree::FromParents(std::vector<int>(std::size_t(n), -1));
}

// ---- brute force: a result is a set of (node mask, parent mask) with 0 the VHC -------------
using Result = std::set<std::pair<ContourMask, ContourMask>>;

Result Initial(const ContourTree& tree)
{
  Result r;
  for (int i = 0; i < tree.Size(); ++i)
  {
    r.insert({ ContourMask(1) << i, tree.Parent[i] < 0 ? 0 : ContourMask(1) << tree.Parent[i] });
  }
  return r;
}

std::vector<Result> Successors(const Result& r)
{
  std::vector<Result> next;
  std::map<ContourMask, ContourMask> parent(r.begin(), r.end());
  auto childrenOf = [&](ContourMask node) {
    std::vector<ContourMask> c;
    for (const auto& e : parent)
    {
      if (e.second == node)
      {
        c.push_back(e.first);
      }
    }
    return c;
  };
  for (const auto& [node, up] : parent)
  {
    // E0: an original contour (not merged) with nothing left inside vanishes.
    if (__builtin_popcountll(node) == 1 && childrenOf(node).empty())
    {
      auto p = parent;
      p.erase(node);
      next.emplace_back(p.begin(), p.end());
    }
    for (const auto& [other, otherUp] : parent)
    {
      if (other > node && otherUp == up)
      {
        // E1_SI: children of both go to the joined node.
        auto p = parent;
        p.erase(node);
        p.erase(other);
        const ContourMask joined = node | other;
        for (auto& e : p)
        {
          if (e.second == node || e.second == other)
          {
            e.second = joined;
          }
        }
        p[joined] = up;
        next.emplace_back(p.begin(), p.end());
      }
      if (otherUp == node)
      {
        // E1_PC(node, other): other's children go to node's parent; node's others stay.
        auto p = parent;
        p.erase(node);
        p.erase(other);
        const ContourMask joined = node | other;
        for (auto& e : p)
        {
          if (e.second == other)
          {
            e.second = up;
          }
          else if (e.second == node)
          {
            e.second = joined;
          }
        }
        p[joined] = up;
        next.emplace_back(p.begin(), p.end());
      }
    }
  }
  return next;
}

/// Results reachable with exactly k operators, for k = 0..n.
std::vector<std::set<Result>> BruteForce(const ContourTree& tree)
{
  std::vector<std::set<Result>> levels{ { Initial(tree) } };
  for (int k = 1; k <= tree.Size(); ++k)
  {
    std::set<Result> level;
    for (const Result& r : levels.back())
    {
      for (Result& s : Successors(r))
      {
        level.insert(std::move(s));
      }
    }
    levels.push_back(std::move(level));
  }
  return levels;
}

std::uint64_t IsomorphismsBruteForce(const Result& a, const Result& b)
{
  if (a.size() != b.size())
  {
    return 0;
  }
  std::vector<std::pair<ContourMask, ContourMask>> va(a.begin(), a.end()), vb(b.begin(), b.end());
  std::vector<int> perm(vb.size());
  for (std::size_t i = 0; i < perm.size(); ++i)
  {
    perm[i] = int(i);
  }
  std::uint64_t count = 0;
  do
  {
    std::map<ContourMask, ContourMask> map{ { 0, 0 } };
    for (std::size_t i = 0; i < va.size(); ++i)
    {
      map[va[i].first] = vb[perm[i]].first;
    }
    bool ok = true;
    for (std::size_t i = 0; i < va.size() && ok; ++i)
    {
      ok = map[va[i].second] == vb[perm[i]].second;
    }
    count += ok ? 1 : 0;
  } while (std::next_permutation(perm.begin(), perm.end()));
  return count;
}

std::uint64_t CountBruteForce(const ContourTree& lower, const ContourTree& upper, int s)
{
  const auto la = BruteForce(lower), lb = BruteForce(upper);
  std::uint64_t total = 0;
  for (int ka = 0; ka <= s && ka < int(la.size()); ++ka)
  {
    const int kb = s - ka;
    if (kb >= int(lb.size()))
    {
      continue;
    }
    for (const Result& a : la[ka])
    {
      for (const Result& b : lb[kb])
      {
        total += IsomorphismsBruteForce(a, b);
      }
    }
  }
  return total;
}

Result FromTransformation(const pvg::TreeTransformation& t)
{
  Result r;
  for (std::size_t i = 0; i < t.Nodes.size(); ++i)
  {
    r.insert({ t.Nodes[i], t.Parent[i] < 0 ? 0 : t.Nodes[t.Parent[i]] });
  }
  return r;
}

ContourTree RandomTree(std::mt19937& random, int n)
{
  std::vector<int> parents;
  for (int i = 0; i < n; ++i)
  {
    std::uniform_int_distribution<int> pick(-1, i - 1);
    parents.push_back(pick(random));
  }
  return ContourTree::FromParents(parents);
}
}

TEST(Enumerator, SiblingCountsOfTheIssue)
{
  EXPECT_EQ(pvg::CountCandidates(Siblings(3), Siblings(3), 0), 6u);
  EXPECT_EQ(pvg::CountCandidates(Siblings(3), Siblings(4), 1), 60u);
  EXPECT_EQ(pvg::CountCandidates(Siblings(4), Siblings(2), 2), 50u);
  EXPECT_EQ(pvg::CountCandidates(Siblings(3), Siblings(6), 3), 2100u);
  // Symmetric in the slices.
  EXPECT_EQ(pvg::CountCandidates(Siblings(6), Siblings(3), 3), 2100u);
  // The smallest number with a candidate is the default.
  EXPECT_EQ(pvg::MinimumSingularPoints(Siblings(3), Siblings(6)), 3);
  EXPECT_EQ(pvg::MinimumSingularPoints(Siblings(4), Siblings(2)), 2);
  EXPECT_EQ(pvg::CountCandidates(Siblings(3), Siblings(4), 2), 0u); // parity
}

TEST(Enumerator, BruteForceAgreesOnSiblingCounts)
{
  EXPECT_EQ(CountBruteForce(Siblings(3), Siblings(3), 0), 6u);
  EXPECT_EQ(CountBruteForce(Siblings(3), Siblings(4), 1), 60u);
  EXPECT_EQ(CountBruteForce(Siblings(4), Siblings(2), 2), 50u);
  EXPECT_EQ(CountBruteForce(Siblings(3), Siblings(6), 3), 2100u);
}

TEST(Enumerator, IndexingEqualsBruteForceOnRandomNestedTrees)
{
  std::mt19937 random(20240611);
  int nested = 0;
  for (int trial = 0; trial < 150; ++trial)
  {
    const ContourTree tree = RandomTree(random, 1 + trial % 6);
    for (int i = 0; i < tree.Size(); ++i)
    {
      nested += tree.Parent[i] >= 0 ? 1 : 0;
    }
    const auto levels = BruteForce(tree);
    for (int k = 0; k <= tree.Size(); ++k)
    {
      std::set<Result> indexed;
      int visits = 0;
      pvg::EnumerateTransformations(tree, tree.Size() - k, [&](const pvg::TreeTransformation& t) {
        EXPECT_EQ(t.SingularPoints(), k);
        indexed.insert(FromTransformation(t));
        ++visits;
      });
      EXPECT_EQ(visits, int(indexed.size())) << "duplicates for " << tree.Describe();
      EXPECT_EQ(indexed, levels[k]) << "tree " << tree.Describe() << " with " << k << " operators";
    }
  }
  EXPECT_GT(nested, 100); // the trees nest
  for (int trial = 0; trial < 60; ++trial)
  {
    const ContourTree a = RandomTree(random, 1 + trial % 4),
                      b = RandomTree(random, 1 + (trial / 4) % 5);
    for (int s = 0; s <= a.Size() + b.Size(); ++s)
    {
      EXPECT_EQ(pvg::CountCandidates(a, b, s), CountBruteForce(a, b, s))
        << a.Describe() << " / " << b.Describe() << " with " << s;
    }
  }
}

TEST(Enumerator, StreamedCountMatchesClosedForm)
{
  std::mt19937 random(7);
  for (int trial = 0; trial < 30; ++trial)
  {
    const ContourTree a = RandomTree(random, 2 + trial % 4),
                      b = RandomTree(random, 2 + (trial / 3) % 4);
    const int s = pvg::MinimumSingularPoints(a, b) + (trial % 2) * 2;
    std::uint64_t visited = 0;
    pvg::VisitCandidates(a, b, pvg::SliceGeometry::Neutral(a.Size()),
                         pvg::SliceGeometry::Neutral(b.Size()), s,
                         [&](const pvg::TopologyCandidate& c) {
                           EXPECT_EQ(c.SingularPoints, s);
                           ++visited;
                         });
    EXPECT_EQ(visited, pvg::CountCandidates(a, b, s));
  }
}

TEST(Enumerator, TopKIsTheBestOfAllCandidates)
{
  std::mt19937 random(11);
  std::uniform_real_distribution<double> u(0.0, 50.0);
  auto geometry = [&](int n) {
    pvg::SliceGeometry g = pvg::SliceGeometry::Neutral(n);
    for (int i = 0; i < n; ++i)
    {
      g.Centroids[i] = { u(random), u(random) };
      g.Areas[i] = 1.0 + u(random);
      g.Radii[i] = std::sqrt(g.Areas[i]);
      for (int j = 0; j < i; ++j)
      {
        g.Gaps[i][j] = g.Gaps[j][i] = u(random) / 5.0;
      }
    }
    return g;
  };
  for (int trial = 0; trial < 20; ++trial)
  {
    const ContourTree a = Siblings(2 + trial % 3), b = RandomTree(random, 3 + trial % 3);
    const auto ga = geometry(a.Size()), gb = geometry(b.Size());
    pvg::EnumerationOptions options;
    options.TopK = 7;
    const auto result = pvg::EnumerateInterspace(a, b, ga, gb, options);
    std::vector<double> all;
    pvg::VisitCandidates(a, b, ga, gb, result.SingularPoints,
                         [&](const pvg::TopologyCandidate& c) { all.push_back(c.Objective); });
    std::sort(all.begin(), all.end());
    ASSERT_EQ(result.Top.size(), std::min<std::size_t>(7, all.size()));
    for (std::size_t k = 0; k < result.Top.size(); ++k)
    {
      EXPECT_NEAR(result.Top[k].Objective, all[k], 1e-9);
    }
  }
}

TEST(Enumerator, TwoNearbyContoursUnderOneMerge)
{
  // One large contour over two nearby ones: the best candidate joins the two (E1_SI).
  pvg::SliceGeometry lower = pvg::SliceGeometry::Neutral(1), upper = pvg::SliceGeometry::Neutral(2);
  lower.Centroids[0] = { 0, 0 };
  lower.Areas[0] = 3.14159 * 100;
  lower.Radii[0] = 10;
  upper.Centroids = { { -5, 0 }, { 5, 0 } };
  upper.Areas = { 3.14159 * 16, 3.14159 * 16 };
  upper.Radii = { 4, 4 };
  upper.Gaps = { { 0, 2 }, { 2, 0 } };
  pvg::EnumerationOptions options;
  const auto result = pvg::EnumerateInterspace(Siblings(1), Siblings(2), lower, upper, options);
  EXPECT_EQ(result.SingularPoints, 1);
  EXPECT_EQ(result.Count, 3u);
  ASSERT_FALSE(result.Top.empty());
  ASSERT_EQ(result.Top[0].Upper.Operators.size(), 1u);
  EXPECT_EQ(result.Top[0].Upper.Operators[0].Type, pvg::MorseOperatorType::E1_SI);
  EXPECT_TRUE(result.Top[0].Lower.Operators.empty());
}

TEST(Enumerator, GuardRefusesWithTheCount)
{
  pvg::EnumerationOptions options;
  options.SingularPoints = 3;
  options.MaximumCandidates = 1000;
  try
  {
    pvg::EnumerateInterspace(Siblings(3), Siblings(6), pvg::SliceGeometry::Neutral(3),
                             pvg::SliceGeometry::Neutral(6), options);
    FAIL() << "no refusal";
  }
  catch (const pvg::InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("2,100 candidates"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("1,000"), std::string::npos) << e.what();
  }
  options.CountOnly = true;
  EXPECT_EQ(pvg::EnumerateInterspace(Siblings(3), Siblings(6), pvg::SliceGeometry::Neutral(3),
                                     pvg::SliceGeometry::Neutral(6), options)
              .Count,
            2100u);
}

TEST(Enumerator, SevenAndEightSiblingsCount)
{
  // 8 -> 7 nodes with one operator: 8 E0 + 28 E1_SI, times 7! correspondences.
  EXPECT_EQ(pvg::CountCandidates(Siblings(7), Siblings(8), 1), 36u * 5040u);
  EXPECT_DOUBLE_EQ(pvg::TransformationBound(6, 3), 350.0);
}

TEST(Enumerator, NestedOperatorsAreNamed)
{
  // a contains b contains c; joining all three on one side is E1_PC twice.
  const ContourTree chain = ContourTree::FromParents({ -1, 0, 1 });
  EXPECT_EQ(chain.Describe(), "(0 (1 (2)))");
  pvg::TreeTransformation t;
  ASSERT_TRUE(pvg::ApplyIndexing(chain, 0, { 0, 0, 0 }, t));
  ASSERT_EQ(t.Operators.size(), 2u);
  EXPECT_EQ(t.Operators[0].Type, pvg::MorseOperatorType::E1_PC);
  EXPECT_EQ(t.Nodes.size(), 1u);
  // a and c alone cannot join (not neighbours): invalid.
  EXPECT_FALSE(pvg::ApplyIndexing(chain, 0, { 0, 1, 0 }, t));
}
