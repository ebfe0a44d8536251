// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// A region's texture in an illustration model file: its type, image, rectangle, layered and
// oriented guidance, labels and scale, each checked with one-line errors.
#include "pvgIllustrationModelParsing.h"

#include "pvgError.h"
#include "pvgJsonValue.h"

#include <algorithm>
#include <cmath>

using nlohmann::json;

namespace pvg
{
namespace modelfile
{
namespace
{
Polyline2 Points2(const json& value, const std::string& source, const std::string& field,
                  std::size_t minimum)
{
  if (!value.is_array() || value.size() < minimum || value.size() > MaximumGuidancePoints)
  {
    Fail(source,
         "field '" + field + "' must be an array of " + std::to_string(minimum) + " to " +
           std::to_string(MaximumGuidancePoints) + " [x, y] points");
  }
  Polyline2 points;
  for (std::size_t i = 0; i < value.size(); ++i)
  {
    const std::string f = field + "[" + std::to_string(i) + "]";
    if (!value[i].is_array() || value[i].size() != 2)
    {
      Fail(source, "field '" + f + "' must be an [x, y] point");
    }
    points.push_back({ JsonReal(value[i][0], source, f + "[0]", CoordinateLimit),
                       JsonReal(value[i][1], source, f + "[1]", CoordinateLimit) });
  }
  return points;
}

Vec3 Point3(const json& value, const std::string& source, const std::string& field)
{
  if (!value.is_array() || value.size() != 3)
  {
    Fail(source, "field '" + field + "' must be an [x, y, z] point");
  }
  return { JsonReal(value[0], source, field + "[0]", CoordinateLimit),
           JsonReal(value[1], source, field + "[1]", CoordinateLimit),
           JsonReal(value[2], source, field + "[2]", CoordinateLimit) };
}

// The rectangle [x0, y0, x1, y1] of an image (integers, inside it, at least 12x12).
std::array<int, 4> Rectangle(const json& value, const SynthesisImage& image,
                             const std::string& source, const std::string& field)
{
  if (!value.is_array() || value.size() != 4)
  {
    Fail(source, "field '" + field + "' must be [x0, y0, x1, y1] in pixels");
  }
  std::array<int, 4> r{};
  for (int k = 0; k < 4; ++k)
  {
    r[k] = static_cast<int>(JsonInteger(value[k], source, field + "[" + std::to_string(k) + "]",
                                        -2147483647LL, 2147483647LL));
  }
  if (r[0] < 0 || r[1] < 0 || r[2] > image.Width || r[3] > image.Height || r[0] >= r[2] ||
      r[1] >= r[3])
  {
    Fail(source,
         "field '" + field + "' [" + std::to_string(r[0]) + ", " + std::to_string(r[1]) + ", " +
           std::to_string(r[2]) + ", " + std::to_string(r[3]) + "] lies outside its image (" +
           std::to_string(image.Width) + "x" + std::to_string(image.Height) + ") or is empty");
  }
  if (r[2] - r[0] < MinimumRectangle || r[3] - r[1] < MinimumRectangle)
  {
    Fail(source,
         "field '" + field + "' is smaller than " + std::to_string(MinimumRectangle) + "x" +
           std::to_string(MinimumRectangle) + " pixels (three pyramid levels need it)");
  }
  return r;
}

void InsideImage(const Polyline2& points, const SynthesisImage& image, const std::string& source,
                 const std::string& field)
{
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    if (points[i][0] < 0 || points[i][1] < 0 || points[i][0] > image.Width ||
        points[i][1] > image.Height)
    {
      Fail(source,
           "field '" + field + "[" + std::to_string(i) + "]' lies outside its image (" +
             std::to_string(image.Width) + "x" + std::to_string(image.Height) + ")");
    }
  }
}

ModelBound Bound(const json& value, const std::string& source, const std::string& field)
{
  if (!value.is_object())
  {
    Fail(source, "field '" + field + "' must be {\"surface\": REGION} or {\"polyline\": [...]}");
  }
  ModelBound bound;
  const json* surface = Find(value, "surface");
  const json* polyline = Find(value, "polyline");
  if ((surface != nullptr) == (polyline != nullptr))
  {
    Fail(source, "field '" + field + "' needs exactly one of 'surface' and 'polyline'");
  }
  if (surface)
  {
    bound.Surface = String(value, "surface", source, field + ".surface");
    return bound;
  }
  if (!polyline->is_array() || polyline->size() < 2 || polyline->size() > MaximumGuidancePoints)
  {
    Fail(source,
         "field '" + field + ".polyline' must be an array of 2 to " +
           std::to_string(MaximumGuidancePoints) + " [x, y, z] points");
  }
  for (std::size_t i = 0; i < polyline->size(); ++i)
  {
    bound.Points.push_back(
      Point3((*polyline)[i], source, field + ".polyline[" + std::to_string(i) + "]"));
  }
  return bound;
}

}

RegionTexture ParseTexture(const json& value, const std::string& source, const std::string& field,
                           const std::string& base)
{
  if (!value.is_object())
  {
    Fail(source, "field '" + field + "' must be an object");
  }
  RegionTexture t;
  const std::string type = String(value, "type", source, field + ".type");
  if (type == "isotropic")
  {
    t.Type = TextureType::Isotropic;
  }
  else if (type == "layered")
  {
    t.Type = TextureType::Layered;
  }
  else if (type == "oriented")
  {
    t.Type = TextureType::Oriented;
  }
  else
  {
    Fail(source,
         "field '" + field + ".type': unknown texture type '" + type +
           "' (isotropic, layered or oriented)");
  }
  if (Find(value, "method"))
  {
    const std::string method = String(value, "method", source, field + ".method");
    if (method == "patch")
    {
      t.Method = TextureMethod::Patch;
    }
    else if (method != "pixel")
    {
      Fail(source, "field '" + field + ".method': unknown method '" + method +
                     "' (pixel or patch)");
    }
    if (t.Method == TextureMethod::Patch && t.Type == TextureType::Oriented)
    {
      Fail(source, "field '" + field + ".method': \"patch\" is for isotropic and layered "
                   "textures (an oriented texture is synthesized by pixels)");
    }
  }
  t.Image = String(value, "image", source, field + ".image");
  t.ImagePath = ResolveModelPath(t.Image, base, source, field + ".image");
  try
  {
    t.Reference = ReadModelImage(t.ImagePath);
  }
  catch (const InputError& e)
  {
    Fail(source, "field '" + field + ".image': " + e.what());
  }
  if (const json* scale = Find(value, "scale"))
  {
    t.Scale = JsonReal(*scale, source, field + ".scale", 1e3);
    if (t.Scale < 0.125 || t.Scale > 8)
    {
      Fail(source, "field '" + field + ".scale' must lie in [0.125, 8]");
    }
  }
  if (t.Type != TextureType::Layered)
  {
    const json* rect = Find(value, "rect");
    if (!rect)
    {
      Fail(source, "field '" + field + ".rect' is missing");
    }
    t.Rect = Rectangle(*rect, t.Reference, source, field + ".rect");
  }
  if (t.Type == TextureType::Layered)
  {
    for (const char* key : { "image_upper", "image_lower", "upper", "lower" })
    {
      if (!Find(value, key))
      {
        Fail(source, "field '" + field + "." + key + "' is missing (a layered texture needs it)");
      }
    }
    t.ImageUpper = Points2(value["image_upper"], source, field + ".image_upper", 2);
    t.ImageLower = Points2(value["image_lower"], source, field + ".image_lower", 2);
    InsideImage(t.ImageUpper, t.Reference, source, field + ".image_upper");
    InsideImage(t.ImageLower, t.Reference, source, field + ".image_lower");
    Polyline2 carved = t.ImageUpper;
    carved.insert(carved.end(), t.ImageLower.rbegin(), t.ImageLower.rend());
    double lo[2] = { carved[0][0], carved[0][1] }, hi[2] = { lo[0], lo[1] };
    for (const Point2& p : carved)
    {
      for (int k = 0; k < 2; ++k)
      {
        lo[k] = std::min(lo[k], p[k]);
        hi[k] = std::max(hi[k], p[k]);
      }
    }
    if (hi[0] - lo[0] < MinimumRectangle || hi[1] - lo[1] < MinimumRectangle ||
        std::abs(SignedArea(carved)) < MinimumRectangle * MinimumRectangle / 2.0)
    {
      Fail(source,
           "field '" + field +
             "': the part of the image between 'image_upper' and "
             "'image_lower' is smaller than " +
             std::to_string(MinimumRectangle) + "x" + std::to_string(MinimumRectangle) + " pixels");
    }
    t.Upper = Bound(value["upper"], source, field + ".upper");
    t.Lower = Bound(value["lower"], source, field + ".lower");
  }
  if (t.Type == TextureType::Oriented)
  {
    const json* arrows = Find(value, "arrows");
    if (!arrows || !arrows->is_array() || arrows->empty() || arrows->size() > MaximumGuidancePoints)
    {
      Fail(source,
           "field '" + field + ".arrows' must be an array of 1 to " +
             std::to_string(MaximumGuidancePoints) + " {\"at\", \"direction\"} arrows");
    }
    for (std::size_t i = 0; i < arrows->size(); ++i)
    {
      const std::string f = field + ".arrows[" + std::to_string(i) + "]";
      const json& a = (*arrows)[i];
      if (!a.is_object() || !Find(a, "at") || !Find(a, "direction"))
      {
        Fail(source, "field '" + f + "' must be {\"at\": [x, y, z], \"direction\": [dx, dy, dz]}");
      }
      FlowArrow arrow;
      arrow.At = Point3(a["at"], source, f + ".at");
      arrow.Direction = Point3(a["direction"], source, f + ".direction");
      if (Norm(arrow.Direction) == 0.0)
      {
        Fail(source, "field '" + f + ".direction' must not be zero");
      }
      t.Arrows.push_back(arrow);
    }
  }
  t.Labels = String(value, "labels", source, field + ".labels", false);
  if (!t.Labels.empty())
  {
    t.LabelsPath = ResolveModelPath(t.Labels, base, source, field + ".labels");
    try
    {
      t.LabelImage = ReadModelImage(t.LabelsPath);
    }
    catch (const InputError& e)
    {
      Fail(source, "field '" + field + ".labels': " + e.what());
    }
    if (t.LabelImage.Width != t.Reference.Width || t.LabelImage.Height != t.Reference.Height)
    {
      Fail(source,
           "field '" + field + ".labels': the label image must have its image's size (" +
             std::to_string(t.Reference.Width) + "x" + std::to_string(t.Reference.Height) + ")");
    }
  }
  return t;
}

}
}
