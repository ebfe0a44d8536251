// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// What the studio's Illustration workflow saves and records: the model written back to JSON
// with paths relative to the new file (read back to the same regions, textures and guidance),
// and the illustration script (every action round-trips; bad scripts are one-line errors).
#include "pvgAtomicFile.h"
#include "pvgDataLocator.h"
#include "pvgError.h"
#include "pvgIllustrationModelWriter.h"
#include "pvgIllustrationScript.h"
#include "pvgIllustrationTestModels.h"
#include "pvgJsonFormats.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace
{
namespace fs = std::filesystem;

void ExpectSameModel(const pvg::IllustrationModel& a, const pvg::IllustrationModel& b)
{
  ASSERT_EQ(a.Regions.size(), b.Regions.size());
  for (std::size_t i = 0; i < a.Regions.size(); ++i)
  {
    const pvg::IllustrationRegion &r = a.Regions[i], &s = b.Regions[i];
    SCOPED_TRACE(r.Name);
    EXPECT_EQ(r.Name, s.Name);
    EXPECT_TRUE(pvg::SameFile(r.MeshPath, s.MeshPath)) << r.MeshPath << " vs " << s.MeshPath;
    EXPECT_EQ(r.Parent, s.Parent);
    const pvg::RegionTexture &t = r.Texture, &u = s.Texture;
    EXPECT_EQ(t.Type, u.Type);
    EXPECT_TRUE(pvg::SameFile(t.ImagePath, u.ImagePath)) << t.ImagePath << " vs " << u.ImagePath;
    EXPECT_EQ(t.Reference.Values, u.Reference.Values);
    if (t.Type != pvg::TextureType::Layered)
    {
      EXPECT_EQ(t.Rect, u.Rect);
    }
    EXPECT_EQ(t.ImageUpper, u.ImageUpper);
    EXPECT_EQ(t.ImageLower, u.ImageLower);
    EXPECT_EQ(t.Upper.Surface, u.Upper.Surface);
    EXPECT_EQ(t.Upper.Points, u.Upper.Points);
    EXPECT_EQ(t.Lower.Surface, u.Lower.Surface);
    EXPECT_EQ(t.Lower.Points, u.Lower.Points);
    ASSERT_EQ(t.Arrows.size(), u.Arrows.size());
    for (std::size_t k = 0; k < t.Arrows.size(); ++k)
    {
      EXPECT_EQ(t.Arrows[k].At, u.Arrows[k].At);
      EXPECT_EQ(t.Arrows[k].Direction, u.Arrows[k].Direction);
    }
    EXPECT_EQ(t.LabelImage.Values, u.LabelImage.Values);
    EXPECT_EQ(t.Scale, u.Scale);
  }
}
}

// A model written into another folder reads back to the same model, its paths relative.
TEST(IllustrationModelWriter, RoundTripsIntoAnotherFolder)
{
  const std::string folder = pvg::test::ScratchFolder("writer-roundtrip");
  const auto egg = pvg::test::WriteEgg(folder, pvg::test::NoiseImage(48, 48, 3),
                                       pvg::test::BandImage(64, 48, 4, 44, 4), 0.5,
                                       ", \"labels\": \"yolk.png\", \"scale\": 0.5");
  const pvg::IllustrationModel model = pvg::ReadIllustrationModel(egg.Model);
  fs::create_directories(folder + "/saved/deeper");
  const std::string saved = folder + "/saved/deeper/copy.json";
  pvg::WriteIllustrationModel(pvg::IllustrationModelToJson(model), folder, saved);
  const pvg::IllustrationModel back = pvg::ReadIllustrationModel(saved);
  ExpectSameModel(model, back);
  EXPECT_EQ(back.Regions[0].Mesh, "../../white.ply") << "relative to the file written";
  EXPECT_EQ(back.Regions[1].Texture.Labels, "../../yolk.png");
  // Written again beside the original: the same text as a fresh conversion.
  const std::string again = folder + "/again.json";
  pvg::WriteIllustrationModel(pvg::IllustrationModelToJson(back), folder + "/saved/deeper", again);
  EXPECT_EQ(pvg::ReadTextFile(again),
            pvg::FormatIllustrationModel(pvg::IllustrationModelToJson(model)));
}

