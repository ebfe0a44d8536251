// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgISISeam.h"

#include "pvgAlphaShape.h"
#include "pvgError.h"
#include "pvgGraphCut.h"

#include <cmath>
#include <limits>
#include <unordered_map>

namespace pvg
{
namespace
{
double SquaredColourDifference(const ISI& a, std::size_t i, const ISI& b, std::size_t j)
{
  double sum = 0.0;
  for (int c = 0; c < a.Channels; ++c)
  {
    const double d = static_cast<double>(a.Colours[i * a.Channels + c]) -
      static_cast<double>(b.Colours[j * b.Channels + c]);
    sum += d * d;
  }
  return sum;
}

// Keeps a candidate seam node only when no kept one lies within `spacing` (hash grid of that
// cell size): every other node along a densely sampled seam.
std::vector<SeamNode> Thin(const std::vector<SeamNode>& nodes, double spacing)
{
  std::vector<SeamNode> kept;
  if (nodes.empty() || !(spacing > 0.0))
  {
    return nodes;
  }
  std::unordered_map<long long, std::vector<std::size_t>> cells;
  auto key = [](long long cx, long long cy) { return cx * 73856093LL ^ cy * 19349663LL; };
  for (const SeamNode& node : nodes)
  {
    const auto cx = static_cast<long long>(std::floor(node.X / spacing));
    const auto cy = static_cast<long long>(std::floor(node.Y / spacing));
    bool near = false;
    for (long long dy = -1; dy <= 1 && !near; ++dy)
    {
      for (long long dx = -1; dx <= 1 && !near; ++dx)
      {
        const auto found = cells.find(key(cx + dx, cy + dy));
        if (found == cells.end())
        {
          continue;
        }
        for (const std::size_t k : found->second)
        {
          if (std::hypot(kept[k].X - node.X, kept[k].Y - node.Y) < spacing)
          {
            near = true;
            break;
          }
        }
      }
    }
    if (!near)
    {
      cells[key(cx, cy)].push_back(kept.size());
      kept.push_back(node);
    }
  }
  return kept;
}
}

StitchResult StitchISIs(const ISI& old, const ISI& patch, const StitchOptions& options)
{
  if (old.Channels != patch.Channels)
  {
    throw InputError("the two ISIs have different channel counts (" +
                     std::to_string(old.Channels) + " and " + std::to_string(patch.Channels) +
                     ")");
  }
  StitchResult result;
  result.KeepOld.assign(old.Size(), 1);
  result.KeepNew.assign(patch.Size(), 1);
  const std::size_t queries = options.Queries ? options.Queries->size() / 2 : 0;
  result.QueriesInNew.assign(queries, 0);
  const AlphaShape oldShape(old.Points.data(), old.Size(), options.Alpha);
  const AlphaShape newShape(patch.Points.data(), patch.Size(), options.Alpha);
  result.NewTriangles = newShape.Triangles();

  std::vector<unsigned char> oldInNew(old.Size()), newInOld(patch.Size());
  for (std::size_t i = 0; i < old.Size(); ++i)
  {
    oldInNew[i] = newShape.Contains(old.Points[2 * i], old.Points[2 * i + 1]);
    result.OverlapOld += oldInNew[i];
  }
  for (std::size_t i = 0; i < patch.Size(); ++i)
  {
    newInOld[i] = oldShape.Contains(patch.Points[2 * i], patch.Points[2 * i + 1]);
    result.OverlapNew += newInOld[i];
  }
  if (result.OverlapOld == 0 && result.OverlapNew == 0)
  {
    for (std::size_t q = 0; q < queries; ++q)
    {
      result.QueriesInNew[q] =
        newShape.Contains((*options.Queries)[2 * q], (*options.Queries)[2 * q + 1]);
    }
    return result;
  }

  // The graph over the denser ISI's overlap points (appendix A.2.5).
  result.NewIsDenser = result.OverlapNew >= result.OverlapOld;
  const ISI& nodesISI = result.NewIsDenser ? patch : old;
  const ISI& otherISI = result.NewIsDenser ? old : patch;
  const AlphaShape& nodeShape = result.NewIsDenser ? newShape : oldShape;
  const AlphaShape& otherShape = result.NewIsDenser ? oldShape : newShape;
  const std::vector<unsigned char>& inOverlap = result.NewIsDenser ? newInOld : oldInNew;
  std::vector<std::size_t> nodeOf(nodesISI.Size(), std::numeric_limits<std::size_t>::max());
  std::vector<std::size_t> pointOf;
  for (std::size_t i = 0; i < nodesISI.Size(); ++i)
  {
    if (inOverlap[i])
    {
      nodeOf[i] = pointOf.size();
      pointOf.push_back(i);
    }
  }
  const std::size_t n = pointOf.size();
  std::vector<double> cost(n);
  for (std::size_t k = 0; k < n; ++k)
  {
    const std::size_t i = pointOf[k];
    const std::size_t j =
      otherShape.Nearest(nodesISI.Points[2 * i], nodesISI.Points[2 * i + 1]);
    cost[k] = SquaredColourDifference(nodesISI, i, otherISI, j);
  }
  // Terminals: own side = "new" (source) when the nodes are the new ISI's.
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> own(n, 0.0), others(n, 0.0);
  std::vector<CutEdge> edges;
  for (const auto& e : nodeShape.Edges())
  {
    const bool a = inOverlap[e.first], b = inOverlap[e.second];
    if (a && b)
    {
      const std::size_t ka = nodeOf[e.first], kb = nodeOf[e.second];
      edges.push_back({ ka, kb, cost[ka] + cost[kb] });
    }
    else if (a)
    {
      own[nodeOf[e.first]] = inf;
    }
    else if (b)
    {
      own[nodeOf[e.second]] = inf;
    }
  }
  // A boundary edge of the node ISI faces the other ISI when the point just outside it (half
  // alpha off its midpoint, on the side its shape does not cover) lies in the other's shape;
  // its nodes are then outermost towards the other. Edges along a border both share (the
  // output's edge) face neither.
  for (const auto& e : nodeShape.BoundaryEdges())
  {
    if (!inOverlap[e.first] && !inOverlap[e.second])
    {
      continue;
    }
    const double ax = nodesISI.Points[2 * e.first], ay = nodesISI.Points[2 * e.first + 1];
    const double bx = nodesISI.Points[2 * e.second], by = nodesISI.Points[2 * e.second + 1];
    const double length = std::hypot(bx - ax, by - ay);
    if (!(length > 0.0))
    {
      continue;
    }
    const double step = 0.5 * options.Alpha / length;
    const double mx = 0.5 * (ax + bx), my = 0.5 * (ay + by);
    const double nx = -(by - ay) * step, ny = (bx - ax) * step;
    bool faces = false;
    if (!nodeShape.Contains(mx + nx, my + ny))
    {
      faces = otherShape.Contains(mx + nx, my + ny);
    }
    else if (!nodeShape.Contains(mx - nx, my - ny))
    {
      faces = otherShape.Contains(mx - nx, my - ny);
    }
    for (const std::size_t i : { e.first, e.second })
    {
      if (faces && inOverlap[i] && own[nodeOf[i]] == 0.0)
      {
        others[nodeOf[i]] = inf;
      }
    }
  }
  for (std::size_t k = 0; k < n; ++k)
  {
    if (options.CentreRadius > 0.0)
    {
      const std::size_t i = pointOf[k];
      if (std::hypot(nodesISI.Points[2 * i] - options.CentreX,
                     nodesISI.Points[2 * i + 1] - options.CentreY) <= options.CentreRadius)
      {
        // Tied to the new ISI: the own side when the nodes are new, the other's otherwise.
        (result.NewIsDenser ? own[k] : others[k]) = inf;
        (result.NewIsDenser ? others[k] : own[k]) = 0.0;
      }
    }
  }
  result.GraphNodes = n;
  result.GraphEdges = edges.size();
  std::vector<double> positions(2 * n);
  for (std::size_t k = 0; k < n; ++k)
  {
    positions[2 * k] = nodesISI.Points[2 * pointOf[k]];
    positions[2 * k + 1] = nodesISI.Points[2 * pointOf[k] + 1];
  }
  // The overlap's alpha-shape edges are planar: the dual shortest path where the ties allow it.
  const CutResult cut = MinimumCutPlanar(n, positions, edges, own, others, &result.DualCut);
  result.CutCost = cut.Value;

  // Merging (appendix A.2.6): nodes on the other's side go; the other ISI's points inside the
  // alpha shape of the node ISI's remaining points go.
  std::vector<unsigned char>& keepNodes = result.NewIsDenser ? result.KeepNew : result.KeepOld;
  std::vector<unsigned char>& keepOthers = result.NewIsDenser ? result.KeepOld : result.KeepNew;
  for (std::size_t k = 0; k < n; ++k)
  {
    keepNodes[pointOf[k]] = cut.SourceSide[k];
  }
  std::vector<double> kept;
  for (std::size_t i = 0; i < nodesISI.Size(); ++i)
  {
    if (keepNodes[i])
    {
      kept.push_back(nodesISI.Points[2 * i]);
      kept.push_back(nodesISI.Points[2 * i + 1]);
    }
  }
  const AlphaShape keptShape(kept.data(), kept.size() / 2, options.Alpha);
  for (std::size_t i = 0; i < otherISI.Size(); ++i)
  {
    if (keptShape.Contains(otherISI.Points[2 * i], otherISI.Points[2 * i + 1]))
    {
      keepOthers[i] = 0;
    }
  }
  for (std::size_t q = 0; q < queries; ++q)
  {
    const double x = (*options.Queries)[2 * q], y = (*options.Queries)[2 * q + 1];
    result.QueriesInNew[q] = result.NewIsDenser
      ? keptShape.Contains(x, y)
      : (newShape.Contains(x, y) && !keptShape.Contains(x, y));
  }

  // Seam nodes on the cut edges, thinned to every other one.
  std::vector<SeamNode> seam;
  double length = 0.0;
  for (const CutEdge& e : edges)
  {
    if (cut.SourceSide[e.A] != cut.SourceSide[e.B])
    {
      const std::size_t a = pointOf[e.A], b = pointOf[e.B];
      const double ax = nodesISI.Points[2 * a], ay = nodesISI.Points[2 * a + 1];
      const double bx = nodesISI.Points[2 * b], by = nodesISI.Points[2 * b + 1];
      seam.push_back({ 0.5 * (ax + bx), 0.5 * (ay + by), e.Capacity });
      length += std::hypot(bx - ax, by - ay);
    }
  }
  result.Seam = Thin(seam, seam.empty() ? 0.0 : length / seam.size());
  return result;
}

ISI MergeISIs(const ISI& old, const ISI& patch, const StitchResult& stitch)
{
  ISI merged;
  merged.Channels = old.Channels != 0 ? old.Channels : patch.Channels;
  for (std::size_t i = 0; i < old.Size(); ++i)
  {
    if (stitch.KeepOld[i])
    {
      merged.AppendFrom(old, i, old.Points[2 * i], old.Points[2 * i + 1]);
    }
  }
  for (std::size_t i = 0; i < patch.Size(); ++i)
  {
    if (stitch.KeepNew[i])
    {
      merged.AppendFrom(patch, i, patch.Points[2 * i], patch.Points[2 * i + 1]);
    }
  }
  return merged;
}
}
