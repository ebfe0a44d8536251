// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Sections of a cut egg (isotropic white, layered yolk): the pieces are closed and add up; every
// pixel is a copy of the reference pixel its source map names; the layered yolk follows its depth
// (a reference whose colour encodes 10 depth bands); labels come through the source map; the same
// cut gives identical bytes with 1 and 2 threads; the coarse preview; isotropic quality on a real
// GIMP pattern; a stroke that misses the model.
#include "pvgCuttingTestMeshes.h"
#include "pvgError.h"
#include "pvgGimpPattern.h"
#include "pvgIllustrationModel.h"
#include "pvgIllustrationSection.h"
#include "pvgIllustrationTestModels.h"
#include "pvgReferenceCube.h"
#include "pvgSynthesisQuality.h"

#include <vtkSMPTools.h>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>

namespace
{
constexpr int Bands = 10;

pvg::test::EggFiles BandEgg(const std::string& name, const std::string& extra = "")
{
  // Yolk reference 96x80: strokes along rows 4 and 76, 10 bands between them.
  return pvg::test::WriteEgg(pvg::test::ScratchFolder(name), pvg::test::NoiseImage(64, 64, 3),
                             pvg::test::BandImage(96, 80, 4, 76, Bands), 0.5, extra);
}

pvg::IllustrationOptions Options(double pixel = 1.0 / 150.0)
{
  pvg::IllustrationOptions options;
  options.Section.PixelSize = pixel; // 150x210 sections keep the tests quick
  options.Guidance.MaximumConstraints = 800;
  return options;
}

TEST(IllustrationSection, PiecesSourcesAndLayeredDepth)
{
  const auto egg = BandEgg("section");
  const pvg::IllustrationModel model = pvg::ReadIllustrationModel(egg.Model);
  const pvg::PreparedIllustration prepared(model, Options());
  const pvg::IllustrationCut cut =
    pvg::CutIllustration(prepared, pvg::test::EggStroke(0.05), "stroke");

  // Pieces: every one closed; per region the pieces' volumes add up to the region's volume.
  std::vector<double> sum(2, 0.0);
  int capped = 0;
  for (const pvg::CutPiece& piece : cut.Cut.Pieces)
  {
    EXPECT_TRUE(piece.Solid.IsClosedManifold());
    sum[piece.Source] += piece.Volume;
    capped += piece.Solid.NumberOfCapTriangles() > 0;
  }
  EXPECT_EQ(cut.Cut.Pieces.size(), 4u);
  EXPECT_EQ(capped, 4);
  for (int r = 0; r < 2; ++r)
  {
    EXPECT_NEAR(sum[r], cut.Cut.SourceVolumes[r], 1e-6 * cut.Cut.SourceVolumes[r]);
  }

  const pvg::IllustrationSection& s = cut.Section;
  ASSERT_EQ(s.Width, cut.Grid->Width());
  ASSERT_EQ(s.Region, cut.Grid->Regions());
  const pvg::test::EggSectionCounts n = pvg::test::CountEggSection(model, s, Bands);
  const std::size_t yolk = n.Yolk, within = n.Within;
  EXPECT_EQ(n.SourceOutside, 0u) << "pixels outside every region name no source";
  ASSERT_EQ(n.Unfilled, 0u) << "region pixels not synthesized";
  // Every pixel is a copy of the reference pixel its source map names.
  EXPECT_EQ(n.Copies, n.Region);
  EXPECT_GT(yolk, 3000u);
  EXPECT_GE(static_cast<double>(within), 0.95 * yolk) << within << " of " << yolk;
  std::cout << "layered faithfulness: " << within << " of " << yolk
            << " yolk pixels within one band of their depth\n"; // quoted in the documentation
  EXPECT_EQ(s.Reports.size(), 2u);
  EXPECT_EQ(s.Reports[1].Pixels, yolk);
  EXPECT_NE(s.Reports[0].Seed, s.Reports[1].Seed);
}

TEST(IllustrationSection, SameCutSameBytesWithOneAndTwoThreads)
{
  const auto egg = BandEgg("threads");
  const pvg::IllustrationModel model = pvg::ReadIllustrationModel(egg.Model);
  std::vector<pvg::IllustrationSection> sections;
  for (int threads : { 1, 2 })
  {
    vtkSMPTools::Initialize(threads);
    const pvg::PreparedIllustration prepared(model, Options());
    sections.push_back(
      pvg::CutIllustration(prepared, pvg::test::EggStroke(-0.1), "stroke").Section);
  }
  vtkSMPTools::Initialize(0);
  EXPECT_EQ(sections[0].Colour.Values, sections[1].Colour.Values);
  EXPECT_EQ(sections[0].SourceX, sections[1].SourceX);
  EXPECT_EQ(sections[0].SourceY, sections[1].SourceY);
  EXPECT_EQ(sections[0].Control, sections[1].Control);
  // Another stroke gives another section.
  const pvg::PreparedIllustration prepared(model, Options());
  const auto other = pvg::CutIllustration(prepared, pvg::test::EggStroke(0.2), "stroke").Section;
  EXPECT_NE(other.Colour.Values, sections[0].Colour.Values);
}

TEST(IllustrationSection, LabelsThroughTheSourceMap)
{
  // The annotation image names the upper half of the yolk's layers "red" and the rest "blue".
  const std::string folder = pvg::test::ScratchFolder("labels");
  pvg::SynthesisImage labels(96, 80, 3, 0.0f);
  for (int y = 0; y < 80; ++y)
  {
    for (int x = 0; x < 96; ++x)
    {
      labels.Pixel(x, y)[y < 40 ? 0 : 2] = 255.0f;
    }
  }
  pvg::test::WritePNG(folder + "/labels.png", labels);
  const auto egg = pvg::test::WriteEgg(folder, pvg::test::NoiseImage(64, 64, 3),
                                       pvg::test::BandImage(96, 80, 4, 76, Bands), 0.5,
                                       ", \"labels\": \"labels.png\"");
  const pvg::IllustrationModel model = pvg::ReadIllustrationModel(egg.Model);
  const pvg::PreparedIllustration prepared(model, Options());
  const pvg::IllustrationSection s =
    pvg::CutIllustration(prepared, pvg::test::EggStroke(), "stroke").Section;
  ASSERT_FALSE(s.Labels.Empty());
  std::size_t red = 0, blue = 0;
  for (std::size_t i = 0; i < s.Region.size(); ++i)
  {
    const float* l = s.Labels.Values.data() + 3 * i;
    if (s.Region[i] != 1)
    {
      EXPECT_EQ(l[0] + l[1] + l[2], 0.0f); // the white has no labels
      continue;
    }
    EXPECT_EQ(l[0], s.SourceY[i] < 40 ? 255.0f : 0.0f);
    red += l[0] > 0;
    blue += l[2] > 0;
    // The outer layers (depth < 0.4) come from the upper half of the reference.
    if (s.Control[i] < 0.4f)
    {
      EXPECT_GT(l[0], 0.0f) << "depth " << s.Control[i];
    }
  }
  EXPECT_GT(red, 500u);
  EXPECT_GT(blue, 500u);
}

TEST(IllustrationSection, CoarsePreviewAndMissingStroke)
{
  const auto egg = BandEgg("coarse");
  const pvg::IllustrationModel model = pvg::ReadIllustrationModel(egg.Model);
  pvg::IllustrationOptions options = Options(1.0 / 300.0);
  options.Coarse = true;
  const pvg::PreparedIllustration prepared(model, options);
  const auto cut = pvg::CutIllustration(prepared, pvg::test::EggStroke(), "stroke");
  EXPECT_EQ(cut.Section.Level, 2);
  EXPECT_EQ(cut.Section.Width, (cut.Grid->Width() + 3) / 4);
  EXPECT_EQ(cut.Section.Height, (cut.Grid->Height() + 3) / 4);
  std::size_t synthesized = 0, inside = 0;
  for (std::size_t i = 0; i < cut.Section.Region.size(); ++i)
  {
    inside += cut.Section.Region[i] >= 0;
    synthesized += cut.Section.SourceX[i] >= 0;
  }
  EXPECT_EQ(synthesized, inside);
  EXPECT_GT(inside, 3000u);
  // A stroke beside the model.
  try
  {
    pvg::CutIllustration(prepared, pvg::test::EggStroke(1.3), "beside.json");
    ADD_FAILURE() << "a stroke beside the model was accepted";
  }
  catch (const pvg::InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("misses"), std::string::npos) << e.what();
  }
}

