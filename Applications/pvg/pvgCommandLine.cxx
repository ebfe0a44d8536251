// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgCommandLine.h"

#include "pvgAtomicFile.h"
#include "pvgCamera.h"
#include "pvgError.h"
#include "pvgMeshIO.h"
#include "pvgVolumeIO.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>

namespace pvg
{
namespace cli
{
ParsedArguments::ParsedArguments(const Arguments& args, const std::set<std::string>& valued,
                                 const std::set<std::string>& flags)
{
  for (std::size_t i = 0; i < args.size(); ++i)
  {
    const std::string& a = args[i];
    if (a == "-h" || a == "--help")
    {
      this->Help = true;
      continue;
    }
    if (a.size() > 2 && a.compare(0, 2, "--") == 0)
    {
      std::string name = a.substr(2);
      std::optional<std::string> inlineValue;
      const auto eq = name.find('=');
      if (eq != std::string::npos)
      {
        inlineValue = name.substr(eq + 1);
        name = name.substr(0, eq);
      }
      if (valued.count(name))
      {
        if (inlineValue)
        {
          this->Given[name].push_back(*inlineValue);
        }
        else if (i + 1 < args.size())
        {
          this->Given[name].push_back(args[++i]);
        }
        else
        {
          throw InputError("option --" + name + " needs a value");
        }
      }
      else if (flags.count(name))
      {
        if (inlineValue)
        {
          throw InputError("option --" + name + " takes no value");
        }
        this->Flags.insert(name);
      }
      else
      {
        throw InputError("unknown option --" + name);
      }
      continue;
    }
    this->Positional.push_back(a);
  }
}

bool ParsedArguments::Has(const std::string& option) const
{
  return this->Flags.count(option) || this->Given.count(option);
}

std::optional<std::string> ParsedArguments::Value(const std::string& option) const
{
  const auto it = this->Given.find(option);
  if (it == this->Given.end())
  {
    return std::nullopt;
  }
  return it->second.back();
}

std::vector<std::string> ParsedArguments::Values(const std::string& option) const
{
  const auto it = this->Given.find(option);
  return it == this->Given.end() ? std::vector<std::string>() : it->second;
}

std::optional<double> ParsedArguments::Number(const std::string& option) const
{
  const auto value = this->Value(option);
  if (!value)
  {
    return std::nullopt;
  }
  char* end = nullptr;
  const double number = std::strtod(value->c_str(), &end);
  if (value->empty() || *end != '\0' || !std::isfinite(number))
  {
    throw InputError("option --" + option + " needs a number, not '" + *value + "'");
  }
  return number;
}

std::optional<std::pair<int, int>> ParsedArguments::Size(const std::string& option) const
{
  const auto value = this->Value(option);
  if (!value)
  {
    return std::nullopt;
  }
  const auto x = value->find('x');
  char* end1 = nullptr;
  char* end2 = nullptr;
  if (x != std::string::npos && x > 0 && x + 1 < value->size())
  {
    const std::string w = value->substr(0, x), h = value->substr(x + 1);
    const long width = std::strtol(w.c_str(), &end1, 10);
    const long height = std::strtol(h.c_str(), &end2, 10);
    // The same bound as a camera's window_size (pvg::MaximumWindowSize).
    if (*end1 == '\0' && *end2 == '\0' && width > 0 && height > 0 && width <= MaximumWindowSize &&
        height <= MaximumWindowSize)
    {
      return std::make_pair(static_cast<int>(width), static_cast<int>(height));
    }
  }
  throw InputError("option --" + option +
                   " needs a size WxH (e.g. 800x600, each at most 8192), not '" + *value + "'");
}

void ParsedArguments::ExpectPositionals(std::size_t min, std::size_t max,
                                        const std::string& what) const
{
  if (this->Positional.size() < min)
  {
    throw InputError("missing " + what);
  }
  if (this->Positional.size() > max)
  {
    throw InputError("unexpected argument '" + this->Positional[max] + "'");
  }
}

void PrintError(const std::string& message)
{
  std::cerr << "pvg: " << OneLine(message) << std::endl;
}

std::string DefaultText(double value)
{
  std::ostringstream text;
  text.precision(12);
  text << value;
  return text.str();
}

namespace
{
std::vector<std::string> ExtensionsOf(OutputKind kind)
{
  switch (kind)
  {
    case OutputKind::Volume:
      return WritableVolumeExtensions();
    case OutputKind::Mesh:
      return WritableMeshExtensions();
    case OutputKind::Json:
      return { ".json" };
    default:
      return { ".png" };
  }
}

const char* KindName(OutputKind kind)
{
  switch (kind)
  {
    case OutputKind::Volume:
      return "volume";
    case OutputKind::Mesh:
      return "mesh";
    case OutputKind::Json:
      return "JSON";
    default:
      return "PNG";
  }
}

bool EndsWithNoCase(const std::string& text, const std::string& end)
{
  if (text.size() < end.size())
  {
    return false;
  }
  return std::equal(end.begin(), end.end(), text.end() - end.size(), [](char a, char b) {
    return std::tolower(static_cast<unsigned char>(a)) ==
      std::tolower(static_cast<unsigned char>(b));
  });
}
}

void ParsedArguments::CheckOutputs(const std::vector<OutputOption>& outputs) const
{
  namespace fs = std::filesystem;
  std::vector<std::pair<std::string, std::string>> given; // (option, path) of every output given
  for (const OutputOption& output : outputs)
  {
    for (const std::string& path : this->Values(output.Option))
    {
      const std::vector<std::string> extensions = ExtensionsOf(output.Kind);
      if (std::none_of(extensions.begin(), extensions.end(),
                       [&](const std::string& e) { return EndsWithNoCase(path, e); }))
      {
        std::string list;
        for (const auto& e : extensions)
        {
          list += (list.empty() ? "" : ", ") + e;
        }
        throw InputError("option --" + output.Option + ": " + path + " is not a " +
                         KindName(output.Kind) + " file name (use " + list + ")");
      }
      std::error_code ec;
      if (fs::is_directory(path, ec))
      {
        throw InputError("option --" + output.Option + ": " + path + " is a folder");
      }
      const fs::path folder =
        fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path();
      if (!fs::is_directory(folder, ec))
      {
        throw InputError("option --" + output.Option + ": folder " + folder.string() +
                         " does not exist");
      }
      for (const auto& other : given)
      {
        if (other.second == path || SameFile(other.second, path))
        {
          throw InputError("options --" + other.first + " and --" + output.Option +
                           " name the same file " + path);
        }
      }
      given.emplace_back(output.Option, path);
    }
  }
  // Every other argument may be an input: an output naming the same file would destroy it.
  std::vector<std::string> inputs = this->Positional;
  for (const auto& option : this->Given)
  {
    const bool isOutput = std::any_of(outputs.begin(), outputs.end(), [&](const OutputOption& o) {
      return o.Option == option.first;
    });
    if (!isOutput)
    {
      inputs.insert(inputs.end(), option.second.begin(), option.second.end());
    }
  }
  for (const auto& output : given)
  {
    for (const std::string& input : inputs)
    {
      if (SameFile(input, output.second))
      {
        throw InputError("option --" + output.first + ": " + output.second +
                         " is an input of this command (" + input + "); it would be overwritten");
      }
    }
  }
}
}
}
