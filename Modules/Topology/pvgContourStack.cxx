// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgContourStack.h"

#include "pvgAtomicFile.h"
#include "pvgError.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace pvg
{
namespace
{
std::string SliceName(int index, double z)
{
  std::ostringstream name;
  name << "slice " << index << " (z " << z << ")";
  return name.str();
}
}

ContourStack ParseContourStack(const std::string& text, const std::string& source)
{
  nlohmann::json json;
  try
  {
    json = nlohmann::json::parse(text);
  }
  catch (const nlohmann::json::exception& e)
  {
    throw InputError(source + ": not JSON (" + std::string(e.what()) + ")");
  }
  if (!json.is_object() || !json.contains("slices") || !json["slices"].is_array())
  {
    throw InputError(source + ": field 'slices' must be an array of {\"z\":z, \"contours\":[...]}");
  }
  ContourStack stack;
  int s = 0;
  for (const auto& slice : json["slices"])
  {
    const std::string where = source + ": slices[" + std::to_string(s) + "]";
    if (!slice.is_object() || !slice.contains("z") || !slice["z"].is_number())
    {
      throw InputError(where + ": field 'z' must be a number");
    }
    ContourSlice out;
    out.Z = slice["z"].get<double>();
    if (slice.contains("contours"))
    {
      if (!slice["contours"].is_array())
      {
        throw InputError(where + ": field 'contours' must be an array of contours");
      }
      int c = 0;
      for (const auto& contour : slice["contours"])
      {
        if (!contour.is_array())
        {
          throw InputError(where + ".contours[" + std::to_string(c) +
                           "]: must be an array of [x,y] points");
        }
        Polygon2 polygon;
        for (const auto& point : contour)
        {
          if (!point.is_array() || point.size() < 2 || !point[0].is_number() ||
              !point[1].is_number())
          {
            throw InputError(where + ".contours[" + std::to_string(c) +
                             "]: points must be [x,y] numbers");
          }
          polygon.push_back({ point[0].get<double>(), point[1].get<double>() });
        }
        out.Contours.push_back(std::move(polygon));
        ++c;
      }
    }
    stack.Slices.push_back(std::move(out));
    ++s;
  }
  ValidateContourStack(stack, source);
  return stack;
}

ContourStack ReadContourStackFile(const std::string& path)
{
  std::ifstream file(path, std::ios::binary);
  if (!file)
  {
    throw InputError(path + ": cannot open the contour stack");
  }
  // Read at most the limit and one byte more: a device such as /dev/urandom never ends.
  std::string text;
  const std::size_t limit = std::size_t(MaximumContourStackBytes);
  text.resize(limit + 1);
  file.read(&text[0], std::streamsize(text.size()));
  text.resize(std::size_t(file.gcount()));
  if (text.size() > limit)
  {
    throw InputError(path + ": larger than " + std::to_string(limit >> 20) +
                     " MiB; not a contour stack PVG reads");
  }
  return ParseContourStack(text, path);
}

std::string FormatContourStack(const ContourStack& stack)
{
  nlohmann::json json;
  json["slices"] = nlohmann::json::array();
  for (const ContourSlice& slice : stack.Slices)
  {
    nlohmann::json contours = nlohmann::json::array();
    for (const Polygon2& polygon : slice.Contours)
    {
      nlohmann::json points = nlohmann::json::array();
      for (const Point2& p : polygon)
      {
        points.push_back({ p[0], p[1] });
      }
      contours.push_back(points);
    }
    json["slices"].push_back({ { "z", slice.Z }, { "contours", contours } });
  }
  return json.dump() + "\n";
}

void WriteContourStackFile(const std::string& path, const ContourStack& stack)
{
  WriteTextFile(path, FormatContourStack(stack));
}

void ValidateContourStack(ContourStack& stack, const std::string& source)
{
  // Remember input indices for messages, then sort by z.
  std::vector<int> order(stack.Slices.size());
  for (std::size_t i = 0; i < order.size(); ++i)
  {
    order[i] = int(i);
  }
  for (std::size_t s = 0; s < stack.Slices.size(); ++s)
  {
    ContourSlice& slice = stack.Slices[s];
    const std::string where = source + ": " + SliceName(int(s), slice.Z);
    if (!std::isfinite(slice.Z))
    {
      throw InputError(source + ": slice " + std::to_string(s) + " has a non-finite z");
    }
    std::size_t slicePoints = 0;
    for (const Polygon2& polygon : slice.Contours)
    {
      slicePoints += polygon.size();
    }
    if (slicePoints > std::size_t(MaximumSlicePoints))
    {
      throw InputError(where + ": " + std::to_string(slicePoints) + " points; at most " +
                       std::to_string(MaximumSlicePoints) +
                       " per slice (simplify or resample the contours)");
    }
    for (std::size_t c = 0; c < slice.Contours.size(); ++c)
    {
      Polygon2& polygon = slice.Contours[c];
      for (const Point2& p : polygon)
      {
        if (!std::isfinite(p[0]) || !std::isfinite(p[1]))
        {
          throw InputError(where + ", contour " + std::to_string(c) + ": non-finite coordinates");
        }
      }
      if (polygon.size() > std::size_t(MaximumContourPoints))
      {
        throw InputError(where + ", contour " + std::to_string(c) + ": " +
                         std::to_string(polygon.size()) + " points; at most " +
                         std::to_string(MaximumContourPoints) +
                         " per contour (simplify or resample it)");
      }
      polygon = RemoveDuplicateVertices(polygon);
      if (polygon.size() < 3)
      {
        throw InputError(where + ", contour " + std::to_string(c) +
                         ": fewer than 3 distinct points");
      }
      const auto crossing = FindSelfIntersection(polygon);
      if (crossing[0] >= 0)
      {
        throw InputError(where + ", contour " + std::to_string(c) +
                         ": self-intersecting or touching itself (edges " +
                         std::to_string(crossing[0]) + " and " + std::to_string(crossing[1]) + ")");
      }
      if (std::abs(SignedArea(polygon)) <= 0.0)
      {
        throw InputError(where + ", contour " + std::to_string(c) + ": encloses no area");
      }
    }
    for (std::size_t a = 0; a < slice.Contours.size(); ++a)
    {
      for (std::size_t b = a + 1; b < slice.Contours.size(); ++b)
      {
        if (BoundariesIntersect(slice.Contours[a], slice.Contours[b]))
        {
          throw InputError(where + ": contours " + std::to_string(a) + " and " + std::to_string(b) +
                           " cross or touch");
        }
      }
    }
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return stack.Slices[a].Z < stack.Slices[b].Z; });
  for (std::size_t i = 1; i < order.size(); ++i)
  {
    const double za = stack.Slices[order[i - 1]].Z, zb = stack.Slices[order[i]].Z;
    if (std::abs(zb - za) <= 1e-9 * std::max(1.0, std::abs(za)))
    {
      throw InputError(source + ": slices " + std::to_string(order[i - 1]) + " and " +
                       std::to_string(order[i]) + " are both at z " + std::to_string(za));
    }
  }
  std::vector<ContourSlice> sorted;
  for (int i : order)
  {
    sorted.push_back(std::move(stack.Slices[i]));
  }
  stack.Slices = std::move(sorted);
}

