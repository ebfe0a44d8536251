// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgStackTopology.h"

#include "pvgContourTree.h"
#include "pvgError.h"

#include <nlohmann/json.hpp>

#include <sstream>

namespace pvg
{
std::vector<InterspaceCandidates> EnumerateStack(const ContourStack& stack,
                                                 const StackTopologyOptions& options)
{
  std::vector<InterspaceCandidates> results;
  for (std::size_t s = 0; s + 1 < stack.Slices.size(); ++s)
  {
    const ContourSlice& lower = stack.Slices[s];
    const ContourSlice& upper = stack.Slices[s + 1];
    EnumerationOptions enumeration = options.Enumeration;
    if (s < options.SingularPoints.size())
    {
      enumeration.SingularPoints = options.SingularPoints[s];
    }
    try
    {
      results.push_back(EnumerateInterspace(
        ContourTree::FromContours(lower.Contours), ContourTree::FromContours(upper.Contours),
        SliceGeometry::FromContours(lower.Contours), SliceGeometry::FromContours(upper.Contours),
        enumeration));
    }
    catch (const InputError& e)
    {
      std::ostringstream where;
      where << "interspace " << s << " (z " << lower.Z << " to " << upper.Z << "): " << e.what();
      throw InputError(where.str());
    }
  }
  return results;
}

std::string DescribeCorrespondence(const TopologyCandidate& candidate)
{
  std::string text;
  for (std::size_t i = 0; i < candidate.Lower.Nodes.size(); ++i)
  {
    text += (text.empty() ? "" : " ") + DescribeMask(candidate.Lower.Nodes[i]) + ">" +
      DescribeMask(candidate.Upper.Nodes[candidate.Correspondence[i]]);
  }
  return text.empty() ? "-" : text;
}

std::string DescribeOperators(const TopologyCandidate& candidate)
{
  auto side = [](const TreeTransformation& t) {
    std::string text;
    for (const MorseOperator& op : t.Operators)
    {
      text += (text.empty() ? "" : " ") + DescribeOperator(op);
    }
    return text.empty() ? std::string("-") : text;
  };
  return "lower: " + side(candidate.Lower) + "; upper: " + side(candidate.Upper);
}

std::string TopologyReportJSON(const ContourStack& stack,
                               const std::vector<InterspaceCandidates>& results,
                               const std::vector<int>& chosen)
{
  nlohmann::json report;
  report["slices"] = nlohmann::json::array();
  for (const ContourSlice& slice : stack.Slices)
  {
    report["slices"].push_back(
      { { "z", slice.Z },
        { "contours", slice.Contours.size() },
        { "tree", ContourTree::FromContours(slice.Contours).Describe() } });
  }
  report["interspaces"] = nlohmann::json::array();
  for (std::size_t i = 0; i < results.size(); ++i)
  {
    const InterspaceCandidates& r = results[i];
    nlohmann::json entry;
    entry["index"] = i;
    entry["z"] = { stack.Slices[i].Z, stack.Slices[i + 1].Z };
    entry["contours"] = { r.LowerContours, r.UpperContours };
    entry["singular_points"] = r.SingularPoints;
    entry["candidates"] = r.Count;
    entry["candidates_saturated"] = r.Saturated;
    if (i < chosen.size())
    {
      entry["chosen"] = chosen[i];
    }
    entry["top"] = nlohmann::json::array();
    for (std::size_t k = 0; k < r.Top.size(); ++k)
    {
      const TopologyCandidate& c = r.Top[k];
      nlohmann::json ops;
      for (const char* name : { "lower", "upper" })
      {
        const TreeTransformation& t = std::string(name) == "lower" ? c.Lower : c.Upper;
        ops[name] = nlohmann::json::array();
        for (const MorseOperator& op : t.Operators)
        {
          ops[name].push_back(DescribeOperator(op));
        }
      }
      nlohmann::json correspondence = nlohmann::json::array();
      for (std::size_t n = 0; n < c.Lower.Nodes.size(); ++n)
      {
        correspondence.push_back(
          { DescribeMask(c.Lower.Nodes[n]), DescribeMask(c.Upper.Nodes[c.Correspondence[n]]) });
      }
      entry["top"].push_back({ { "rank", k },
                               { "singular_points", c.SingularPoints },
                               { "objective", c.Objective },
                               { "operators", ops },
                               { "correspondence", correspondence } });
    }
    report["interspaces"].push_back(entry);
  }
  return report.dump(2) + "\n";
}
}
