// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgContourTree.h"

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>

namespace pvg
{
std::vector<int> ContourTree::Children(int node) const
{
  std::vector<int> children;
  for (int i = 0; i < this->Size(); ++i)
  {
    if (this->Parent[i] == node)
    {
      children.push_back(i);
    }
  }
  return children;
}

int ContourTree::Depth(int node) const
{
  int depth = 0;
  for (int n = node; n >= 0; n = this->Parent[n])
  {
    ++depth;
  }
  return depth;
}

std::string ContourTree::Describe() const
{
  std::function<std::string(int)> describe = [&](int node) {
    std::string text;
    for (int child : this->Children(node))
    {
      if (!text.empty())
      {
        text += " ";
      }
      text += std::to_string(child);
      if (!this->Children(child).empty())
      {
        text += " " + describe(child);
      }
    }
    return "(" + text + ")";
  };
  return describe(-1);
}

ContourTree ContourTree::FromParents(const std::vector<int>& parents)
{
  ContourTree tree;
  tree.Parent = parents;
  const int n = tree.Size();
  for (int i = 0; i < n; ++i)
  {
    if (parents[i] < -1 || parents[i] >= n)
    {
      throw std::invalid_argument("contour tree: bad parent index");
    }
    int steps = 0;
    for (int p = parents[i]; p >= 0; p = parents[p])
    {
      if (++steps > n)
      {
        throw std::invalid_argument("contour tree: cycle");
      }
    }
  }
  return tree;
}

ContourTree ContourTree::FromContours(const std::vector<Polygon2>& contours)
{
  const int n = int(contours.size());
  std::vector<double> areas(n);
  for (int i = 0; i < n; ++i)
  {
    areas[i] = std::abs(SignedArea(contours[i]));
  }
  std::vector<int> parents(n, -1);
  for (int i = 0; i < n; ++i)
  {
    double smallest = std::numeric_limits<double>::infinity();
    for (int j = 0; j < n; ++j)
    {
      // Contours do not cross, so one vertex tells whether i lies inside j.
      if (j != i && areas[j] > areas[i] && areas[j] < smallest &&
          ContainsPoint(contours[j], contours[i][0]))
      {
        smallest = areas[j];
        parents[i] = j;
      }
    }
  }
  return FromParents(parents);
}
}
