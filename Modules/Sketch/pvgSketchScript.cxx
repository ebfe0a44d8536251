// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgSketchScript.h"

#include "pvgAtomicFile.h"
#include "pvgError.h"
#include "pvgJsonFormats.h"
#include "pvgJsonValue.h"

#include <nlohmann/json.hpp>

namespace pvg
{
namespace
{
using json = nlohmann::json;

Stroke StrokeField(const json& op, const char* field, const std::string& where)
{
  if (!op.contains(field))
  {
    throw InputError(where + ": missing field '" + field + "'");
  }
  return ParseStroke(op[field].dump(), where + "." + field);
}

std::vector<Stroke> StrokeList(const json& op, const char* field, const std::string& where)
{
  if (!op.contains(field) || !op[field].is_array() || op[field].empty())
  {
    throw InputError(where + ": field '" + field + "' must be a non-empty array of strokes");
  }
  std::vector<Stroke> strokes;
  for (std::size_t i = 0; i < op[field].size(); ++i)
  {
    strokes.push_back(
      ParseStroke(op[field][i].dump(), where + "." + field + "[" + std::to_string(i) + "]"));
  }
  return strokes;
}

json StrokeJson(const Stroke& stroke)
{
  return json::parse(FormatStroke(stroke));
}
}

SketchScript ParseSketchScript(const std::string& text, const std::string& source)
{
  // Every parser failure, a number such as 1e999 included, is one InputError.
  const json root = ParseJson(text, source);
  if (!root.is_object())
  {
    throw InputError(source + ": a sketch script is a JSON object with 'operations'");
  }
  SketchScript script;
  if (root.contains("size"))
  {
    // Checked before conversion: 4294967360 must not wrap to 64.
    script.Size = static_cast<int>(JsonInteger(root["size"], source, "size", 16, 512));
  }
  if (!root.contains("operations") || !root["operations"].is_array())
  {
    throw InputError(source + ": field 'operations' must be an array");
  }
  const json& operations = root["operations"];
  for (std::size_t i = 0; i < operations.size(); ++i)
  {
    const json& op = operations[i];
    const std::string where = source + ": operations[" + std::to_string(i) + "]";
    if (!op.is_object() || !op.contains("op") || !op["op"].is_string())
    {
      throw InputError(where + ": field 'op' must be a string");
    }
    SketchOperation operation;
    operation.Op = op["op"].get<std::string>();
    if (operation.Op == "create")
    {
      operation.Strokes = StrokeList(op, "strokes", where);
    }
    else if (operation.Op == "extrude")
    {
      operation.First = StrokeField(op, "contour", where);
      operation.Second = StrokeField(op, "silhouette", where);
      if (op.contains("pierce"))
      {
        if (!op["pierce"].is_boolean())
        {
          throw InputError(where + ": field 'pierce' must be true or false");
        }
        operation.Pierce = op["pierce"].get<bool>();
      }
      if (op.contains("wall_voxels"))
      {
        if (!op["wall_voxels"].is_number() || !(op["wall_voxels"].get<double>() >= 0.0) ||
            !(op["wall_voxels"].get<double>() <= 1e6))
        {
          throw InputError(where + ": field 'wall_voxels' must be a number in [0, 1e6]");
        }
        operation.WallVoxels = op["wall_voxels"].get<double>();
      }
    }
    else if (operation.Op == "sweep")
    {
      operation.Strokes = StrokeList(op, "contours", where);
      operation.First = StrokeField(op, "path", where);
    }
    else if (operation.Op == "cut" || operation.Op == "deactivate")
    {
      operation.First = StrokeField(op, "stroke", where);
    }
    else if (operation.Op != "reactivate" && operation.Op != "undo" && operation.Op != "redo" &&
             operation.Op != "new")
    {
      throw InputError(where + ": unknown op '" + operation.Op +
                       "' (create, extrude, sweep, cut, deactivate, reactivate, undo, redo, new)");
    }
    script.Operations.push_back(std::move(operation));
  }
  return script;
}

SketchScript ReadSketchScript(const std::string& path)
{
  return ParseSketchScript(ReadTextFile(path), path);
}

std::string FormatSketchScript(const SketchScript& script)
{
  json root;
  root["size"] = script.Size;
  root["operations"] = json::array();
  for (const SketchOperation& operation : script.Operations)
  {
    json op;
    op["op"] = operation.Op;
    if (operation.Op == "create" || operation.Op == "sweep")
    {
      json list = json::array();
      for (const Stroke& stroke : operation.Strokes)
      {
        list.push_back(StrokeJson(stroke));
      }
      op[operation.Op == "create" ? "strokes" : "contours"] = list;
    }
    if (operation.Op == "extrude")
    {
      op["contour"] = StrokeJson(operation.First);
      op["silhouette"] = StrokeJson(operation.Second);
      if (operation.Pierce)
      {
        op["pierce"] = true;
      }
    }
    if (operation.Op == "sweep")
    {
      op["path"] = StrokeJson(operation.First);
    }
    if (operation.Op == "cut" || operation.Op == "deactivate")
    {
      op["stroke"] = StrokeJson(operation.First);
    }
    root["operations"].push_back(op);
  }
  return root.dump(1) + "\n";
}

SketchOutcome RunSketchOperation(SketchModel& model, const SketchOperation& operation)
{
  SketchOutcome outcome;
  const std::string& op = operation.Op;
  if (op == "create")
  {
    outcome.Changed = model.Create(operation.Strokes);
  }
  else if (op == "extrude")
  {
    ExtrudeOptions options;
    options.Pierce = operation.Pierce;
    options.WallVoxels = operation.WallVoxels;
    const ExtrudeResult result = model.Extrude(operation.First, operation.Second, options);
    outcome.Extrude = result;
    outcome.Changed = result.Changed;
    outcome.Detail = result.Type == ExtrudeResult::Add ? "add"
      : result.Type == ExtrudeResult::Dig              ? "dig"
                                                       : "loop";
  }
  else if (op == "sweep")
  {
    const SweepResult result = model.Sweep(operation.Strokes, operation.First);
    outcome.Sweep = result;
    outcome.Changed = result.Removed + result.Added;
    outcome.Detail =
      "removed " + std::to_string(result.Removed) + ", added " + std::to_string(result.Added);
  }
  else if (op == "cut")
  {
    outcome.Changed = model.Cut(operation.First);
  }
  else if (op == "deactivate")
  {
    outcome.Changed = model.Deactivate(operation.First);
  }
  else if (op == "reactivate")
  {
    outcome.Changed = model.Reactivate();
  }
  else if (op == "undo" || op == "redo")
  {
    const std::size_t before = model.Grid().UndoHistory().size();
    if (!(op == "undo" ? model.Undo() : model.Redo()))
    {
      throw InputError(op + ": nothing to " + op);
    }
    const auto& history = model.Grid().UndoHistory();
    (void)before;
    outcome.Detail = op;
    outcome.Changed = op == "redo" && !history.empty() ? history.back().ChangedVoxels() : 0;
  }
  else if (op == "new")
  {
    model.Reset(model.Grid().Size());
  }
  else
  {
    throw InputError("unknown sketch operation '" + op + "'");
  }
  return outcome;
}
}
