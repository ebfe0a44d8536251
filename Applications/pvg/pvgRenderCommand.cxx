// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// pvg render: a volume rendered offscreen to PNG, with the camera it used written as JSON so
// that a stroke can be drawn over exactly that image (Documentation/formats.md, camera and stroke
// JSON).
#include "pvgAnatomicalView.h"
#include "pvgAtomicFile.h"
#include "pvgCommand.h"
#include "pvgCommandLine.h"
#include "pvgError.h"
#include "pvgJsonFormats.h"
#include "pvgMeshIO.h"
#include "pvgOffscreenPicture.h"
#include "pvgPatientSpace.h"
#include "pvgVolumeIO.h"
#include "vtkPVGTransferFunctionPreset.h"
#include "vtkPVGVolumeScene.h"

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <cstdlib>
#include <iostream>
#include <numeric>
#include <optional>
#include <vector>

namespace
{
const char* Usage =
  "usage: pvg render VOLUME --png OUT.png [--view VIEW | --camera CAMERA.json]\n"
  "                  [--tf PRESET] [--size WxH] [--camera-out CAMERA.json]\n"
  "                  [--stroke STROKE.json] [--surface MESH] [--fade F]\n\n"
  "Renders VOLUME offscreen with vtkSmartVolumeMapper and writes a PNG.\n\n"
  "  --view VIEW          left, right, anterior, posterior, superior, inferior (default left),\n"
  "                       from the patient orientation in the file's header\n"
  "  --camera FILE        render with this camera JSON instead (its window_size wins over --size)\n"
  "  --tf PRESET          a ParaView preset JSON file, or a shipped preset name:\n"
  "                       mri-head, mri-brain, ct-bone, ct-skin, grey-ramp, rgb-colour\n"
  "                       (default: chosen from the data's range)\n"
  "  --size WxH           image size in pixels (default 800x600)\n"
  "  --png FILE           the image to write\n"
  "  --camera-out FILE    write the camera used, so a stroke can be drawn over the image\n"
  "  --stroke FILE        draw a stroke over the image (its camera is used unless --view or\n"
  "                       --camera is given)\n"
  "  --surface FILE       show a surface (e.g. from pvg catch) in red inside the volume; a\n"
  "                       header saying SPACE=LPS or RAS maps it from VOLUME's patient frame\n"
  "  --fade F             scale the volume's opacity by F in (0, 1], to see a surface inside\n\n"
  "Rendering needs an X display (Debian's VTK renders through GLX): run under xvfb-run\n"
  "where there is no screen.\n";

// Multiplies every opacity node of the volume's scalar opacity by `factor`.
void FadeOpacity(vtkVolumeProperty* property, double factor)
{
  vtkPiecewiseFunction* opacity = property->GetScalarOpacity(0);
  double node[4];
  for (int i = 0; i < opacity->GetSize(); ++i)
  {
    opacity->GetNodeValue(i, node);
    node[1] *= factor;
    opacity->SetNodeValue(i, node);
  }
}

vtkSmartPointer<vtkActor> SurfaceActor(vtkPolyData* surface)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(surface);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.9, 0.12, 0.1);
  actor->GetProperty()->SetSpecular(0.3);
  return actor;
}

// The stroke as a yellow polyline in display pixels, scaled if the image size differs from
// the window it was drawn in.
vtkSmartPointer<vtkActor2D> StrokeActor(const pvg::Stroke& stroke, const std::array<int, 2>& size)
{
  vtkNew<vtkPoints> points;
  const double sx = double(size[0]) / stroke.Camera.WindowSize[0];
  const double sy = double(size[1]) / stroke.Camera.WindowSize[1];
  for (const auto& p : stroke.Points)
  {
    points->InsertNextPoint(p[0] * sx, p[1] * sy, 0.0);
  }
  std::vector<vtkIdType> ids(stroke.Points.size());
  std::iota(ids.begin(), ids.end(), 0);
  if (stroke.IsClosed() && !ids.empty())
  {
    ids.push_back(0);
  }
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  vtkNew<vtkPolyData> line;
  line->SetPoints(points);
  line->SetLines(lines);
  vtkNew<vtkPolyDataMapper2D> mapper;
  mapper->SetInputData(line);
  auto actor = vtkSmartPointer<vtkActor2D>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(1.0, 0.85, 0.1);
  actor->GetProperty()->SetLineWidth(2.0);
  return actor;
}

