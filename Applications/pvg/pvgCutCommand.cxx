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
#include <cctype>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <optional>
#include <system_error>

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

namespace fs = std::filesystem;

// "piece-<n>.vtp": n, or -1 for any other name.
long PieceNumber(const std::string& name)
{
  if (name.size() <= 10 || name.compare(0, 6, "piece-") != 0 ||
      name.compare(name.size() - 4, 4, ".vtp") != 0)
  {
    return -1;
  }
  const std::string digits = name.substr(6, name.size() - 10);
  if (digits.size() > 9 || !std::all_of(digits.begin(), digits.end(), ::isdigit))
  {
    return -1;
  }
  return std::stol(digits);
}

// DIR without a trailing slash ("pieces/" is "pieces").
fs::path FolderName(const std::string& dir)
{
  const fs::path name = fs::path(dir).lexically_normal();
  return name.filename().empty() && name.has_parent_path() ? name.parent_path() : name;
}

// --out DIR before any work: a folder or a name in an existing folder, holding no input (a
// piece written there would overwrite a mesh or stroke being read).
void CheckPieceFolder(const std::string& dir, const pvg::cli::ParsedArguments& parsed)
{
  std::error_code ec;
  const fs::path path = FolderName(dir);
  if (fs::exists(path, ec) && !fs::is_directory(path, ec))
  {
    throw pvg::InputError("option --out: " + dir + " is a file, not a folder");
  }
  const fs::path parent = path.has_parent_path() ? path.parent_path() : fs::path(".");
  if (!fs::exists(path, ec) && !fs::is_directory(parent, ec))
  {
    throw pvg::InputError("option --out: folder " + parent.string() + " does not exist");
  }
  if (!fs::is_directory(path, ec))
  {
    return; // a new folder holds no input
  }
  std::vector<std::string> inputs = parsed.Positionals();
  inputs.push_back(*parsed.Value("stroke"));
  for (const std::string& input : inputs)
  {
    const fs::path in(input);
    if (PieceNumber(in.filename().string()) >= 0 &&
        fs::equivalent(in.has_parent_path() ? in.parent_path() : ".", path, ec))
    {
      throw pvg::InputError("option --out: " + dir + " holds the input " + input +
                            "; the pieces would overwrite it");
    }
  }
}

// Pieces of an earlier cut that this one would not replace would read as part of its result.
void RefuseEarlierPieces(const std::string& dir, std::size_t pieces)
{
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
  {
    const long n = PieceNumber(it->path().filename().string());
    if (n >= static_cast<long>(pieces))
    {
      throw pvg::InputError("option --out: " + dir + " holds " + it->path().filename().string() +
                            " of an earlier cut, which this cut (" + std::to_string(pieces) +
                            " pieces) would not replace: remove it or choose another folder");
    }
  }
}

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
  // Outputs checked before any work: the report's name and folder, and the pieces' folder.
  parsed.CheckOutputs({ { "report", pvg::cli::OutputKind::Json } });
  CheckPieceFolder(*outDir, parsed);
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

  // Everything checked and computed: only now is anything written, and all of it through the
  // command's OutputTransaction (pvg.cxx): the pieces, their folder and the report appear
  // together when everything was written, or not at all.
  RefuseEarlierPieces(*outDir, cut.Pieces.size());
  std::optional<pvg::AtomicFile> newFolder;
  fs::path folder = *outDir;
  if (!fs::exists(folder))
  {
    // A new folder is written under a temporary name and committed last (after its pieces).
    newFolder.emplace(FolderName(*outDir).string());
    folder = newFolder->TemporaryPath();
    std::error_code ec;
    fs::create_directory(folder, ec);
    if (ec)
    {
      throw pvg::Error(*outDir + ": cannot create the folder (" + ec.message() + ")");
    }
  }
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
    pvg::WriteMesh((folder / file).string(), data);
    report["pieces"].push_back({ { "file", file },
                                 { "source", piece.Source },
                                 { "side", piece.Side },
                                 { "volume", piece.Volume },
                                 { "closed", piece.Solid.IsClosedManifold() },
                                 { "triangles", piece.Solid.NumberOfTriangles() },
                                 { "cap_triangles", piece.Solid.NumberOfCapTriangles() } });
  }
  if (newFolder)
  {
    newFolder->Commit();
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
