// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// pvg catch: Owada's volume catcher in batch. A stroke (with the camera of the view it was
// drawn over, e.g. from `pvg render --camera-out`) in; a mask, a surface and a report out.
#include "pvgAtomicFile.h"
#include "pvgCommand.h"
#include "pvgCommandLine.h"
#include "pvgError.h"
#include "pvgFilterError.h"
#include "pvgJsonFormats.h"
#include "pvgMeshIO.h"
#include "pvgPatientSpace.h"
#include "pvgProgressBar.h"
#include "pvgTransferFunctionPresetFile.h"
#include "pvgVolumeCatcher.h"
#include "pvgVolumeIO.h"
#include "vtkPVGStroke.h"
#include "vtkPVGTransferFunctionPreset.h"
#include "vtkPVGVolumeCatcher.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <nlohmann/json.hpp>

#include <iostream>
#include <sstream>

namespace
{
// Defaults and format lists come from the catcher's options and Core: written once, there.
const std::string Usage = std::string() +
  "usage: pvg catch VOLUME --stroke STROKE.json [--add STROKE.json ...] [--subtract STROKE.json "
  "...]\n"
  "                 [--tf PRESET] [--q Q|auto] [--mask OUT.nii.gz] [--surface OUT.vtp]\n" +
  "                 [--space lps|ras|data] [--report REPORT.json] [--keep-holes]\n"
  "                 [--no-peel]\n\n"
  "Segments the region a stroke traces on a volume rendering (Owada's volume catcher):\n"
  "the stroke's depth is found from the data, constraints are placed on either side of it,\n"
  "and constrained statistical region merging returns the region inside it.\n\n"
  "  --stroke FILE     the stroke (PVG stroke JSON, with its camera); inside is the inside of a\n"
  "                    closed stroke, or the right-hand side of an open one\n"
  "  --add FILE        a correction stroke adding to the result (repeatable, in order)\n"
  "  --subtract FILE   a correction stroke removing from the result (repeatable)\n"
  "  --tf PRESET       the transfer function of the view the stroke was drawn on (a ParaView\n"
  "                    preset file or a shipped name); default: as `pvg render` chooses\n"
  "  --q Q|auto        SRM's complexity (default " +
  pvg::cli::DefaultText(pvg::CatcherOptions{}.Q) +
  "; auto: chosen per stroke, 6x slower)\n"
  "  --mask FILE       the label mask (.nii.gz, .nii, .nrrd, .mha, .vti), with VOLUME's header\n"
  "  --surface FILE    the region's surface (" +
  pvg::MeshExtensionList() +
  ")\n"
  "  --space SPACE     the surface's frame: lps (default: VOLUME's patient frame, as 3D Slicer\n"
  "                    and ITK-SNAP read meshes), ras, or data (origin + index x spacing)\n"
  "  --report FILE     JSON: voxels, volume_mm3, volume_ml, bounds, path_points, q, timings_ms\n"
  "  --keep-holes      the raw region (tissue only); by default it is made solid: enclosed\n"
  "                    holes filled, gaps narrower than the stroke's error margin closed,\n"
  "                    and the dark layer at its boundary (within the margin) peeled\n"
  "  --no-peel         solid, but the dark boundary layer (CSF, skull) kept\n\n"
  "Prints the report's figures on stdout. Bad input exits 2 with one line; nothing is written.\n";

struct Step
{
  std::string File;
  int Mode;
};

vtkSmartPointer<vtkPVGStroke> LoadStroke(const std::string& path)
{
  auto stroke = vtkSmartPointer<vtkPVGStroke>::New();
  stroke->SetStroke(pvg::ReadStrokeFile(path));
  return stroke;
}

nlohmann::json MaskBounds(vtkImageData* mask)
{
  int extent[6];
  mask->GetExtent(extent);
  int lo[3] = { extent[1], extent[3], extent[5] }, hi[3] = { extent[0], extent[2], extent[4] };
  vtkDataArray* labels = mask->GetPointData()->GetScalars();
  const int nx = extent[1] - extent[0] + 1, ny = extent[3] - extent[2] + 1;
  for (vtkIdType id = 0; labels && id < labels->GetNumberOfTuples(); ++id)
  {
    if (labels->GetComponent(id, 0) != 0)
    {
      const int ijk[3] = { int(id % nx), int((id / nx) % ny), int(id / (vtkIdType(nx) * ny)) };
      for (int a = 0; a < 3; ++a)
      {
        lo[a] = std::min(lo[a], ijk[a] + extent[2 * a]);
        hi[a] = std::max(hi[a], ijk[a] + extent[2 * a]);
      }
    }
  }
  if (lo[0] > hi[0])
  {
    return nullptr;
  }
  double origin[3], spacing[3];
  mask->GetOrigin(origin);
  mask->GetSpacing(spacing);
  nlohmann::json box;
  box["index_min"] = { lo[0], lo[1], lo[2] };
  box["index_max"] = { hi[0], hi[1], hi[2] };
  box["world_min"] = { origin[0] + lo[0] * spacing[0], origin[1] + lo[1] * spacing[1],
                       origin[2] + lo[2] * spacing[2] };
  box["world_max"] = { origin[0] + hi[0] * spacing[0], origin[1] + hi[1] * spacing[1],
                       origin[2] + hi[2] * spacing[2] };
  return box;
}

int Catch(const pvg::cli::Arguments& args)
{
  const pvg::cli::ParsedArguments parsed(
    args, { "stroke", "add", "subtract", "tf", "q", "mask", "surface", "space", "report" },
    { "keep-holes", "no-peel" });
  parsed.ExpectPositionals(1, 1, "VOLUME (see 'pvg catch --help')");
  // Outputs checked before any work: kinds, folders, and never an input (issue 9).
  parsed.CheckOutputs({ { "mask", pvg::cli::OutputKind::Volume },
                        { "surface", pvg::cli::OutputKind::Mesh },
                        { "report", pvg::cli::OutputKind::Json } });
  if (!parsed.Has("stroke"))
  {
    throw pvg::InputError("missing --stroke STROKE.json");
  }
  if (parsed.Values("stroke").size() > 1)
  {
    throw pvg::InputError("give one --stroke; further strokes are --add or --subtract");
  }
  double q = pvg::CatcherOptions{}.Q;
  if (const auto value = parsed.Value("q"))
  {
    q = *value == "auto" ? 0.0 : parsed.Number("q").value();
    if (*value != "auto" && !(q > 0.0))
    {
      throw pvg::InputError("option --q needs a positive number or 'auto'");
    }
  }
  // Check output names before the work, so a typo costs nothing.
  const auto maskPath = parsed.Value("mask");
  const auto surfacePath = parsed.Value("surface");
  const auto reportPath = parsed.Value("report");
  if (maskPath && !pvg::IsVolumePath(*maskPath))
  {
    throw pvg::InputError(*maskPath +
                          ": not a volume format PVG writes (.nii.gz, .nii, .nrrd, .mha, .vti)");
  }
  if (surfacePath && !pvg::IsMeshPath(*surfacePath))
  {
    throw pvg::InputError(*surfacePath + ": not a mesh format PVG writes (" +
                          pvg::MeshExtensionList() + ")");
  }
  const pvg::MeshSpace space =
    parsed.Value("space") ? pvg::ParseMeshSpace(*parsed.Value("space")) : pvg::DefaultMeshSpace;

  // Strokes in order: the first replaces, then --add and --subtract as given on the line.
  std::vector<Step> steps{ { *parsed.Value("stroke"), vtkPVGVolumeCatcher::REPLACE } };
  for (std::size_t i = 0; i < args.size(); ++i)
  {
    if ((args[i] == "--add" || args[i] == "--subtract") && i + 1 < args.size())
    {
      steps.push_back(
        { args[i + 1],
          args[i] == "--add" ? vtkPVGVolumeCatcher::ADD : vtkPVGVolumeCatcher::SUBTRACT });
    }
    else if (args[i].rfind("--add=", 0) == 0 || args[i].rfind("--subtract=", 0) == 0)
    {
      const auto eq = args[i].find('=');
      steps.push_back(
        { args[i].substr(eq + 1),
          args[i][2] == 'a' ? vtkPVGVolumeCatcher::ADD : vtkPVGVolumeCatcher::SUBTRACT });
    }
  }
  std::vector<vtkSmartPointer<vtkPVGStroke>> strokes;
  for (const Step& step : steps)
  {
    strokes.push_back(LoadStroke(step.File));
  }
  vtkSmartPointer<vtkPVGTransferFunctionPreset> preset;
  if (const auto name = parsed.Value("tf"))
  {
    preset = vtkSmartPointer<vtkPVGTransferFunctionPreset>::New();
    if (!preset->Load(name->c_str()))
    {
      throw pvg::InputError(preset->GetErrorMessage());
    }
  }
  const std::string volumePath = parsed.Positionals()[0];
  vtkSmartPointer<vtkImageData> volume = pvg::ReadVolume(volumePath);
  if (!preset)
  {
    // The view `pvg render` shows by default: the person traced that.
    double range[2];
    volume->GetPointData()->GetScalars()->GetRange(range, 0);
    preset = vtkSmartPointer<vtkPVGTransferFunctionPreset>::New();
    preset->Load(pvg::DefaultPresetName(range, volume->GetNumberOfScalarComponents()).c_str());
  }

  nlohmann::json report;
  report["volume"] = volumePath;
  report["strokes"] = nlohmann::json::array();
  nlohmann::json timings = nlohmann::json::array();
  vtkSmartPointer<vtkImageData> current;
  vtkSmartPointer<vtkPolyData> surface;
  vtkNew<vtkPVGVolumeCatcher> catcher;
  pvg::cli::ProgressBar progress("catch");
  progress.Watch(catcher);
  pvg::FilterErrorObserver errors(catcher); // VTK's convention: the catcher raises ErrorEvent
  for (std::size_t k = 0; k < steps.size(); ++k)
  {
    catcher->SetInputData(volume);
    catcher->SetStroke(strokes[k]);
    catcher->SetPreset(preset);
    catcher->SetQ(q);
    catcher->SetMode(steps[k].Mode);
    catcher->SetKeepHoles(parsed.Has("keep-holes"));
    catcher->SetPeelBoundary(!parsed.Has("no-peel"));
    catcher->SetCurrentMask(current);
    catcher->SetGenerateSurface(k + 1 == steps.size());
    catcher->Update();
    errors.ThrowIfError(steps[k].File);
    current = vtkSmartPointer<vtkImageData>::New();
    current->DeepCopy(catcher->GetMask());
    report["strokes"].push_back({ { "file", steps[k].File },
                                  { "mode",
                                    steps[k].Mode == 0     ? "replace"
                                      : steps[k].Mode == 1 ? "add"
                                                           : "subtract" },
                                  { "path_points", catcher->GetNumberOfPathPoints() },
                                  { "q", catcher->GetQUsed() },
                                  { "voxels", catcher->GetVoxelCount() } });
    timings.push_back(nlohmann::json::parse(catcher->GetTimingsJSON()));
  }
  progress.Done();
  surface = catcher->GetSurface();

  double spacing[3];
  volume->GetSpacing(spacing);
  const double voxelVolume = spacing[0] * spacing[1] * spacing[2];
  vtkIdType voxels = 0;
  vtkDataArray* labels = current->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < labels->GetNumberOfTuples(); ++i)
  {
    voxels += labels->GetComponent(i, 0) != 0;
  }
  report["voxels"] = voxels;
  report["volume_mm3"] = double(voxels) * voxelVolume;
  report["volume_ml"] = double(voxels) * voxelVolume / 1000.0;
  report["bounds"] = MaskBounds(current);
  report["path_points"] = catcher->GetNumberOfPathPoints();
  report["q"] = catcher->GetQUsed();
  report["surface_triangles"] = surface ? surface->GetNumberOfPolys() : 0;
  report["timings_ms"] = timings.size() == 1 ? timings[0] : timings;
  report["preset"] = preset->GetName();

  if (maskPath)
  {
    pvg::WriteVolume(*maskPath, current, volume);
  }
  if (surfacePath)
  {
    pvg::WriteMesh(*surfacePath, pvg::MeshToSpace(surface, volume, space));
  }
  if (reportPath)
  {
    pvg::WriteTextFile(*reportPath, report.dump(2) + "\n");
  }
  std::cout << "caught " << voxels << " voxels (" << report["volume_ml"].get<double>()
            << " mL) with Q " << catcher->GetQUsed() << " in "
            << (timings.back().contains("total") ? timings.back()["total"].get<double>() : 0.0)
            << " ms\n";
  return pvg::cli::ExitSuccess;
}

const pvg::cli::Registration CatchRegistration(
  { "catch", "segment the region a stroke traces on a rendering (volume catcher)", Usage, Catch });
}
