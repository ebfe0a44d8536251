// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// pvg synthesize: 2D texture synthesis in batch (PVG::TextureSynthesis). An exemplar image in
// (PNG or GIMP pattern); a synthesized texture, its timings and quality figures out.
#include "pvgAtomicFile.h"
#include "pvgCommand.h"
#include "pvgCommandLine.h"
#include "pvgError.h"
#include "pvgISIOutputs.h"
#include "pvgProgressBar.h"
#include "pvgDistortedSynthesis.h"
#include "pvgDistortionMeasure.h"
#include "pvgISIVTK.h"
#include "pvgSynthesisQuality.h"
#include "pvgSynthesisVTK.h"
#include "pvgTextureSynthesis.h"
#include "vtkPVGTextureSynthesis.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnsignedShortArray.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace
{
const char* Usage =
  "usage: pvg synthesize EXEMPLAR.(png|pat) --size WxH [--method pixel|patch] [--seed N]\n"
  "                      [--curves CURVES.json | --field FIELD.json] [--patch-size N]\n"
  "                      [--level coarse|fine] [--k K] [--png OUT.png] [--points OUT.vtp]\n"
  "                      [--compare OUT.png] [--report REPORT.json] [--quality]\n\n"
  "Synthesizes a texture that looks like the exemplar. EXEMPLAR may be gimp:Wood/wood2.pat (an\n"
  "installed GIMP pattern). Every output sample is a copy of an exemplar pixel; the same\n"
  "exemplar, size and seed always give the same result.\n\n"
  "--method pixel (default): Wei & Levoy's pixel-based synthesis (a three-level Gaussian\n"
  "pyramid, 3x3 neighbourhoods at the coarse level and 5x5 L-shaped ones above it, k-coherence).\n"
  "--method patch: patches on irregularly sampled images (the dissertation's appendix A):\n"
  "patches placed as in Graphcut Textures, distorted point by point into the field, stitched\n"
  "along graph-cut seams over their alpha shapes; no resampling. The PNG draws the points'\n"
  "alpha shape with per-point colour.\n\n"
  "  --size WxH        output size in pixels (required)\n"
  "  --seed N          seed (default 0)\n"
  "  --curves FILE     patch: the curvy field of two curves (CURVES.json, formats.md)\n"
  "  --field FILE      patch: a uniform or sampled scale and orientation field (FIELD.json)\n"
  "  --patch-size N    patch: exemplar pixels per patch side (default 32)\n"
  "  --level L         pixel: coarse, the coarse preview only (a quarter of the size); fine\n"
  "  --k K             pixel: k of the k-coherence candidate sets (default 4)\n"
  "  --png FILE        the synthesized texture\n"
  "  --points FILE     patch: the ISI (.vtp: points, Colors, SourcePixel, alpha-shape triangles)\n"
  "  --compare FILE    the exemplar and the result side by side (for documentation)\n"
  "  --report FILE     JSON: sizes, seed, seconds (per level, or per stage and patches placed\n"
  "                    and seam cost); with --quality the patch-coherence energy and the\n"
  "                    exemplar's leave-one-out energy, and with a field how closely the\n"
  "                    result follows it\n"
  "  --quality         also measure the energies (seconds: every 3rd patch position is "
  "evaluated)\n\n"
  "Prints the figures on stdout. Bad input exits 2 with one line; nothing is written.\n";

int ParseSeed(const std::string& text)
{
  try
  {
    std::size_t used = 0;
    const long long value = std::stoll(text, &used);
    if (used == text.size() && value >= 0 && value <= 4294967295LL)
    {
      return static_cast<int>(static_cast<unsigned int>(value));
    }
  }
  catch (const std::exception&)
  {
  }
  throw pvg::InputError("option --seed needs an integer from 0 to 4294967295, not '" + text + "'");
}

// The output as 8- or 16-bit pixels for vtkPNGWriter (the coarse level's blurred values rounded).
vtkSmartPointer<vtkImageData> PictureOf(vtkImageData* output, bool sixteenBit)
{
  vtkDataArray* colours = output->GetPointData()->GetScalars();
  auto picture = vtkSmartPointer<vtkImageData>::New();
  picture->SetDimensions(output->GetDimensions());
  vtkSmartPointer<vtkDataArray> pixels;
  if (sixteenBit)
  {
    pixels = vtkSmartPointer<vtkUnsignedShortArray>::New();
  }
  else
  {
    pixels = vtkSmartPointer<vtkUnsignedCharArray>::New();
  }
  pixels->SetNumberOfComponents(colours->GetNumberOfComponents());
  pixels->SetNumberOfTuples(colours->GetNumberOfTuples());
  const double top = sixteenBit ? 65535.0 : 255.0;
  for (vtkIdType i = 0; i < colours->GetNumberOfTuples(); ++i)
  {
    for (int j = 0; j < colours->GetNumberOfComponents(); ++j)
    {
      pixels->SetComponent(i, j, std::clamp(std::round(colours->GetComponent(i, j)), 0.0, top));
    }
  }
  picture->GetPointData()->SetScalars(pixels);
  return picture;
}

// The exemplar (left) and the result (right) on one white canvas, 8 px apart, tops aligned.
vtkSmartPointer<vtkImageData> SideBySide(vtkImageData* left, vtkImageData* right)
{
  int a[3], b[3];
  left->GetDimensions(a);
  right->GetDimensions(b);
  vtkDataArray* la = left->GetPointData()->GetScalars();
  vtkDataArray* ra = right->GetPointData()->GetScalars();
  const int c = ra->GetNumberOfComponents();
  const int gap = 8, w = a[0] + gap + b[0], h = std::max(a[1], b[1]);
  auto canvas = vtkSmartPointer<vtkImageData>::New();
  canvas->SetDimensions(w, h, 1);
  vtkSmartPointer<vtkDataArray> pixels;
  pixels.TakeReference(ra->NewInstance());
  pixels->SetNumberOfComponents(c);
  pixels->SetNumberOfTuples(static_cast<vtkIdType>(w) * h);
  const double white = ra->GetDataType() == VTK_UNSIGNED_CHAR ? 255.0 : 65535.0;
  for (int j = 0; j < c; ++j)
  {
    pixels->FillComponent(j, white); // white, and opaque where there is alpha
  }
  // VTK rows run bottom-up: align the tops.
  for (int y = 0; y < a[1]; ++y)
  {
    for (int x = 0; x < a[0]; ++x)
    {
      for (int j = 0; j < c; ++j)
      {
        pixels->SetComponent(static_cast<vtkIdType>(y + h - a[1]) * w + x, j,
                             la->GetComponent(y * a[0] + x, j));
      }
    }
  }
  for (int y = 0; y < b[1]; ++y)
  {
    for (int x = 0; x < b[0]; ++x)
    {
      for (int j = 0; j < c; ++j)
      {
        pixels->SetComponent(static_cast<vtkIdType>(y + h - b[1]) * w + a[0] + gap + x, j,
                             ra->GetComponent(y * b[0] + x, j));
      }
    }
  }
  canvas->GetPointData()->SetScalars(pixels);
  return canvas;
}

void WritePNG(vtkImageData* image, pvg::AtomicFile& file)
{
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName(file.TemporaryPath().c_str());
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    throw pvg::Error(file.Destination() + ": cannot write the PNG image");
  }
}

