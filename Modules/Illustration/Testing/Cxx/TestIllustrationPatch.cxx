// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// "method": "patch" in an illustration model (appendix A's synthesis through the section
// pipeline): a cut egg whose isotropic white and layered yolk both use it has every region pixel
// filled with a copy of the reference pixel its source map names (no resampling), the yolk's
// copies come from reference rows of the target depth, the pixel method's bytes are the same
// whether "method": "pixel" is written or not, and a patch method on an oriented texture or an
// unknown method is refused in one line.
#include "pvgError.h"
#include "pvgIllustrationModel.h"
#include "pvgIllustrationSection.h"
#include "pvgIllustrationTestModels.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

namespace
{
constexpr int Bands = 10;

std::string ReadText(const std::string& path)
{
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The band egg of TestIllustrationSection (yolk reference 96x80, 10 depth bands), its white
// given `whiteExtra` after its type, its yolk `yolkExtra` at the end of its texture.
pvg::IllustrationModel BandEgg(const std::string& name, const std::string& whiteExtra,
                               const std::string& yolkExtra)
{
  const auto egg =
    pvg::test::WriteEgg(pvg::test::ScratchFolder(name), pvg::test::NoiseImage(64, 64, 3),
                        pvg::test::BandImage(96, 80, 4, 76, Bands), 0.5, yolkExtra);
  std::string text = ReadText(egg.Model);
  const std::string isotropic = "\"type\": \"isotropic\"";
  text.replace(text.find(isotropic), isotropic.size(), isotropic + whiteExtra);
  return pvg::ParseIllustrationModel(text, egg.Model, egg.Folder);
}

pvg::IllustrationOptions Options()
{
  pvg::IllustrationOptions options;
  options.Section.PixelSize = 1.0 / 150.0;
  options.Guidance.MaximumConstraints = 800;
  return options;
}
}

TEST(IllustrationPatch, EveryPixelAReferencePixelAndTheYolkFollowsItsDepth)
{
  const pvg::IllustrationModel model =
    BandEgg("patch-method", ", \"method\": \"patch\"", ", \"method\": \"patch\"");
  ASSERT_EQ(model.Regions[0].Texture.Method, pvg::TextureMethod::Patch);
  ASSERT_EQ(model.Regions[1].Texture.Method, pvg::TextureMethod::Patch);
  const pvg::PreparedIllustration prepared(model, Options());
  const pvg::IllustrationCut cut =
    pvg::CutIllustration(prepared, pvg::test::EggStroke(0.05), "stroke");
  const pvg::IllustrationSection& s = cut.Section;
  const pvg::test::EggSectionCounts n = pvg::test::CountEggSection(model, s, Bands);
  const std::size_t yolk = n.Yolk, within = n.Within;
  EXPECT_EQ(n.SourceOutside, 0u) << "pixels outside every region name no source";
  ASSERT_EQ(n.Unfilled, 0u) << "region pixels without a source";
  EXPECT_EQ(n.Copies, n.Region); // every colour is a reference colour, at the pixel named
  EXPECT_GT(yolk, 3000u);
  std::cout << "patch method, layered faithfulness: " << within << " of " << yolk
            << " yolk pixels within one band of their depth\n";
  EXPECT_GE(static_cast<double>(within), 0.8 * yolk) << within << " of " << yolk;
  for (const pvg::RegionSectionReport& report : s.Reports)
  {
    EXPECT_NE(report.Note.find("patch method"), std::string::npos) << report.Note;
  }
}

TEST(IllustrationPatch, PixelMethodUnchangedAndBadMethods)
{
  const pvg::IllustrationModel plain = BandEgg("pixel-default", "", "");
  pvg::IllustrationModel written =
    BandEgg("pixel-written", ", \"method\": \"pixel\"", ", \"method\": \"pixel\"");
  // The seeds come from the model's digest (its text): the same digest, the same random draws.
  EXPECT_NE(written.Digest, plain.Digest);
  written.Digest = plain.Digest;
  pvg::IllustrationOptions options = Options();
  options.Coarse = true; // the same code path at a quarter of the cost
  const pvg::PreparedIllustration a(plain, options), b(written, options);
  const auto cutA = pvg::CutIllustration(a, pvg::test::EggStroke(0.05), "stroke");
  const auto cutB = pvg::CutIllustration(b, pvg::test::EggStroke(0.05), "stroke");
  EXPECT_EQ(cutA.Section.Colour.Values, cutB.Section.Colour.Values);
  EXPECT_EQ(cutA.Section.SourceX, cutB.Section.SourceX);

  try
  {
    BandEgg("bad-method", ", \"method\": \"pixels\"", "");
    FAIL() << "an unknown method was accepted";
  }
  catch (const pvg::InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("unknown method 'pixels' (pixel or patch)"),
              std::string::npos)
      << e.what();
  }
  const auto ball =
    pvg::test::WriteFibreBall(pvg::test::ScratchFolder("patch-oriented"),
                              pvg::test::DotsImage(48, 48, 2), { { { 0, 0, 0 }, { 0, 0, 1 } } });
  std::string text = ReadText(ball.Model);
  const std::string oriented = "\"type\": \"oriented\"";
  ASSERT_NE(text.find(oriented), std::string::npos);
  text.replace(text.find(oriented), oriented.size(), oriented + ", \"method\": \"patch\"");
  EXPECT_THROW(pvg::ParseIllustrationModel(text, ball.Model, ball.Folder), pvg::InputError);
}
