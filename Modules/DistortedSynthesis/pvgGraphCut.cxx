// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Boykov & Kolmogorov's max-flow ("An experimental comparison of min-cut/max-flow algorithms for
// energy minimization in vision", PAMI 26(9), 2004, section 3) on flat arrays: the arcs in one
// compressed adjacency (CSR), residual capacities in one vector, the terminal links folded into
// one signed residual per node (source minus sink, the common part pushed at once), the active
// nodes in a ring buffer and the orphans in a FIFO vector. Two search trees grow from the
// terminals (growth), a path found between them is saturated (augmentation), and the nodes it
// cut off look for new parents in their own tree (adoption). The distance / time-stamp
// heuristic of the paper's section 3.2.3 keeps the trees shallow. Appendix A.2.5 of the
// dissertation cuts the seam graph with this algorithm; Boost's general implementation
// (pvgGraphCutBoost.cxx) was 4 times over issue 13's 20 ms budget on a 2 x 10^4-node graph.
#include "pvgGraphCut.h"

#include "pvgGraphCutInput.h"

#include <cmath>
#include <cstdint>
#include <limits>

namespace pvg
{
namespace
{
using Index = std::int32_t;
constexpr Index None = -1;     // not in a tree (free)
constexpr Index Terminal = -2; // tied straight to its tree's terminal
constexpr Index Orphan = -3;   // cut off from its tree, looking for a parent

class MaxFlow
{
public:
  MaxFlow(std::size_t nodes, const std::vector<CutEdge>& edges, const std::vector<double>& source,
          const std::vector<double>& sink, double infinite)
    : N(static_cast<Index>(nodes))
    , First(nodes + 1, 0)
    , Residual(nodes, 0.0)
    , Parent(nodes, None)
    , InSink(nodes, 0)
    , Active(nodes, 0)
    , Stamp(nodes, 0)
    , Distance(nodes, 0)
    , Ring(nodes + 1)
  {
    auto capacityOf = [infinite](double c) { return std::isinf(c) ? infinite : c; };
    // CSR: both arcs of an undirected edge, each other's sister.
    for (const CutEdge& e : edges)
    {
      if (e.A != e.B && e.Capacity > 0.0)
      {
        ++First[e.A + 1];
        ++First[e.B + 1];
      }
    }
    for (std::size_t i = 0; i < nodes; ++i)
    {
      First[i + 1] += First[i];
    }
    const std::size_t arcs = static_cast<std::size_t>(First[nodes]);
    Head.resize(arcs);
    Sister.resize(arcs);
    Capacity.resize(arcs);
    std::vector<Index> fill(First.begin(), First.end() - 1);
    for (const CutEdge& e : edges)
    {
      if (e.A != e.B && e.Capacity > 0.0)
      {
        const Index ab = fill[e.A]++;
        const Index ba = fill[e.B]++;
        Head[ab] = static_cast<Index>(e.B);
        Head[ba] = static_cast<Index>(e.A);
        Sister[ab] = ba;
        Sister[ba] = ab;
        Capacity[ab] = Capacity[ba] = capacityOf(e.Capacity);
      }
    }
    // Terminal links: the common part of source and sink is cut whatever the partition.
    for (Index i = 0; i < N; ++i)
    {
      const double s = capacityOf(source[i]);
      const double t = capacityOf(sink[i]);
      Flow += std::min(s, t);
      Residual[i] = s - t;
      if (Residual[i] != 0.0)
      {
        Parent[i] = Terminal;
        InSink[i] = Residual[i] < 0.0 ? 1 : 0;
        Stamp[i] = 0;
        Distance[i] = 1;
        Activate(i);
      }
    }
  }

  double Run()
  {
    for (;;)
    {
      const Index i = NextActive();
      if (i == None)
      {
        return Flow;
      }
      // Keep growing from i while it finds paths: it stays "active" (not queued twice) meanwhile.
      while (Parent[i] != None)
      {
        Index from = None, to = None, bridge = None;
        if (!Grow(i, from, to, bridge))
        {
          break;
        }
        ++Time;
        Augment(from, to, bridge);
        Adopt();
      }
      Active[i] = 0;
    }
  }

