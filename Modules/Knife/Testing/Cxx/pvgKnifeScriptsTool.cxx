// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Not a test: writes the example scripts and the sphere of Data/Knife (they were made with it):
//   pvg-knife-scripts Data/Knife
// sphere.ply (unit sphere, 32 rings, 64 segments), sphere-slice.json (normal mode),
// sphere-peel.json (skin peel, r = 0.15), sphere-flap.json (snick and deformation),
// sphere-stroke.json (a freeform stroke), sphere-half-stroke.json (a straight stroke up the
// middle: the game's "half" target made exactly), pepper-peel.json (skin peel of the shared pepper,
// written only when ../shared/data/pepper.ply is found); the kiwi, an illustration model
// (kiwi.json: kiwi-skin.ply, kiwi-flesh.ply, kiwi-core.ply, textured from gimp-data patterns)
// with kiwi-slice.json (normal mode across its long axis) and kiwi-flap.json (snick and
// flap); head-brain-slice.json (normal mode through a hemisphere of the brain caught from the
// default head, framed by that head's box in its LPS frame, where `pvg catch` writes surfaces:
// written only when the head is found).
#include "pvgAtomicFile.h"
#include "pvgCuttingTestMeshes.h"
#include "pvgJsonFormats.h"
#include "pvgKnifeScript.h"
#include "pvgKnifeTestSupport.h"
#include "pvgMeshIO.h"
#include "pvgPolyDataMesh.h"
#include "pvgDataLocator.h"
#include "pvgPatientSpace.h"
#include "pvgVolumeIO.h"

#include <algorithm>
#include <array>

#include "vtkImageData.h"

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
    // The game's "half" made exactly: a straight stroke up the middle throws away x < 0.
    pvg::WriteStrokeFile(
      (folder / "sphere-half-stroke.json").string(),
      pvg::test::WorldLineStroke(pvg::test::ScenarioCamera(), 0.0, -1.4, 0.0, 1.4));

    // The kiwi (an illustration model): brown fuzzy skin, green flesh, a pale core, each an
    // isotropic texture from a gimp-data pattern (walnut, leaves, marble1); an ellipsoid elongated
    // along x, the flesh 0.08 under the skin, the core a thin spindle along the axis.
    auto writeMesh = [&](const char* name, const pvg::IndexedMesh& mesh) {
      vtkNew<vtkPolyData> data;
      pvg::IndexedMeshToPolyData(mesh, data);
      pvg::WriteMesh((folder / name).string(), data);
    };
    writeMesh("kiwi-skin.ply", pvg::test::KiwiEllipsoid(1.0, 0.8, 0.8));
    writeMesh("kiwi-flesh.ply", pvg::test::KiwiEllipsoid(0.92, 0.72, 0.72));
    writeMesh("kiwi-core.ply", pvg::test::KiwiEllipsoid(0.6, 0.2, 0.2));
    pvg::WriteTextFile(
      (folder / "kiwi.json").string(),
      "{\"format\": \"pvg-illustration\", \"version\": 1,\n"
      " \"regions\": [\n"
      "  {\"name\": \"skin\", \"mesh\": \"kiwi-skin.ply\",\n"
      "   \"texture\": {\"type\": \"isotropic\", \"image\": \"gimp:Wood/walnut.pat\", "
      "\"rect\": [0, 0, 128, 128]}},\n"
      "  {\"name\": \"flesh\", \"mesh\": \"kiwi-flesh.ply\", \"inside_of\": \"skin\",\n"
      "   \"texture\": {\"type\": \"isotropic\", \"image\": \"gimp:Plant/leaves.pat\", "
      "\"rect\": [0, 0, 50, 50]}},\n"
      "  {\"name\": \"core\", \"mesh\": \"kiwi-core.ply\", \"inside_of\": \"flesh\",\n"
      "   \"texture\": {\"type\": \"isotropic\", \"image\": \"gimp:Stone/marble1.pat\", "
      "\"rect\": [0, 0, 128, 128]}}]}\n");
    std::cout << (folder / "kiwi.json").string() << ": skin, flesh, core\n";
    {
      // Across the long axis at x = 0.25, seen from above (the view turned to slice).
      const double px = 0.25, py = 0.3;
      const double pz = 0.8 * std::sqrt(1.0 - px * px - py * py / 0.64);
      write("kiwi-slice.json",
            pvg::test::ViewSliceScript(pvg::test::ScenarioCamera(), { px, py, pz }, 2.5));
      write("kiwi-flap.json", pvg::test::ViewSliceScript(pvg::test::ScenarioCamera(),
                                                         { px, py, pz }, 0.0, 0.8, 0.35, 0.9));
    }
    const std::string head = pvg::FindDataFile("KmeansTest_T1UCharRaw.nii.gz");
    if (!head.empty())
    {
      // Seen from above (LPS z), framed by the head's box; the knife put at a sixth of the
      // box's width right of its centre (inside one hemisphere), sliced through along z.
      // In the head's LPS frame, where `pvg catch` writes surfaces by default.
      const vtkSmartPointer<vtkImageData> volume = pvg::ReadVolume(head);
      const std::array<double, 16> m = pvg::DataToSpaceMatrix(volume, pvg::MeshSpace::LPS);
      double d[6], b[6] = { 1e300, -1e300, 1e300, -1e300, 1e300, -1e300 };
      volume->GetBounds(d);
      for (int c = 0; c < 8; ++c)
      {
        const double p[3] = { d[c & 1], d[2 + ((c >> 1) & 1)], d[4 + ((c >> 2) & 1)] };
        for (int r = 0; r < 3; ++r)
        {
          const double q = m[4 * r] * p[0] + m[4 * r + 1] * p[1] + m[4 * r + 2] * p[2] + m[4 * r + 3];
          b[2 * r] = std::min(b[2 * r], q);
          b[2 * r + 1] = std::max(b[2 * r + 1], q);
        }
      }
      const pvg::Vec3 centre{ 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
      const double half = 0.6 * std::max(b[1] - b[0], b[3] - b[2]);
      const pvg::Camera camera = pvg::test::TopCamera(centre, half);
      write("head-brain-slice.json",
            pvg::test::ViewSliceScript(camera, { centre[0] + (b[1] - b[0]) / 6.0, centre[1], b[5] },
                                       1.5 * (b[5] - b[4])));
    }
    else
    {
      std::cout << "KmeansTest_T1UCharRaw.nii.gz not found: head-brain-slice.json not written\n";
    }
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
