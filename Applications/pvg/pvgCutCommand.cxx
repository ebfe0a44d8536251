// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// pvg cut: split closed meshes by a stroke swept along its view (PVG::Cutting).
#include "pvgCommand.h"
#include "pvgCommandLine.h"

#include "pvgAtomicFile.h"
#include "pvgError.h"
#include "pvgJsonFormats.h"
#include "pvgMeshCut.h"
#include "pvgMeshIO.h"
#include "pvgPolyDataMesh.h"
#include "pvgSolidMesh.h"
#include "pvgStrokeCutSurface.h"

#include "vtkNew.h"
#include "vtkPolyData.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>

namespace
{
const char* Usage =
  "usage: pvg cut MESH [MESH...] --stroke STROKE.json --out DIR [--close-holes] [--report R.json]\n"
  "\n"
  "Cuts closed triangle meshes (the regions of a nested model are cut together) by the stroke\n"
  "swept along its camera's view, ends extended past the meshes. Writes every piece to\n"
  "DIR/piece-<n>.vtp with cell arrays Cap (1 on cut faces), Side (-1 left of the stroke, 1\n"
  "right, 0 not reached) and Source (which MESH). --close-holes first fills the holes of open\n"
  "scans (e.g. the Stanford bunny). The report gives each piece's source, side, volume,\n"
  "triangles and cap triangles, the meshes' volumes and the time of the cut.\n";

int Cut(const pvg::cli::Arguments& args)
{
  const pvg::cli::ParsedArguments parsed(args, { "stroke", "out", "report" }, { "close-holes" });
  parsed.ExpectPositionals(1, 64, "MESH (see 'pvg cut --help')");
  const auto strokePath = parsed.Value("stroke");
  const auto outDir = parsed.Value("out");
  if (!strokePath || !outDir)
  {
    throw pvg::InputError("--stroke STROKE.json and --out DIR are required");
  }
  const pvg::Stroke stroke = pvg::ReadStrokeFile(*strokePath);

  std::vector<pvg::SolidMesh> solids;
  for (const std::string& path : parsed.Positionals())
  {
    vtkSmartPointer<vtkPolyData> data = pvg::ReadMesh(path);
    pvg::IndexedMesh mesh = pvg::IndexedMeshFromPolyData(data, path);
    if (parsed.Has("close-holes"))
    {
      mesh = pvg::CloseHoles(mesh, path);
    }
    solids.push_back(pvg::SolidMesh::FromIndexedMesh(mesh, path));
  }
  std::vector<const pvg::SolidMesh*> pointers;
  double bounds[6] = { 1, -1, 1, -1, 1, -1 };
  for (std::size_t i = 0; i < solids.size(); ++i)
  {
    pointers.push_back(&solids[i]);
    const auto b = solids[i].Bounds();
    for (int k = 0; k < 3; ++k)
    {
      bounds[2 * k] = i ? std::min(bounds[2 * k], b[2 * k]) : b[2 * k];
      bounds[2 * k + 1] = i ? std::max(bounds[2 * k + 1], b[2 * k + 1]) : b[2 * k + 1];
    }
  }
  const auto start = std::chrono::steady_clock::now();
  const pvg::CutResult cut =
    pvg::CutSolids(pointers, pvg::SweptStrokeSurface(stroke, bounds), *strokePath);
  const double milliseconds =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

  // Everything checked and computed: only now is anything written.
  std::filesystem::create_directories(*outDir);
  nlohmann::json report;
  report["stroke"] = *strokePath;
  report["meshes"] = parsed.Positionals();
  report["source_volumes"] = cut.SourceVolumes;
  report["timings_ms"] = { { "cut", milliseconds } };
  report["pieces"] = nlohmann::json::array();
  for (std::size_t p = 0; p < cut.Pieces.size(); ++p)
  {
    const pvg::CutPiece& piece = cut.Pieces[p];
    vtkNew<vtkPolyData> data;
    pvg::CutResult single;
    single.Pieces.push_back(piece);
    single.SourceVolumes = cut.SourceVolumes;
    pvg::CutResultToPolyData(single, data);
    const std::string file = "piece-" + std::to_string(p) + ".vtp";
    pvg::WriteMesh((std::filesystem::path(*outDir) / file).string(), data);
    report["pieces"].push_back({ { "file", file },
                                 { "source", piece.Source },
                                 { "side", piece.Side },
                                 { "volume", piece.Volume },
                                 { "closed", piece.Solid.IsClosedManifold() },
                                 { "triangles", piece.Solid.NumberOfTriangles() },
                                 { "cap_triangles", piece.Solid.NumberOfCapTriangles() } });
  }
  if (const auto reportPath = parsed.Value("report"))
  {
    pvg::WriteTextFile(*reportPath, report.dump(2) + "\n");
  }
  std::cout << cut.Pieces.size() << " piece(s) in " << *outDir << ", cut in " << milliseconds
            << " ms\n";
  return pvg::cli::ExitSuccess;
}

const pvg::cli::Registration CutRegistration(
  { "cut", "split closed meshes by a stroke swept along its view (pieces with caps)", Usage, Cut });
}
