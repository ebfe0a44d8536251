// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgTransferFunctionPresetFile.h"

#include "pvgAtomicFile.h"
#include "pvgDataLocator.h"
#include "pvgError.h"
#include "pvgJsonValue.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

using nlohmann::json;
namespace fs = std::filesystem;

namespace pvg
{
std::array<double, 2> TransferFunctionPreset::PointRange() const
{
  double lo = 0.0, hi = 1.0;
  bool first = true;
  auto extend = [&](double x) {
    lo = first ? x : std::min(lo, x);
    hi = first ? x : std::max(hi, x);
    first = false;
  };
  for (const auto& p : this->RGBPoints)
  {
    extend(p[0]);
  }
  for (const auto& p : this->OpacityPoints)
  {
    extend(p[0]);
  }
  return { lo, hi };
}

double TransferFunctionPreset::MapToData(double x, const double dataRange[2]) const
{
  if (this->AbsoluteRange)
  {
    return x;
  }
  const auto range = this->PointRange();
  const double span = range[1] - range[0];
  const double t = span > 0.0 ? (x - range[0]) / span : 0.0;
  return dataRange[0] + t * (dataRange[1] - dataRange[0]);
}

namespace
{
[[noreturn]] void Fail(const std::string& where, const std::string& what)
{
  throw InputError(where + ": " + what);
}

std::vector<std::array<double, 4>> Quads(const json& values, std::size_t stride,
                                         const std::string& where, const char* field)
{
  if (!values.is_array() || values.size() % stride != 0 || values.empty())
  {
    Fail(where,
         std::string("field '") + field + "' must hold " + std::to_string(stride) +
           " numbers per point");
  }
  if (values.size() / stride > MaximumPresetPoints)
  {
    Fail(where,
         std::string("field '") + field + "' holds " + std::to_string(values.size() / stride) +
           " points, more than the limit of " + std::to_string(MaximumPresetPoints));
  }
  std::vector<std::array<double, 4>> points;
  for (std::size_t i = 0; i < values.size(); i += stride)
  {
    std::array<double, 4> p{ 0.0, 0.0, 0.5, 0.0 };
    for (std::size_t k = 0; k < stride; ++k)
    {
      if (!values[i + k].is_number() || !std::isfinite(values[i + k].get<double>()) ||
          std::fabs(values[i + k].get<double>()) > 1e15)
      {
        Fail(where,
             std::string("field '") + field +
               "' holds a value that is not a finite number (|x| <= 1e15)");
      }
      p[k] = values[i + k].get<double>();
    }
    if (!points.empty() && p[0] < points.back()[0])
    {
      Fail(where, std::string("field '") + field + "' must have increasing x values");
    }
    points.push_back(p);
  }
  return points;
}

TransferFunctionPreset PresetFromJson(const json& j, const std::string& where)
{
  if (!j.is_object())
  {
    Fail(where, "a preset must be a JSON object");
  }
  TransferFunctionPreset preset;
  if (j.contains("Name") && j["Name"].is_string())
  {
    preset.Name = j["Name"].get<std::string>();
  }
  if (j.contains("ColorSpace") && j["ColorSpace"].is_string())
  {
    preset.ColorSpace = j["ColorSpace"].get<std::string>();
  }
  if (!j.contains("RGBPoints"))
  {
    Fail(where, "field 'RGBPoints' is missing");
  }
  preset.RGBPoints = Quads(j["RGBPoints"], 4, where, "RGBPoints");
  for (const auto& p : preset.RGBPoints)
  {
    for (int k = 1; k < 4; ++k)
    {
      if (p[k] < 0.0 || p[k] > 1.0)
      {
        Fail(where, "field 'RGBPoints' colours must lie in [0, 1]");
      }
    }
  }
  if (j.contains("Points"))
  {
    preset.OpacityPoints = Quads(j["Points"], 4, where, "Points");
    for (const auto& p : preset.OpacityPoints)
    {
      if (p[1] < 0.0 || p[1] > 1.0)
      {
        Fail(where, "field 'Points' opacities must lie in [0, 1]");
      }
    }
  }
  if (j.contains("AbsoluteRange"))
  {
    if (!j["AbsoluteRange"].is_boolean())
    {
      Fail(where, "field 'AbsoluteRange' must be true or false");
    }
    preset.AbsoluteRange = j["AbsoluteRange"].get<bool>();
  }
  return preset;
}
}

std::vector<TransferFunctionPreset> ParsePresets(const std::string& text, const std::string& source)
{
  // Every parser failure, a number such as 1e999 included, is one InputError.
  const json j = ParseJson(text, source);
  std::vector<TransferFunctionPreset> presets;
  if (j.is_array())
  {
    if (j.empty())
    {
      throw InputError(source + ": the preset file holds no preset");
    }
    for (std::size_t i = 0; i < j.size(); ++i)
    {
      presets.push_back(PresetFromJson(j[i], source + ": preset " + std::to_string(i)));
    }
  }
  else
  {
    presets.push_back(PresetFromJson(j, source));
  }
  return presets;
}

std::vector<TransferFunctionPreset> ReadPresetFile(const std::string& path)
{
  return ParsePresets(ReadTextFile(path), path);
}

void WritePresetFile(const std::string& path, const std::vector<TransferFunctionPreset>& presets)
{
  json all = json::array();
  for (const auto& preset : presets)
  {
    json rgb = json::array();
    for (const auto& p : preset.RGBPoints)
    {
      rgb.insert(rgb.end(), { p[0], p[1], p[2], p[3] });
    }
    json j{ { "Name", preset.Name }, { "ColorSpace", preset.ColorSpace }, { "RGBPoints", rgb } };
    if (!preset.OpacityPoints.empty())
    {
      json opacity = json::array();
      for (const auto& p : preset.OpacityPoints)
      {
        opacity.insert(opacity.end(), { p[0], p[1], p[2], p[3] });
      }
      j["Points"] = opacity;
    }
    if (preset.AbsoluteRange)
    {
      j["AbsoluteRange"] = true;
    }
    all.push_back(j);
  }
  WriteTextFile(path, all.dump(2) + "\n");
}

std::string PresetDirectory()
{
  return (fs::path(ProjectDataDirectory()) / "Presets").string();
}

std::vector<std::string> ShippedPresetNames()
{
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(PresetDirectory(), ec))
  {
    if (entry.path().extension() == ".json")
    {
      names.push_back(entry.path().stem().string());
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

TransferFunctionPreset LoadPreset(const std::string& pathOrName)
{
  std::error_code ec;
  std::string path = pathOrName;
  if (!fs::is_regular_file(path, ec))
  {
    const fs::path shipped = fs::path(PresetDirectory()) / (pathOrName + ".json");
    if (!fs::is_regular_file(shipped, ec))
    {
      std::string names;
      for (const auto& n : ShippedPresetNames())
      {
        names += (names.empty() ? "" : ", ") + n;
      }
      throw InputError(pathOrName + ": no such preset file or shipped preset (shipped: " + names +
                       ")");
    }
    path = shipped.string();
  }
  return ReadPresetFile(path).front();
}

std::string DefaultPresetName(const double scalarRange[2], int components)
{
  if (components >= 3)
  {
    return "rgb-colour";
  }
  // CT in Hounsfield units reaches down to air at about -1000.
  if (scalarRange[0] <= -500.0 && scalarRange[1] >= 500.0)
  {
    return "ct-bone";
  }
  return "mri-head";
}
}
