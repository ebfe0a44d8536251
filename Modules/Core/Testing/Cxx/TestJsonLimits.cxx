// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// JSON numbers and sizes beyond what PVG can hold: each is one InputError naming the field,
// never nlohmann's out_of_range, a wrapped integer, or a runaway later on.
#include "pvgCoreTestSupport.h"
#include "pvgError.h"
#include "pvgJsonFormats.h"
#include "pvgJsonValue.h"
#include "pvgSweepLattice.h"

#include <gtest/gtest.h>

namespace
{
std::string Camera(const std::string& parallelScale = "1", const std::string& window = "[800,600]")
{
  return R"({"position":[0,0,500],"focal_point":[0,0,0],"view_up":[0,1,0],"view_angle":30,
    "parallel_projection":true,"parallel_scale":)" +
    parallelScale + R"(,"clipping_range":[1,1000],"window_size":)" + window + "}";
}

std::string Stroke(const std::string& camera, const std::string& points)
{
  return "{\"camera\":" + camera + ",\"points\":" + points + "}";
}
}

TEST(JsonLimits, NumberBeyondDoubleIsAnInputError)
{
  // nlohmann throws out_of_range.406 (not a parse_error) for 1e999; it used to escape as
  // "internal error" in the CLI and kill Python.
  const std::string message = pvg::testing::InputErrorOf(
    [] { pvg::ParseStroke(Stroke(Camera(), "[[1e999,0],[1,1]]"), "s.json"); }, "1e999 point");
  EXPECT_NE(message.find("s.json: not valid JSON"), std::string::npos) << message;
  EXPECT_NE(
    pvg::testing::InputErrorOf([] { pvg::ParseCamera(Camera("1e999"), "c.json"); }, "camera")
      .find("too large"),
    std::string::npos);
  EXPECT_NE(
    pvg::testing::InputErrorOf([] { pvg::ParseJson("[-1e999]", "x"); }, "negative").find("x: "),
    std::string::npos);
}

TEST(JsonLimits, WindowSizeIsCheckedBeforeConversion)
{
  // 65536 passed validation and died later with an X error; 4294967360 wrapped to 64.
  for (const char* window :
       { "[65536,600]", "[4294967360,600]", "[800,8193]", "[800.5,600]", "[0,600]" })
  {
    const std::string message =
      pvg::testing::InputErrorOf([&] { pvg::ParseCamera(Camera("1", window), "c.json"); }, window);
    EXPECT_NE(message.find("window_size"), std::string::npos) << window << ": " << message;
  }
  const pvg::Camera largest = pvg::ParseCamera(Camera("1", "[8192,8192]"), "c.json");
  EXPECT_EQ(largest.WindowSize[0], pvg::MaximumWindowSize);
}

TEST(JsonLimits, StrokePointsFarOffScreenAreRefused)
{
  const std::string message = pvg::testing::InputErrorOf(
    [] { pvg::ParseStroke(Stroke(Camera(), "[[0,0],[1e16,5]]"), "s.json"); }, "1e16 px");
  EXPECT_NE(message.find("points[1][0]"), std::string::npos) << message;
  // Off the window but within what a pointer can report is accepted.
  EXPECT_NO_THROW(pvg::ParseStroke(Stroke(Camera(), "[[-500,0],[30000,5]]"), "s.json"));
}

TEST(JsonLimits, HugeParallelScaleIsRefused)
{
  EXPECT_NE(pvg::testing::InputErrorOf([] { pvg::ParseCamera(Camera("1e300"), "c.json"); }, "scale")
              .find("parallel_scale"),
            std::string::npos);
}

TEST(JsonLimits, SweepLatticeRefusesBeforeResampling)
{
  // A camera 2e12 world units across the window, within every bound: one lattice step of the
  // 100-unit box is a tiny fraction of a pixel, and the lattice used to resample the stroke
  // into trillions of points before its size guard was reached.
  pvg::Stroke stroke = pvg::ParseStroke(Stroke(Camera("1e12"), "[[0,0],[800,600]]"), "s.json");
  const double bounds[6] = { -50, 50, -50, 50, -50, 50 };
  const std::string message =
    pvg::testing::InputErrorOf([&] { pvg::BuildSweepLattice(stroke, bounds); }, "lattice");
  EXPECT_NE(message.find("sweep lattice would need"), std::string::npos) << message;
}

TEST(JsonLimits, IntegerRange)
{
  using nlohmann::json;
  EXPECT_EQ(pvg::JsonInteger(json::parse("64"), "s", "size", 16, 512), 64);
  EXPECT_EQ(pvg::JsonInteger(json::parse("64.0"), "s", "size", 16, 512), 64);
  for (const char* bad :
       { "4294967360", "18446744073709551615", "-9223372036854775808", "64.5", "\"64\"", "1e300" })
  {
    const std::string message = pvg::testing::InputErrorOf(
      [&] { pvg::JsonInteger(json::parse(bad), "s", "size", 16, 512); }, bad);
    EXPECT_NE(message.find("field 'size' must be an integer in [16, 512]"), std::string::npos)
      << message;
  }
}