void ContourStackToPolyData(const ContourStack& stack, vtkPolyData* output)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIntArray> sliceIds;
  sliceIds->SetName("slice");
  vtkNew<vtkIntArray> contourIds;
  contourIds->SetName("contour");
  for (std::size_t s = 0; s < stack.Slices.size(); ++s)
  {
    const ContourSlice& slice = stack.Slices[s];
    for (std::size_t c = 0; c < slice.Contours.size(); ++c)
    {
      const Polygon2& polygon = slice.Contours[c];
      const vtkIdType first = points->GetNumberOfPoints();
      lines->InsertNextCell(vtkIdType(polygon.size() + 1));
      for (std::size_t i = 0; i < polygon.size(); ++i)
      {
        points->InsertNextPoint(polygon[i][0], polygon[i][1], slice.Z);
        lines->InsertCellPoint(first + vtkIdType(i));
      }
      lines->InsertCellPoint(first);
      sliceIds->InsertNextValue(int(s));
      contourIds->InsertNextValue(int(c));
    }
  }
  output->Initialize();
  output->SetPoints(points);
  output->SetLines(lines);
  output->GetCellData()->AddArray(sliceIds);
  output->GetCellData()->AddArray(contourIds);
}

ContourStack ContourStackFromPolyData(vtkPolyData* input, double tolerance)
{
  ContourStack stack;
  if (!input || !input->GetPoints())
  {
    return stack;
  }
  auto addCells = [&](vtkCellArray* cells) {
    if (!cells)
    {
      return;
    }
    vtkIdType npts;
    const vtkIdType* ids;
    for (cells->InitTraversal(); cells->GetNextCell(npts, ids);)
    {
      if (npts == 0)
      {
        continue;
      }
      Polygon2 polygon;
      double z = 0.0;
      for (vtkIdType i = 0; i < npts; ++i)
      {
        double p[3];
        input->GetPoint(ids[i], p);
        polygon.push_back({ p[0], p[1] });
        z += p[2] / double(npts);
      }
      if (polygon.size() > 1 && polygon.front() == polygon.back())
      {
        polygon.pop_back();
      }
      auto slice =
        std::find_if(stack.Slices.begin(), stack.Slices.end(), [&](const ContourSlice& s) {
          return std::abs(s.Z - z) <= tolerance * std::max(1.0, std::abs(z));
        });
      if (slice == stack.Slices.end())
      {
        stack.Slices.push_back(ContourSlice{ z, {} });
        slice = stack.Slices.end() - 1;
      }
      slice->Contours.push_back(std::move(polygon));
    }
  };
  addCells(input->GetLines());
  addCells(input->GetPolys());
  std::stable_sort(stack.Slices.begin(), stack.Slices.end(),
                   [](const ContourSlice& a, const ContourSlice& b) { return a.Z < b.Z; });
  return stack;
}
}