int Render(const pvg::cli::Arguments& args)
{
  const pvg::cli::ParsedArguments parsed(
    args, { "view", "camera", "tf", "size", "png", "camera-out", "stroke", "surface", "fade" }, {});
  parsed.ExpectPositionals(1, 1, "VOLUME (see 'pvg render --help')");
  // Outputs checked before any work: kinds, folders, and never an input (issue 9).
  parsed.CheckOutputs(
    { { "png", pvg::cli::OutputKind::Png }, { "camera-out", pvg::cli::OutputKind::Json } });
  const auto png = parsed.Value("png");
  if (!png)
  {
    throw pvg::InputError("missing --png OUT.png");
  }
  if (parsed.Has("view") && parsed.Has("camera"))
  {
    throw pvg::InputError("give --view or --camera, not both");
  }
  pvg::cli::RequireDisplay();

  // Check every input before the (slow) volume is read.
  const auto size = parsed.Size("size").value_or(std::make_pair(800, 600));
  pvg::Camera camera;
  std::optional<pvg::AnatomicalView> view;
  std::optional<pvg::Stroke> stroke;
  if (const auto strokeFile = parsed.Value("stroke"))
  {
    stroke = pvg::ReadStrokeFile(*strokeFile);
  }
  const double fade = parsed.Number("fade").value_or(1.0);
  if (!(fade > 0.0 && fade <= 1.0))
  {
    throw pvg::InputError("option --fade needs a number in (0, 1]");
  }
  vtkSmartPointer<vtkPolyData> surface;
  std::optional<pvg::MeshSpace> surfaceSpace; // as its header says; shown in data coordinates
  if (const auto surfaceFile = parsed.Value("surface"))
  {
    surface = pvg::ReadMesh(*surfaceFile);
    surfaceSpace = pvg::MeshFileSpace(*surfaceFile, surface);
  }
  if (const auto cameraFile = parsed.Value("camera"))
  {
    camera = pvg::ReadCameraFile(*cameraFile);
  }
  else if (stroke && !parsed.Has("view"))
  {
    camera = stroke->Camera; // draw over exactly the view the stroke was drawn on
  }
  else
  {
    view = pvg::ParseAnatomicalView(parsed.Value("view").value_or("left"));
  }
  vtkNew<vtkPVGVolumeScene> scene;
  if (const auto presetName = parsed.Value("tf"))
  {
    vtkNew<vtkPVGTransferFunctionPreset> preset;
    if (!preset->Load(presetName->c_str()))
    {
      throw pvg::InputError(preset->GetErrorMessage());
    }
    scene->SetPreset(preset);
  }
  pvg::AtomicFile file(*png); // a missing output folder is reported before the work
  const std::string volumePath = parsed.Positionals()[0];
  vtkSmartPointer<vtkImageData> volume = pvg::ReadVolume(volumePath);
  if (surface && surfaceSpace && *surfaceSpace != pvg::MeshSpace::Data)
  {
    surface = pvg::MeshFromSpace(surface, volume, *surfaceSpace);
  }
  if (view)
  {
    double bounds[6];
    volume->GetBounds(bounds);
    camera =
      pvg::AnatomicalCamera(*view, bounds, pvg::PatientDirection(volume), size.first, size.second);
  }

  scene->SetInputData(volume);
  scene->Update();
  if (fade < 1.0)
  {
    FadeOpacity(scene->GetVolume()->GetProperty(), fade);
  }
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.08, 0.08, 0.1);
  renderer->AddVolume(scene->GetVolume());
  if (surface)
  {
    renderer->AddActor(SurfaceActor(surface));
  }
  if (stroke)
  {
    renderer->AddActor2D(StrokeActor(*stroke, camera.WindowSize));
  }
  pvg::ApplyCamera(camera, renderer->GetActiveCamera());
  pvg::cli::WritePicture(renderer, camera.WindowSize[0], camera.WindowSize[1], file);
  if (const auto cameraOut = parsed.Value("camera-out"))
  {
    pvg::WriteCameraFile(*cameraOut, camera);
  }
  std::cout << "wrote " << *png << " (" << camera.WindowSize[0] << "x" << camera.WindowSize[1]
            << ", preset " << scene->GetPreset()->GetName() << ")\n";
  return pvg::cli::ExitSuccess;
}

const pvg::cli::Registration RenderRegistration(
  { "render", "render a volume offscreen to PNG and write the camera used", Usage, Render });
}
