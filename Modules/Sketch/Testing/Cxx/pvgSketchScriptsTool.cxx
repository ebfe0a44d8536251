// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// pvg-sketch-scripts: writes the example sketch scripts of Data/Sketch (not a test).
#include "pvgAtomicFile.h"
#include "pvgSketchStrokes.h"

#include <iostream>
#include <string>

int main(int argc, char** argv)
{
  if (argc != 2)
  {
    std::cerr << "usage: pvg-sketch-scripts FOLDER\n";
    return 2;
  }
  const std::string folder = argv[1];
  using namespace pvg::sketchtest;
  pvg::WriteTextFile(folder + "/torus.json", pvg::FormatSketchScript(TorusScript(256)));
  pvg::WriteTextFile(folder + "/hollow-sphere.json",
                     pvg::FormatSketchScript(HollowSphereScript(256)));
  pvg::WriteTextFile(folder + "/tube.json", pvg::FormatSketchScript(TubeScript(256)));
  pvg::WriteTextFile(folder + "/extrude-add.json",
                     pvg::FormatSketchScript(ExtrudeScript(256, false)));
  pvg::WriteTextFile(folder + "/extrude-dig.json",
                     pvg::FormatSketchScript(ExtrudeScript(256, true)));
  pvg::WriteTextFile(folder + "/cut.json", pvg::FormatSketchScript(CutScript(256)));
  std::cout << "wrote 6 scripts to " << folder << "\n";
  return 0;
}
