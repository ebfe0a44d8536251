// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Sketch scripts: parse, format, errors.
#include "pvgError.h"
#include "pvgSketchScript.h"
#include "pvgSketchStrokes.h"

#include <gtest/gtest.h>

TEST(SketchScript, FormatsAndParsesBack)
{
  const pvg::SketchScript script = pvg::sketchtest::HollowSphereScript(200);
  const pvg::SketchScript back = pvg::ParseSketchScript(pvg::FormatSketchScript(script), "test");
  ASSERT_EQ(back.Operations.size(), script.Operations.size());
  EXPECT_EQ(back.Size, 200);
  EXPECT_EQ(back.Operations[2].Op, "extrude");
  EXPECT_EQ(back.Operations[2].First.Points.size(), script.Operations[2].First.Points.size());
  EXPECT_EQ(back.Operations[2].Second.Camera.Position, script.Operations[2].Second.Camera.Position);
}

TEST(SketchScript, BadScriptsNameTheField)
{
  auto message = [](const std::string& text) {
    try
    {
      pvg::ParseSketchScript(text, "s.json");
    }
    catch (const pvg::InputError& error)
    {
      return std::string(error.what());
    }
    return std::string();
  };
  EXPECT_NE(message("[1]").find("s.json"), std::string::npos);
  EXPECT_NE(message("{\"operations\":[{\"op\":\"melt\"}]}").find("unknown op 'melt'"),
            std::string::npos);
  EXPECT_NE(message("{\"operations\":[{\"op\":\"cut\"}]}").find("'stroke'"), std::string::npos);
  EXPECT_NE(message("{\"size\":9999,\"operations\":[]}").find("'size'"), std::string::npos);
  EXPECT_NE(message("{\"operations\":[{\"op\":\"create\",\"strokes\":[{\"points\":[]}]}]}")
              .find("operations[0].strokes[0]"),
            std::string::npos);
}
