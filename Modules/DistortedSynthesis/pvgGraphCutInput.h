// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgGraphCutInput.h
 * @brief The input checks both minimum-cut solvers share (pvgGraphCut.cxx, pvgGraphCutBoost.cxx),
 *        and the finite stand-in for an infinite capacity. Internal to the module.
 */
#ifndef pvgGraphCutInput_h
#define pvgGraphCutInput_h

#include "pvgError.h"
#include "pvgGraphCut.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace pvg
{
namespace cutinput
{
inline bool Valid(double c)
{
  return c >= 0.0; // false for NaN too
}

/**
 * Checks the graph (pvg::InputError on a bad one) and returns the capacity that stands for
 * infinity: all finite capacities + 1, so that a cut at least that large severs an infinite link.
 */
inline double CheckAndBound(std::size_t nodes, const std::vector<CutEdge>& edges,
                            const std::vector<double>& source, const std::vector<double>& sink)
{
  if (source.size() != nodes || sink.size() != nodes)
  {
    throw InputError("the terminal links must have one value per node");
  }
  double finite = 1.0;
  for (const CutEdge& e : edges)
  {
    if (e.A >= nodes || e.B >= nodes)
    {
      throw InputError("a graph edge names node " + std::to_string(std::max(e.A, e.B)) + " of " +
                       std::to_string(nodes));
    }
    if (!Valid(e.Capacity))
    {
      throw InputError("a graph edge has a negative or NaN capacity");
    }
    finite += std::isinf(e.Capacity) ? 0.0 : 2.0 * e.Capacity;
  }
  for (std::size_t i = 0; i < nodes; ++i)
  {
    if (!Valid(source[i]) || !Valid(sink[i]))
    {
      throw InputError("a terminal link has a negative or NaN capacity");
    }
    finite += (std::isinf(source[i]) ? 0.0 : source[i]) + (std::isinf(sink[i]) ? 0.0 : sink[i]);
  }
  return finite;
}
}
}

#endif
