// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The knife script format (see pvgKnifeScript.h).
#include "pvgKnifeScript.h"

#include "pvgAtomicFile.h"
#include "pvgError.h"
#include "pvgJsonFormats.h"
#include "pvgJsonValue.h"

#include <nlohmann/json.hpp>

namespace pvg
{
namespace
{
using nlohmann::json;

// Display coordinates: X11 reports pointer positions as signed 16-bit integers.
constexpr double DisplayLimit = 32767;
// Times: a session of more than a day is no recording.
constexpr double TimeLimit = 86400;

[[noreturn]] void Fail(const std::string& source, const std::string& field, const std::string& what)
{
  throw InputError(source + ": field '" + field + "' " + what);
}

const char* ButtonName(KnifeButton button)
{
  return button == KnifeButton::Left ? "left" : "right";
}
}

KnifeScript ParseKnifeScript(const std::string& text, const std::string& source)
{
  const json j = ParseJson(text, source);
  if (!j.is_object())
  {
    throw InputError(source + ": a knife script must be a JSON object with 'camera' and 'events'");
  }
  KnifeScript script;
  const auto camera = j.find("camera");
  if (camera == j.end())
  {
    Fail(source, "camera", "is missing");
  }
  // The camera parser names fields without the "camera." prefix: give it the context.
  script.Camera = ParseCamera(camera->dump(), source + ": camera");
  const auto events = j.find("events");
  if (events == j.end())
  {
    Fail(source, "events", "is missing");
  }
  if (!events->is_array())
  {
    Fail(source, "events", "must be an array of event objects");
  }
  if (events->size() > KnifeEventLimit)
  {
    Fail(source, "events",
         "holds " + std::to_string(events->size()) + " events, more than the limit of " +
           std::to_string(KnifeEventLimit));
  }
  bool down[3] = { false, false, false };
  script.Events.reserve(events->size());
  for (std::size_t i = 0; i < events->size(); ++i)
  {
    const json& e = (*events)[i];
    const std::string field = "events[" + std::to_string(i) + "]";
    if (!e.is_object())
    {
      Fail(source, field, "must be an object with t, type, x and y");
    }
    for (const char* key : { "t", "type", "x", "y" })
    {
      if (!e.contains(key))
      {
        Fail(source, field + "." + key, "is missing");
      }
    }
    KnifeEvent event;
    event.T = JsonReal(e["t"], source, field + ".t", TimeLimit);
    if (event.T < 0.0)
    {
      Fail(source, field + ".t", "must not be negative");
    }
    if (!script.Events.empty() && event.T < script.Events.back().T)
    {
      Fail(source, field + ".t", "goes back in time (events must be in time order)");
    }
    event.X = JsonReal(e["x"], source, field + ".x", DisplayLimit);
    event.Y = JsonReal(e["y"], source, field + ".y", DisplayLimit);
    const json& type = e["type"];
    const std::string typeName = type.is_string() ? type.get<std::string>() : "";
    if (typeName == "press")
    {
      event.Type = KnifeEventType::Press;
    }
    else if (typeName == "move")
    {
      event.Type = KnifeEventType::Move;
    }
    else if (typeName == "release")
    {
      event.Type = KnifeEventType::Release;
    }
    else
    {
      Fail(source, field + ".type", "must be \"press\", \"move\" or \"release\"");
    }
    if (event.Type != KnifeEventType::Move)
    {
      const auto button = e.find("button");
      if (button == e.end())
      {
        Fail(source, field + ".button", "is missing");
      }
      const std::string name = button->is_string() ? button->get<std::string>() : "";
      if (name == "left")
      {
        event.Button = KnifeButton::Left;
      }
      else if (name == "right")
      {
        event.Button = KnifeButton::Right;
      }
      else
      {
        Fail(source, field + ".button", "must be \"left\" or \"right\"");
      }
      bool& isDown = down[static_cast<int>(event.Button)];
      if (event.Type == KnifeEventType::Press && isDown)
      {
        Fail(source, field,
             std::string("presses the ") + ButtonName(event.Button) + " button, already down");
      }
      if (event.Type == KnifeEventType::Release && !isDown)
      {
        Fail(source, field,
             std::string("releases the ") + ButtonName(event.Button) +
               " button, which is not down");
      }
      isDown = event.Type == KnifeEventType::Press;
    }
    else if (e.contains("button") && !e["button"].is_null())
    {
      Fail(source, field + ".button", "is not allowed on a move");
    }
    for (const char* key : { "shift", "ctrl" })
    {
      if (e.contains(key))
      {
        if (!e[key].is_boolean())
        {
          Fail(source, field + "." + key, "must be true or false");
        }
        (key[0] == 's' ? event.Shift : event.Ctrl) = e[key].get<bool>();
      }
    }
    script.Events.push_back(event);
  }
  if (down[1] || down[2])
  {
    Fail(source, "events",
         std::string("end with the ") + (down[1] ? "left" : "right") +
           " button still down (no release)");
  }
  return script;
}

KnifeScript ReadKnifeScript(const std::string& path)
{
  return ParseKnifeScript(ReadTextFile(path), path);
}

std::string FormatKnifeScript(const KnifeScript& script)
{
  json events = json::array();
  for (const KnifeEvent& event : script.Events)
  {
    json e;
    e["t"] = event.T;
    e["type"] = event.Type == KnifeEventType::Press
      ? "press"
      : (event.Type == KnifeEventType::Move ? "move" : "release");
    if (event.Type != KnifeEventType::Move)
    {
      e["button"] = ButtonName(event.Button);
    }
    e["x"] = event.X;
    e["y"] = event.Y;
    if (event.Shift)
    {
      e["shift"] = true;
    }
    if (event.Ctrl)
    {
      e["ctrl"] = true;
    }
    events.push_back(e);
  }
  // One event a line: a script stays readable and diffs well.
  std::string text =
    "{\"camera\": " + json::parse(FormatCamera(script.Camera)).dump() + ",\n \"events\": [";
  for (std::size_t i = 0; i < events.size(); ++i)
  {
    text += (i ? ",\n  " : "\n  ") + events[i].dump();
  }
  return text + "\n ]}\n";
}
}