TEST(IllustrationSection, ReferenceCubeFaces)
{
  const auto egg = BandEgg("cube");
  const pvg::IllustrationModel model = pvg::ReadIllustrationModel(egg.Model);
  const pvg::PreparedIllustration prepared(model, Options());
  const pvg::ReferenceCube cube = pvg::MakeReferenceCube(prepared, 1, 64);
  ASSERT_EQ(cube.Front.Width, 64);
  // Layered: the side faces run from the upper bound's bands at the top to the lower's below.
  double topBand = 0, bottomBand = 0;
  for (int x = 0; x < 64; ++x)
  {
    topBand += pvg::test::BandOfRed(cube.Front.Pixel(x, 2)[0], Bands);
    bottomBand += pvg::test::BandOfRed(cube.Front.Pixel(x, 61)[0], Bands);
  }
  EXPECT_LT(topBand / 64, 1.5);
  EXPECT_GT(bottomBand / 64, 7.5);
  const pvg::SynthesisImage picture = pvg::DrawReferenceCube(cube, model.Regions[1].Texture);
  EXPECT_GT(picture.Width, 96);
  EXPECT_THROW(pvg::MakeReferenceCube(prepared, 5, 64), pvg::InputError);
}

// The acceptance measure of isotropic quality on a real texture: the section's patch-coherence
// energy is no higher than the reference's leave-one-out energy, and no verbatim copy exceeds a
// quarter of the reference rectangle.
TEST(IllustrationSection, IsotropicQualityOnAGimpPattern)
{
  const std::string granite = pvg::FindGimpPattern("Stone/granite1.pat");
  if (granite.empty())
  {
    GTEST_SKIP() << "gimp-data's Stone/granite1.pat is not installed";
  }
  const std::string folder = pvg::test::ScratchFolder("quality");
  const auto egg = pvg::test::WriteEgg(folder, pvg::test::NoiseImage(64, 64, 3),
                                       pvg::test::BandImage(96, 80, 4, 76, Bands));
  std::string text;
  {
    std::ifstream in(egg.Model);
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  text.replace(text.find("\"white.png\", \"rect\": [0, 0, 64, 64]"),
               std::string("\"white.png\", \"rect\": [0, 0, 64, 64]").size(),
               "\"gimp:Stone/granite1.pat\", \"rect\": [0, 0, 100, 100]");
  std::ofstream(egg.Model) << text;
  const pvg::IllustrationModel model = pvg::ReadIllustrationModel(egg.Model);
  const pvg::PreparedIllustration prepared(model, Options(1.0 / 300.0));
  const pvg::IllustrationSection s =
    pvg::CutIllustration(prepared, pvg::test::EggStroke(0.4), "stroke").Section;
  const pvg::SynthesisImage& ref = model.Regions[0].Texture.Reference;
  std::vector<int> source(s.Region.size(), -1);
  pvg::SynthesisImage grey(s.Width, s.Height, 1);
  for (std::size_t i = 0; i < s.Region.size(); ++i)
  {
    grey.Values[i] = s.Colour.Values[3 * i];
    if (s.Region[i] == 0)
    {
      source[i] = s.SourceY[i] * ref.Width + s.SourceX[i];
    }
  }
  const pvg::VerbatimCopy copy = pvg::LargestVerbatimCopy(source, s.Width, s.Height, ref.Width);
  EXPECT_LT(copy.Pixels, ref.PixelCount() / 4);
  const double energy = pvg::PatchCoherenceEnergy(grey, ref, 3, &source);
  const double leaveOneOut = pvg::LeaveOneOutEnergy(ref, 3);
  EXPECT_LE(energy, leaveOneOut) << "section " << energy << ", reference " << leaveOneOut;
}
}
