// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgISIOutputs.h"

#include "pvgError.h"
#include "pvgGimpPattern.h"
#include "pvgISIVTK.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

namespace pvg
{
namespace cli
{
void WriteISIPicture(const SynthesisImage& image, AtomicFile& file)
{
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(ImageToVTK(image));
  writer->SetFileName(file.TemporaryPath().c_str());
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    throw Error(file.Destination() + ": cannot write the PNG image");
  }
}

void WriteISIPoints(const ISI& isi, const std::vector<std::size_t>& triangles, AtomicFile& file)
{
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(ISIToPolyData(isi, &triangles));
  writer->SetFileName(file.TemporaryPath().c_str());
  writer->SetDataModeToBinary();
  if (writer->Write() != 1 || writer->GetErrorCode() != 0)
  {
    throw Error(file.Destination() + ": cannot write the ISI's points");
  }
}

std::string ResolveExemplar(const std::string& argument)
{
  if (argument.rfind("gimp:", 0) != 0)
  {
    return argument;
  }
  const std::string found = FindGimpPattern(argument.substr(5));
  if (found.empty())
  {
    throw InputError(argument + ": GIMP pattern '" + argument.substr(5) +
                     "' is not installed (Debian's gimp-data, or set PVG_GIMP_PATTERNS)");
  }
  return found;
}
}
}