  bool SourceSide(Index i) const { return Parent[i] != None && !InSink[i]; }

private:
  void Activate(Index i)
  {
    if (!Active[i])
    {
      Active[i] = 1;
      Ring[RingTail] = i;
      RingTail = RingTail + 1 == Ring.size() ? 0 : RingTail + 1;
    }
  }

  // The next active node still in a tree (free ones were orphaned since they were queued).
  Index NextActive()
  {
    while (RingHead != RingTail)
    {
      const Index i = Ring[RingHead];
      RingHead = RingHead + 1 == Ring.size() ? 0 : RingHead + 1;
      if (Parent[i] != None)
      {
        return i; // stays marked active while it is processed
      }
      Active[i] = 0;
    }
    return None;
  }

  // Growth stage (section 3.1): i takes its free neighbours into its tree; returns true with the
  // arc `bridge` from the source-tree node `from` to the sink-tree node `to` once the trees meet.
  bool Grow(Index i, Index& from, Index& to, Index& bridge)
  {
    const bool sinkTree = InSink[i] != 0;
    for (Index a = First[i]; a < First[i + 1]; ++a)
    {
      // The arc the flow would use: i->j in the source tree, j->i in the sink tree.
      if ((sinkTree ? Capacity[Sister[a]] : Capacity[a]) <= 0.0)
      {
        continue;
      }
      const Index j = Head[a];
      if (Parent[j] == None)
      {
        InSink[j] = sinkTree ? 1 : 0;
        Parent[j] = Sister[a]; // the arc from j to its parent i
        Stamp[j] = Stamp[i];
        Distance[j] = Distance[i] + 1;
        Activate(j);
      }
      else if ((InSink[j] != 0) != sinkTree)
      {
        from = sinkTree ? j : i;
        to = sinkTree ? i : j;
        bridge = sinkTree ? Sister[a] : a;
        return true;
      }
      else if (Stamp[j] <= Stamp[i] && Distance[j] > Distance[i])
      {
        // Section 3.2.3: j hangs under a closer parent (i), keeping paths short.
        Parent[j] = Sister[a];
        Stamp[j] = Stamp[i];
        Distance[j] = Distance[i] + 1;
      }
    }
    return false;
  }

  void MakeOrphan(Index i)
  {
    Parent[i] = Orphan;
    Orphans.push_back(i);
  }

  // Augmentation stage (section 3.2): the bottleneck along source -> from -> to -> sink is
  // pushed; the saturated tree arcs leave orphans.
  void Augment(Index from, Index to, Index bridge)
  {
    double bottleneck = Capacity[bridge];
    Index i = from;
    for (; Parent[i] != Terminal; i = Head[Parent[i]])
    {
      bottleneck = std::min(bottleneck, Capacity[Sister[Parent[i]]]);
    }
    bottleneck = std::min(bottleneck, Residual[i]);
    for (i = to; Parent[i] != Terminal; i = Head[Parent[i]])
    {
      bottleneck = std::min(bottleneck, Capacity[Parent[i]]);
    }
    bottleneck = std::min(bottleneck, -Residual[i]);

    Capacity[bridge] -= bottleneck;
    Capacity[Sister[bridge]] += bottleneck;
    for (i = from; Parent[i] != Terminal;)
    {
      const Index up = Parent[i]; // i -> parent; the flow runs parent -> i
      Capacity[Sister[up]] -= bottleneck;
      Capacity[up] += bottleneck;
      const Index next = Head[up];
      if (Capacity[Sister[up]] <= 0.0)
      {
        MakeOrphan(i);
      }
      i = next;
    }
    Residual[i] -= bottleneck;
    if (Residual[i] <= 0.0)
    {
      Residual[i] = 0.0;
      MakeOrphan(i);
    }
    for (i = to; Parent[i] != Terminal;)
    {
      const Index up = Parent[i]; // i -> parent; the flow runs i -> parent
      Capacity[up] -= bottleneck;
      Capacity[Sister[up]] += bottleneck;
      const Index next = Head[up];
      if (Capacity[up] <= 0.0)
      {
        MakeOrphan(i);
      }
      i = next;
    }
    Residual[i] += bottleneck;
    if (Residual[i] >= 0.0)
    {
      Residual[i] = 0.0;
      MakeOrphan(i);
    }
    Flow += bottleneck;
  }

