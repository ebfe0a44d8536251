// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The illustration model file: a valid egg is read with its nesting, sizes and digest; every bad
// input of the issue is one line naming the file and the problem.
#include "pvgCuttingTestMeshes.h"
#include "pvgError.h"
#include "pvgIllustrationModel.h"
#include "pvgIllustrationTestModels.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace
{
std::string Read(const std::string& path)
{
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void Write(const std::string& path, const std::string& text)
{
  std::ofstream(path) << text;
}

std::string Replace(std::string text, const std::string& from, const std::string& to)
{
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos)
  {
    text.replace(at, from.size(), to);
  }
  return text;
}

class IllustrationModelTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    this->Egg =
      pvg::test::WriteEgg(pvg::test::ScratchFolder("model-" + name),
                          pvg::test::NoiseImage(64, 64, 1), pvg::test::NoiseImage(48, 40, 2));
    this->Text = Read(this->Egg.Model);
  }

  // The one-line error of a model text (written beside the egg's files), or "".
  std::string ErrorOf(const std::string& text)
  {
    const std::string path = this->Egg.Folder + "/bad.json";
    Write(path, text);
    try
    {
      pvg::ReadIllustrationModel(path);
    }
    catch (const pvg::InputError& e)
    {
      const std::string message = e.what();
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
      EXPECT_EQ(message.rfind(path, 0), 0u) << message; // names the model file first
      return message;
    }
    return "";
  }

  pvg::test::EggFiles Egg;
  std::string Text;
};

TEST_F(IllustrationModelTest, ReadsANestedModel)
{
  const pvg::IllustrationModel model = pvg::ReadIllustrationModel(this->Egg.Model);
  ASSERT_EQ(model.Regions.size(), 2u);
  EXPECT_EQ(model.Regions[0].Name, "white");
  EXPECT_EQ(model.Regions[0].Parent, -1);
  EXPECT_EQ(model.Regions[1].Parent, 0);
  EXPECT_EQ(model.Regions[1].Depth, 1);
  EXPECT_EQ(model.Regions[0].Texture.Type, pvg::TextureType::Isotropic);
  EXPECT_EQ(model.Regions[1].Texture.Type, pvg::TextureType::Layered);
  EXPECT_EQ(model.Regions[1].Texture.Upper.SurfaceRegion, 1);
  EXPECT_EQ(model.Regions[1].Texture.Lower.Points.size(), 2u);
  EXPECT_EQ(model.Regions[0].Texture.Reference.Width, 64);
  EXPECT_EQ(model.Regions[1].Texture.Reference.Height, 40);
  // Rows top first: the PNG's first row is the image's row 0.
  const pvg::SynthesisImage noise = pvg::test::NoiseImage(48, 40, 2);
  EXPECT_EQ(model.Regions[1].Texture.Reference.Pixel(5, 1)[0], noise.Pixel(5, 1)[0]);
  EXPECT_EQ(model.Regions[1].Texture.Reference.Pixel(5, 38)[1], noise.Pixel(5, 38)[1]);
  const auto b = model.Bounds();
  EXPECT_NEAR(b[0], -1.0, 1e-9);
  EXPECT_NEAR(b[5], 1.0, 1e-9);
  EXPECT_GT(model.BytesOnDisk, this->Text.size());
  // The digest follows the content: the same files give the same digest, another image another.
  EXPECT_EQ(pvg::ReadIllustrationModel(this->Egg.Model).Digest, model.Digest);
  pvg::test::WritePNG(this->Egg.Folder + "/white.png", pvg::test::NoiseImage(64, 64, 9));
  EXPECT_NE(pvg::ReadIllustrationModel(this->Egg.Model).Digest, model.Digest);
}

TEST_F(IllustrationModelTest, MissingOrUnreadableImage)
{
  std::string e = this->ErrorOf(Replace(this->Text, "\"white.png\"", "\"nothere.png\""));
  EXPECT_NE(e.find("nothere.png"), std::string::npos) << e;
  Write(this->Egg.Folder + "/text.png", "this is not a PNG image");
  e = this->ErrorOf(Replace(this->Text, "\"yolk.png\"", "\"text.png\""));
  EXPECT_NE(e.find("text.png"), std::string::npos) << e;
  e = this->ErrorOf(Replace(this->Text, "\"white.png\"", "\"gimp:Nowhere/none.pat\""));
  EXPECT_NE(e.find("not installed"), std::string::npos) << e;
}

TEST_F(IllustrationModelTest, RegionWithoutTextureAndUnknownType)
{
  std::string text = this->Text;
  const auto at = text.find(",\n   \"texture\": {\"type\": \"isotropic\"");
  const auto end = text.find("}},\n  {\"name\": \"yolk\"");
  text.replace(at, end - at + 1, "");
  std::string e = this->ErrorOf(text);
  EXPECT_NE(e.find("region 'white' has no texture"), std::string::npos) << e;
  e = this->ErrorOf(Replace(this->Text, "\"isotropic\"", "\"marbled\""));
  EXPECT_NE(e.find("unknown texture type 'marbled'"), std::string::npos) << e;
}

