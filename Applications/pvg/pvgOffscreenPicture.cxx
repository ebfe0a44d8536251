// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgOffscreenPicture.h"

#include "pvgAtomicFile.h"
#include "pvgError.h"
#include "pvgVTKErrorCatcher.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkWindowToImageFilter.h>

#include <cstdlib>
#include <cstring>
#include <fstream>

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
  {
    // libpng reports a failed write on stderr itself; PVG says it as its one line.
    QuietStderr quiet;
    writer->Write();
  }
  window->RemoveRenderer(renderer);
  if (writer->GetErrorCode() != 0)
  {
    throw Error(file.Destination() + ": cannot write the PNG");
  }
  // Read back: libpng's writes are not checked for a full disk.
  vtkNew<vtkPNGReader> reader;
  int dims[3] = { 0, 0, 0 };
  if (reader->CanReadFile(file.TemporaryPath().c_str()))
  {
    reader->SetFileName(file.TemporaryPath().c_str());
    reader->Update();
    reader->GetOutput()->GetDimensions(dims);
  }
  // A complete PNG ends with its IEND chunk (type, then that chunk's fixed CRC).
  char tail[8] = {};
  {
    std::ifstream in(file.TemporaryPath(), std::ios::binary | std::ios::ate);
    if (in && in.tellg() >= 8)
    {
      in.seekg(-8, std::ios::end);
      in.read(tail, 8);
    }
  }
  if (dims[0] != width || dims[1] != height || std::memcmp(tail, "IEND\xAE\x42\x60\x82", 8) != 0)
  {
    throw Error(file.Destination() +
                ": cannot write the PNG (the file written is incomplete: disk full?)");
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
