// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgSynthesisVTK.h"

#include "pvgError.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cctype>
#include <fstream>

namespace pvg
{
namespace
{
// Holds back what a VTK reader reports (vtkErrorMacro prints on stderr) and notes that it did.
void NoteError(vtkObject*, unsigned long, void* clientData, void*)
{
  *static_cast<bool*>(clientData) = true;
}
}

SynthesisImage SynthesisImageFromVTK(vtkImageData* image, const std::string& what)
{
  if (!image || image->GetNumberOfPoints() == 0)
  {
    throw InputError(what + " is empty");
  }
  int dims[3];
  image->GetDimensions(dims);
  if (dims[2] != 1)
  {
    throw InputError(what + " is 3D (" + std::to_string(dims[2]) +
                     " slices); synthesis needs a 2D image");
  }
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (!scalars)
  {
    throw InputError(what + " has no point scalars");
  }
  const int c = scalars->GetNumberOfComponents();
  if (c < 1 || c > 4)
  {
    throw InputError(what + " has " + std::to_string(c) + " components (1 to 4 supported)");
  }
  SynthesisImage out(dims[0], dims[1], c);
  const vtkIdType n = scalars->GetNumberOfTuples();
  for (vtkIdType i = 0; i < n; ++i)
  {
    for (int j = 0; j < c; ++j)
    {
      out.Values[static_cast<std::size_t>(i) * c + j] =
        static_cast<float>(scalars->GetComponent(i, j));
    }
  }
  return out;
}

vtkSmartPointer<vtkImageData> GimpPatternToVTK(const GimpPattern& pattern)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(pattern.Width, pattern.Height, 1);
  vtkNew<vtkUnsignedCharArray> pixels;
  pixels->SetName("Pattern");
  pixels->SetNumberOfComponents(pattern.Bytes);
  pixels->SetNumberOfTuples(static_cast<vtkIdType>(pattern.Width) * pattern.Height);
  const std::size_t row = static_cast<std::size_t>(pattern.Width) * pattern.Bytes;
  for (int y = 0; y < pattern.Height; ++y)
  {
    const unsigned char* from =
      pattern.Pixels.data() + static_cast<std::size_t>(pattern.Height - 1 - y) * row;
    std::copy(from, from + row, pixels->GetPointer(0) + static_cast<std::size_t>(y) * row);
  }
  image->GetPointData()->SetScalars(pixels);
  return image;
}

vtkSmartPointer<vtkImageData> ReadExemplarImage(const std::string& path)
{
  std::string lower = path;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char ch) { return std::tolower(ch); });
  const auto endsWith = [&lower](const std::string& tail) {
    return lower.size() >= tail.size() &&
      lower.compare(lower.size() - tail.size(), tail.size(), tail) == 0;
  };
  if (endsWith(".pat"))
  {
    return GimpPatternToVTK(ReadGimpPattern(path));
  }
  if (!endsWith(".png"))
  {
    throw InputError(path + ": exemplars are PNG images (.png) or GIMP patterns (.pat)");
  }
  if (!std::ifstream(path, std::ios::binary))
  {
    throw InputError(path + ": cannot open the file");
  }
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile(path.c_str()))
  {
    throw InputError(path + ": not a PNG image");
  }
  bool failed = false;
  vtkNew<vtkCallbackCommand> quiet;
  quiet->SetCallback(NoteError);
  quiet->SetClientData(&failed);
  reader->AddObserver(vtkCommand::ErrorEvent, quiet);
  reader->AddObserver(vtkCommand::WarningEvent, quiet);
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  if (failed || reader->GetErrorCode() != 0 || !image || image->GetNumberOfPoints() == 0 ||
      !image->GetPointData()->GetScalars())
  {
    throw InputError(path + ": cannot read the PNG image");
  }
  auto copy = vtkSmartPointer<vtkImageData>::New();
  copy->DeepCopy(image);
  return copy;
}
}
