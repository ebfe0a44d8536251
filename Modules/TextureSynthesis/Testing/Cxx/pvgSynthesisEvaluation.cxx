// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Not a test: synthesizes 300x300 from every installed GIMP pattern (and the ITK cryosection)
// and prints a Markdown table of energy, leave-one-out energy, largest copy and time, the
// table of Documentation/texture-synthesis.md. Usage: pvg-synthesis-evaluation [K] [STRIDE]
#include "pvgGimpPattern.h"
#include "pvgSynthesisQuality.h"
#include "pvgSynthesisTestImages.h"
#include "pvgTextureSynthesis.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

int main(int argc, char* argv[])
{
  const int k = argc > 1 ? std::atoi(argv[1]) : 4;
  const int stride = argc > 2 ? std::atoi(argv[2]) : 3;
  std::vector<std::string> files;
  const std::string folder = pvg::GimpPatternDirectory();
  if (!folder.empty())
  {
    for (const auto& entry : std::filesystem::recursive_directory_iterator(folder))
    {
      if (entry.path().extension() == ".pat")
      {
        files.push_back(entry.path().string());
      }
    }
  }
  std::sort(files.begin(), files.end());
  files.push_back("VisibleWomanHeadSlice.png");
  std::printf("| texture | size | energy | leave-one-out | ratio | largest copy (%% of reference) "
              "| analysis s | synthesis s |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  int pass = 0, total = 0;
  for (const std::string& file : files)
  {
    pvg::SynthesisImage ref;
    std::string name = file;
    try
    {
      ref = file == "VisibleWomanHeadSlice.png" ? pvg::synthtest::HeadSlice()
                                                : pvg::synthtest::ImageFile(file);
      if (!folder.empty() && name.rfind(folder, 0) == 0)
      {
        name = name.substr(folder.size() + 1);
      }
      if (ref.Empty() || ref.Width < 15 || ref.Height < 15)
      {
        continue;
      }
      const auto t0 = std::chrono::steady_clock::now();
      pvg::ExemplarOptions eo;
      eo.CoherenceK = k;
      const pvg::TextureExemplar exemplar(ref, eo);
      const auto t1 = std::chrono::steady_clock::now();
      pvg::SynthesisOptions options;
      options.Seed = 1;
      const pvg::SynthesisResult r = pvg::SynthesizeTexture(exemplar, options);
      const auto t2 = std::chrono::steady_clock::now();
      const double energy = pvg::PatchCoherenceEnergy(r.Output.Image, ref, stride);
      const double loo = pvg::LeaveOneOutEnergy(ref, std::max(1, stride - 1));
      const pvg::VerbatimCopy copy = pvg::LargestVerbatimCopy(r.Output.Source, 300, 300, ref.Width);
      const double share = 100.0 * copy.Pixels / ref.PixelCount();
      const bool ok = energy <= loo && share <= 25.0;
      pass += ok;
      ++total;
      std::printf("| %s%s | %dx%d | %.0f | %.0f | %.2f | %.1f | %.3f | %.3f |\n", name.c_str(),
                  ok ? "" : " (fails)", ref.Width, ref.Height, energy, loo,
                  loo > 0 ? energy / loo : 0.0, share,
                  std::chrono::duration<double>(t1 - t0).count(),
                  std::chrono::duration<double>(t2 - t1).count());
      std::fflush(stdout);
    }
    catch (const std::exception& e)
    {
      std::printf("| %s | error: %s |\n", name.c_str(), e.what());
    }
  }
  std::printf("\n%d of %d textures meet both bounds (K = %d, energy stride %d)\n", pass, total, k,
              stride);
  return 0;
}
