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
// - egg-cut.json, pepper-cut.json: strokes across them on a parallel top view;
// - meat.json (oriented): meat.ply, a rounded slab 2 x 1.2 x 0.7, fibres along its length
//   bending up towards its ends (six arrows), its cross-section gimp-data's Animal/leather;
//   strokes meat-across.json (across the fibres) and meat-along.json (along them);
// - head.json (layered): head-scalp.ply and head-brain.ply, the ITK example T1 head's scalp
//   and brain (pvgIllustrationExampleMeshes.h), the head layered between its two surfaces from
//   VisibleWomanHeadSlice.png (strokes along the skin and the brain's edge at the back of the
//   head), the brain isotropic from a rectangle of the same slice's cortex; stroke
//   head-cut.json.
#include "pvgCuttingTestMeshes.h"
#include "pvgDataLocator.h"
#include "pvgError.h"
#include "pvgIllustrationExampleMeshes.h"
#include "pvgIllustrationModel.h"
#include "pvgIllustrationTestModels.h"
#include "pvgJsonFormats.h"
#include "pvgMeshIO.h"
#include "pvgPointInMesh.h"
#include "pvgPolyDataMesh.h"

#include <vtkPolyData.h>

#include <filesystem>
#include <fstream>
#include <iostream>

namespace
{
void MakeMeat(const std::string& folder)
{
  pvg::test::WritePLY(folder + "/meat.ply", pvg::test::RoundedSlab(1.0, 0.6, 0.35, 40, 80));
  // Fibres along x, bending up (+z) towards the ends and fanning a little in y: six arrows
  // that span 3D (a 3D thin-plate per component).
  std::ofstream(folder + "/meat.json")
    << R"({"format": "pvg-illustration", "version": 1,
 "regions": [
  {"name": "meat", "mesh": "meat.ply",
   "texture": {"type": "oriented", "image": "gimp:Animal/leather.pat", "rect": [0, 0, 64, 64],
               "arrows": [{"at": [-0.8, 0, 0], "direction": [1, 0, -0.35]},
                          {"at": [-0.4, 0.3, 0.1], "direction": [1, 0.1, -0.15]},
                          {"at": [0, 0, 0], "direction": [1, 0, 0]},
                          {"at": [0.4, -0.3, -0.1], "direction": [1, -0.1, 0.15]},
                          {"at": [0.8, 0, 0], "direction": [1, 0, 0.35]},
                          {"at": [0, 0, 0.25], "direction": [1, 0, 0]}]}}]}
)";
  const pvg::Camera top = pvg::test::TopCamera({ 0, 0, 0 }, 1.2);
  pvg::WriteStrokeFile(folder + "/meat-across.json",
                       pvg::test::WorldLineStroke(top, 0.25, -0.8, 0.35, 0.8, 20));
  pvg::WriteStrokeFile(folder + "/meat-along.json",
                       pvg::test::WorldLineStroke(top, -1.15, 0.1, 1.15, 0.0, 30));
}

void MakeHead(const std::string& folder)
{
  const std::string t1 = pvg::FindDataFile("KmeansTest_T1UCharRaw.nii.gz");
  const std::string brain = pvg::FindDataFile("KmeansTest_T1RawSkullStrip.nii.gz");
  if (t1.empty() || brain.empty())
  {
    std::cerr << "the ITK example head (insighttoolkit5-examples) is not installed: the head "
                 "example is not made\n";
    return;
  }
  const pvg::test::HeadMeshes head = pvg::test::MakeHeadMeshes(t1, brain);
  std::cout << "head: scalp " << head.Scalp.Triangles.size() << " triangles (threshold "
            << head.Threshold << "), brain " << head.Brain.Triangles.size() << " triangles\n";
  pvg::test::WritePLY(folder + "/head-scalp.ply", head.Scalp);
  pvg::test::WritePLY(folder + "/head-brain.ply", head.Brain);
  std::ofstream(folder + "/head.json")
    << R"({"format": "pvg-illustration", "version": 1,
 "regions": [
  {"name": "head", "mesh": "head-scalp.ply",
   "texture": {"type": "layered", "image": "data:VisibleWomanHeadSlice.png",
               "image_upper": [[28, 128], [50, 150], [71, 157], [92, 150], [114, 128]],
               "image_lower": [[40, 118], [56, 135], [71, 140], [86, 135], [102, 118]],
               "upper": {"surface": "head"}, "lower": {"surface": "brain"}}},
  {"name": "brain", "mesh": "head-brain.ply", "inside_of": "head",
   "texture": {"type": "isotropic", "image": "data:VisibleWomanHeadSlice.png",
               "rect": [20, 66, 58, 114]}}]}
)";
  // A stroke across the head on a parallel view down its z axis, through its centre.
  double b[6] = { 1e300, -1e300, 1e300, -1e300, 1e300, -1e300 };
  for (const pvg::Vec3& p : head.Scalp.Points)
  {
    for (int k = 0; k < 3; ++k)
    {
      b[2 * k] = std::min(b[2 * k], p[k]);
      b[2 * k + 1] = std::max(b[2 * k + 1], p[k]);
    }
  }
  const pvg::Vec3 c{ 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  const pvg::Camera view = pvg::test::TopCamera(c, 0.6 * (b[3] - b[2]));
  pvg::WriteStrokeFile(folder + "/head-cut.json",
                       pvg::test::WorldLineStroke(view, b[0] - 5, c[1] + 5, b[1] + 5, c[1] - 5, 30));
}
}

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
    MakeMeat(folder);
    MakeHead(folder);
    for (const auto& entry : std::filesystem::directory_iterator(folder))
    {
      const std::string path = entry.path().string();
      if (entry.path().extension() == ".json" &&
          entry.path().stem().string().find('-') == std::string::npos) // strokes: NAME-*.json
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
