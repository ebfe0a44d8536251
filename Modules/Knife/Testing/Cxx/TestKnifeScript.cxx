// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The knife script format: a round trip, and one clear line for every kind of malformed
// script (fields missing or of the wrong type, numbers out of range, buttons that do not pair).
#include "pvgError.h"
#include "pvgKnifeScript.h"
#include "pvgKnifeTestSupport.h"

#include <gtest/gtest.h>

namespace
{
using namespace pvg;

const char* Camera = R"("camera": {"position": [0, 0, 10], "focal_point": [0, 0, 0],
  "view_up": [0, 1, 0], "window_size": [600, 400]})";

std::string ScriptWith(const std::string& events)
{
  return std::string("{") + Camera + ", \"events\": [" + events + "]}";
}

std::string ErrorOf(const std::string& text)
{
  try
  {
    ParseKnifeScript(text, "knife.json");
  }
  catch (const InputError& e)
  {
    return e.what();
  }
  return "";
}

TEST(KnifeScript, ParsesTheIssuesExample)
{
  const KnifeScript script = ParseKnifeScript(
    ScriptWith(R"({"t": 0.0, "type": "press", "button": "left", "x": 310, "y": 240},
      {"t": 0.02, "type": "move", "x": 312, "y": 240, "shift": true},
      {"t": 1.9, "type": "release", "button": "left", "x": 420, "y": 236, "ctrl": true})"),
    "knife.json");
  ASSERT_EQ(script.Events.size(), 3u);
  EXPECT_EQ(script.Camera.WindowSize[0], 600);
  EXPECT_EQ(script.Events[0].Type, KnifeEventType::Press);
  EXPECT_EQ(script.Events[0].Button, KnifeButton::Left);
  EXPECT_EQ(script.Events[1].Type, KnifeEventType::Move);
  EXPECT_EQ(script.Events[1].Button, KnifeButton::None);
  EXPECT_TRUE(script.Events[1].Shift);
  EXPECT_FALSE(script.Events[1].Ctrl);
  EXPECT_DOUBLE_EQ(script.Events[1].X, 312.0);
  EXPECT_EQ(script.Events[2].Type, KnifeEventType::Release);
  EXPECT_TRUE(script.Events[2].Ctrl);
  EXPECT_DOUBLE_EQ(script.Events[2].T, 1.9);
}

TEST(KnifeScript, RoundTripsThroughItsText)
{
  const KnifeScript script = test::SphereFlapScript(0.8, 0.3);
  const KnifeScript again = ParseKnifeScript(FormatKnifeScript(script), "again");
  ASSERT_EQ(again.Events.size(), script.Events.size());
  for (std::size_t i = 0; i < script.Events.size(); ++i)
  {
    EXPECT_DOUBLE_EQ(again.Events[i].T, script.Events[i].T);
    EXPECT_EQ(again.Events[i].Type, script.Events[i].Type);
    EXPECT_EQ(again.Events[i].Button, script.Events[i].Button);
    EXPECT_DOUBLE_EQ(again.Events[i].X, script.Events[i].X);
    EXPECT_DOUBLE_EQ(again.Events[i].Y, script.Events[i].Y);
  }
  EXPECT_EQ(again.Camera.Position, script.Camera.Position);
  EXPECT_EQ(again.Camera.ParallelProjection, script.Camera.ParallelProjection);
}

TEST(KnifeScript, MalformedScriptsGetOneLineNamingTheField)
{
  const std::string press = R"({"t": 0, "type": "press", "button": "left", "x": 1, "y": 1})";
  const std::string release = R"({"t": 1, "type": "release", "button": "left", "x": 1, "y": 1})";
  struct Case
  {
    std::string Text;
    std::string Expected;
  };
  const std::vector<Case> cases = {
    { "not json", "knife.json: not valid JSON" },
    { "[1, 2]", "must be a JSON object" },
    { R"({"events": []})", "field 'camera' is missing" },
    { std::string("{") + Camera + "}", "field 'events' is missing" },
    { std::string("{") + Camera + ", \"events\": 3}", "field 'events' must be an array" },
    { ScriptWith("7"), "field 'events[0]' must be an object" },
    { ScriptWith(R"({"type": "move", "x": 1, "y": 1})"), "field 'events[0].t' is missing" },
    { ScriptWith(R"({"t": 0, "type": "move", "y": 1})"), "field 'events[0].x' is missing" },
    { ScriptWith(R"({"t": "soon", "type": "move", "x": 1, "y": 1})"), "events[0].t" },
    { ScriptWith(R"({"t": -1, "type": "move", "x": 1, "y": 1})"), "must not be negative" },
    { ScriptWith(R"({"t": 0, "type": "move", "x": 1e999, "y": 1})"), "not valid JSON" },
    { ScriptWith(R"({"t": 0, "type": "move", "x": 40000, "y": 1})"), "events[0].x" },
    { ScriptWith(R"({"t": 0, "type": "jump", "x": 1, "y": 1})"),
      "field 'events[0].type' must be \"press\", \"move\" or \"release\"" },
    { ScriptWith(R"({"t": 0, "type": "press", "x": 1, "y": 1})"),
      "field 'events[0].button' is missing" },
    { ScriptWith(R"({"t": 0, "type": "press", "button": "middle", "x": 1, "y": 1})"),
      "must be \"left\" or \"right\"" },
    { ScriptWith(R"({"t": 0, "type": "move", "button": "left", "x": 1, "y": 1})"),
      "is not allowed on a move" },
    { ScriptWith(R"({"t": 0, "type": "move", "x": 1, "y": 1, "shift": 1})"),
      "field 'events[0].shift' must be true or false" },
    { ScriptWith(release), "releases the left button, which is not down" },
    { ScriptWith(press + "," + press), "presses the left button, already down" },
    { ScriptWith(press), "end with the left button still down" },
    { ScriptWith(
        R"({"t": 2, "type": "move", "x": 1, "y": 1}, {"t": 1, "type": "move", "x": 1, "y": 1})"),
      "field 'events[1].t' goes back in time" },
    { R"({"camera": {"position": [0, 0, 0], "focal_point": [0, 0, 0], "view_up": [0, 1, 0],
      "window_size": [600, 400]}, "events": []})",
      "knife.json: camera" },
  };
  for (const Case& c : cases)
  {
    const std::string message = ErrorOf(c.Text);
    EXPECT_NE(message.find(c.Expected), std::string::npos)
      << "script: " << c.Text << "\nmessage: " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_EQ(message.rfind("knife.json", 0), 0u) << message;
  }
}
}