int SynthesizePatch(const pvg::cli::ParsedArguments& parsed, const std::string& exemplarPath,
                    int width, int height, int seed);

int Synthesize(const pvg::cli::Arguments& args)
{
  const pvg::cli::ParsedArguments parsed(args,
                                         { "size", "method", "seed", "level", "k", "png", "compare",
                                           "report", "curves", "field", "points", "patch-size" },
                                         { "quality" });
  parsed.ExpectPositionals(1, 1, "one EXEMPLAR image (see 'pvg synthesize --help')");
  const std::string exemplarPath = pvg::cli::ResolveExemplar(parsed.Positionals()[0]);
  const std::string method = parsed.Value("method").value_or("pixel");
  if (method != "pixel" && method != "patch")
  {
    throw pvg::InputError("unknown --method '" + method + "' (pixel or patch)");
  }
  const std::vector<std::string> patchOnly{ "curves", "field", "points", "patch-size" };
  const std::vector<std::string> pixelOnly{ "level", "k" };
  for (const std::string& option : method == "pixel" ? patchOnly : pixelOnly)
  {
    if (parsed.Has(option))
    {
      throw pvg::InputError("option --" + option + " belongs to --method " +
                            (method == "pixel" ? "patch" : "pixel"));
    }
  }
  const auto size = parsed.Size("size");
  if (!size)
  {
    throw pvg::InputError("option --size WxH is required");
  }
  if (size->first > 16384 || size->second > 16384)
  {
    throw pvg::InputError("option --size: at most 16384x16384");
  }
  const int seed = parsed.Value("seed") ? ParseSeed(*parsed.Value("seed")) : 0;
  if (method == "patch")
  {
    return SynthesizePatch(parsed, exemplarPath, size->first, size->second, seed);
  }
  const std::string level = parsed.Value("level").value_or("fine");
  if (level != "coarse" && level != "fine")
  {
    throw pvg::InputError("option --level is coarse or fine, not '" + level + "'");
  }
  if (parsed.Has("quality") && level == "coarse")
  {
    throw pvg::InputError("--quality measures the full-size result; leave out --level coarse");
  }
  int k = 4;
  if (const auto value = parsed.Number("k"))
  {
    if (*value < 1 || *value > 32 || *value != std::floor(*value))
    {
      throw pvg::InputError("option --k needs an integer from 1 to 32");
    }
    k = static_cast<int>(*value);
  }
  const auto pngPath = parsed.Value("png");
  const auto reportPath = parsed.Value("report");
  const auto comparePath = parsed.Value("compare");
  // Check where the outputs go before the work (a wrong extension, a missing folder or an
  // output that is an input is refused here); pvg's transaction commits them all or none.
  parsed.CheckOutputs({ { "png", pvg::cli::OutputKind::Png },
                        { "compare", pvg::cli::OutputKind::Png },
                        { "report", pvg::cli::OutputKind::Json } });
  std::unique_ptr<pvg::AtomicFile> png =
    pngPath ? std::make_unique<pvg::AtomicFile>(*pngPath) : nullptr;
  std::unique_ptr<pvg::AtomicFile> compare =
    comparePath ? std::make_unique<pvg::AtomicFile>(*comparePath) : nullptr;

  const vtkSmartPointer<vtkImageData> exemplar = pvg::ReadExemplarImage(exemplarPath);
  vtkNew<vtkPVGTextureSynthesis> synthesis;
  synthesis->SetInputData(exemplar);
  synthesis->SetOutputSize(size->first, size->second);
  synthesis->SetSeed(static_cast<unsigned int>(seed));
  synthesis->SetCoherenceK(k);
  synthesis->SetFinestLevel(level == "coarse" ? synthesis->GetLevels() - 1 : 0);
  synthesis->GlobalWarningDisplayOff(); // its error comes back as the one line below
  pvg::cli::ProgressBar progress("synthesize");
  progress.Watch(synthesis);
  const auto start = std::chrono::steady_clock::now();
  synthesis->Update();
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  progress.Done();
  synthesis->GlobalWarningDisplayOn();
  if (std::string(synthesis->GetErrorMessage()) != "")
  {
    throw pvg::InputError(exemplarPath + ": " + synthesis->GetErrorMessage());
  }
  vtkImageData* output = synthesis->GetOutput();
  int dims[3];
  output->GetDimensions(dims);
  int exemplarDims[3];
  exemplar->GetDimensions(exemplarDims);
  const int outLevel = level == "coarse" ? synthesis->GetLevels() - 1 : 0;
  int rw = 0, rh = 0;
  pvg::LevelSize(exemplarDims[0], exemplarDims[1], outLevel, rw, rh);
  auto* sourceMap = vtkIntArray::SafeDownCast(output->GetPointData()->GetArray("SourceMap"));
  std::vector<int> source(static_cast<std::size_t>(dims[0]) * dims[1]);
  for (std::size_t i = 0; i < source.size(); ++i)
  {
    source[i] = sourceMap->GetTypedComponent(static_cast<vtkIdType>(i), 1) * rw +
      sourceMap->GetTypedComponent(static_cast<vtkIdType>(i), 0);
  }
  const pvg::VerbatimCopy copy = pvg::LargestVerbatimCopy(source, dims[0], dims[1], rw);

  nlohmann::json figures;
  figures["exemplar"] = exemplarPath;
  figures["exemplar_size"] = { exemplarDims[0], exemplarDims[1] };
  figures["size"] = { dims[0], dims[1] };
  figures["method"] = method;
  figures["seed"] = seed;
  figures["k"] = k;
  figures["level"] = level;
  vtkDataArray* levelSeconds = output->GetFieldData()->GetArray("LevelSeconds");
  nlohmann::json perLevel = nlohmann::json::array();
  for (vtkIdType i = 0; i < levelSeconds->GetNumberOfTuples(); ++i)
  {
    perLevel.push_back(levelSeconds->GetTuple1(i));
  }
  figures["seconds_per_level"] = perLevel;
  figures["seconds"] = seconds;
  figures["exhaustive_searches"] =
    output->GetFieldData()->GetArray("ExhaustiveSearches")->GetTuple1(0);
  figures["largest_copy_pixels"] = copy.Pixels;
  figures["largest_copy_share"] = static_cast<double>(copy.Pixels) / (static_cast<double>(rw) * rh);
  if (parsed.Has("quality"))
  {
    const pvg::SynthesisImage result = pvg::SynthesisImageFromVTK(output, "the result");
    const pvg::SynthesisImage reference = pvg::SynthesisImageFromVTK(exemplar, exemplarPath);
    figures["energy_stride"] = 3;
    figures["energy"] = pvg::PatchCoherenceEnergy(result, reference, 3);
    figures["leave_one_out_energy"] = pvg::LeaveOneOutEnergy(reference, 3);
  }

  const bool sixteenBit =
    exemplar->GetPointData()->GetScalars()->GetDataType() != VTK_UNSIGNED_CHAR;
  const vtkSmartPointer<vtkImageData> picture = PictureOf(output, sixteenBit);
  if (png)
  {
    WritePNG(picture, *png);
  }
  if (compare)
  {
    WritePNG(SideBySide(PictureOf(exemplar, sixteenBit), picture), *compare);
  }
  if (reportPath)
  {
    pvg::WriteTextFile(*reportPath, figures.dump(2) + "\n"); // atomic, in the transaction
  }
  if (png)
  {
    png->Commit();
  }
  if (compare)
  {
    compare->Commit();
  }
  std::cout << figures.dump(2) << "\n";
  return pvg::cli::ExitSuccess;
}