// Texture type changes (the studio's modeling) survive the file: an oriented region keeps its
// rectangle and arrows, a polyline bound its points.
TEST(IllustrationModelWriter, KeepsOrientedArrowsAndEditedGuidance)
{
  const std::string folder = pvg::test::ScratchFolder("writer-oriented");
  const auto egg = pvg::test::WriteEgg(folder, pvg::test::NoiseImage(48, 48, 5),
                                       pvg::test::BandImage(64, 48, 4, 44, 4));
  nlohmann::json doc = pvg::IllustrationModelToJson(pvg::ReadIllustrationModel(egg.Model));
  doc["regions"][0]["texture"]["type"] = "oriented";
  doc["regions"][0]["texture"]["arrows"] = { { { "at", { 0.1, 0.2, 0.3 } },
                                               { "direction", { 0, 0, 1 } } } };
  doc["regions"][1]["texture"]["lower"] = { { "polyline", { { 0, 0, -0.1 }, { 0.05, 0, 0.1 } } } };
  const std::string path = folder + "/edited.json";
  pvg::WriteIllustrationModel(doc, folder, path);
  const pvg::IllustrationModel edited = pvg::ReadIllustrationModel(path);
  ASSERT_EQ(edited.Regions[0].Texture.Type, pvg::TextureType::Oriented);
  ASSERT_EQ(edited.Regions[0].Texture.Arrows.size(), 1u);
  EXPECT_EQ(edited.Regions[0].Texture.Arrows[0].At, (pvg::Vec3{ 0.1, 0.2, 0.3 }));
  EXPECT_EQ(edited.Regions[1].Texture.Lower.Points.size(), 2u);
  // And what is read is what is written again.
  const std::string copy = folder + "/copy.json";
  pvg::WriteIllustrationModel(pvg::IllustrationModelToJson(edited), folder, copy);
  ExpectSameModel(edited, pvg::ReadIllustrationModel(copy));
}

// The shipped egg: gimp: and data: names are kept, the meshes found from the new folder.
TEST(IllustrationModelWriter, ShippedEggKeepsInstalledNames)
{
  const std::string path = pvg::ProjectDataDirectory() + "/Illustration/egg.json";
  pvg::IllustrationModel model;
  try
  {
    model = pvg::ReadIllustrationModel(path);
  }
  catch (const pvg::InputError& e)
  {
    GTEST_SKIP() << "the shipped egg needs gimp-data and insighttoolkit5-examples: " << e.what();
  }
  const std::string folder = pvg::test::ScratchFolder("writer-egg");
  const std::string saved = folder + "/egg-copy.json";
  pvg::WriteIllustrationModel(pvg::IllustrationModelToJson(model),
                              fs::path(path).parent_path().string(), saved);
  const pvg::IllustrationModel back = pvg::ReadIllustrationModel(saved);
  ExpectSameModel(model, back);
  EXPECT_EQ(back.Regions[0].Texture.Image, "gimp:Paper/crinklepaper.pat");
  EXPECT_EQ(back.Regions[1].Texture.Image, "data:VisibleWomanHeadSlice.png");
  EXPECT_FALSE(fs::path(back.Regions[0].Mesh).is_absolute());
}

TEST(IllustrationModelWriter, RefusesWhatItCannotWrite)
{
  const std::string folder = pvg::test::ScratchFolder("writer-bad");
  const nlohmann::json doc = { { "format", "pvg-illustration" }, { "regions", nlohmann::json::array() } };
  EXPECT_THROW(pvg::WriteIllustrationModel(doc, folder, folder + "/missing/x.json"), pvg::Error);
  EXPECT_FALSE(fs::exists(folder + "/missing"));
  EXPECT_THROW(pvg::RelocateModelPaths(nlohmann::json::object(), folder, folder), pvg::InputError);
}

