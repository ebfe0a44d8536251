// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The example models of Data/Illustration (made by pvg-illustration-examples): each opens, each
// of its strokes cuts it into closed pieces whose volumes add up to the regions', and every
// region the stroke crosses gets synthesized pixels (the coarse level, to keep the test quick;
// the full sections are measured by pvg-illustration-quality). Skipped, saying so, where the
// installed images or meshes the models name are missing.
#include "pvgDataLocator.h"
#include "pvgError.h"
#include "pvgIllustrationModel.h"
#include "pvgIllustrationSection.h"
#include "pvgJsonFormats.h"
#include "pvgPointInMesh.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace
{
struct Example
{
  const char* Model;
  std::vector<const char*> Strokes;
  std::vector<const char*> RegionsCrossed; // every stroke crosses these
};

class IllustrationExample : public testing::TestWithParam<Example>
{
};

TEST_P(IllustrationExample, OpensCutsIntoClosedPiecesAndFillsEveryRegion)
{
  const Example& e = GetParam();
  const std::string folder = pvg::ProjectDataDirectory() + "/Illustration/";
  pvg::IllustrationModel model;
  try
  {
    model = pvg::ReadIllustrationModel(folder + e.Model + ".json");
  }
  catch (const pvg::InputError& error)
  {
    const std::string message = error.what();
    if (message.find("not found") != std::string::npos ||
        message.find("not installed") != std::string::npos ||
        message.find("cannot find") != std::string::npos)
    {
      GTEST_SKIP() << message;
    }
    FAIL() << message;
  }
  pvg::IllustrationOptions options;
  options.Coarse = true;
  const pvg::PreparedIllustration prepared(model, options);
  for (const char* strokeName : e.Strokes)
  {
    SCOPED_TRACE(strokeName);
    const pvg::Stroke stroke = pvg::ReadStrokeFile(folder + strokeName + ".json");
    const pvg::IllustrationCut cut = pvg::CutIllustration(prepared, stroke, strokeName);
    std::vector<double> sum(model.Regions.size(), 0.0);
    for (const pvg::CutPiece& piece : cut.Cut.Pieces)
    {
      EXPECT_TRUE(piece.Solid.IsClosedManifold());
      sum[piece.Source] += piece.Volume;
    }
    for (std::size_t r = 0; r < model.Regions.size(); ++r)
    {
      EXPECT_NEAR(sum[r], cut.Cut.SourceVolumes[r], 1e-6 * cut.Cut.SourceVolumes[r]);
    }
    for (const char* name : e.RegionsCrossed)
    {
      const auto at = std::find_if(model.Regions.begin(), model.Regions.end(),
                                   [name](const pvg::IllustrationRegion& r) { return r.Name == name; });
      ASSERT_NE(at, model.Regions.end()) << name;
      const std::size_t r = static_cast<std::size_t>(at - model.Regions.begin());
      EXPECT_GT(cut.Section.Reports[r].Pixels, 100u) << name;
      // Every pixel of the region was synthesized (it has a source).
      for (std::size_t i = 0; i < cut.Section.Region.size(); ++i)
      {
        if (cut.Section.Region[i] == static_cast<int>(r))
        {
          ASSERT_GE(cut.Section.SourceX[i], 0) << name << " pixel " << i;
        }
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
  Shipped, IllustrationExample,
  testing::Values(Example{ "egg", { "egg-cut" }, { "white", "yolk" } },
                  Example{ "meat", { "meat-across", "meat-along" }, { "meat" } },
                  Example{ "head", { "head-cut" }, { "head", "brain" } }),
  [](const testing::TestParamInfo<Example>& info) { return std::string(info.param.Model); });
}
