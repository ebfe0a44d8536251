// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// pvg sketch: replays a sketch script (Owada's volumetric sketch modeler, dissertation chapter
// 3) on a voxel model and writes its surface, its voxels and a report.
#include "pvgAtomicFile.h"
#include "pvgCommand.h"
#include "pvgCommandLine.h"
#include "pvgError.h"
#include "pvgJsonFormats.h"
#include "pvgMeshIO.h"
#include "pvgMeshTopology.h"
#include "pvgOffscreenPicture.h"
#include "pvgSketchModel.h"
#include "pvgSketchScript.h"
#include "pvgVolumeIO.h"
#include "vtkPVGSketchModel.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkWindowedSincPolyDataFilter.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <iostream>
#include <optional>

namespace
{
// The mesh formats come from Core (pvg::MeshExtensionList): written once, there.
const std::string Usage = std::string() +
  "usage: pvg sketch SCRIPT.json [--surface OUT.MESH] [--volume OUT.vti]\n"
  "                  [--report REPORT.json] [--png OUT.png [--camera CAMERA.json]] [--smooth N]\n\n"
  "Replays a sketch script on a voxel model spanning [-1, 1]^3 (Owada's volumetric sketch\n"
  "modeler): {\"size\":256, \"operations\":[{\"op\":\"create\",\"strokes\":[STROKE,...]},\n"
  "{\"op\":\"extrude\",\"contour\":STROKE,\"silhouette\":STROKE}, "
  "{\"op\":\"sweep\",\"contours\":[...],\n"
  "\"path\":STROKE}, {\"op\":\"cut\",\"stroke\":STROKE}, "
  "{\"op\":\"deactivate\",\"stroke\":STROKE},\n"
  "{\"op\":\"reactivate\"}, {\"op\":\"undo\"}, {\"op\":\"redo\"}, {\"op\":\"new\"}]}; every stroke "
  "carries\n"
  "its camera. An extrude whose silhouette is closed around the contour is a loop extrusion.\n\n"
  "  --surface FILE   the surface of the active voxels (" +
  pvg::MeshExtensionList() +
  ")\n"
  "  --volume FILE    the voxels (0 empty, 1 active, 2 deactivated; .vti, .nii.gz, .mha, ...)\n"
  "  --report FILE    JSON: per operation its time (including the surface update) and voxels\n"
  "                   changed; the final surface's components, Euler characteristic, closed\n"
  "  --png FILE       a picture of the final model from the last stroke's camera (needs X);\n"
  "                   deactivated parts are shown translucent\n"
  "  --camera FILE    the camera JSON for --png instead\n"
  "  --smooth N       windowed-sinc smoothing iterations for --surface and --png (default 0)\n\n"
  "Prints one line per operation. Bad input (a stroke that misses the model, a self-crossing\n"
  "contour, an extrusion with no surface under it) exits 2 with one line; nothing is written.\n";

double Since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
    .count();
}

const pvg::Camera* LastCamera(const pvg::SketchScript& script)
{
  for (auto op = script.Operations.rbegin(); op != script.Operations.rend(); ++op)
  {
    if (!op->Strokes.empty())
    {
      return &op->Strokes.front().Camera;
    }
    if (!op->First.Points.empty())
    {
      return &op->First.Camera;
    }
  }
  return nullptr;
}

void WritePicture(const std::string& path, vtkPolyData* surface, vtkPolyData* hidden,
                  const pvg::Camera& camera)
{
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);
  auto add = [&](vtkPolyData* mesh, double opacity) {
    if (!mesh || mesh->GetNumberOfPolys() == 0)
    {
      return;
    }
    // The model's own normals (from its smoothed field) where the mesh has them; otherwise
    // (after --smooth moved the points) averaged from the triangles.
    vtkNew<vtkPolyDataNormals> normals;
    normals->SetInputData(mesh);
    normals->SplittingOff();
    vtkNew<vtkPolyDataMapper> mapper;
    if (mesh->GetPointData()->GetNormals())
    {
      mapper->SetInputData(mesh);
    }
    else
    {
      mapper->SetInputConnection(normals->GetOutputPort());
    }
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(0.93, 0.86, 0.72);
    actor->GetProperty()->SetOpacity(opacity);
    actor->GetProperty()->SetSpecular(0.2);
    renderer->AddActor(actor);
  };
  add(surface, 1.0);
  add(hidden, 0.25);
  pvg::ApplyCamera(camera, renderer->GetActiveCamera());
  renderer->ResetCameraClippingRange();
  pvg::cli::WritePicture(renderer, camera.WindowSize[0], camera.WindowSize[1], path);
}

