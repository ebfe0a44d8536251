// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// pvg-outline-stroke: writes the stroke a hand would draw around a mask's projected outline.
//
//   pvg-outline-stroke MASK VOLUME --view VIEW [--jitter PX] [--seed N] [--counter-clockwise]
//                      [--size WxH] --out STROKE.json
//
// The camera is the one `pvg render VOLUME --view VIEW --size WxH` uses, so the stroke can be
// drawn over that image. Made Data/Strokes/*.json; tests make theirs the same way in code.
#include "pvgAnatomicalView.h"
#include "pvgError.h"
#include "pvgJsonFormats.h"
#include "pvgOutlineStroke.h"
#include "pvgVolumeIO.h"

#include <vtkImageData.h>

#include <cstdlib>
#include <iostream>
#include <string>

int main(int argc, char* argv[])
{
  std::string mask, volume, view = "left", out;
  double jitter = 3.0;
  unsigned seed = 1;
  bool clockwise = true;
  int width = 800, height = 600;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
    if (a == "--view")
      view = next();
    else if (a == "--jitter")
      jitter = std::atof(next().c_str());
    else if (a == "--seed")
      seed = static_cast<unsigned>(std::atoi(next().c_str()));
    else if (a == "--counter-clockwise")
      clockwise = false;
    else if (a == "--size")
    {
      const std::string s = next();
      width = std::atoi(s.c_str());
      height = std::atoi(s.substr(s.find('x') + 1).c_str());
    }
    else if (a == "--out")
      out = next();
    else if (mask.empty())
      mask = a;
    else
      volume = a;
  }
  if (mask.empty() || volume.empty() || out.empty())
  {
    std::cerr << "usage: pvg-outline-stroke MASK VOLUME --view VIEW [--jitter PX] [--seed N] "
                 "[--counter-clockwise] [--size WxH] --out STROKE.json\n";
    return 2;
  }
  try
  {
    auto maskImage = pvg::ReadVolume(mask);
    auto volumeImage = pvg::ReadVolume(volume);
    double bounds[6];
    volumeImage->GetBounds(bounds);
    const pvg::Camera camera = pvg::AnatomicalCamera(
      pvg::ParseAnatomicalView(view), bounds, pvg::PatientDirection(volumeImage), width, height);
    pvg::WriteStrokeFile(out,
                         pvg::testing::OutlineStroke(maskImage, camera, jitter, seed, clockwise));
  }
  catch (const std::exception& e)
  {
    std::cerr << "pvg-outline-stroke: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
