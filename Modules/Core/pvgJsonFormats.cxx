// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgJsonFormats.h"

#include "pvgAtomicFile.h"
#include "pvgError.h"
#include "pvgJsonValue.h"

#include <nlohmann/json.hpp>

#include <cmath>

using nlohmann::json;

namespace pvg
{
namespace
{
// Reports a problem with one field, naming where it came from.
[[noreturn]] void Fail(const std::string& source, const std::string& field, const std::string& what)
{
  throw InputError(source + ": field '" + field + "' " + what);
}

// Limits on what a camera or stroke may hold (Documentation/formats.md, "Limits").
// World coordinates: beyond 1e15 a double no longer resolves a unit, and products of two
// coordinates (distances squared) must stay finite.
constexpr double WorldLimit = 1e15;
// Display coordinates: X11 reports pointer positions as signed 16-bit integers, so no mouse
// ever gives a point further out than this, on or off the window.
constexpr double DisplayLimit = 32767;
// Points of one stroke: a mouse at 1000 events a second for over 15 minutes.
constexpr std::size_t StrokePointLimit = 1000000;

json ParseDocument(const std::string& text, const std::string& source)
{
  return ParseJson(text, source);
}

const json& Require(const json& object, const char* key, const std::string& source,
                    const std::string& prefix)
{
  const auto it = object.find(key);
  if (it == object.end())
  {
    Fail(source, prefix + key, "is missing");
  }
  return *it;
}

double Number(const json& value, const std::string& source, const std::string& field,
              double limit = WorldLimit)
{
  return JsonReal(value, source, field, limit);
}

template<std::size_t N>
std::array<double, N> Numbers(const json& value, const std::string& source,
                              const std::string& field, double limit = WorldLimit)
{
  if (!value.is_array() || value.size() != N)
  {
    Fail(source, field, "must be an array of " + std::to_string(N) + " numbers");
  }
  std::array<double, N> out{};
  for (std::size_t i = 0; i < N; ++i)
  {
    out[i] = Number(value[i], source, field + "[" + std::to_string(i) + "]", limit);
  }
  return out;
}

bool Boolean(const json& value, const std::string& source, const std::string& field)
{
  if (!value.is_boolean())
  {
    Fail(source, field, "must be true or false");
  }
  return value.get<bool>();
}

Camera CameraFromJson(const json& j, const std::string& source, const std::string& prefix)
{
  if (!j.is_object())
  {
    throw InputError(source + ": " + (prefix.empty() ? "the camera" : "field 'camera'") +
                     " must be a JSON object");
  }
  Camera camera;
  camera.Position = Numbers<3>(Require(j, "position", source, prefix), source, prefix + "position");
  camera.FocalPoint =
    Numbers<3>(Require(j, "focal_point", source, prefix), source, prefix + "focal_point");
  camera.ViewUp = Numbers<3>(Require(j, "view_up", source, prefix), source, prefix + "view_up");
  if (j.contains("view_angle"))
  {
    camera.ViewAngle = Number(j["view_angle"], source, prefix + "view_angle");
  }
  if (j.contains("parallel_projection"))
  {
    camera.ParallelProjection =
      Boolean(j["parallel_projection"], source, prefix + "parallel_projection");
  }
  if (j.contains("parallel_scale"))
  {
    camera.ParallelScale = Number(j["parallel_scale"], source, prefix + "parallel_scale");
  }
  if (j.contains("clipping_range"))
  {
    camera.ClippingRange = Numbers<2>(j["clipping_range"], source, prefix + "clipping_range");
  }
  else
  {
    const double distance = Norm(Sub(camera.FocalPoint, camera.Position));
    camera.ClippingRange = { std::max(1e-3 * distance, 1e-6), 1e3 * std::max(distance, 1e-3) };
  }
  const json& size = Require(j, "window_size", source, prefix);
  if (!size.is_array() || size.size() != 2)
  {
    Fail(source, prefix + "window_size", "must be an array of 2 positive integers");
  }
  for (std::size_t k = 0; k < 2; ++k)
  {
    camera.WindowSize[k] = static_cast<int>(JsonInteger(
      size[k], source, prefix + "window_size[" + std::to_string(k) + "]", 1, MaximumWindowSize));
  }
  std::string field, problem;
  if (!CheckCamera(camera, field, problem))
  {
    Fail(source, prefix + field, problem);
  }
  return camera;
}

json CameraToJson(const Camera& camera)
{
  return json{ { "position", camera.Position },
               { "focal_point", camera.FocalPoint },
               { "view_up", camera.ViewUp },
               { "view_angle", camera.ViewAngle },
               { "parallel_projection", camera.ParallelProjection },
               { "parallel_scale", camera.ParallelScale },
               { "clipping_range", camera.ClippingRange },
               { "window_size", camera.WindowSize } };
}
}

Camera ParseCamera(const std::string& text, const std::string& source)
{
  return CameraFromJson(ParseDocument(text, source), source, "");
}

std::string FormatCamera(const Camera& camera)
{
  return CameraToJson(camera).dump(2) + "\n";
}

Camera ReadCameraFile(const std::string& path)
{
  return ParseCamera(ReadTextFile(path), path);
}

void WriteCameraFile(const std::string& path, const Camera& camera)
{
  WriteTextFile(path, FormatCamera(camera));
}

Stroke ParseStroke(const std::string& text, const std::string& source)
{
  const json j = ParseDocument(text, source);
  if (!j.is_object())
  {
    throw InputError(source + ": a stroke must be a JSON object with 'camera' and 'points'");
  }
  Stroke stroke;
  stroke.Camera = CameraFromJson(Require(j, "camera", source, ""), source, "camera.");
  const json& points = Require(j, "points", source, "");
  if (!points.is_array())
  {
    Fail(source, "points", "must be an array of [x, y] pairs");
  }
  if (points.size() > StrokePointLimit)
  {
    Fail(source, "points",
         "holds " + std::to_string(points.size()) + " points, more than the limit of " +
           std::to_string(StrokePointLimit));
  }
  stroke.Points.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    // Display pixels: a point beyond X11's 16-bit range is no mouse position.
    stroke.Points.push_back(
      Numbers<2>(points[i], source, "points[" + std::to_string(i) + "]", DisplayLimit));
  }
  if (stroke.Points.size() < 2)
  {
    Fail(source, "points",
         "must hold at least 2 points (it holds " + std::to_string(stroke.Points.size()) + ")");
  }
  if (j.contains("closed") && !j["closed"].is_null())
  {
    stroke.Closed = Boolean(j["closed"], source, "closed");
  }
  return stroke;
}

std::string FormatStroke(const Stroke& stroke)
{
  // The camera as indented JSON, the points one [x, y] pair a line: readable, diffable.
  std::string camera = CameraToJson(stroke.Camera).dump(2);
  std::string indented;
  for (char ch : camera)
  {
    indented += ch;
    if (ch == '\n')
    {
      indented += "  ";
    }
  }
  std::string text = "{\n  \"camera\": " + indented + ",\n";
  if (stroke.Closed.has_value())
  {
    text += std::string("  \"closed\": ") + (*stroke.Closed ? "true" : "false") + ",\n";
  }
  text += "  \"points\": [";
  for (std::size_t i = 0; i < stroke.Points.size(); ++i)
  {
    text += (i ? ",\n    " : "\n    ") + json(stroke.Points[i]).dump();
  }
  text += "\n  ]\n}\n";
  return text;
}

Stroke ReadStrokeFile(const std::string& path)
{
  return ParseStroke(ReadTextFile(path), path);
}

void WriteStrokeFile(const std::string& path, const Stroke& stroke)
{
  WriteTextFile(path, FormatStroke(stroke));
}
}
