// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Not a test: writes the example scripts and the sphere of Data/Knife (they were made with it):
//   pvg-knife-scripts Data/Knife
// sphere.ply (unit sphere, 32 rings, 64 segments), sphere-slice.json (normal mode),
// sphere-peel.json (skin peel, r = 0.15), sphere-flap.json (snick and deformation),
// sphere-stroke.json (a freeform stroke), pepper-peel.json (skin peel of the shared pepper,
// written only when ../shared/data/pepper.ply is found).
#include "pvgAtomicFile.h"
#include "pvgCuttingTestMeshes.h"
#include "pvgJsonFormats.h"
#include "pvgKnifeScript.h"
#include "pvgKnifeTestSupport.h"
#include "pvgMeshIO.h"
#include "pvgPolyDataMesh.h"

#include "vtkNew.h"
#include "vtkPolyData.h"

#include <cmath>
#include <filesystem>
#include <iostream>

int main(int argc, char* argv[])
{
  if (argc != 2)
  {
    std::cerr << "usage: pvg-knife-scripts FOLDER\n";
    return 2;
  }
  const std::filesystem::path folder = argv[1];
  try
  {
    std::filesystem::create_directories(folder);
    vtkNew<vtkPolyData> sphere;
    pvg::IndexedMeshToPolyData(pvg::test::Sphere(1.0, 32, 64), sphere);
    pvg::WriteMesh((folder / "sphere.ply").string(), sphere);
    auto write = [&](const char* name, const pvg::KnifeScript& script) {
      pvg::WriteTextFile((folder / name).string(), pvg::FormatKnifeScript(script));
      std::cout << (folder / name).string() << ": " << script.Events.size() << " events\n";
    };
    write("sphere-slice.json", pvg::test::SphereSliceScript());
    write("sphere-peel.json", pvg::test::SpherePeelScript(0.15, 1.2));
    write("sphere-flap.json", pvg::test::SphereFlapScript(0.8, 0.3));
    // A freeform stroke over the sphere, bottom to top, bending right: the left is thrown away.
    pvg::Stroke stroke;
    stroke.Camera = pvg::test::ScenarioCamera();
    for (int k = 0; k <= 40; ++k)
    {
      const double t = k / 40.0;
      stroke.Points.push_back({ 330 + 60 * std::sin(3.14159265358979 * t), 40 + 520 * t });
    }
    stroke.Closed = false;
    pvg::WriteStrokeFile((folder / "sphere-stroke.json").string(), stroke);
    const pvg::IndexedMesh pepper = pvg::test::LoadPepper();
    if (!pepper.Points.empty())
    {
      write("pepper-peel.json", pvg::test::PepperPeelScript(pepper));
    }
    else
    {
      std::cout << "pepper.ply not found: pepper-peel.json not written\n";
    }
  }
  catch (const std::exception& e)
  {
    std::cerr << "pvg-knife-scripts: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