  // Whether j (in a tree) still reaches its terminal; its distance to it in `d`. Marks the
  // nodes it walked with this augmentation's time stamp (section 3.2.3).
  bool Rooted(Index j, Index& d)
  {
    d = 0;
    Index k = j;
    for (;;)
    {
      if (Stamp[k] == Time)
      {
        d += Distance[k];
        break;
      }
      const Index up = Parent[k];
      ++d;
      if (up == Terminal)
      {
        Stamp[k] = Time;
        Distance[k] = 1;
        break;
      }
      if (up == Orphan || up == None)
      {
        return false;
      }
      k = Head[up];
    }
    Index dk = d;
    for (k = j; Stamp[k] != Time; k = Head[Parent[k]])
    {
      Stamp[k] = Time;
      Distance[k] = dk--;
    }
    return true;
  }

  // Adoption stage (section 3.3): each orphan takes the closest valid parent in its own tree,
  // or becomes free, orphaning its children and reactivating the neighbours that could regrow.
  void Adopt()
  {
    for (std::size_t o = 0; o < Orphans.size(); ++o)
    {
      const Index i = Orphans[o];
      const bool sinkTree = InSink[i] != 0;
      Index best = None;
      Index bestDistance = std::numeric_limits<Index>::max();
      for (Index a = First[i]; a < First[i + 1]; ++a)
      {
        // The arc the flow would use between parent j and i: j->i (source), i->j (sink).
        if ((sinkTree ? Capacity[a] : Capacity[Sister[a]]) <= 0.0)
        {
          continue;
        }
        const Index j = Head[a];
        Index d = 0;
        if (Parent[j] != None && (InSink[j] != 0) == sinkTree && Rooted(j, d) && d < bestDistance)
        {
          best = a;
          bestDistance = d;
        }
      }
      if (best != None)
      {
        Parent[i] = best;
        Stamp[i] = Time;
        Distance[i] = bestDistance + 1;
        continue;
      }
      Parent[i] = None;
      for (Index a = First[i]; a < First[i + 1]; ++a)
      {
        const Index j = Head[a];
        if (Parent[j] == None || (InSink[j] != 0) != sinkTree)
        {
          continue;
        }
        if ((sinkTree ? Capacity[a] : Capacity[Sister[a]]) > 0.0)
        {
          Activate(j);
        }
        if (Parent[j] >= 0 && Head[Parent[j]] == i)
        {
          MakeOrphan(j);
        }
      }
    }
    Orphans.clear();
  }

  Index N;
  std::vector<Index> First; // CSR offsets, N + 1
  std::vector<Index> Head;
  std::vector<Index> Sister;
  std::vector<double> Capacity; // residual per arc
  std::vector<double> Residual; // terminal residual per node: > 0 from the source, < 0 to the sink
  std::vector<Index> Parent;    // the arc to the parent, or None / Terminal / Orphan
  std::vector<unsigned char> InSink;
  std::vector<unsigned char> Active;
  std::vector<Index> Stamp;
  std::vector<Index> Distance;
  std::vector<Index> Ring; // active nodes, each at most once (N + 1 slots)
  std::size_t RingHead = 0;
  std::size_t RingTail = 0;
  std::vector<Index> Orphans;
  Index Time = 0;
  double Flow = 0.0;
};
}

CutResult MinimumCut(std::size_t nodes, const std::vector<CutEdge>& edges,
                     const std::vector<double>& source, const std::vector<double>& sink)
{
  const double infinite = cutinput::CheckAndBound(nodes, edges, source, sink);
  if (nodes >= static_cast<std::size_t>(std::numeric_limits<Index>::max() / 2) ||
      edges.size() >= static_cast<std::size_t>(std::numeric_limits<Index>::max() / 2))
  {
    throw InputError("the graph has too many nodes or edges for the cut (" + std::to_string(nodes) +
                     " nodes, " + std::to_string(edges.size()) + " edges)");
  }
  MaxFlow flow(nodes, edges, source, sink, infinite);
  const double value = flow.Run();
  CutResult result;
  result.Value = value >= infinite ? std::numeric_limits<double>::infinity() : value;
  result.SourceSide.resize(nodes);
  for (std::size_t i = 0; i < nodes; ++i)
  {
    result.SourceSide[i] = flow.SourceSide(static_cast<Index>(i)) ? 1 : 0;
  }
  return result;
}
}
