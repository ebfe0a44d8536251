#include "pvgOffscreenPicture.h"

#include "pvgAtomicFile.h"
#include "pvgError.h"

#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkWindowToImageFilter.h>

#include <cstdlib>

namespace pvg
{
namespace cli
{
void RequireDisplay()
{
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
  {
    throw InputError("no X display: run under xvfb-run (Debian's VTK renders through GLX)");
  }
}

void WritePicture(vtkRenderer* renderer, int width, int height, AtomicFile& file)
{
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(width, height);
  window->AddRenderer(renderer);
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(file.TemporaryPath().c_str());
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  window->RemoveRenderer(renderer);
  if (writer->GetErrorCode() != 0)
  {
    throw Error(file.Destination() + ": cannot write the PNG");
  }
  file.Commit();
}

void WritePicture(vtkRenderer* renderer, int width, int height, const std::string& path)
{
  AtomicFile file(path);
  WritePicture(renderer, width, height, file);
}
}
}
