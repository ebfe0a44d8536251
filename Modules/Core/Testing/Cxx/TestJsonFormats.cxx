// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Camera and stroke JSON: round trips, and one-line errors that name the field.
#include "pvgError.h"
#include "pvgJsonFormats.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

namespace
{
const char* ValidCamera = R"({"position":[0,0,500],"focal_point":[0,0,0],"view_up":[0,1,0],
  "view_angle":30,"parallel_projection":false,"parallel_scale":1,
  "clipping_range":[1,1000],"window_size":[800,600]})";

// The message of the InputError that parsing `text` as a stroke raises ("" if none).
std::string StrokeError(const std::string& text)
{
  try
  {
    pvg::ParseStroke(text, "s.json");
  }
  catch (const pvg::InputError& e)
  {
    return e.what();
  }
  return "";
}

std::string WithCamera(const std::string& camera, const std::string& rest)
{
  return std::string("{\"camera\":") + camera + "," + rest + "}";
}
}

TEST(JsonFormats, CameraRoundTrip)
{
  const pvg::Camera camera = pvg::ParseCamera(ValidCamera, "c.json");
  EXPECT_DOUBLE_EQ(camera.Position[2], 500.0);
  EXPECT_EQ(camera.WindowSize[0], 800);
  EXPECT_EQ(camera.WindowSize[1], 600);
  const pvg::Camera again = pvg::ParseCamera(pvg::FormatCamera(camera), "again");
  EXPECT_EQ(again.Position, camera.Position);
  EXPECT_EQ(again.FocalPoint, camera.FocalPoint);
  EXPECT_EQ(again.ViewUp, camera.ViewUp);
  EXPECT_EQ(again.ClippingRange, camera.ClippingRange);
  EXPECT_EQ(again.WindowSize, camera.WindowSize);
  EXPECT_EQ(again.ParallelProjection, camera.ParallelProjection);
}

TEST(JsonFormats, CameraOptionalFieldsTakeDefaults)
{
  const pvg::Camera camera = pvg::ParseCamera(
    R"({"position":[0,0,10],"focal_point":[0,0,0],"view_up":[0,1,0],"window_size":[64,32]})", "c");
  EXPECT_DOUBLE_EQ(camera.ViewAngle, 30.0);
  EXPECT_FALSE(camera.ParallelProjection);
  EXPECT_GT(camera.ClippingRange[0], 0.0);
  EXPECT_GT(camera.ClippingRange[1], 10.0);
}

TEST(JsonFormats, StrokeRoundTripKeepsPointsAndClosedFlag)
{
  pvg::Stroke stroke = pvg::ParseStroke(
    WithCamera(ValidCamera, R"("points":[[1,2],[3.5,4],[10,20]],"closed":false)"), "s.json");
  ASSERT_EQ(stroke.Points.size(), 3u);
  EXPECT_DOUBLE_EQ(stroke.Points[1][0], 3.5);
  ASSERT_TRUE(stroke.Closed.has_value());
  EXPECT_FALSE(*stroke.Closed);
  const pvg::Stroke again = pvg::ParseStroke(pvg::FormatStroke(stroke), "again");
  EXPECT_EQ(again.Points, stroke.Points);
  EXPECT_EQ(again.Closed, stroke.Closed);

  stroke = pvg::ParseStroke(WithCamera(ValidCamera, R"("points":[[1,2],[3,4]])"), "s.json");
  EXPECT_FALSE(stroke.Closed.has_value()) << "closed may be left out";
}

TEST(JsonFormats, MalformedStrokesNameTheField)
{
  EXPECT_NE(StrokeError("{").find("not valid JSON"), std::string::npos);
  EXPECT_NE(StrokeError("[1,2]").find("JSON object"), std::string::npos);
  EXPECT_NE(StrokeError(R"({"points":[[0,0],[1,1]]})").find("'camera' is missing"),
            std::string::npos);
  EXPECT_NE(StrokeError(WithCamera(ValidCamera, R"("pts":[])")).find("'points' is missing"),
            std::string::npos);
  EXPECT_NE(StrokeError(WithCamera(ValidCamera, R"("points":[[0,0]])")).find("at least 2"),
            std::string::npos);
  EXPECT_NE(
    StrokeError(WithCamera(ValidCamera, R"("points":[[0,0],[1,"a"]])")).find("points[1][1]"),
    std::string::npos);
  EXPECT_NE(StrokeError(WithCamera(ValidCamera, R"("points":[[0,0],[1,2,3]])")).find("points[1]"),
            std::string::npos);
  EXPECT_NE(StrokeError(WithCamera(ValidCamera, R"("points":[[0,0],[1,2]],"closed":"yes")"))
              .find("'closed'"),
            std::string::npos);

  const std::string noSize = R"({"position":[0,0,1],"focal_point":[0,0,0],"view_up":[0,1,0]})";
  EXPECT_NE(StrokeError(WithCamera(noSize, R"("points":[[0,0],[1,1]])")).find("camera.window_size"),
            std::string::npos);
  const std::string badUp =
    R"({"position":[0,0,1],"focal_point":[0,0,0],"view_up":[0,0,3],"window_size":[10,10]})";
  const std::string upError = StrokeError(WithCamera(badUp, R"("points":[[0,0],[1,1]])"));
  EXPECT_NE(upError.find("camera.view_up"), std::string::npos) << upError;
  EXPECT_NE(upError.find("parallel"), std::string::npos) << upError;
  const std::string badSize =
    R"({"position":[0,0,1],"focal_point":[0,0,0],"view_up":[0,1,0],"window_size":[10.5,10]})";
  EXPECT_NE(StrokeError(WithCamera(badSize, R"("points":[[0,0],[1,1]])")).find("window_size"),
            std::string::npos);
  // Every message is a single line that starts with the source name.
  const std::string message = StrokeError(WithCamera(badSize, R"("points":[[0,0],[1,1]])"));
  EXPECT_EQ(message.rfind("s.json: ", 0), 0u);
  EXPECT_EQ(message.find('\n'), std::string::npos);
}

TEST(JsonFormats, FilesRoundTripAndMissingFilesFail)
{
  const char* tmp = std::getenv("PVG_TEST_TMP");
  const std::filesystem::path folder =
    std::filesystem::path(tmp ? tmp : std::filesystem::temp_directory_path().string()) /
    "JsonFiles";
  std::filesystem::create_directories(folder);
  pvg::Stroke stroke;
  stroke.Camera = pvg::ParseCamera(ValidCamera, "c");
  stroke.Points = { { 0, 0 }, { 5, 5 }, { 9, 1 } };
  const std::string path = (folder / "stroke.json").string();
  pvg::WriteStrokeFile(path, stroke);
  EXPECT_EQ(pvg::ReadStrokeFile(path).Points, stroke.Points);
  EXPECT_THROW(pvg::ReadStrokeFile((folder / "absent.json").string()), pvg::InputError);
  EXPECT_THROW(pvg::ReadCameraFile((folder / "absent.json").string()), pvg::InputError);
}
