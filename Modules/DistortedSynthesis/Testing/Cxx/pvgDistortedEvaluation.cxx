// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Not a test: the quality table of Documentation/distorted-synthesis.md over every installed
// GIMP pattern. Per pattern: the pixel method's and the patch method's patch-coherence energy
// (no field, SIZE x SIZE, energy stride 3), and how closely a curvy-field result follows its
// field (two arcs over SIZE+32 x SIZE+32; share of the area within 10 % and 10 degrees).
// Usage: pvg-distorted-evaluation [SIZE] [PATCH] [ALPHA_FACTOR] [GAMMA] [FILTER]
#include "pvgDistortedSynthesis.h"
#include "pvgDistortionField.h"
#include "pvgDistortionMeasure.h"
#include "pvgGimpPattern.h"
#include "pvgSynthesisQuality.h"
#include "pvgSynthesisVTK.h"
#include "pvgTextureSynthesis.h"

#include <vtkImageData.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace
{
double Seconds(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

pvg::Curve Arc(double width, double y0, double bulge)
{
  pvg::Curve curve;
  for (int i = 0; i <= 16; ++i)
  {
    curve.push_back({ width * i / 16, y0 - bulge * std::sin(3.14159265358979 * i / 16) });
  }
  return curve;
}
}

int main(int argc, char* argv[])
{
  const int size = argc > 1 ? std::atoi(argv[1]) : 128;
  pvg::DistortedSynthesisOptions options;
  options.PatchSize = argc > 2 ? std::atoi(argv[2]) : options.PatchSize;
  options.AlphaFactor = argc > 3 ? std::atof(argv[3]) : options.AlphaFactor;
  options.Gamma = argc > 4 ? std::atof(argv[4]) : options.Gamma;
  const std::string filter = argc > 5 ? argv[5] : "";
  options.Seed = 1;
  std::vector<std::string> files;
  const std::string folder = pvg::GimpPatternDirectory();
  if (folder.empty())
  {
    std::printf("gimp-data is not installed\n");
    return 0;
  }
  for (const auto& entry : std::filesystem::recursive_directory_iterator(folder))
  {
    if (entry.path().extension() == ".pat" &&
        entry.path().string().find(filter) != std::string::npos)
    {
      files.push_back(entry.path().string());
    }
  }
  std::sort(files.begin(), files.end());
  std::printf("| pattern | size | pixel energy | patch energy | patch / pixel | curvy: area within "
              "10 %% and 10 deg | pixel s | patch s | curvy s |\n|---|---|---|---|---|---|---|---|---|\n");
  int lower = 0, follows = 0, total = 0;
  for (const std::string& file : files)
  {
    try
    {
      const pvg::SynthesisImage ref = pvg::SynthesisImageFromVTK(pvg::ReadExemplarImage(file), file);
      if (ref.Width < 32 || ref.Height < 32)
      {
        continue;
      }
      auto start = std::chrono::steady_clock::now();
      pvg::SynthesisOptions pixelOptions;
      pixelOptions.Width = size;
      pixelOptions.Height = size;
      pixelOptions.Seed = 1;
      const pvg::TextureExemplar exemplar(ref);
      const pvg::SynthesisResult pixel = pvg::SynthesizeTexture(exemplar, pixelOptions);
      const double pixelSeconds = Seconds(start);
      const double pixelEnergy = pvg::PatchCoherenceEnergy(pixel.Output.Image, ref, 3);

      const pvg::ISI isi = pvg::ISIFromImage(ref, true);
      options.Width = size;
      options.Height = size;
      options.Field = nullptr;
      start = std::chrono::steady_clock::now();
      const pvg::DistortedSynthesisResult patch =
        pvg::SynthesizeDistorted(isi, ref.Width, ref.Height, options);
      const double patchSeconds = Seconds(start);
      const pvg::ISIRaster raster = pvg::RasterizeISI(patch.Output, patch.Triangles, size, size);
      // In the reference's (VTK's, bottom-up) row order, as the pixel method's output is.
      pvg::SynthesisImage flipped(size, size, ref.Channels);
      std::vector<int> source(static_cast<std::size_t>(size) * size);
      for (int y = 0; y < size; ++y)
      {
        std::copy(raster.Image.Pixel(0, y), raster.Image.Pixel(0, y) + size * ref.Channels,
                  flipped.Pixel(0, size - 1 - y));
        for (int x = 0; x < size; ++x)
        {
          source[static_cast<std::size_t>(size - 1 - y) * size + x] =
            raster.Covered[static_cast<std::size_t>(y) * size + x] ? 0 : -1;
        }
      }
      const double patchEnergy = pvg::PatchCoherenceEnergy(flipped, ref, 3, &source);

      const int curvySize = size + 32;
      const auto field = pvg::CurvyField(Arc(curvySize, 0.3 * curvySize, 0.15 * curvySize),
                                         Arc(curvySize, 0.9 * curvySize, 0.25 * curvySize),
                                         curvySize, curvySize, false);
      options.Width = curvySize;
      options.Height = curvySize;
      options.Field = field.get();
      start = std::chrono::steady_clock::now();
      const pvg::DistortedSynthesisResult curvy =
        pvg::SynthesizeDistorted(isi, ref.Width, ref.Height, options);
      const double curvySeconds = Seconds(start);
      const pvg::DistortionAgreement agreement =
        pvg::MeasureDistortion(curvy.Output, curvy.Alpha, *field, curvySize, curvySize);
      ++total;
      lower += patchEnergy < pixelEnergy;
      follows += agreement.Fraction >= 0.8;
      std::printf("| %s | %dx%d | %.0f | %.0f | %.2f | %.3f | %.2f | %.2f | %.2f |\n",
                  file.substr(folder.size() + 1).c_str(), ref.Width, ref.Height, pixelEnergy,
                  patchEnergy, patchEnergy / pixelEnergy, agreement.Fraction, pixelSeconds,
                  patchSeconds, curvySeconds);
      std::fflush(stdout);
    }
    catch (const std::exception& error)
    {
      std::printf("| %s | skipped: %s |\n", file.c_str(), error.what());
    }
  }
  std::printf("\npatch energy below pixel energy: %d of %d; curvy field followed on >= 80 %% of "
              "the area: %d of %d\n", lower, total, follows, total);
  return 0;
}
