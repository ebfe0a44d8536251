// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The acceptance measures on real textures (Debian's gimp-data patterns; skipped when absent):
// with no field the patch method's patch-coherence energy is below the pixel method's on the
// same exemplar and size; with a curvy field the output's scale and orientation, measured from
// its source positions, follow the field within 10 % and 10 degrees on >= 80 % of the area.
// Thresholds: the measured figures (Documentation/distorted-synthesis.md: patch / pixel 0.61
// for brick, 0.43 for walnut at 128x128; curvy 0.989 and 0.992) with a margin.
#include "pvgDistortedSynthesis.h"
#include "pvgDistortionField.h"
#include "pvgDistortionMeasure.h"
#include "pvgGimpPattern.h"
#include "pvgSynthesisQuality.h"
#include "pvgSynthesisVTK.h"
#include "pvgTextureSynthesis.h"

#include <vtkImageData.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace
{
pvg::SynthesisImage Pattern(const std::string& name)
{
  const std::string path = pvg::FindGimpPattern(name);
  return path.empty() ? pvg::SynthesisImage()
                      : pvg::SynthesisImageFromVTK(pvg::ReadExemplarImage(path), path);
}

class RealTextures : public ::testing::TestWithParam<const char*>
{
};
}

TEST_P(RealTextures, PatchEnergyBelowPixelEnergyAndCurvyFieldFollowed)
{
  const pvg::SynthesisImage ref = Pattern(GetParam());
  if (ref.Empty())
  {
    GTEST_SKIP() << GetParam() << " is not installed (gimp-data)";
  }
  const int size = 112;
  pvg::SynthesisOptions pixelOptions;
  pixelOptions.Width = size;
  pixelOptions.Height = size;
  pixelOptions.Seed = 1;
  const pvg::SynthesisResult pixel = pvg::SynthesizeTexture(pvg::TextureExemplar(ref), pixelOptions);
  const double pixelEnergy = pvg::PatchCoherenceEnergy(pixel.Output.Image, ref, 3);

  const pvg::ISI isi = pvg::ISIFromImage(ref, true);
  pvg::DistortedSynthesisOptions options;
  options.Width = size;
  options.Height = size;
  options.Seed = 1;
  const pvg::DistortedSynthesisResult patch =
    pvg::SynthesizeDistorted(isi, ref.Width, ref.Height, options);
  const pvg::ISIRaster raster = pvg::RasterizeISI(patch.Output, patch.Triangles, size, size);
  ASSERT_GT(raster.CoveredFraction, 0.999);
  pvg::SynthesisImage flipped(size, size, ref.Channels); // VTK's row order, as the reference
  for (int y = 0; y < size; ++y)
  {
    std::copy(raster.Image.Pixel(0, y), raster.Image.Pixel(0, y) + size * ref.Channels,
              flipped.Pixel(0, size - 1 - y));
  }
  const double patchEnergy = pvg::PatchCoherenceEnergy(flipped, ref, 3);
  EXPECT_LT(patchEnergy, 0.85 * pixelEnergy) << patchEnergy << " vs " << pixelEnergy;

  // Two arcs, the exemplar's rows along them.
  pvg::Curve inner, outer;
  for (int i = 0; i <= 16; ++i)
  {
    const double x = 144.0 * i / 16, s = std::sin(3.14159265358979 * i / 16);
    inner.push_back({ x, 43.0 - 22.0 * s });
    outer.push_back({ x, 130.0 - 36.0 * s });
  }
  const auto field = pvg::CurvyField(inner, outer, 144, 144, false);
  options.Width = 144;
  options.Height = 144;
  options.Field = field.get();
  const pvg::DistortedSynthesisResult curvy =
    pvg::SynthesizeDistorted(isi, ref.Width, ref.Height, options);
  const pvg::DistortionAgreement agreement =
    pvg::MeasureDistortion(curvy.Output, curvy.Alpha, *field, 144, 144);
  EXPECT_GT(agreement.Fraction, 0.9);
  EXPECT_GT(curvy.CoveredFraction, 0.99);
}

INSTANTIATE_TEST_SUITE_P(Patterns, RealTextures,
                         ::testing::Values("Stone/brick.pat", "Wood/walnut.pat"));
