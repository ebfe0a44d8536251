// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// pvg illustrate: cut a volumetric illustration model by a stroke and synthesize its section
// (PVG::Illustration); or show a region's reference cube.
#include "pvgCommand.h"
#include "pvgCommandLine.h"
#include "pvgIllustrateOutputs.h"
#include "pvgOffscreenPicture.h"
#include "pvgProgressBar.h"

#include "pvgAtomicFile.h"
#include "pvgError.h"
#include "pvgIllustrationModel.h"
#include "pvgIllustrationQuality.h"
#include "pvgIllustrationSection.h"
#include "pvgJsonFormats.h"
#include "pvgMeshIO.h"
#include "pvgPolyDataMesh.h"
#include "pvgReferenceCube.h"
#include "pvgSynthesisQuality.h"

#include <vtkNew.h>
#include <vtkPolyData.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

namespace
{
const char* Usage =
  "usage: pvg illustrate MODEL.json --cut STROKE.json [--section OUT.png] [--png OUT.png]\n"
  "                      [--pieces DIR] [--source-map OUT.vti] [--labels OUT.png]\n"
  "                      [--level coarse|fine] [--pixel SIZE] [--report R.json] [--quality]\n"
  "       pvg illustrate MODEL.json --reference-cube REGION --png OUT.png [--report R.json]\n"
  "\n"
  "Cuts a volumetric illustration model (Documentation/formats.md, \"Illustration model\") by\n"
  "the stroke swept along its camera's view and synthesizes the section from each region's 2D\n"
  "reference: isotropic from its rectangle, layered between its two image strokes steered by\n"
  "the region's 3D depth field (oriented regions are synthesized as isotropic: their flow is not\n"
  "used yet). The same model and stroke always give the same images.\n"
  "\n"
  "  --cut FILE         the stroke with its camera (JSON, as for pvg cut)\n"
  "  --section FILE     the section, RGBA: x (depth from the screen) to the right, y (along the\n"
  "                     stroke from its start) upwards, transparent outside the model\n"
  "  --png FILE         the opened model (the part right of the stroke) with its textured\n"
  "                     section, in the stroke camera's window size (needs a display)\n"
  "  --pieces DIR       every piece as DIR/piece-<n>.vtp (arrays as pvg cut; Source = region)\n"
  "  --source-map FILE  .vti: per section pixel Region, SourcePixel (reference image x, y,\n"
  "                     origin top-left) and Control (the layered target control map)\n"
  "  --labels FILE      the regions' annotation images through the source map (RGBA)\n"
  "  --level L          coarse: the coarsest level only (a quarter size preview); fine (default)\n"
  "  --pixel SIZE       pixel size as a fraction of the model's size (default 1/300)\n"
  "  --report FILE      JSON: per region pixels and seconds per level, time per stage, the\n"
  "                     pieces, the model's size on disk; with --quality, per isotropic region\n"
  "                     the patch-coherence energy against the reference's leave-one-out\n"
  "                     energy and the largest verbatim copy\n"
  "  --reference-cube R the reference image of region R and its synthesis on a cube (with --png)\n"
  "\n"
  "Bad input (the model, its images and meshes, a stroke that misses the model) exits 2 with\n"
  "one line; nothing is written.\n";

double Since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

nlohmann::json Quality(const pvg::PreparedIllustration& prepared, const pvg::IllustrationCut& cut)
{
  const pvg::IllustrationModel& model = prepared.Model();
  const pvg::IllustrationSection& s = cut.Section;
  nlohmann::json quality = nlohmann::json::array();
  for (std::size_t r = 0; r < model.Regions.size(); ++r)
  {
    if (s.Reports[r].Pixels == 0 || s.Level != 0)
    {
      continue;
    }
    const pvg::RegionQuality m = pvg::MeasureRegionQuality(prepared, *cut.Grid, s, r);
    nlohmann::json q;
    q["region"] = model.Regions[r].Name;
    q["type"] = pvg::TextureTypeName(m.Type);
    if (m.Type == pvg::TextureType::Isotropic)
    {
      q["energy_stride"] = 3;
      q["energy"] = m.Energy;
      q["leave_one_out_energy"] = m.LeaveOneOut;
      q["largest_copy_pixels"] = m.LargestCopy;
      q["largest_copy_share_of_rect"] = m.LargestCopyShare;
    }
    else if (m.Type == pvg::TextureType::Layered)
    {
      q["within_one_of_10_depth_bands"] = static_cast<double>(m.WithinOneBand) / m.Pixels;
    }
    else
    {
      q["along_pixels"] = m.AlongPixels;
      q["along_within_15_degrees"] =
        m.AlongPixels ? static_cast<double>(m.AlongFollowing) / m.AlongPixels : 0.0;
      q["along_coherence"] = m.AlongCoherence;
      q["across_pixels"] = m.AcrossPixels;
      q["across_coherence"] = m.AcrossCoherence;
    }
    quality.push_back(q);
  }
  return quality;
}

int ReferenceCube(const pvg::cli::ParsedArguments& parsed, const std::string& modelPath)
{
  const std::string name = *parsed.Value("reference-cube");
  const auto pngPath = parsed.Value("png");
  if (!pngPath)
  {
    throw pvg::InputError("--reference-cube needs --png OUT.png");
  }
  for (const char* option : { "cut", "section", "pieces", "source-map", "labels", "level" })
  {
    if (parsed.Has(option))
    {
      throw pvg::InputError(std::string("--") + option +
                            " belongs to a cut, not to --reference-cube");
    }
  }
  parsed.CheckOutputs(
    { { "png", pvg::cli::OutputKind::Png }, { "report", pvg::cli::OutputKind::Json } });
  pvg::AtomicFile png(*pngPath);
  const auto start = std::chrono::steady_clock::now();
  const pvg::IllustrationModel model = pvg::ReadIllustrationModel(modelPath);
  const int region = model.FindRegion(name);
  if (region < 0)
  {
    throw pvg::InputError(modelPath + ": no region named '" + name + "'");
  }
  const pvg::PreparedIllustration prepared(model, pvg::IllustrationOptions());
  const pvg::ReferenceCube cube = pvg::MakeReferenceCube(prepared, region);
  const pvg::SynthesisImage picture = pvg::DrawReferenceCube(cube, model.Regions[region].Texture);
  pvg::cli::WriteIllustrationPNG(picture, nullptr, true, png);
  nlohmann::json report;
  report["model"] = modelPath;
  report["region"] = name;
  report["type"] = pvg::TextureTypeName(model.Regions[region].Texture.Type);
  report["face_size"] = cube.Front.Width;
  report["seconds"] = Since(start);
  report["cube_seconds"] = cube.Seconds;
  if (const auto reportPath = parsed.Value("report"))
  {
    pvg::WriteTextFile(*reportPath, report.dump(2) + "\n");
  }
  std::cout << report.dump(2) << "\n";
  return pvg::cli::ExitSuccess;
}

int Illustrate(const pvg::cli::Arguments& args)
{
  const pvg::cli::ParsedArguments parsed(args,
                                         { "cut", "section", "png", "pieces", "source-map",
                                           "labels", "level", "pixel", "report", "reference-cube" },
                                         { "quality" });
  parsed.ExpectPositionals(1, 1, "one MODEL.json (see 'pvg illustrate --help')");
  const std::string modelPath = parsed.Positionals()[0];
  if (parsed.Has("reference-cube"))
  {
    return ReferenceCube(parsed, modelPath);
  }
  const auto strokePath = parsed.Value("cut");
  if (!strokePath)
  {
    throw pvg::InputError("--cut STROKE.json is required (or --reference-cube REGION)");
  }
  const std::string level = parsed.Value("level").value_or("fine");
  if (level != "coarse" && level != "fine")
  {
    throw pvg::InputError("option --level is coarse or fine, not '" + level + "'");
  }
  if (parsed.Has("quality") && level == "coarse")
  {
    throw pvg::InputError("--quality measures the full-size section; leave out --level coarse");
  }
  pvg::IllustrationOptions options;
  if (const auto pixel = parsed.Number("pixel"))
  {
    if (!(*pixel >= 1.0 / 4096 && *pixel <= 0.5))
    {
      throw pvg::InputError("option --pixel needs a size from 1/4096 to 0.5 of the model's size");
    }
    options.Section.PixelSize = *pixel;
  }
  options.Coarse = level == "coarse";
  parsed.CheckOutputs({ { "section", pvg::cli::OutputKind::Png },
                        { "png", pvg::cli::OutputKind::Png },
                        { "labels", pvg::cli::OutputKind::Png },
                        { "source-map", pvg::cli::OutputKind::Volume },
                        { "report", pvg::cli::OutputKind::Json } });
  const auto sourceMapPath = parsed.Value("source-map");
  if (sourceMapPath && std::filesystem::path(*sourceMapPath).extension() != ".vti")
  {
    throw pvg::InputError("option --source-map writes VTK XML image data: its name ends in .vti");
  }
  const auto piecesDir = parsed.Value("pieces");
  if (piecesDir && std::filesystem::exists(*piecesDir) &&
      !std::filesystem::is_directory(*piecesDir))
  {
    throw pvg::InputError("option --pieces: '" + *piecesDir + "' is a file, not a folder");
  }
  if (piecesDir && !std::filesystem::path(*piecesDir).parent_path().empty() &&
      !std::filesystem::is_directory(std::filesystem::path(*piecesDir).parent_path()))
  {
    throw pvg::InputError("option --pieces: the folder above '" + *piecesDir + "' does not exist");
  }
  if (parsed.Has("png"))
  {
    pvg::cli::RequireDisplay(); // before the work, not after it
  }
  std::map<std::string, std::unique_ptr<pvg::AtomicFile>> files;
  for (const char* option : { "section", "png", "labels", "source-map" })
  {
    if (const auto path = parsed.Value(option))
    {
      files[option] = std::make_unique<pvg::AtomicFile>(*path);
    }
  }

  auto start = std::chrono::steady_clock::now();
  const auto total = start;
  const pvg::Stroke stroke = pvg::ReadStrokeFile(*strokePath);
  const pvg::IllustrationModel model = pvg::ReadIllustrationModel(modelPath);
  const double readSeconds = Since(start);
  bool labelled = false;
  for (const pvg::IllustrationRegion& r : model.Regions)
  {
    labelled = labelled || !r.Texture.Labels.empty();
  }
  if (parsed.Has("labels") && !labelled)
  {
    throw pvg::InputError(modelPath + ": --labels needs a region with \"labels\" (none has)");
  }
  start = std::chrono::steady_clock::now();
  pvg::cli::ProgressBar progress("illustrate");
  options.Progress = [&progress](double fraction) {
    progress.Update(fraction);
    return true;
  };
  const pvg::PreparedIllustration prepared(model, options);
  const double prepareSeconds = Since(start);
  const pvg::IllustrationCut cut = pvg::CutIllustration(prepared, stroke, *strokePath);
  progress.Done();
  const pvg::IllustrationSection& s = cut.Section;

  nlohmann::json report;
  report["model"] = modelPath;
  report["stroke"] = *strokePath;
  report["model_bytes_on_disk"] = model.BytesOnDisk;
  report["section_size"] = { s.Width, s.Height };
  report["level"] = level;
  report["pixel_size"] = options.Section.PixelSize;
  report["pixel_world"] = cut.Grid->PixelWorld() * (1 << s.Level);
  report["model_size"] = cut.Grid->ModelSize();
  nlohmann::json regions = nlohmann::json::array();
  for (std::size_t r = 0; r < model.Regions.size(); ++r)
  {
    const pvg::RegionSectionReport& rr = s.Reports[r];
    const auto& ready = prepared.At(r);
    nlohmann::json j;
    j["name"] = rr.Name;
    j["type"] = pvg::TextureTypeName(rr.Type);
    j["pixels"] = rr.Pixels;
    j["seconds"] = rr.Seconds;
    j["seconds_per_level"] = rr.LevelSeconds;
    j["depth_field_sampling_seconds"] = rr.FieldSeconds;
    j["exhaustive_searches"] = rr.ExhaustiveSearches;
    j["seed"] = std::to_string(rr.Seed);
    j["analysis_seconds"] = ready.AnalysisSeconds;
    j["depth_field_solve_seconds"] = ready.FieldSeconds;
    if (ready.Flow)
    {
      j["flow_method"] = ready.Flow->Method();
      j["flow_guidance_seconds"] = rr.GuidanceSeconds;
      j["singular_flow_pixels"] = rr.SingularPixels;
    }
    if (!rr.Note.empty())
    {
      j["note"] = rr.Note;
    }
    regions.push_back(j);
  }
  report["regions"] = regions;
  nlohmann::json pieces = nlohmann::json::array();
  for (const pvg::CutPiece& piece : cut.Cut.Pieces)
  {
    pieces.push_back({ { "region", model.Regions[piece.Source].Name },
                       { "side", piece.Side },
                       { "volume", piece.Volume },
                       { "cap_triangles", piece.Solid.NumberOfCapTriangles() } });
  }
  report["pieces"] = pieces;
  if (parsed.Has("quality"))
  {
    report["quality"] = Quality(prepared, cut);
  }

  // Everything computed: only now is anything written (all through the transaction).
  start = std::chrono::steady_clock::now();
  if (files.count("section"))
  {
    pvg::cli::WriteSectionPNG(s, *files["section"]);
  }
  if (files.count("labels"))
  {
    pvg::cli::WriteLabelsPNG(s, *files["labels"]);
  }
  if (files.count("source-map"))
  {
    pvg::cli::WriteSourceMap(s, cut.Grid->PixelWorld(), *files["source-map"]);
  }
  if (files.count("png"))
  {
    pvg::cli::WriteOpenedModelPNG(model, stroke, cut, *files["png"]);
  }
  if (piecesDir)
  {
    std::filesystem::create_directories(*piecesDir);
    for (std::size_t p = 0; p < cut.Cut.Pieces.size(); ++p)
    {
      vtkNew<vtkPolyData> data;
      pvg::CutResult single;
      single.Pieces.push_back(cut.Cut.Pieces[p]);
      single.SourceVolumes = cut.Cut.SourceVolumes;
      pvg::CutResultToPolyData(single, data);
      pvg::WriteMesh(
        (std::filesystem::path(*piecesDir) / ("piece-" + std::to_string(p) + ".vtp")).string(),
        data);
    }
  }
  report["timings_seconds"] = { { "read", readSeconds },    { "prepare", prepareSeconds },
                                { "cut", cut.CutSeconds },  { "grid", cut.GridSeconds },
                                { "synthesis", s.Seconds }, { "write", Since(start) },
                                { "total", Since(total) } };
  if (const auto reportPath = parsed.Value("report"))
  {
    pvg::WriteTextFile(*reportPath, report.dump(2) + "\n");
  }
  std::cout << "section " << s.Width << "x" << s.Height << " (" << level << "), "
            << cut.Cut.Pieces.size() << " piece(s); cut " << cut.CutSeconds << " s, synthesis "
            << s.Seconds << " s\n";
  return pvg::cli::ExitSuccess;
}

const pvg::cli::Registration IllustrateRegistration(
  { "illustrate", "cut a volumetric illustration model and synthesize its section", Usage,
    Illustrate });
}