int Sketch(const pvg::cli::Arguments& args)
{
  const pvg::cli::ParsedArguments parsed(
    args, { "surface", "volume", "report", "png", "camera", "smooth" }, {});
  parsed.ExpectPositionals(1, 1, "SCRIPT.json (see 'pvg sketch --help')");
  // Outputs checked before any work: kinds, folders, and never an input (issue 9).
  parsed.CheckOutputs({ { "surface", pvg::cli::OutputKind::Mesh },
                        { "volume", pvg::cli::OutputKind::Volume },
                        { "report", pvg::cli::OutputKind::Json },
                        { "png", pvg::cli::OutputKind::Png } });
  const auto surfacePath = parsed.Value("surface");
  const auto volumePath = parsed.Value("volume");
  const auto reportPath = parsed.Value("report");
  const auto pngPath = parsed.Value("png");
  if (pngPath)
  {
    pvg::cli::RequireDisplay(); // before the work, not after it
  }
  int smooth = 0;
  if (parsed.Has("smooth"))
  {
    const double n = parsed.Number("smooth").value();
    if (!(n >= 0.0 && n <= 200.0) || n != int(n))
    {
      throw pvg::InputError("option --smooth needs a whole number of iterations in [0, 200]");
    }
    smooth = int(n);
  }
  if (surfacePath && !pvg::IsMeshPath(*surfacePath))
  {
    throw pvg::InputError(*surfacePath + ": not a mesh format PVG writes (" +
                          pvg::MeshExtensionList() + ")");
  }
  if (volumePath && !pvg::IsVolumePath(*volumePath))
  {
    throw pvg::InputError(*volumePath +
                          ": not a volume format PVG writes (.vti, .nii.gz, .nii, .nrrd, .mha)");
  }
  std::optional<pvg::Camera> pictureCamera;
  if (const auto cameraPath = parsed.Value("camera"))
  {
    pictureCamera = pvg::ReadCameraFile(*cameraPath);
  }
  const std::string scriptPath = parsed.Positionals()[0];
  const pvg::SketchScript script = pvg::ReadSketchScript(scriptPath);

  vtkNew<vtkPVGSketchModel> holder;
  if (!holder->Initialize(script.Size))
  {
    throw pvg::InputError(scriptPath + ": " + holder->GetErrorMessage());
  }
  pvg::SketchModel& model = holder->GetModel();
  model.Surface();
  nlohmann::json operations = nlohmann::json::array();
  for (std::size_t i = 0; i < script.Operations.size(); ++i)
  {
    const pvg::SketchOperation& op = script.Operations[i];
    const auto start = std::chrono::steady_clock::now();
    pvg::SketchOutcome outcome;
    try
    {
      outcome = pvg::RunSketchOperation(model, op);
    }
    catch (const pvg::InputError& error)
    {
      throw pvg::InputError(scriptPath + ": operations[" + std::to_string(i) + "] (" + op.Op +
                            "): " + error.what());
    }
    const double operationMs = Since(start);
    const auto surfaceStart = std::chrono::steady_clock::now();
    const std::size_t bricks = model.UpdateSurfaces();
    model.Surface();
    model.DeactivatedSurface();
    const double surfaceMs = Since(surfaceStart);
    nlohmann::json entry{ { "op", op.Op },
                          { "changed_voxels", outcome.Changed },
                          { "operation_ms", operationMs },
                          { "surface_ms", surfaceMs },
                          { "total_ms", operationMs + surfaceMs },
                          { "dirty_bricks", bricks } };
    if (!outcome.Detail.empty())
    {
      entry["detail"] = outcome.Detail;
    }
    std::cout << op.Op << (outcome.Detail.empty() ? "" : " (" + outcome.Detail + ")") << ": "
              << outcome.Changed << " voxels in " << int(operationMs + surfaceMs + 0.5) << " ms\n";
    operations.push_back(entry);
  }

  vtkSmartPointer<vtkPolyData> surface = model.Surface();
  const pvg::MeshTopology topology = pvg::MeasureTopology(surface);
  if (smooth > 0 && surface->GetNumberOfPolys() > 0)
  {
    vtkNew<vtkWindowedSincPolyDataFilter> smoother;
    smoother->SetInputData(surface);
    smoother->SetNumberOfIterations(smooth);
    smoother->SetPassBand(0.1);
    smoother->NormalizeCoordinatesOn();
    smoother->BoundarySmoothingOff();
    smoother->FeatureEdgeSmoothingOff();
    smoother->NonManifoldSmoothingOn();
    smoother->Update();
    surface = smoother->GetOutput();
    surface->GetPointData()->SetNormals(
      nullptr); // the points moved: the field's normals no longer fit
  }
  nlohmann::json report;
  report["script"] = scriptPath;
  report["size"] = script.Size;
  report["operations"] = operations;
  report["active_voxels"] = model.Grid().Count(pvg::VoxelActive);
  report["deactivated_voxels"] = model.Grid().Count(pvg::VoxelDeactivated);
  report["history_bytes"] = model.Grid().HistoryBytes();
  report["surface"] = { { "triangles", topology.Triangles },
                        { "points", topology.Vertices },
                        { "components", topology.Components },
                        { "euler_characteristic", topology.Euler },
                        { "closed", topology.Closed },
                        { "component_euler", topology.ComponentEuler },
                        { "genus",
                          topology.Closed && topology.Components == 1
                            ? nlohmann::json((2 - topology.Euler) / 2)
                            : nlohmann::json() } };

  if (surfacePath)
  {
    pvg::WriteMesh(*surfacePath, surface);
  }
  if (volumePath)
  {
    vtkNew<vtkImageData> volume;
    holder->GetVolume(volume);
    pvg::WriteVolume(*volumePath, volume);
  }
  if (pngPath)
  {
    const pvg::Camera* camera = pictureCamera ? &*pictureCamera : LastCamera(script);
    if (!camera)
    {
      throw pvg::InputError(scriptPath + ": no stroke, so no camera for --png");
    }
    WritePicture(*pngPath, surface, model.DeactivatedSurface(), *camera);
  }
  if (reportPath)
  {
    pvg::WriteTextFile(*reportPath, report.dump(2) + "\n");
  }
  std::cout << "surface: " << topology.Triangles << " triangles, " << topology.Components
            << " component(s), Euler " << topology.Euler
            << (topology.Closed ? ", closed" : ", open") << "\n";
  return pvg::cli::ExitSuccess;
}

const pvg::cli::Registration SketchRegistration(
  { "sketch", "replay a sketch script on a voxel model (create, extrude, sweep, cut, ...)", Usage,
    Sketch });
}
