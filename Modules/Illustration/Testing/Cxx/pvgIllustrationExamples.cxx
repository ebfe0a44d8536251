// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Not a test: makes the meshes and strokes of the example models in Data/Illustration (it made
// the files there) and checks that every example model reads.
//   pvg-illustration-examples DATA/Illustration
// - egg-white.ply: an egg, a sphere whose radius shrinks towards +z (r = 1 - 0.15 z, then
//   scaled to 0.75 across), egg-yolk.ply a sphere of radius 0.42 below its centre;
// - pepper-core.ply: an ellipsoid inside the shared pepper scan (../shared/data/pepper.ply,
//   named "data:pepper.ply" by the model): centred on the midpoint of the pepper's chords along
//   x, y and z, semi-axes 0.3 of the half chords;
// - egg-cut.json, pepper-cut.json: strokes across them on a parallel top view.
#include "pvgCuttingTestMeshes.h"
#include "pvgDataLocator.h"
#include "pvgError.h"
#include "pvgIllustrationModel.h"
#include "pvgIllustrationTestModels.h"
#include "pvgJsonFormats.h"
#include "pvgMeshIO.h"
#include "pvgPointInMesh.h"
#include "pvgPolyDataMesh.h"

#include <vtkPolyData.h>

#include <filesystem>
#include <iostream>

int main(int argc, char* argv[])
{
  if (argc != 2)
  {
    std::cerr << "usage: pvg-illustration-examples DATA/Illustration\n";
    return 2;
  }
  const std::string folder = argv[1];
  try
  {
    pvg::IndexedMesh egg = pvg::test::Sphere(1.0, 40, 80);
    for (pvg::Vec3& p : egg.Points)
    {
      const double s = 0.75 * (1.0 - 0.15 * p[2]);
      p = { p[0] * s, p[1] * s, p[2] };
    }
    pvg::test::WritePLY(folder + "/egg-white.ply", egg);
    pvg::test::WritePLY(folder + "/egg-yolk.ply", pvg::test::Sphere(0.42, 24, 48, { 0, 0, -0.12 }));
    // The egg seen from above at 1.2 world units half height: a stroke along y, off the centre.
    const pvg::Camera top = pvg::test::TopCamera({ 0, 0, 0 }, 1.2);
    pvg::WriteStrokeFile(folder + "/egg-cut.json",
                         pvg::test::WorldLineStroke(top, -0.15, -1.05, 0.05, 1.05, 24));

    const std::string pepperPath = pvg::FindDataFile("pepper.ply");
    if (pepperPath.empty())
    {
      std::cerr << "pepper.ply not found (../shared/data): the pepper example is not made\n";
    }
    else
    {
      const pvg::IndexedMesh pepper =
        pvg::IndexedMeshFromPolyData(pvg::ReadMesh(pepperPath), pepperPath);
      double b[6] = { 1e300, -1e300, 1e300, -1e300, 1e300, -1e300 };
      for (const pvg::Vec3& p : pepper.Points)
      {
        for (int k = 0; k < 3; ++k)
        {
          b[2 * k] = std::min(b[2 * k], p[k]);
          b[2 * k + 1] = std::max(b[2 * k + 1], p[k]);
        }
      }
      // The pepper's middle: the midpoint of its chords along x, y and z through the point,
      // from the box's centre, twice round; the core's semi-axes 0.3 of those half chords.
      pvg::Vec3 c{ 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
      pvg::Vec3 half{ 1, 1, 1 };
      for (int round = 0; round < 2; ++round)
      {
        for (int k = 0; k < 3; ++k)
        {
          pvg::Vec3 from = c, along{ 0, 0, 0 };
          from[k] = b[2 * k] - 1.0;
          along[k] = 1.0;
          const std::vector<double> hits = pvg::RayCrossings(pepper, from, along);
          if (hits.size() >= 2)
          {
            c[k] = from[k] + 0.5 * (hits.front() + hits.back());
            half[k] = 0.5 * (hits.back() - hits.front());
          }
        }
      }
      pvg::IndexedMesh core = pvg::test::Sphere(1.0, 24, 48);
      for (pvg::Vec3& p : core.Points)
      {
        p = { c[0] + 0.3 * half[0] * p[0], c[1] + 0.3 * half[1] * p[1],
              c[2] + 0.3 * half[2] * p[2] };
      }
      std::cout << "pepper core centre " << c[0] << " " << c[1] << " " << c[2] << ", semi-axes "
                << 0.3 * half[0] << " " << 0.3 * half[1] << " " << 0.3 * half[2] << "\n";
      pvg::test::WritePLY(folder + "/pepper-core.ply", core);
      const pvg::Camera view = pvg::test::TopCamera(c, 80.0);
      pvg::WriteStrokeFile(
        folder + "/pepper-cut.json",
        pvg::test::WorldLineStroke(view, c[0] - 4, b[2] - 8, c[0] + 3, b[3] + 8, 30));
    }
    for (const auto& entry : std::filesystem::directory_iterator(folder))
    {
      const std::string path = entry.path().string();
      if (entry.path().extension() == ".json" && path.find("-cut") == std::string::npos)
      {
        const pvg::IllustrationModel model = pvg::ReadIllustrationModel(path);
        std::cout << path << ": " << model.Regions.size() << " regions, " << model.BytesOnDisk
                  << " bytes on disk\n";
      }
    }
  }
  catch (const pvg::Error& e)
  {
    std::cerr << e.what() << "\n";
    return 1;
  }
  return 0;
}