TEST_F(IllustrationModelTest, RectangleOutsideItsImage)
{
  std::string e = this->ErrorOf(Replace(this->Text, "[0, 0, 64, 64]", "[10, 10, 80, 40]"));
  EXPECT_NE(e.find("lies outside its image (64x64)"), std::string::npos) << e;
  e = this->ErrorOf(Replace(this->Text, "[0, 0, 64, 64]", "[0, 0, 8, 64]"));
  EXPECT_NE(e.find("smaller than 12x12"), std::string::npos) << e;
  e = this->ErrorOf(Replace(this->Text, "[0, 0, 64, 64]", "[0, 0, 4294967360, 64]"));
  EXPECT_NE(e.find("rect[2]"), std::string::npos) << e;
  e = this->ErrorOf(Replace(this->Text, "[[0, 4], [48, 4]]", "[[0, 4], [60, 4]]"));
  EXPECT_NE(e.find("image_upper[1]' lies outside its image"), std::string::npos) << e;
}

TEST_F(IllustrationModelTest, OpenOrSelfIntersectingMesh)
{
  pvg::IndexedMesh open = pvg::test::Sphere(1.0, 24, 48);
  open.Triangles.pop_back();
  pvg::test::WritePLY(this->Egg.Folder + "/open.ply", open);
  std::string e = this->ErrorOf(Replace(this->Text, "\"white.ply\"", "\"open.ply\""));
  EXPECT_NE(e.find("region 'white'"), std::string::npos) << e;
  EXPECT_NE(e.find("not closed"), std::string::npos) << e;
  // Two overlapping cubes in one mesh: closed, manifold, but self-intersecting.
  pvg::IndexedMesh twice = pvg::test::Cube(1.0);
  const pvg::IndexedMesh other = pvg::test::Cube(1.0, { 0.5, 0.5, 0.5 });
  const int base = static_cast<int>(twice.Points.size());
  twice.Points.insert(twice.Points.end(), other.Points.begin(), other.Points.end());
  for (auto t : other.Triangles)
  {
    twice.Triangles.push_back({ t[0] + base, t[1] + base, t[2] + base });
  }
  pvg::test::WritePLY(this->Egg.Folder + "/twice.ply", twice);
  e = this->ErrorOf(Replace(this->Text, "\"white.ply\"", "\"twice.ply\""));
  EXPECT_NE(e.find("intersects itself"), std::string::npos) << e;
  e = this->ErrorOf(Replace(this->Text, "\"white.ply\"", "\"absent.ply\""));
  EXPECT_NE(e.find("absent.ply"), std::string::npos) << e;
}

TEST_F(IllustrationModelTest, RegionsThatIntersectOrAreWronglyNested)
{
  pvg::test::WritePLY(this->Egg.Folder + "/off.ply", pvg::test::Sphere(0.5, 16, 32, { 0.8, 0, 0 }));
  std::string e = this->ErrorOf(Replace(this->Text, "\"yolk.ply\"", "\"off.ply\""));
  EXPECT_NE(e.find("regions 'white' and 'yolk' intersect"), std::string::npos) << e;
  e = this->ErrorOf(Replace(this->Text, "\"inside_of\": \"white\"", "\"inside_of\": \"shell\""));
  EXPECT_NE(e.find("unknown region 'shell'"), std::string::npos) << e;
  e = this->ErrorOf(Replace(this->Text, "\"inside_of\": \"white\",", ""));
  EXPECT_NE(e.find("lies inside 'white' but is not declared inside_of it"), std::string::npos) << e;
  pvg::test::WritePLY(this->Egg.Folder + "/apart.ply", pvg::test::Sphere(0.5, 16, 32, { 3, 0, 0 }));
  e = this->ErrorOf(Replace(this->Text, "\"yolk.ply\"", "\"apart.ply\""));
  EXPECT_NE(e.find("does not lie inside it"), std::string::npos) << e;
  e = this->ErrorOf(Replace(this->Text, "{\"surface\": \"yolk\"}", "{\"surface\": \"shell\"}"));
  EXPECT_NE(e.find("unknown surface 'shell'"), std::string::npos) << e;
}

TEST_F(IllustrationModelTest, MalformedDocuments)
{
  EXPECT_NE(this->ErrorOf("{").find("not valid JSON"), std::string::npos);
  EXPECT_NE(this->ErrorOf(Replace(this->Text, "pvg-illustration", "pvg-sketch")).find("format"),
            std::string::npos);
  EXPECT_NE(this->ErrorOf(Replace(this->Text, "\"version\": 1", "\"version\": 2")).find("version"),
            std::string::npos);
  EXPECT_NE(this->ErrorOf(Replace(this->Text, "\"name\": \"yolk\"", "\"name\": \"white\""))
              .find("two regions are named 'white'"),
            std::string::npos);
  EXPECT_NE(
    this->ErrorOf(Replace(this->Text, "[0, 0, -0.02]", "[0, 1e999, -0.02]")).find("not valid JSON"),
    std::string::npos);
  EXPECT_NE(this->ErrorOf(Replace(this->Text, "\"lower\": {\"polyline\"", "\"lower\": {\"line\""))
              .find("exactly one of 'surface' and 'polyline'"),
            std::string::npos);
}
}
