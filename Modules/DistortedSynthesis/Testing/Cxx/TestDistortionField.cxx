// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Distortion fields: uniform and grid fields, the curvy field of two curves, their JSON formats.
#include "pvgDistortionField.h"
#include "pvgError.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
constexpr double Pi = 3.14159265358979323846;

std::string ErrorOf(const std::string& text)
{
  try
  {
    pvg::ParseCurvesJson(text, "c.json", 100, 80);
  }
  catch (const pvg::InputError& error)
  {
    return error.what();
  }
  return "";
}
}

TEST(DistortionField, Uniform)
{
  const pvg::UniformField field(1.5, 0.3);
  EXPECT_DOUBLE_EQ(field.Scale(3, 4), 1.5);
  EXPECT_DOUBLE_EQ(field.Angle(3, 4), 0.3);
  EXPECT_THROW(pvg::UniformField(0.0, 0.0), pvg::InputError);
  EXPECT_THROW(pvg::UniformField(1.0, std::nan("")), pvg::InputError);
}

TEST(DistortionField, CurvyBetweenTwoLines)
{
  // Curves y = 20 (value 0) and y = 60 (value 1) across a 100 x 80 output.
  const pvg::Curve top{ { 0, 20 }, { 100, 20 } }, bottom{ { 0, 60 }, { 50, 60 }, { 100, 60 } };
  const std::vector<double> f = pvg::CurvyValue(top, bottom, 100, 80);
  EXPECT_NEAR(f[39 * 100 + 50], (39.5 - 20) / 40, 1e-12);
  // Past the curves the value keeps growing linearly (signed distances), no fold.
  EXPECT_NEAR(f[9 * 100 + 50], (9.5 - 20) / 40, 1e-12);
  EXPECT_NEAR(f[70 * 100 + 50], (70.5 - 20) / 40, 1e-12);
  const auto across = pvg::CurvyField(top, bottom, 100, 80, false);
  const auto along = pvg::CurvyField(top, bottom, 100, 80, true, 2.0);
  for (double y : { 5.0, 30.0, 55.0, 75.0 })
  {
    EXPECT_NEAR(across->Scale(50, y), 1.0, 1e-9);
    EXPECT_NEAR(along->Scale(50, y), 2.0, 1e-9);
    EXPECT_NEAR(along->Angle(50, y), 0.5 * Pi, 1e-9); // the gradient points down (+y)
    EXPECT_NEAR(across->Angle(50, y), 0.0, 1e-9);     // rows follow the curves
  }
}

TEST(DistortionField, CurvyScaleFollowsTheGap)
{
  // Two lines that converge from a gap of 60 (left) to 20 (right): the scale is the gap over
  // its median, so the left is about 3 times the right.
  const pvg::Curve top{ { 0, 10 }, { 200, 30 } }, bottom{ { 0, 70 }, { 200, 50 } };
  const auto field = pvg::CurvyField(top, bottom, 200, 80, false);
  const double left = field->Scale(10, 40), right = field->Scale(190, 40);
  EXPECT_NEAR(left / right, 58.0 / 22.0, 0.15);
  EXPECT_NEAR(field->Scale(100, 40) / right, 40.0 / 22.0, 0.1);
}

TEST(DistortionField, CurvesJson)
{
  const auto field = pvg::ParseCurvesJson(
    R"({"curves": [[[0, 20], [100, 20]], [[0, 60], [100, 60]]], "orientation": "along"})",
    "c.json", 100, 80);
  EXPECT_NEAR(field->Angle(50, 40), 0.5 * Pi, 1e-9);
  EXPECT_NE(ErrorOf(R"({"curves": [[[0, 20], [100, 60]], [[0, 60], [100, 20]]]})")
              .find("the curves cross (segment 1 of the first meets segment 1"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"curves": [[[0, 20], [100, 20]]]})").find("exactly two"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"curves": [[[0, 20]], [[0, 60], [100, 60]]]})").find("at least 2"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"curves": [[[0, 20], [0, 20]], [[0, 60], [100, 60]]]})")
              .find("length zero"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"curves": [[[0, 20], [100, 20]], [[0, 60], [100, 60]]],
                        "orientation": "sideways"})")
              .find("orientation"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"curves": [[[0, 20], [100, 20]], [[0, 60], [100, 60]]], "scale": 0})")
              .find("scale"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"curves": [[[0, "a"], [100, 20]], [[0, 60], [100, 60]]]})")
              .find("curves[0][0]"),
            std::string::npos);
  EXPECT_NE(ErrorOf("{\"curves\": [").find("not valid JSON"), std::string::npos);
  EXPECT_EQ(ErrorOf(R"({"curves": [[[0, 20], [100, 20]], [[0, 60], [100, 60]]]})"), "");
}

TEST(DistortionField, FieldJson)
{
  const auto uniform = pvg::ParseFieldJson(R"({"scale": 1.5, "angle": 90})", "f.json", 64, 64);
  EXPECT_DOUBLE_EQ(uniform->Scale(1, 1), 1.5);
  EXPECT_NEAR(uniform->Angle(1, 1), 0.5 * Pi, 1e-12);
  // A 2 x 1 grid: scale 1 on the left half, 2 on the right, interpolated between the samples.
  const auto grid =
    pvg::ParseFieldJson(R"({"size": [2, 1], "scale": [1, 2], "angle": 0})", "f.json", 100, 50);
  EXPECT_DOUBLE_EQ(grid->Scale(10, 25), 1.0);
  EXPECT_DOUBLE_EQ(grid->Scale(50, 25), 1.5);
  EXPECT_DOUBLE_EQ(grid->Scale(90, 25), 2.0);
  EXPECT_DOUBLE_EQ(grid->MaxScale(), 2.0);
  EXPECT_THROW(pvg::ParseFieldJson(R"({"scale": 0})", "f.json", 64, 64), pvg::InputError);
  EXPECT_THROW(pvg::ParseFieldJson(R"({"size": [2, 1], "scale": [1, 0]})", "f.json", 64, 64),
               pvg::InputError);
  EXPECT_THROW(pvg::ParseFieldJson(R"({"size": [2, 2], "scale": [1, 1]})", "f.json", 64, 64),
               pvg::InputError);
  EXPECT_THROW(pvg::ParseFieldJson(R"({"angle": 3})", "f.json", 64, 64), pvg::InputError);
  EXPECT_THROW(pvg::ParseFieldJson("[1, 2", "f.json", 64, 64), pvg::InputError);
}
