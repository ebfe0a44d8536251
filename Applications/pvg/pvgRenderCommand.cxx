// pvg render: a volume rendered offscreen to PNG, with the camera it used written as JSON so
// that a stroke can be drawn over exactly that image (DESIGN.md, camera and stroke JSON).
#include "pvgAnatomicalView.h"
#include "pvgAtomicFile.h"
#include "pvgCommand.h"
#include "pvgCommandLine.h"
#include "pvgError.h"
#include "pvgJsonFormats.h"
#include "pvgVolumeIO.h"
#include "vtkPVGVolumeScene.h"

#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>
#include <vtkWindowToImageFilter.h>

#include <cstdlib>
#include <iostream>
#include <optional>

namespace
{
const char* Usage =
  "usage: pvg render VOLUME --png OUT.png [--view VIEW | --camera CAMERA.json]\n"
  "                  [--tf PRESET] [--size WxH] [--camera-out CAMERA.json]\n\n"
  "Renders VOLUME offscreen with vtkSmartVolumeMapper and writes a PNG.\n\n"
  "  --view VIEW          left, right, anterior, posterior, superior, inferior (default left),\n"
  "                       from the patient orientation in the file's header\n"
  "  --camera FILE        render with this camera JSON instead (its window_size wins over --size)\n"
  "  --tf PRESET          a ParaView preset JSON file, or a shipped preset name:\n"
  "                       mri-head, mri-brain, ct-bone, ct-skin, grey-ramp, rgb-colour\n"
  "                       (default: chosen from the data's range)\n"
  "  --size WxH           image size in pixels (default 800x600)\n"
  "  --png FILE           the image to write\n"
  "  --camera-out FILE    write the camera used, so a stroke can be drawn over the image\n\n"
  "Rendering needs an X display (Debian's VTK renders through GLX): run under xvfb-run\n"
  "where there is no screen.\n";

int Render(const pvg::cli::Arguments& args)
{
  const pvg::cli::ParsedArguments parsed(
    args, { "view", "camera", "tf", "size", "png", "camera-out" }, {});
  parsed.ExpectPositionals(1, 1, "VOLUME (see 'pvg render --help')");
  const auto png = parsed.Value("png");
  if (!png)
  {
    throw pvg::InputError("missing --png OUT.png");
  }
  if (parsed.Has("view") && parsed.Has("camera"))
  {
    throw pvg::InputError("give --view or --camera, not both");
  }
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
  {
    throw pvg::InputError("no X display: run under xvfb-run (Debian's VTK renders through GLX)");
  }

  // Check every input before the (slow) volume is read.
  const auto size = parsed.Size("size").value_or(std::make_pair(800, 600));
  pvg::Camera camera;
  std::optional<pvg::AnatomicalView> view;
  if (const auto cameraFile = parsed.Value("camera"))
  {
    camera = pvg::ReadCameraFile(*cameraFile);
  }
  else
  {
    view = pvg::ParseAnatomicalView(parsed.Value("view").value_or("left"));
  }
  vtkNew<vtkPVGVolumeScene> scene;
  if (const auto preset = parsed.Value("tf"))
  {
    if (!scene->LoadPreset(preset->c_str()))
    {
      scene->GetPreset()->Load(preset->c_str()); // sets the one-line message
      throw pvg::InputError(scene->GetPreset()->GetErrorMessage());
    }
  }
  const std::string volumePath = parsed.Positionals()[0];
  vtkSmartPointer<vtkImageData> volume = pvg::ReadVolume(volumePath);
  if (view)
  {
    double bounds[6];
    volume->GetBounds(bounds);
    camera = pvg::AnatomicalCamera(
      *view, bounds, pvg::PatientDirection(volume), size.first, size.second);
  }

  scene->SetInputData(volume);
  scene->Update();
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.08, 0.08, 0.1);
  renderer->AddVolume(scene->GetVolume());
  pvg::ApplyCamera(camera, renderer->GetActiveCamera());
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(camera.WindowSize[0], camera.WindowSize[1]);
  window->AddRenderer(renderer);
  window->Render();

  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  pvg::AtomicFile file(*png);
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(file.TemporaryPath().c_str());
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    throw pvg::Error(*png + ": cannot write the PNG");
  }
  file.Commit();
  if (const auto cameraOut = parsed.Value("camera-out"))
  {
    pvg::WriteCameraFile(*cameraOut, camera);
  }
  std::cout << "wrote " << *png << " (" << camera.WindowSize[0] << "x" << camera.WindowSize[1]
            << ", preset " << scene->GetPreset()->GetName() << ")\n";
  return pvg::cli::ExitSuccess;
}

const pvg::cli::Registration RenderRegistration({ "render",
  "render a volume offscreen to PNG and write the camera used", Usage, Render });
}
