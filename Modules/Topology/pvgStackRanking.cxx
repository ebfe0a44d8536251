// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgStackRanking.h"

#include "pvgContourOverlap.h"
#include "pvgContourTree.h"
#include "pvgError.h"
#include "pvgMeshSelfIntersection.h"
#include "pvgStackMesher.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

namespace pvg
{
namespace
{
int FirstBit(ContourMask mask)
{
  return __builtin_ctzll(mask);
}

/// Union-find over a small set.
struct Classes
{
  std::vector<int> Root;
  explicit Classes(int n)
    : Root(std::size_t(n))
  {
    std::iota(this->Root.begin(), this->Root.end(), 0);
  }
  int Find(int i) { return this->Root[i] == i ? i : this->Root[i] = this->Find(this->Root[i]); }
  void Join(int a, int b) { this->Root[this->Find(a)] = this->Find(b); }
};

/// One interspace step of the component count: `labels` says which lower contours are
/// connected below; returns the labels of the upper contours and adds the classes that end.
std::vector<int> StepComponents(const std::vector<int>& labels, int upperCount,
                                const TopologyCandidate& c, int& closed)
{
  const int n = int(labels.size());
  Classes classes(n + upperCount);
  std::map<int, int> firstOfLabel;
  for (int i = 0; i < n; ++i)
  {
    auto it = firstOfLabel.find(labels[i]);
    if (it == firstOfLabel.end())
    {
      firstOfLabel[labels[i]] = i;
    }
    else
    {
      classes.Join(i, it->second);
    }
  }
  auto joinMask = [&](ContourMask mask, int offset) {
    const int first = FirstBit(mask);
    for (int b = 0; b < 64; ++b)
    {
      if (mask >> b & 1)
      {
        classes.Join(offset + b, offset + first);
      }
    }
  };
  for (std::size_t k = 0; k < c.Lower.Nodes.size(); ++k)
  {
    joinMask(c.Lower.Nodes[k], 0);
    const ContourMask upper = c.Upper.Nodes[c.Correspondence[k]];
    joinMask(upper, n);
    classes.Join(FirstBit(c.Lower.Nodes[k]), n + FirstBit(upper));
  }
  std::vector<char> reachesUp(std::size_t(n + upperCount), 0);
  for (int j = 0; j < upperCount; ++j)
  {
    reachesUp[classes.Find(n + j)] = 1;
  }
  std::vector<char> counted(std::size_t(n + upperCount), 0);
  for (int i = 0; i < n; ++i)
  {
    const int r = classes.Find(i);
    if (!reachesUp[r] && !counted[r])
    {
      counted[r] = 1;
      ++closed;
    }
  }
  // Canonical labels: by first appearance.
  std::vector<int> out(static_cast<std::size_t>(upperCount));
  std::map<int, int> canonical;
  for (int j = 0; j < upperCount; ++j)
  {
    const int r = classes.Find(n + j);
    auto it = canonical.emplace(r, int(canonical.size())).first;
    out[j] = it->second;
  }
  return out;
}

int DistinctLabels(const std::vector<int>& labels)
{
  return labels.empty() ? 0 : *std::max_element(labels.begin(), labels.end()) + 1;
}

bool CandidateBetter(const TopologyCandidate& a, const TopologyCandidate& b)
{
  if (a.Cost != b.Cost)
  {
    return a.Cost < b.Cost;
  }
  if (a.SingularPoints != b.SingularPoints)
  {
    return a.SingularPoints < b.SingularPoints;
  }
  return a.Objective < b.Objective;
}

/// Re-ranks one interspace by evidence, adding the level of two more singular points when
/// the number was automatic.
void RankInterspaceByEvidence(const ContourSlice& lowerSlice, const ContourSlice& upperSlice,
                              bool automatic, const StackRankingOptions& options,
                              InterspaceCandidates& result, std::vector<int>& flat)
{
  const ContourTree lower = ContourTree::FromContours(lowerSlice.Contours);
  const ContourTree upper = ContourTree::FromContours(upperSlice.Contours);
  const SliceGeometry lowerGeometry = SliceGeometry::FromContours(lowerSlice.Contours);
  const SliceGeometry upperGeometry = SliceGeometry::FromContours(upperSlice.Contours);
  const SliceOverlap overlap = ComputeOverlap(lowerSlice.Contours, upperSlice.Contours);
  const EnumerationOptions& enumeration = options.Topology.Enumeration;
  const std::size_t keep = std::size_t(std::max(1, enumeration.TopK));
  std::vector<TopologyCandidate> scored;
  auto add = [&](TopologyCandidate c) {
    c.Cost = EvidenceCost(c, lowerSlice, upperSlice, overlap);
    scored.push_back(std::move(c));
    // Keep the list bounded: sort and cut when it doubles.
    if (scored.size() >= 4 * keep + 1024)
    {
      std::sort(scored.begin(), scored.end(), CandidateBetter);
      scored.resize(keep);
    }
  };
  const int maxLevel = automatic ? result.SingularPoints + 2 : result.SingularPoints;
  for (int level = result.SingularPoints; level <= maxLevel; level += 2)
  {
    const std::uint64_t count = level == result.SingularPoints
      ? result.Count
      : CountCandidates(lower, upper, level, enumeration.MaximumTransformations);
    if (count == 0 ||
        (level != result.SingularPoints && double(count) > enumeration.MaximumCandidates))
    {
      continue;
    }
    if (double(count) <= options.ScoreAllLimit)
    {
      VisitCandidates(lower, upper, lowerGeometry, upperGeometry, level, add);
    }
    else
    {
      EnumerationOptions some = enumeration;
      some.SingularPoints = level;
      some.TopK = std::max<int>(int(keep), 256);
      some.CountOnly = false;
      for (const TopologyCandidate& c :
           EnumerateInterspace(lower, upper, lowerGeometry, upperGeometry, some).Top)
      {
        add(c);
      }
    }
  }
  std::sort(scored.begin(), scored.end(), CandidateBetter);
  if (scored.size() > keep)
  {
    scored.resize(keep);
  }
  // This interspace's part of the initial mesh (uncapped), checked for self-intersection.
  ContourStack pair;
  pair.Slices = { lowerSlice, upperSlice };
  StackMeshOptions open;
  open.Caps = false;
  // Per candidate whether the mesher chose flat crotches (-1: not decided), for the stack's
  // meshes below, which then skip the mesher's own check.
  flat.assign(scored.size(), -1);
  for (std::size_t k = 0; k < scored.size(); ++k)
  {
    TopologyCandidate& c = scored[k];
    // Beyond the first checks, unchecked counts as intersecting (the programme prefers checked).
    if (int(k) >= options.EmbeddingChecks)
    {
      c.SelfIntersecting = 1;
      continue;
    }
    // The mesher has checked an interspace with saddles already when it kept its first mesh.
    std::vector<int> checks;
    open.InterspaceChecks = &checks;
    const TriangleMesh part = MeshContourStack(pair, { c }, open);
    const int check = checks.empty() ? -1 : checks[0];
    flat[k] = check < 0 ? -1 : check;
    c.SelfIntersecting = check != 0 && DoesSelfIntersect(part) ? 1 : 0;
  }
  result.Top = std::move(scored);
}

struct Partial
{
  std::vector<int> Ranks;
  int Closed = 0;
  int Intersecting = 0; ///< interspaces whose part of the mesh intersects itself
  double Cost = 0.0;
  int SingularPoints = 0;
  double Objective = 0.0;
};

bool PartialBetter(const Partial& a, const Partial& b)
{
  if (a.Closed != b.Closed)
    return a.Closed < b.Closed;
  if (a.Intersecting != b.Intersecting)
    return a.Intersecting < b.Intersecting;
  if (a.Cost != b.Cost)
    return a.Cost < b.Cost;
  if (a.SingularPoints != b.SingularPoints)
    return a.SingularPoints < b.SingularPoints;
  return a.Objective < b.Objective;
}

std::vector<StackCandidate> RankByEvidence(const ContourStack& stack,
                                           const std::vector<InterspaceCandidates>& results,
                                           const StackRankingOptions& options)
{
  const std::size_t keep = std::size_t(std::max(1, options.StackTopK));
  std::map<std::vector<int>, std::vector<Partial>> states;
  {
    std::vector<int> labels(stack.Slices.empty() ? 0 : stack.Slices[0].Contours.size());
    std::iota(labels.begin(), labels.end(), 0);
    states[labels].push_back(Partial());
  }
  for (std::size_t s = 0; s < results.size(); ++s)
  {
    const int upperCount = int(stack.Slices[s + 1].Contours.size());
    std::map<std::vector<int>, std::vector<Partial>> next;
    for (const auto& state : states)
    {
      for (std::size_t r = 0; r < results[s].Top.size(); ++r)
      {
        const TopologyCandidate& c = results[s].Top[r];
        int closed = 0;
        const std::vector<int> labels = StepComponents(state.first, upperCount, c, closed);
        std::vector<Partial>& bucket = next[labels];
        for (const Partial& p : state.second)
        {
          Partial q = p;
          q.Ranks.push_back(int(r));
          q.Closed += closed;
          q.Intersecting += c.SelfIntersecting > 0 ? 1 : 0;
          q.Cost += c.Cost;
          q.SingularPoints += c.SingularPoints;
          q.Objective += c.Objective;
          bucket.push_back(std::move(q));
        }
        if (bucket.size() > 4 * keep)
        {
          std::stable_sort(bucket.begin(), bucket.end(), PartialBetter);
          bucket.resize(keep);
        }
      }
    }
    // Per state the best `keep`; at most MaximumStates states, by their best's final promise.
    std::vector<std::pair<std::vector<int>, std::vector<Partial>>> ordered;
    for (auto& entry : next)
    {
      std::stable_sort(entry.second.begin(), entry.second.end(), PartialBetter);
      if (entry.second.size() > keep)
      {
        entry.second.resize(keep);
      }
      ordered.emplace_back(entry.first, std::move(entry.second));
    }
    if (int(ordered.size()) > options.MaximumStates)
    {
      std::stable_sort(ordered.begin(), ordered.end(), [](const auto& a, const auto& b) {
        Partial pa = a.second.front(), pb = b.second.front();
        pa.Closed += DistinctLabels(a.first);
        pb.Closed += DistinctLabels(b.first);
        return PartialBetter(pa, pb);
      });
      ordered.resize(std::size_t(options.MaximumStates));
    }
    states.clear();
    for (auto& entry : ordered)
    {
      states[entry.first] = std::move(entry.second);
    }
  }
  std::vector<Partial> finals;
  for (const auto& state : states)
  {
    for (Partial p : state.second)
    {
      p.Closed += DistinctLabels(state.first);
      finals.push_back(std::move(p));
    }
  }
  std::stable_sort(finals.begin(), finals.end(), PartialBetter);
  std::vector<StackCandidate> out;
  for (std::size_t k = 0; k < finals.size() && k < keep; ++k)
  {
    out.push_back({ finals[k].Ranks, finals[k].Closed, finals[k].Cost, finals[k].SingularPoints,
                    finals[k].Objective });
  }
  return out;
}

/// Owada's order stack-wide: fewest singular points in all, then the smallest summed distance.
std::vector<StackCandidate> RankByDissertation(const ContourStack& stack,
                                               const std::vector<InterspaceCandidates>& results,
                                               std::size_t keep)
{
  auto better = [](const StackCandidate& a, const StackCandidate& b) {
    return a.SingularPoints != b.SingularPoints ? a.SingularPoints < b.SingularPoints
                                                : a.Objective < b.Objective;
  };
  std::vector<StackCandidate> best(1);
  for (const InterspaceCandidates& interspace : results)
  {
    std::vector<StackCandidate> next;
    for (const StackCandidate& partial : best)
    {
      for (std::size_t r = 0; r < interspace.Top.size(); ++r)
      {
        StackCandidate c = partial;
        c.Ranks.push_back(int(r));
        c.SingularPoints += interspace.Top[r].SingularPoints;
        c.Objective += interspace.Top[r].Objective;
        next.push_back(std::move(c));
      }
    }
    std::stable_sort(next.begin(), next.end(), better);
    if (next.size() > keep)
    {
      next.resize(keep);
    }
    best = std::move(next);
  }
  StackTopology topology;
  topology.Interspaces = results;
  for (std::size_t k = 0; k < best.size(); ++k)
  {
    topology.Candidates = { best[k] };
    best[k].Components = CountStackComponents(stack, ChosenCandidates(topology, 0));
  }
  return best;
}
}

TopologyRanking ParseTopologyRanking(const std::string& text)
{
  if (text == "evidence")
    return TopologyRanking::Evidence;
  if (text == "dissertation")
    return TopologyRanking::Dissertation;
  throw InputError("the ranking is evidence or dissertation, not '" + text + "'");
}

const char* TopologyRankingName(TopologyRanking ranking)
{
  return ranking == TopologyRanking::Evidence ? "evidence" : "dissertation";
}

double EvidenceCost(const TopologyCandidate& c, const ContourSlice& lower,
                    const ContourSlice& upper, const SliceOverlap& overlap)
{
  const double h = std::abs(upper.Z - lower.Z);
  // A node's region: the alternating sum of its contours' interiors (a parent merged with its
  // hole is the material between them), signed so that its outermost contour counts +1.
  auto outermostSign = [](ContourMask mask, const std::vector<int>& signs,
                          const ContourTree& tree) {
    int best = -1;
    for (std::size_t i = 0; i < signs.size(); ++i)
    {
      if ((mask >> i & 1) && (best < 0 || tree.Depth(int(i)) < tree.Depth(best)))
      {
        best = int(i);
      }
    }
    return best < 0 ? 1 : signs[std::size_t(best)];
  };
  const ContourTree lowerTree = ContourTree::FromContours(lower.Contours);
  const ContourTree upperTree = ContourTree::FromContours(upper.Contours);
  double cost = 0.0;
  for (std::size_t k = 0; k < c.Lower.Nodes.size(); ++k)
  {
    const ContourMask lm = c.Lower.Nodes[k], um = c.Upper.Nodes[c.Correspondence[k]];
    const int sl = outermostSign(lm, overlap.LowerSigns, lowerTree);
    const int su = outermostSign(um, overlap.UpperSigns, upperTree);
    double a = 0.0, b = 0.0, o = 0.0;
    for (std::size_t i = 0; i < lower.Contours.size(); ++i)
    {
      if (lm >> i & 1)
      {
        const int si = sl * overlap.LowerSigns[i];
        a += si * overlap.LowerAreas[i];
        for (std::size_t j = 0; j < upper.Contours.size(); ++j)
        {
          o += (um >> j & 1) ? si * su * overlap.UpperSigns[j] * overlap.Overlap[i][j] : 0.0;
        }
      }
    }
    for (std::size_t j = 0; j < upper.Contours.size(); ++j)
    {
      b += (um >> j & 1) ? su * overlap.UpperSigns[j] * overlap.UpperAreas[j] : 0.0;
    }
    cost += 0.5 * h * std::max(0.0, a + b - 2.0 * o);
  }
  for (std::size_t i = 0; i < lower.Contours.size(); ++i)
  {
    cost += (c.Lower.Removed >> i & 1) ? 0.5 * h * overlap.LowerAreas[i] : 0.0;
  }
  for (std::size_t j = 0; j < upper.Contours.size(); ++j)
  {
    cost += (c.Upper.Removed >> j & 1) ? 0.5 * h * overlap.UpperAreas[j] : 0.0;
  }
  return cost;
}

int CountStackComponents(const ContourStack& stack, const std::vector<TopologyCandidate>& chosen)
{
  if (stack.Slices.empty())
  {
    return 0;
  }
  std::vector<int> labels(stack.Slices[0].Contours.size());
  std::iota(labels.begin(), labels.end(), 0);
  int closed = 0;
  for (std::size_t s = 0; s < chosen.size() && s + 1 < stack.Slices.size(); ++s)
  {
    labels = StepComponents(labels, int(stack.Slices[s + 1].Contours.size()), chosen[s], closed);
  }
  return closed + DistinctLabels(labels);
}

StackTopology RankStack(const ContourStack& stack, const StackRankingOptions& options)
{
  StackTopology topology;
  topology.Ranking = options.Ranking;
  topology.Interspaces = EnumerateStack(stack, options.Topology);
  if (options.Topology.Enumeration.CountOnly)
  {
    return topology;
  }
  for (std::size_t s = 0; s < topology.Interspaces.size(); ++s)
  {
    if (topology.Interspaces[s].Top.empty())
    {
      throw InputError("interspace " + std::to_string(s) + " has no candidate with " +
                       std::to_string(topology.Interspaces[s].SingularPoints) + " singular points");
    }
  }
  if (options.Ranking == TopologyRanking::Dissertation)
  {
    topology.Candidates =
      RankByDissertation(stack, topology.Interspaces, std::size_t(std::max(1, options.StackTopK)));
    return topology;
  }
  std::vector<std::vector<int>> flat(topology.Interspaces.size());
  for (std::size_t s = 0; s < topology.Interspaces.size(); ++s)
  {
    const int requested = s < options.Topology.SingularPoints.size()
      ? options.Topology.SingularPoints[s]
      : options.Topology.Enumeration.SingularPoints;
    try
    {
      RankInterspaceByEvidence(stack.Slices[s], stack.Slices[s + 1], requested < 0, options,
                               topology.Interspaces[s], flat[s]);
    }
    catch (const InputError& e)
    {
      throw InputError("interspace " + std::to_string(s) + ": " + e.what());
    }
  }
  topology.Candidates = RankByEvidence(stack, topology.Interspaces, options);
  // The first embedded initial mesh among the best with the fewest components goes first.
  const int fewest = topology.Candidates.empty() ? 0 : topology.Candidates.front().Components;
  for (std::size_t k = 0; k < topology.Candidates.size() && int(k) < options.EmbeddingChecks; ++k)
  {
    StackCandidate& c = topology.Candidates[k];
    if (c.Components != fewest)
    {
      break;
    }
    std::vector<int> decided;
    for (std::size_t s = 0; s < c.Ranks.size() && s < flat.size(); ++s)
    {
      const std::size_t r = std::size_t(c.Ranks[s]);
      decided.push_back(r < flat[s].size() ? flat[s][r] : -1);
    }
    StackMeshOptions meshOptions;
    meshOptions.FlatCrotches = &decided;
    const TriangleMesh mesh = MeshContourStack(stack, ChosenCandidates(topology, k), meshOptions);
    bool checked = false;
    const bool intersecting = DoesSelfIntersect(mesh, &checked);
    c.SelfIntersecting = !checked || intersecting ? 1 : 0;
    if (c.SelfIntersecting == 0)
    {
      std::rotate(topology.Candidates.begin(), topology.Candidates.begin() + long(k),
                  topology.Candidates.begin() + long(k) + 1);
      break;
    }
  }
  return topology;
}

std::vector<TopologyCandidate> ChosenCandidates(const StackTopology& topology, std::size_t index)
{
  if (index >= topology.Candidates.size())
  {
    throw InputError("there is no stack candidate " + std::to_string(index) + "; " +
                     std::to_string(topology.Candidates.size()) + " are listed");
  }
  return ChosenCandidates(topology, topology.Candidates[index].Ranks);
}

std::vector<TopologyCandidate> ChosenCandidates(const StackTopology& topology,
                                                const std::vector<int>& ranks)
{
  std::vector<TopologyCandidate> chosen;
  for (std::size_t s = 0; s < topology.Interspaces.size(); ++s)
  {
    const int r = s < ranks.size() ? ranks[s] : 0;
    if (r < 0 || r >= int(topology.Interspaces[s].Top.size()))
    {
      throw InputError("interspace " + std::to_string(s) + " lists " +
                       std::to_string(topology.Interspaces[s].Top.size()) +
                       " candidates; there is no rank " + std::to_string(r));
    }
    chosen.push_back(topology.Interspaces[s].Top[std::size_t(r)]);
  }
  return chosen;
}

std::string StackTopologyReportJSON(const ContourStack& stack, const StackTopology& topology,
                                    const std::vector<int>& chosen, std::size_t listed)
{
  std::vector<InterspaceCandidates> shown = topology.Interspaces;
  for (InterspaceCandidates& r : shown)
  {
    if (r.Top.size() > listed)
    {
      r.Top.resize(listed);
    }
  }
  nlohmann::json report = nlohmann::json::parse(TopologyReportJSON(stack, shown, chosen));
  report["ranking"] = TopologyRankingName(topology.Ranking);
  for (std::size_t i = 0; i < shown.size(); ++i)
  {
    for (std::size_t k = 0; k < shown[i].Top.size(); ++k)
    {
      report["interspaces"][i]["top"][k]["cost"] = shown[i].Top[k].Cost;
    }
  }
  report["stack_candidates"] = nlohmann::json::array();
  for (std::size_t k = 0; k < topology.Candidates.size() && k < listed; ++k)
  {
    const StackCandidate& c = topology.Candidates[k];
    report["stack_candidates"].push_back({ { "rank", k },
                                           { "components", c.Components },
                                           { "cost", c.Cost },
                                           { "singular_points", c.SingularPoints },
                                           { "objective", c.Objective },
                                           { "ranks", c.Ranks } });
    if (c.SelfIntersecting >= 0)
    {
      report["stack_candidates"].back()["initial_mesh_self_intersecting"] = c.SelfIntersecting == 1;
    }
  }
  return report.dump(2) + "\n";
}

int EncodedChoiceSize(const ContourStack& stack)
{
  int size = 0;
  for (std::size_t s = 0; s + 1 < stack.Slices.size(); ++s)
  {
    size += int(stack.Slices[s].Contours.size() + stack.Slices[s + 1].Contours.size());
  }
  return size;
}

std::vector<int> EncodeChoice(const ContourStack& stack,
                              const std::vector<TopologyCandidate>& chosen)
{
  std::vector<int> code;
  for (std::size_t s = 0; s + 1 < stack.Slices.size() && s < chosen.size(); ++s)
  {
    const TopologyCandidate& c = chosen[s];
    std::vector<int> lower(stack.Slices[s].Contours.size(), -1),
      upper(stack.Slices[s + 1].Contours.size(), -1);
    for (std::size_t k = 0; k < c.Lower.Nodes.size(); ++k)
    {
      for (std::size_t i = 0; i < lower.size(); ++i)
      {
        lower[i] = (c.Lower.Nodes[k] >> i & 1) ? int(k) : lower[i];
      }
      for (std::size_t j = 0; j < upper.size(); ++j)
      {
        upper[j] = (c.Upper.Nodes[c.Correspondence[k]] >> j & 1) ? int(k) : upper[j];
      }
    }
    code.insert(code.end(), lower.begin(), lower.end());
    code.insert(code.end(), upper.begin(), upper.end());
  }
  return code;
}

std::vector<TopologyCandidate> DecodeChoice(const ContourStack& stack, const std::vector<int>& code)
{
  if (int(code.size()) != EncodedChoiceSize(stack))
  {
    throw InputError("the encoded topology has " + std::to_string(code.size()) +
                     " entries for a stack of " + std::to_string(EncodedChoiceSize(stack)) +
                     " contour entries");
  }
  std::vector<TopologyCandidate> chosen;
  std::size_t at = 0;
  for (std::size_t s = 0; s + 1 < stack.Slices.size(); ++s)
  {
    TopologyCandidate c;
    const ContourTree* trees[2] = { nullptr, nullptr };
    const ContourTree lowerTree = ContourTree::FromContours(stack.Slices[s].Contours);
    const ContourTree upperTree = ContourTree::FromContours(stack.Slices[s + 1].Contours);
    trees[0] = &lowerTree;
    trees[1] = &upperTree;
    TreeTransformation* sides[2] = { &c.Lower, &c.Upper };
    std::vector<int> labels[2];
    for (int side = 0; side < 2; ++side)
    {
      const int n = trees[side]->Size();
      ContourMask removed = 0;
      labels[side].assign(code.begin() + long(at), code.begin() + long(at) + n);
      at += std::size_t(n);
      for (int i = 0; i < n; ++i)
      {
        removed |= labels[side][i] < 0 ? ContourMask(1) << i : 0;
      }
      std::vector<int> index = labels[side];
      for (int& v : index)
      {
        v = v < 0 ? 0 : v;
      }
      if (!ApplyIndexing(*trees[side], removed, index, *sides[side]))
      {
        throw InputError("interspace " + std::to_string(s) +
                         ": the encoded topology is not a valid transformation");
      }
    }
    if (c.Lower.Nodes.size() != c.Upper.Nodes.size())
    {
      throw InputError("interspace " + std::to_string(s) + ": the encoded trees differ in size");
    }
    for (std::size_t k = 0; k < c.Lower.Nodes.size(); ++k)
    {
      const int label = labels[0][std::size_t(FirstBit(c.Lower.Nodes[k]))];
      int match = -1;
      for (std::size_t m = 0; m < c.Upper.Nodes.size(); ++m)
      {
        match = labels[1][std::size_t(FirstBit(c.Upper.Nodes[m]))] == label ? int(m) : match;
      }
      if (match < 0)
      {
        throw InputError("interspace " + std::to_string(s) + ": the encoded node " +
                         std::to_string(label) + " has no partner");
      }
      c.Correspondence.push_back(match);
    }
    c.SingularPoints = c.Lower.SingularPoints() + c.Upper.SingularPoints();
    chosen.push_back(std::move(c));
  }
  return chosen;
}
}