// Every action of a script reads back to what was written.
TEST(IllustrationScript, EveryActionRoundTrips)
{
  pvg::IllustrationScript script;
  script.Actions.reserve(16); // the references below stay valid
  auto add = [&script](const std::string& op) -> pvg::IllustrationAction& {
    script.Actions.emplace_back();
    script.Actions.back().Op = op;
    return script.Actions.back();
  };
  add("cut").Cut = pvg::test::EggStroke(0.125);
  add("select").Region = "yolk";
  auto& type = add("type");
  type.Region = "yolk";
  type.Type = "oriented";
  auto& image = add("image");
  image.Region = "yolk";
  image.Image = "gimp:Wood/wood2.pat";
  auto& rect = add("rect");
  rect.Region = "yolk";
  rect.Rect = { 1, 2, 30, 40 };
  auto& upper = add("image_bound");
  upper.Region = "yolk";
  upper.Bound = "upper";
  upper.ImagePoints = { { 1.5, 2 }, { 3, 4.25 } };
  auto& surface = add("bound_surface");
  surface.Region = "yolk";
  surface.Bound = "lower";
  surface.Surface = "white";
  auto& line = add("bound_polyline");
  line.Region = "yolk";
  line.Bound = "lower";
  line.Polyline = { { 0, 0.1, 0.2 }, { 1.0 / 3.0, 0, -1e-7 } };
  auto& arrow = add("arrow");
  arrow.Region = "white";
  arrow.Arrow.At = { 0.5, 0, 0 };
  arrow.Arrow.Direction = { 0, 1, 0 };
  add("close");
  add("save").Path = "out/model.json";

  const std::string text = pvg::FormatIllustrationScript(script);
  const pvg::IllustrationScript back = pvg::ParseIllustrationScript(text, "s.json");
  ASSERT_EQ(back.Actions.size(), script.Actions.size());
  EXPECT_EQ(pvg::FormatStroke(back.Actions[0].Cut), pvg::FormatStroke(script.Actions[0].Cut))
    << "the stroke's text (the section's seed) is kept";
  EXPECT_EQ(back.Actions[2].Type, "oriented");
  EXPECT_EQ(back.Actions[3].Image, "gimp:Wood/wood2.pat");
  EXPECT_EQ(back.Actions[4].Rect, (std::array<int, 4>{ 1, 2, 30, 40 }));
  EXPECT_EQ(back.Actions[5].ImagePoints, upper.ImagePoints);
  EXPECT_EQ(back.Actions[6].Surface, "white");
  EXPECT_EQ(back.Actions[7].Polyline, line.Polyline);
  EXPECT_EQ(back.Actions[8].Arrow.Direction, (pvg::Vec3{ 0, 1, 0 }));
  EXPECT_EQ(back.Actions[10].Path, "out/model.json");
  EXPECT_EQ(pvg::FormatIllustrationScript(back), text);
}

TEST(IllustrationScript, BadScriptsAreOneLineErrors)
{
  const std::string head = "{\"format\": \"pvg-illustration-script\", \"version\": 1, \"actions\": [";
  const std::vector<std::pair<std::string, std::string>> cases = {
    { "{\"format\": \"pvg-sketch\", \"version\": 1, \"actions\": []}", "not an illustration script" },
    { "{\"format\": \"pvg-illustration-script\", \"version\": 2, \"actions\": []}", "'version'" },
    { head + "{\"op\": \"fly\"}]}", "action 1: unknown op 'fly'" },
    { head + "{\"op\": \"close\"}, {\"op\": \"select\"}]}", "action 2 (select): field 'region'" },
    { head + "{\"op\": \"type\", \"region\": \"a\", \"type\": \"woven\"}]}",
      "unknown texture type 'woven'" },
    { head + "{\"op\": \"rect\", \"region\": \"a\", \"rect\": [5, 5, 2, 9]}]}", "x0 < x1" },
    { head + "{\"op\": \"image_bound\", \"region\": \"a\", \"bound\": \"middle\", \"points\": []}]}",
      "'upper' or 'lower'" },
    { head + "{\"op\": \"bound_polyline\", \"region\": \"a\", \"bound\": \"lower\", "
             "\"points\": [[0, 0, 0]]}]}",
      "2 to" },
    { head + "{\"op\": \"arrow\", \"region\": \"a\", \"at\": [0, 0, 0], \"direction\": [0, 0, 0]}]}",
      "must not be zero" },
    { head + "{\"op\": \"cut\", \"stroke\": {\"points\": []}}]}", "action 1 (cut)" },
    { head + "{\"op\": \"close\"}", "not valid JSON" },
  };
  for (const auto& [text, expected] : cases)
  {
    try
    {
      pvg::ParseIllustrationScript(text, "s.json");
      ADD_FAILURE() << "accepted: " << text;
    }
    catch (const pvg::InputError& e)
    {
      const std::string message = e.what();
      EXPECT_NE(message.find(expected), std::string::npos) << message;
      EXPECT_EQ(message.rfind("s.json", 0), 0u) << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
  }
}