// --method patch: distorted synthesis on ISIs (PVG::DistortedSynthesis).
int SynthesizePatch(const pvg::cli::ParsedArguments& parsed, const std::string& exemplarPath,
                    int width, int height, int seed)
{
  if (parsed.Has("curves") && parsed.Has("field"))
  {
    throw pvg::InputError("give --curves or --field, not both");
  }
  pvg::DistortedSynthesisOptions options;
  if (const auto value = parsed.Number("patch-size"))
  {
    if (*value < 4 || *value > 512 || *value != std::floor(*value))
    {
      throw pvg::InputError("option --patch-size needs an integer from 4 to 512");
    }
    options.PatchSize = static_cast<int>(*value);
  }
  const auto pointsPath = parsed.Value("points");
  if (pointsPath && (pointsPath->size() < 4 || pointsPath->substr(pointsPath->size() - 4) != ".vtp"))
  {
    throw pvg::InputError("option --points writes a .vtp file, not '" + *pointsPath + "'");
  }
  parsed.CheckOutputs({ { "png", pvg::cli::OutputKind::Png },
                        { "compare", pvg::cli::OutputKind::Png },
                        { "report", pvg::cli::OutputKind::Json },
                        { "points", pvg::cli::OutputKind::Mesh } });
  auto fileFor = [&](const char* option) {
    const auto path = parsed.Value(option);
    return path ? std::make_unique<pvg::AtomicFile>(*path) : nullptr;
  };
  std::unique_ptr<pvg::AtomicFile> png = fileFor("png"), compare = fileFor("compare"),
                                   points = fileFor("points");
  const auto reportPath = parsed.Value("report");

  const vtkSmartPointer<vtkImageData> exemplar = pvg::ReadExemplarImage(exemplarPath);
  int exemplarDims[3];
  exemplar->GetDimensions(exemplarDims);
  const pvg::ISI isi = pvg::ISIFromVTKImage(exemplar, exemplarPath);
  std::unique_ptr<pvg::DistortionField> field;
  std::string fieldKind = "none";
  std::vector<double> pinnedLevel; // the kiwi constraint's level per output pixel
  if (const auto curves = parsed.Value("curves"))
  {
    const pvg::CurvesSpec spec = pvg::ParseCurvesSpec(pvg::ReadTextFile(*curves), *curves);
    field = pvg::MakeCurvesField(spec, *curves, width, height, exemplarDims[1], pinnedLevel);
    fieldKind = spec.PinnedRows ? "curves, rows pinned" : "curves";
  }
  else if (const auto given = parsed.Value("field"))
  {
    field = pvg::ParseFieldJson(pvg::ReadTextFile(*given), *given, width, height);
    fieldKind = "field";
  }
  options.Width = width;
  options.Height = height;
  options.Seed = static_cast<std::uint64_t>(static_cast<unsigned int>(seed));
  options.Field = field.get();
  options.TargetLevel = pinnedLevel.empty() ? nullptr : &pinnedLevel;
  const double maxScale = field ? field->MaxScale() : 1.0;
  // About one covering patch per (patch size x 3/4 x scale)^2 of output, and a quarter more.
  const double patchArea = std::pow(0.75 * options.PatchSize, 2.0);
  const double expected = 1.25 * width * height / patchArea + 1.0;
  pvg::cli::ProgressBar progress("synthesize");
  options.PatchDone = [&](const pvg::ISI&, int placed) {
    progress.Update(std::min(0.95, placed / expected));
    return true;
  };
  const auto start = std::chrono::steady_clock::now();
  const pvg::DistortedSynthesisResult result =
    pvg::SynthesizeDistorted(isi, exemplarDims[0], exemplarDims[1], options);
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  progress.Done();
  const pvg::ISIRaster raster =
    pvg::RasterizeISI(result.Output, result.Triangles, width, height, 255.0f);

  nlohmann::json figures;
  figures["exemplar"] = exemplarPath;
  figures["exemplar_size"] = { exemplarDims[0], exemplarDims[1] };
  figures["size"] = { width, height };
  figures["method"] = "patch";
  figures["seed"] = seed;
  figures["field"] = fieldKind;
  figures["field_max_scale"] = maxScale;
  figures["patch_size"] = std::min({ options.PatchSize, exemplarDims[0], exemplarDims[1] });
  figures["alpha"] = result.Alpha;
  figures["points"] = result.Output.Size();
  figures["patches_placed"] = result.CoveringPatches + result.RefinementPatches;
  figures["covering_patches"] = result.CoveringPatches;
  figures["refinement_patches"] = result.RefinementPatches;
  figures["seam_cost"] = result.SeamCost;
  figures["graph_cuts"] = { { "total", result.Cuts }, { "dual_shortest_path", result.DualCuts } };
  figures["seam_nodes_left"] = result.Seams.size();
  figures["covered_fraction"] = result.CoveredFraction;
  figures["seconds"] = seconds;
  figures["seconds_per_stage"] = { { "distort", result.DistortSeconds },
                                   { "match", result.MatchSeconds },
                                   { "stitch", result.StitchSeconds },
                                   { "merge", result.MergeSeconds },
                                   { "shape", result.ShapeSeconds } };
  if (parsed.Has("quality"))
  {
    // Both images in VTK's row order, as the pixel method measures them.
    const pvg::SynthesisImage image =
      pvg::SynthesisImageFromVTK(pvg::ImageToVTK(raster.Image), "the result");
    std::vector<int> source(raster.Covered.size());
    for (int y = 0; y < height; ++y)
    {
      for (int x = 0; x < width; ++x)
      {
        source[static_cast<std::size_t>(height - 1 - y) * width + x] =
          raster.Covered[static_cast<std::size_t>(y) * width + x] ? 0 : -1;
      }
    }
    const pvg::SynthesisImage reference = pvg::SynthesisImageFromVTK(exemplar, exemplarPath);
    figures["energy_stride"] = 3;
    figures["energy"] = pvg::PatchCoherenceEnergy(image, reference, 3, &source);
    figures["leave_one_out_energy"] = pvg::LeaveOneOutEnergy(reference, 3);
    const pvg::UniformField identity;
    const pvg::DistortionField& followed = field ? *field : static_cast<const pvg::DistortionField&>(identity);
    const pvg::DistortionAgreement agreement =
      pvg::MeasureDistortion(result.Output, result.Alpha, followed, width, height);
    figures["field_agreement"] = { { "fraction_within_10_percent_10_degrees", agreement.Fraction },
                                   { "median_scale_error", agreement.MedianScaleError },
                                   { "median_angle_error_degrees", agreement.MedianAngleError },
                                   { "points_measured", agreement.Measured } };
  }
  if (png)
  {
    pvg::cli::WriteISIPicture(raster.Image, *png);
  }
  if (compare)
  {
    const vtkSmartPointer<vtkImageData> picture = pvg::ImageToVTK(raster.Image);
    const vtkSmartPointer<vtkImageData> left = PictureOf(exemplar, false);
    if (left->GetPointData()->GetScalars()->GetNumberOfComponents() !=
        picture->GetPointData()->GetScalars()->GetNumberOfComponents())
    {
      throw pvg::InputError("--compare: the exemplar and the result differ in channels");
    }
    WritePNG(SideBySide(left, picture), *compare);
  }
  if (points)
  {
    pvg::cli::WriteISIPoints(result.Output, result.Triangles, *points);
  }
  if (reportPath)
  {
    pvg::WriteTextFile(*reportPath, figures.dump(2) + "\n");
  }
  for (auto* file : { png.get(), compare.get(), points.get() })
  {
    if (file)
    {
      file->Commit();
    }
  }
  std::cout << figures.dump(2) << "\n";
  return pvg::cli::ExitSuccess;
}

const pvg::cli::Registration registration(
  { "synthesize",
    "synthesize a texture like an exemplar image (pixel-based, or patches on ISIs with a field)",
    Usage,
    Synthesize });
}
