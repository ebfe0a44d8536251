// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgIllustrationScript.h"

#include "pvgAtomicFile.h"
#include "pvgError.h"
#include "pvgIllustrationModelWriter.h"
#include "pvgJsonFormats.h"
#include "pvgJsonValue.h"

#include <nlohmann/json.hpp>

#include <algorithm>

namespace pvg
{
namespace
{
using json = nlohmann::json;

// Limits: a session of a million actions, or guidance of a million points, is not drawn by hand.
constexpr std::size_t MaximumActions = 100000;
constexpr std::size_t MaximumPoints = 100000;
constexpr double CoordinateLimit = 1e15;

[[noreturn]] void Fail(const std::string& where, const std::string& what)
{
  throw InputError(where + ": " + what);
}

const json& Member(const json& object, const char* key, const std::string& where)
{
  if (!object.contains(key))
  {
    Fail(where, std::string("field '") + key + "' is missing");
  }
  return object[key];
}

std::string Text(const json& object, const char* key, const std::string& where)
{
  const json& value = Member(object, key, where);
  if (!value.is_string() || value.get<std::string>().empty())
  {
    Fail(where, std::string("field '") + key + "' must be a non-empty string");
  }
  return value.get<std::string>();
}

std::vector<double> Numbers(const json& value, std::size_t n, const std::string& where,
                            const std::string& field)
{
  if (!value.is_array() || value.size() != n)
  {
    Fail(where, "field '" + field + "' must be an array of " + std::to_string(n) + " numbers");
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < n; ++i)
  {
    out.push_back(JsonReal(value[i], where, field, CoordinateLimit));
  }
  return out;
}

Vec3 Point3(const json& value, const std::string& where, const std::string& field)
{
  const auto v = Numbers(value, 3, where, field);
  return { v[0], v[1], v[2] };
}

template<typename Point>
std::vector<Point> PointList(const json& object, const char* key, std::size_t dimension,
                             const std::string& where)
{
  const json& value = Member(object, key, where);
  if (!value.is_array() || value.size() < 2 || value.size() > MaximumPoints)
  {
    Fail(where, std::string("field '") + key + "' must be an array of 2 to " +
                  std::to_string(MaximumPoints) + " points");
  }
  std::vector<Point> out;
  for (std::size_t i = 0; i < value.size(); ++i)
  {
    const auto v =
      Numbers(value[i], dimension, where, std::string(key) + "[" + std::to_string(i) + "]");
    Point p{};
    std::copy(v.begin(), v.end(), p.begin());
    out.push_back(p);
  }
  return out;
}

std::string BoundName(const json& object, const std::string& where)
{
  const std::string bound = Text(object, "bound", where);
  if (bound != "upper" && bound != "lower")
  {
    Fail(where, "field 'bound' must be 'upper' or 'lower', not '" + bound + "'");
  }
  return bound;
}

IllustrationAction ParseAction(const json& value, const std::string& where)
{
  if (!value.is_object())
  {
    Fail(where, "must be an object with an 'op'");
  }
  IllustrationAction a;
  a.Op = Text(value, "op", where);
  const auto& ops = IllustrationScriptOps();
  if (std::find(ops.begin(), ops.end(), a.Op) == ops.end())
  {
    std::string list;
    for (const std::string& op : ops)
    {
      list += (list.empty() ? "" : ", ") + op;
    }
    Fail(where, "unknown op '" + a.Op + "' (" + list + ")");
  }
  const std::string at = where + " (" + a.Op + ")";
  if (a.Op == "cut")
  {
    a.Cut = ParseStroke(Member(value, "stroke", at).dump(), at + ": field 'stroke'");
    return a;
  }
  if (a.Op == "close")
  {
    return a;
  }
  if (a.Op == "save")
  {
    a.Path = Text(value, "path", at);
    return a;
  }
  a.Region = Text(value, "region", at);
  if (a.Op == "type")
  {
    a.Type = Text(value, "type", at);
    if (a.Type != "isotropic" && a.Type != "layered" && a.Type != "oriented")
    {
      Fail(at, "unknown texture type '" + a.Type + "' (isotropic, layered or oriented)");
    }
  }
  else if (a.Op == "image")
  {
    a.Image = Text(value, "image", at);
  }
  else if (a.Op == "rect")
  {
    const json& rect = Member(value, "rect", at);
    if (!rect.is_array() || rect.size() != 4)
    {
      Fail(at, "field 'rect' must be [x0, y0, x1, y1]");
    }
    for (int k = 0; k < 4; ++k)
    {
      a.Rect[k] = static_cast<int>(JsonInteger(rect[k], at, "rect", 0, 1 << 20));
    }
    if (a.Rect[2] <= a.Rect[0] || a.Rect[3] <= a.Rect[1])
    {
      Fail(at, "field 'rect' must have x0 < x1 and y0 < y1");
    }
  }
  else if (a.Op == "image_bound")
  {
    a.Bound = BoundName(value, at);
    a.ImagePoints = PointList<Point2>(value, "points", 2, at);
  }
  else if (a.Op == "bound_surface")
  {
    a.Bound = BoundName(value, at);
    a.Surface = Text(value, "surface", at);
  }
  else if (a.Op == "bound_polyline")
  {
    a.Bound = BoundName(value, at);
    a.Polyline = PointList<Vec3>(value, "points", 3, at);
  }
  else if (a.Op == "arrow")
  {
    a.Arrow.At = Point3(Member(value, "at", at), at, "at");
    a.Arrow.Direction = Point3(Member(value, "direction", at), at, "direction");
    if (a.Arrow.Direction == Vec3{ 0, 0, 0 })
    {
      Fail(at, "field 'direction' must not be zero");
    }
  }
  return a;
}

json Array2(const Polyline2& points)
{
  json out = json::array();
  for (const Point2& p : points)
  {
    out.push_back({ p[0], p[1] });
  }
  return out;
}

json Array3(const Vec3& p)
{
  return json::array({ p[0], p[1], p[2] });
}
}

const std::vector<std::string>& IllustrationScriptOps()
{
  static const std::vector<std::string> ops = { "cut",         "close",         "select",
                                                "type",        "image",         "rect",
                                                "image_bound", "bound_surface", "bound_polyline",
                                                "arrow",       "save" };
  return ops;
}

IllustrationScript ParseIllustrationScript(const std::string& text, const std::string& source)
{
  const json document = ParseJson(text, source);
  if (!document.is_object() || !document.contains("format") || document["format"] !=
      "pvg-illustration-script")
  {
    Fail(source, "not an illustration script (field 'format' must be 'pvg-illustration-script')");
  }
  if (!document.contains("version") || JsonInteger(document["version"], source, "version", 0,
                                                   1000) != 1)
  {
    Fail(source, "field 'version' must be 1");
  }
  if (!document.contains("actions") || !document["actions"].is_array() ||
      document["actions"].size() > MaximumActions)
  {
    Fail(source, "field 'actions' must be an array of at most " + std::to_string(MaximumActions) +
                   " actions");
  }
  IllustrationScript script;
  const json& actions = document["actions"];
  for (std::size_t i = 0; i < actions.size(); ++i)
  {
    script.Actions.push_back(ParseAction(actions[i], source + ": action " + std::to_string(i + 1)));
  }
  return script;
}

IllustrationScript ReadIllustrationScript(const std::string& path)
{
  return ParseIllustrationScript(ReadTextFile(path), path);
}

std::string FormatIllustrationScript(const IllustrationScript& script)
{
  json actions = json::array();
  for (const IllustrationAction& a : script.Actions)
  {
    json out{ { "op", a.Op } };
    if (a.Op == "cut")
    {
      out["stroke"] = json::parse(FormatStroke(a.Cut));
    }
    else if (a.Op == "save")
    {
      out["path"] = a.Path;
    }
    else if (a.Op != "close")
    {
      out["region"] = a.Region;
    }
    if (a.Op == "type")
    {
      out["type"] = a.Type;
    }
    else if (a.Op == "image")
    {
      out["image"] = a.Image;
    }
    else if (a.Op == "rect")
    {
      out["rect"] = json::array({ a.Rect[0], a.Rect[1], a.Rect[2], a.Rect[3] });
    }
    else if (a.Op == "image_bound")
    {
      out["bound"] = a.Bound;
      out["points"] = Array2(a.ImagePoints);
    }
    else if (a.Op == "bound_surface")
    {
      out["bound"] = a.Bound;
      out["surface"] = a.Surface;
    }
    else if (a.Op == "bound_polyline")
    {
      out["bound"] = a.Bound;
      json points = json::array();
      for (const Vec3& p : a.Polyline)
      {
        points.push_back(Array3(p));
      }
      out["points"] = points;
    }
    else if (a.Op == "arrow")
    {
      out["at"] = Array3(a.Arrow.At);
      out["direction"] = Array3(a.Arrow.Direction);
    }
    actions.push_back(out);
  }
  const json document{ { "format", "pvg-illustration-script" }, { "version", 1 },
                       { "actions", actions } };
  return FormatIllustrationJson(document);
}
}
