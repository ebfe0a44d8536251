// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgIllustrationModelWriter.h"

#include "pvgAtomicFile.h"
#include "pvgError.h"

#include <algorithm>
#include <filesystem>
#include <sstream>

namespace pvg
{
namespace
{
using json = nlohmann::json;
namespace fs = std::filesystem;

json Points(const Polyline2& points)
{
  json out = json::array();
  for (const Point2& p : points)
  {
    out.push_back({ p[0], p[1] });
  }
  return out;
}

json Vector(const Vec3& v)
{
  return json::array({ v[0], v[1], v[2] });
}

json Bound(const ModelBound& bound)
{
  if (!bound.Surface.empty())
  {
    return json{ { "surface", bound.Surface } };
  }
  json line = json::array();
  for (const Vec3& p : bound.Points)
  {
    line.push_back(Vector(p));
  }
  return json{ { "polyline", line } };
}

json Texture(const RegionTexture& t)
{
  json out = json::object();
  out["type"] = TextureTypeName(t.Type);
  out["image"] = t.Image;
  if (t.Method == TextureMethod::Patch)
  {
    out["method"] = "patch";
  }
  if (t.Type == TextureType::Layered)
  {
    out["image_upper"] = Points(t.ImageUpper);
    out["image_lower"] = Points(t.ImageLower);
    out["upper"] = Bound(t.Upper);
    out["lower"] = Bound(t.Lower);
  }
  else
  {
    out["rect"] = json::array({ t.Rect[0], t.Rect[1], t.Rect[2], t.Rect[3] });
  }
  if (t.Type == TextureType::Oriented)
  {
    json arrows = json::array();
    for (const FlowArrow& a : t.Arrows)
    {
      arrows.push_back({ { "at", Vector(a.At) }, { "direction", Vector(a.Direction) } });
    }
    out["arrows"] = arrows;
  }
  if (!t.Labels.empty())
  {
    out["labels"] = t.Labels;
  }
  if (t.Scale != 1.0)
  {
    out["scale"] = t.Scale;
  }
  return out;
}

bool Installed(const std::string& spec)
{
  return spec.rfind("gimp:", 0) == 0 || spec.rfind("data:", 0) == 0;
}

std::string Relocated(const std::string& spec, const fs::path& from, const fs::path& to)
{
  if (spec.empty() || Installed(spec) || fs::path(spec).is_absolute())
  {
    return spec;
  }
  const fs::path target = (from / spec).lexically_normal();
  const fs::path relative = target.lexically_relative(to);
  return relative.empty() ? target.string() : relative.generic_string();
}

// The order keys are written in (the rest follow alphabetically): as formats.md shows them.
const std::vector<std::string>& KeyOrder()
{
  static const std::vector<std::string> order = { "format", "version", "regions", "actions",
    "op", "name", "mesh", "inside_of", "region", "type", "method", "image", "rect", "image_upper",
    "image_lower", "upper", "lower", "bound", "surface", "polyline", "points", "at", "direction",
    "arrows", "labels", "scale", "path", "camera", "stroke", "texture" };
  return order;
}

std::vector<std::string> Keys(const json& object)
{
  std::vector<std::string> keys;
  for (const std::string& k : KeyOrder())
  {
    if (object.contains(k))
    {
      keys.push_back(k);
    }
  }
  for (auto it = object.begin(); it != object.end(); ++it)
  {
    if (std::find(keys.begin(), keys.end(), it.key()) == keys.end())
    {
      keys.push_back(it.key());
    }
  }
  return keys;
}

std::string Inline(const json& v)
{
  if (v.is_array())
  {
    std::string out = "[";
    for (std::size_t i = 0; i < v.size(); ++i)
    {
      out += (i ? ", " : "") + Inline(v[i]);
    }
    return out + "]";
  }
  if (v.is_object())
  {
    std::string out = "{";
    bool first = true;
    for (const std::string& k : Keys(v))
    {
      out += (first ? "" : ", ") + json(k).dump() + ": " + Inline(v[k]);
      first = false;
    }
    return out + "}";
  }
  return v.dump();
}

// Objects one key a line, short values (points, rectangles, small objects) on one line, long
// lists of points one point a line.
void Emit(const json& v, const std::string& indent, std::string& out)
{
  const std::string flat = Inline(v);
  if (flat.size() + indent.size() <= 100 || !(v.is_array() || v.is_object()))
  {
    out += flat;
    return;
  }
  const std::string inner = indent + "  ";
  if (v.is_array())
  {
    out += "[\n";
    for (std::size_t i = 0; i < v.size(); ++i)
    {
      out += inner;
      Emit(v[i], inner, out);
      out += i + 1 < v.size() ? ",\n" : "\n";
    }
    out += indent + "]";
    return;
  }
  out += "{\n";
  const std::vector<std::string> keys = Keys(v);
  for (std::size_t i = 0; i < keys.size(); ++i)
  {
    out += inner + json(keys[i]).dump() + ": ";
    Emit(v[keys[i]], inner, out);
    out += i + 1 < keys.size() ? ",\n" : "\n";
  }
  out += indent + "}";
}

fs::path Absolute(const std::string& folder)
{
  std::error_code ec;
  const fs::path path = fs::absolute(folder.empty() ? fs::path(".") : fs::path(folder), ec);
  return (ec ? fs::path(folder) : path).lexically_normal();
}
}

json IllustrationModelToJson(const IllustrationModel& model)
{
  json regions = json::array();
  for (const IllustrationRegion& r : model.Regions)
  {
    json region = json::object();
    region["name"] = r.Name;
    region["mesh"] = r.Mesh;
    if (r.Parent >= 0)
    {
      region["inside_of"] = model.Regions[static_cast<std::size_t>(r.Parent)].Name;
    }
    region["texture"] = Texture(r.Texture);
    regions.push_back(region);
  }
  return json{ { "format", "pvg-illustration" }, { "version", 1 }, { "regions", regions } };
}

json RelocateModelPaths(const json& document, const std::string& fromDirectory,
                        const std::string& toDirectory)
{
  if (!document.is_object() || !document.contains("regions") || !document["regions"].is_array())
  {
    throw InputError("not an illustration model document (no 'regions' array)");
  }
  const fs::path from = Absolute(fromDirectory), to = Absolute(toDirectory);
  json out = document;
  for (json& region : out["regions"])
  {
    if (region.contains("mesh") && region["mesh"].is_string())
    {
      region["mesh"] = Relocated(region["mesh"].get<std::string>(), from, to);
    }
    if (!region.contains("texture") || !region["texture"].is_object())
    {
      continue;
    }
    json& texture = region["texture"];
    for (const char* key : { "image", "labels" })
    {
      if (texture.contains(key) && texture[key].is_string())
      {
        texture[key] = Relocated(texture[key].get<std::string>(), from, to);
      }
    }
  }
  return out;
}

std::string FormatIllustrationJson(const json& document)
{
  std::string out;
  Emit(document, "", out);
  return out + "\n";
}

std::string FormatIllustrationModel(const json& document)
{
  return FormatIllustrationJson(document);
}

void WriteIllustrationModel(const json& document, const std::string& fromDirectory,
                            const std::string& path)
{
  const fs::path folder = Absolute(path).parent_path();
  WriteTextFile(path, FormatIllustrationModel(RelocateModelPaths(document, fromDirectory,
                                                                 folder.string())));
}
}
