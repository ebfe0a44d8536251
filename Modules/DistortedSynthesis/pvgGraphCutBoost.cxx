// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The reference minimum cut through boost::boykov_kolmogorov_max_flow (the one file that
// includes Boost.Graph): the tests and the benchmark compare pvg::MinimumCut with it.
#include "pvgGraphCut.h"

#include "pvgGraphCutInput.h"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/boykov_kolmogorov_max_flow.hpp>

#include <cmath>
#include <limits>
#include <string>

namespace pvg
{
namespace
{
using Traits = boost::adjacency_list_traits<boost::vecS, boost::vecS, boost::directedS>;
using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS,
  boost::property<boost::vertex_index_t, long,
    boost::property<boost::vertex_color_t, boost::default_color_type,
      boost::property<boost::vertex_distance_t, long,
        boost::property<boost::vertex_predecessor_t, Traits::edge_descriptor>>>>,
  boost::property<boost::edge_capacity_t, double,
    boost::property<boost::edge_residual_capacity_t, double,
      boost::property<boost::edge_reverse_t, Traits::edge_descriptor>>>>;
}

CutResult MinimumCutBoost(std::size_t nodes, const std::vector<CutEdge>& edges,
                          const std::vector<double>& source, const std::vector<double>& sink)
{
  const double infinite = cutinput::CheckAndBound(nodes, edges, source, sink);
  auto capacityOf = [infinite](double c) { return std::isinf(c) ? infinite : c; };

  Graph graph(nodes + 2);
  const auto s = static_cast<Traits::vertex_descriptor>(nodes);
  const auto t = static_cast<Traits::vertex_descriptor>(nodes + 1);
  auto capacity = boost::get(boost::edge_capacity, graph);
  auto reverse = boost::get(boost::edge_reverse, graph);
  auto addPair = [&](std::size_t a, std::size_t b, double ab, double ba) {
    const auto forward = boost::add_edge(a, b, graph).first;
    const auto backward = boost::add_edge(b, a, graph).first;
    capacity[forward] = ab;
    capacity[backward] = ba;
    reverse[forward] = backward;
    reverse[backward] = forward;
  };
  for (const CutEdge& e : edges)
  {
    if (e.A != e.B)
    {
      addPair(e.A, e.B, capacityOf(e.Capacity), capacityOf(e.Capacity));
    }
  }
  for (std::size_t i = 0; i < nodes; ++i)
  {
    if (source[i] > 0.0)
    {
      addPair(s, i, capacityOf(source[i]), 0.0);
    }
    if (sink[i] > 0.0)
    {
      addPair(i, t, capacityOf(sink[i]), 0.0);
    }
  }
  CutResult result;
  const double flow = boost::boykov_kolmogorov_max_flow(graph, s, t);
  result.Value = flow >= infinite ? std::numeric_limits<double>::infinity() : flow;
  auto colour = boost::get(boost::vertex_color, graph);
  const auto sourceColour = boost::get(colour, s);
  result.SourceSide.resize(nodes);
  for (std::size_t i = 0; i < nodes; ++i)
  {
    result.SourceSide[i] = boost::get(colour, i) == sourceColour ? 1 : 0;
  }
  return result;
}
}
