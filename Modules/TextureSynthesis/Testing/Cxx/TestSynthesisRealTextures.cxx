// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Issue 11's acceptance on real textures: a 300x300 isotropic synthesis has a patch-coherence
// energy no higher than its reference's leave-one-out energy and no verbatim copy larger than a
// quarter of the reference. Defaults were chosen on the "tuning" textures; the "held-out" ones
// (and the ITK cryosection) were not looked at while choosing them. Energies are evaluated at
// every 5th patch position of the output (in x and y) and every 3rd of the reference (a regular
// subsample of the means; see pvgSynthesisQuality.h), against all reference patches.
#include "pvgSynthesisQuality.h"
#include "pvgSynthesisTestImages.h"
#include "pvgTextureSynthesis.h"

#include <gtest/gtest.h>

#include <string>

namespace
{
struct Case
{
  std::string Name;
  bool HeldOut;
};

class RealTexture : public testing::TestWithParam<Case>
{
};

void Check(const pvg::SynthesisImage& ref, const std::string& name)
{
  const pvg::TextureExemplar exemplar(ref);
  pvg::SynthesisOptions options;
  options.Width = 300;
  options.Height = 300;
  options.Seed = 1;
  const pvg::SynthesisResult r = pvg::SynthesizeTexture(exemplar, options);
  const double energy = pvg::PatchCoherenceEnergy(r.Output.Image, ref, 5);
  const double leaveOneOut = pvg::LeaveOneOutEnergy(ref, 3);
  const pvg::VerbatimCopy copy = pvg::LargestVerbatimCopy(r.Output.Source, 300, 300, ref.Width);
  std::cout << name << ": " << ref.Width << "x" << ref.Height << " energy " << energy
            << " leave-one-out " << leaveOneOut << " largest copy " << copy.Pixels << " px ("
            << 100.0 * copy.Pixels / ref.PixelCount() << " % of the reference)\n";
  EXPECT_LE(energy, leaveOneOut) << name;
  EXPECT_LE(copy.Pixels, ref.PixelCount() / 4) << name;
}

TEST_P(RealTexture, EnergyAndCopiesWithinBounds)
{
  const pvg::SynthesisImage ref = pvg::synthtest::Pattern(GetParam().Name);
  if (ref.Empty())
  {
    GTEST_SKIP() << "gimp-data's " << GetParam().Name << " is not installed";
  }
  Check(ref, GetParam().Name + (GetParam().HeldOut ? " (held out)" : " (tuning)"));
}

INSTANTIATE_TEST_SUITE_P(Patterns, RealTexture,
                         testing::Values(Case{ "Stone/granite1.pat", false },
                                         Case{ "Wood/walnut.pat", false },
                                         Case{ "Animal/leather.pat", true },
                                         Case{ "Fabric/burlap.pat", true }),
                         [](const testing::TestParamInfo<Case>& info) {
                           std::string name = info.param.Name.substr(info.param.Name.find('/') + 1);
                           return name.substr(0, name.find('.'));
                         });

TEST(RealTexture, VisibleWomanHeadSliceHeldOut)
{
  const pvg::SynthesisImage ref = pvg::synthtest::HeadSlice();
  if (ref.Empty())
  {
    GTEST_SKIP() << "VisibleWomanHeadSlice.png (insighttoolkit5-examples) is not installed";
  }
  Check(ref, "VisibleWomanHeadSlice.png (held out)");
}
}
