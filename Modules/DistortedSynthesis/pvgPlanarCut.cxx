// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The minimum cut of a planar seam graph as a shortest path in its dual (Hassin, "Maximum flow
// in (s,t) planar networks", IPL 1981; Reif, "Minimum s-t cut of a planar undirected network in
// O(n log^2 n) time", SIAM J. Comput. 1983): with the source and the sink on the outer face, a
// minimum cut is a shortest path between the two stretches of the outer face that lie between
// them, each dual edge crossing one primal edge at its capacity. The seam graph of an overlap
// (appendix A.2.5: alpha-shape edges, a subgraph of a Delaunay triangulation) is planar, and
// its terminals are sets of nodes tied by infinite links: each set is contracted into one
// terminal, which keeps the graph planar when each set is one run along the outer face. Every
// assumption is checked (Euler's formula for the embedding the edges' angles give, each tied
// node once on the outer face, one run of each kind, the partition separating the sets and
// costing the path's length); where one fails the cut is Boykov-Kolmogorov's (pvgGraphCut.cxx).
#include "pvgGraphCut.h"

#include "pvgGraphCutInput.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <utility>

namespace pvg
{
namespace
{
constexpr unsigned char Free = 0, Source = 1, Sink = 2;
using Id = std::int32_t;

// Scratch arrays, kept per thread between cuts: a synthesis cuts hundreds of graphs, and on
// these machines touching fresh pages cost twice the cut itself (12 ms against 34 ms of CPU for
// the benchmark's graph). A few MB at most stay allocated.
struct Workspace
{
  std::vector<Id> End, Kept, First, Rotation, Slot, Fill, From, Head, Twin, FaceOf, FaceEdge;
  std::vector<Id> Stack, Walk, Via;
  std::vector<double> Capacity, Area, Distance;
  std::vector<unsigned char> Seen, Cut;
  std::vector<std::pair<double, Id>> Around, Queue;
};

Workspace& TheWorkspace()
{
  thread_local Workspace workspace;
  return workspace;
}

// The dual path's cut, or an empty result (SourceSide empty) where an assumption fails.
// Input half-edge h runs from end[h] to end[h ^ 1] (2k and 2k + 1 are edge kept[k]); once sorted
// around their nodes, half-edges are numbered by their slot in that order (node-major, for
// locality): slot s runs from from[s] to head[s], its twin is twin[s].
CutResult DualCut(std::size_t nodes, const std::vector<double>& xy,
                  const std::vector<CutEdge>& edges, const std::vector<unsigned char>& label,
                  double infinite)
{
  CutResult none;
  auto capacityOf = [infinite](double c) { return std::isinf(c) ? infinite : c; };
  const Id n = static_cast<Id>(nodes);
  Workspace& w = TheWorkspace();
  std::vector<Id>& end = w.End;
  std::vector<Id>& kept = w.Kept;
  end.clear();
  kept.clear();
  for (std::size_t e = 0; e < edges.size(); ++e)
  {
    if (edges[e].A != edges[e].B) // self-loops dropped
    {
      end.push_back(static_cast<Id>(edges[e].A));
      end.push_back(static_cast<Id>(edges[e].B));
      kept.push_back(static_cast<Id>(e));
    }
  }
  const Id halves = static_cast<Id>(end.size());
  const Id m = halves / 2;
  // Rotation system: each node's outgoing half-edges by angle, counter-clockwise.
  std::vector<Id>& first = w.First;
  first.assign(static_cast<std::size_t>(n) + 1, 0);
  for (Id h = 0; h < halves; ++h)
  {
    ++first[end[h] + 1];
  }
  for (Id i = 0; i < n; ++i)
  {
    first[i + 1] += first[i];
  }
  std::vector<Id>& rotation = w.Rotation;
  std::vector<Id>& slot = w.Slot;
  rotation.resize(halves);
  slot.resize(halves);
  {
    std::vector<Id>& fill = w.Fill;
    fill.assign(first.begin(), first.end() - 1);
    for (Id h = 0; h < halves; ++h)
    {
      rotation[fill[end[h]]++] = h;
    }
  }
  {
    // A pseudo-angle, monotonic in the angle (no atan2): the position on the unit diamond.
    auto pseudoAngle = [&](Id h) {
      const Id a = end[h], b = end[h ^ 1];
      const double dx = xy[2 * b] - xy[2 * a], dy = xy[2 * b + 1] - xy[2 * a + 1];
      const double r = dy / (std::abs(dx) + std::abs(dy) + 1e-300);
      return dx >= 0.0 ? (dy >= 0.0 ? r : 4.0 + r) : 2.0 - r; // [0, 4)
    };
    std::vector<std::pair<double, Id>>& around = w.Around;
    for (Id v = 0; v < n; ++v)
    {
      around.clear();
      for (Id s = first[v]; s < first[v + 1]; ++s)
      {
        around.emplace_back(pseudoAngle(rotation[s]), rotation[s]);
      }
      std::sort(around.begin(), around.end());
      for (Id s = first[v]; s < first[v + 1]; ++s)
      {
        rotation[s] = around[s - first[v]].second;
        slot[rotation[s]] = s;
      }
    }
  }
  std::vector<Id>& from = w.From;
  std::vector<Id>& head = w.Head;
  std::vector<Id>& twin = w.Twin;
  std::vector<double>& capacity = w.Capacity;
  from.resize(halves);
  head.resize(halves);
  twin.resize(halves);
  capacity.resize(halves);
  for (Id v = 0; v < n; ++v)
  {
    for (Id s = first[v]; s < first[v + 1]; ++s)
    {
      const Id h = rotation[s];
      from[s] = v;
      head[s] = end[h ^ 1];
      twin[s] = slot[h ^ 1];
      capacity[s] = capacityOf(edges[kept[h / 2]].Capacity);
    }
  }
  // The face to the left of u -> v continues with the half-edge out of v clockwise-next to v -> u.
  auto next = [&](Id h) {
    const Id t = twin[h], v = head[h];
    return t == first[v] ? first[v + 1] - 1 : t - 1;
  };
  std::vector<Id>& faceOf = w.FaceOf;
  std::vector<double>& area = w.Area;
  std::vector<Id>& faceEdge = w.FaceEdge; // a half-edge of each face (each outer region, below)
  faceOf.assign(halves, -1);
  area.clear();
  faceEdge.clear();
  for (Id h0 = 0; h0 < halves; ++h0)
  {
    if (faceOf[h0] >= 0)
    {
      continue;
    }
    const Id f = static_cast<Id>(area.size());
    faceEdge.push_back(h0);
    double a = 0.0;
    Id h = h0;
    do
    {
      faceOf[h] = f;
      const Id p = from[h], q = head[h];
      a += xy[2 * p] * xy[2 * q + 1] - xy[2 * q] * xy[2 * p + 1];
      h = next(h);
    } while (h != h0);
    area.push_back(0.5 * a);
  }
  // One connected component among the nodes with edges, and a planar embedding: V - E + F = 2.
  Id used = 0, reached = 0;
  std::vector<unsigned char>& seen = w.Seen;
  std::vector<Id>& stack = w.Stack;
  seen.assign(nodes, 0);
  stack.clear();
  for (Id v = 0; v < n; ++v)
  {
    if (first[v + 1] > first[v])
    {
      ++used;
      if (stack.empty() && reached == 0)
      {
        stack.push_back(v);
        seen[v] = 1;
        while (!stack.empty())
        {
          const Id u = stack.back();
          stack.pop_back();
          ++reached;
          for (Id s = first[u]; s < first[u + 1]; ++s)
          {
            const Id w = head[s];
            if (!seen[w])
            {
              seen[w] = 1;
              stack.push_back(w);
            }
          }
        }
      }
    }
  }
  const Id faces = static_cast<Id>(area.size());
  if (used == 0 || reached != used || used + faces != m + 2)
  {
    return none;
  }
  const Id outer = static_cast<Id>(std::min_element(area.begin(), area.end()) - area.begin());
  if (!(area[outer] < 0.0))
  {
    return none;
  }
  // The outer face's walk; each tied node (with edges) on it exactly once.
  std::vector<Id>& walk = w.Walk;
  walk.clear();
  {
    Id h0 = 0;
    while (faceOf[h0] != outer)
    {
      ++h0;
    }
    Id h = h0;
    do
    {
      walk.push_back(h);
      h = next(h);
    } while (h != h0);
  }
  std::vector<unsigned char>& onOuter = w.Seen; // reused
  onOuter.assign(nodes, 0);
  for (const Id h : walk)
  {
    onOuter[from[h]] = static_cast<unsigned char>(std::min(2, onOuter[from[h]] + 1));
  }
  for (Id v = 0; v < n; ++v)
  {
    if (label[v] != Free && first[v + 1] > first[v] && onOuter[v] != 1)
    {
      return none;
    }
  }
  // One run of source nodes and one of sink nodes along the walk.
  const std::size_t L = walk.size();
  std::size_t changes = 0, start = L;
  unsigned char previous = Free;
  for (std::size_t k = 0; k < 2 * L; ++k)
  {
    const unsigned char l = label[from[walk[k % L]]];
    if (l == Free)
    {
      continue;
    }
    if (previous != Free && l != previous && k >= L)
    {
      ++changes;
      if (l == Source)
      {
        start = k % L;
      }
    }
    previous = l;
  }
  if (changes != 2 || start == L)
  {
    return none;
  }
  // From the run's first source node: the stretches between consecutive tied nodes of a run
  // are faces of the contracted graph (pockets); the stretch after the last source node is gap
  // A, after the last sink node gap B. The outer half-edges take these regions as their faces.
  std::size_t lastSource = 0, lastSink = 0;
  for (std::size_t k = 0; k < L; ++k)
  {
    const unsigned char l = label[from[walk[(start + k) % L]]];
    if (l == Source)
    {
      lastSource = k;
    }
    else if (l == Sink)
    {
      lastSink = k;
    }
  }
  const Id gapA = faces, gapB = faces + 1;
  Id dualNodes = faces + 2;
  faceEdge.resize(static_cast<std::size_t>(dualNodes), -1);
  Id region = gapA;
  for (std::size_t k = 0; k < L; ++k)
  {
    const Id h = walk[(start + k) % L];
    const unsigned char l = label[from[h]];
    if (l == Source || l == Sink)
    {
      const bool last = k == (l == Source ? lastSource : lastSink);
      region = last ? (l == Source ? gapA : gapB) : dualNodes++;
      if (!last)
      {
        faceEdge.push_back(-1);
      }
      faceEdge[region] = h; // each region is one stretch of the walk, from this half-edge
    }
    faceOf[h] = region;
  }
  // The dual graph, implicit: from face f across each of its half-edges h (a cycle by next(),
  // a stretch of the walk for the outer face's regions) to the face of h's twin, at the edge's
  // capacity; edges inside a contracted terminal are not crossed.
  auto crossable = [&](Id h) {
    const Id a = from[h], b = head[h];
    return !(label[a] != Free && label[a] == label[b]) && faceOf[h] != faceOf[twin[h]];
  };
  // Dijkstra from gap A to gap B.
  const double unreached = std::numeric_limits<double>::infinity();
  std::vector<double>& distance = w.Distance;
  std::vector<Id>& via = w.Via;
  distance.assign(dualNodes, unreached);
  via.assign(dualNodes, -1);
  std::vector<std::pair<double, Id>>& queue = w.Queue; // a binary min-heap
  queue.clear();
  const auto later = [](const std::pair<double, Id>& p, const std::pair<double, Id>& q) {
    return p > q;
  };
  distance[gapA] = 0.0;
  queue.emplace_back(0.0, gapA);
  while (!queue.empty())
  {
    std::pop_heap(queue.begin(), queue.end(), later);
    const auto [d, f] = queue.back();
    queue.pop_back();
    if (d > distance[f])
    {
      continue;
    }
    if (f == gapB)
    {
      break;
    }
    const Id h0 = faceEdge[f];
    Id h = h0;
    do
    {
      if (crossable(h))
      {
        const Id g = faceOf[twin[h]];
        const double length = d + capacity[h];
        if (length < distance[g])
        {
          distance[g] = length;
          via[g] = h;
          queue.emplace_back(length, g);
          std::push_heap(queue.begin(), queue.end(), later);
        }
      }
      h = next(h);
    } while (h != h0 && faceOf[h] == f);
  }
  if (!(distance[gapB] < unreached))
  {
    return none;
  }
  std::vector<unsigned char>& cut = w.Cut;
  cut.assign(static_cast<std::size_t>(halves), 0);
  for (Id f = gapB; f != gapA;)
  {
    const Id h = via[f];
    cut[h] = cut[twin[h]] = 1;
    f = faceOf[h] == f ? faceOf[twin[h]] : faceOf[h];
  }
  // The source side: the source nodes' component once the path's edges are removed.
  CutResult result;
  result.SourceSide.assign(nodes, 0);
  stack.clear();
  for (Id v = 0; v < n; ++v)
  {
    if (label[v] == Source)
    {
      result.SourceSide[v] = 1;
      stack.push_back(v);
    }
  }
  while (!stack.empty())
  {
    const Id v = stack.back();
    stack.pop_back();
    for (Id s = first[v]; s < first[v + 1]; ++s)
    {
      const Id w = head[s];
      if (!cut[s] && !result.SourceSide[w])
      {
        if (label[w] == Sink)
        {
          return none; // the path does not separate the runs
        }
        result.SourceSide[w] = 1;
        stack.push_back(w);
      }
    }
  }
  double value = 0.0;
  for (const CutEdge& e : edges)
  {
    value += result.SourceSide[e.A] != result.SourceSide[e.B] ? capacityOf(e.Capacity) : 0.0;
  }
  if (std::abs(value - distance[gapB]) > 1e-9 * std::max(1.0, distance[gapB]))
  {
    return none;
  }
  result.Value = value >= infinite ? std::numeric_limits<double>::infinity() : value;
  return result;
}
}

CutResult MinimumCutPlanar(std::size_t nodes, const std::vector<double>& xy,
                           const std::vector<CutEdge>& edges, const std::vector<double>& source,
                           const std::vector<double>& sink, bool* dual)
{
  if (dual)
  {
    *dual = false;
  }
  const double infinite = cutinput::CheckAndBound(nodes, edges, source, sink);
  if (xy.size() != 2 * nodes)
  {
    throw InputError("the node positions must be two numbers per node");
  }
  if (nodes >= static_cast<std::size_t>(std::numeric_limits<Id>::max() / 4) ||
      edges.size() >= static_cast<std::size_t>(std::numeric_limits<Id>::max() / 4))
  {
    return MinimumCut(nodes, edges, source, sink); // (which refuses it, naming the sizes)
  }
  // Terminal links 0 or infinite only, never both, and both terminals present.
  std::vector<unsigned char> label(nodes, Free);
  bool sources = false, sinks = false, plain = true;
  for (std::size_t i = 0; i < nodes && plain; ++i)
  {
    const bool s = std::isinf(source[i]), t = std::isinf(sink[i]);
    plain = (s || source[i] == 0.0) && (t || sink[i] == 0.0) && !(s && t) &&
      std::isfinite(xy[2 * i]) && std::isfinite(xy[2 * i + 1]);
    label[i] = s ? Source : t ? Sink : Free;
    sources = sources || s;
    sinks = sinks || t;
  }
  if (plain && sources && sinks)
  {
    CutResult result = DualCut(nodes, xy, edges, label, infinite);
    if (!result.SourceSide.empty())
    {
      if (dual)
      {
        *dual = true;
      }
      return result;
    }
  }
  return MinimumCut(nodes, edges, source, sink);
}
}
