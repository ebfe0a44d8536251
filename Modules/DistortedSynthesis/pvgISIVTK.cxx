// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgISIVTK.h"

#include "pvgError.h"
#include "pvgSynthesisVTK.h"

#include <vtkCellArray.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>

namespace pvg
{
vtkSmartPointer<vtkPolyData> ISIToPolyData(const ISI& isi,
                                           const std::vector<std::size_t>* triangles)
{
  const auto n = static_cast<vtkIdType>(isi.Size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetName("Colors");
  colours->SetNumberOfComponents(std::max(isi.Channels, 1));
  colours->SetNumberOfTuples(n);
  vtkNew<vtkIntArray> source;
  source->SetName("SourcePixel");
  source->SetNumberOfComponents(2);
  source->SetNumberOfTuples(n);
  vtkNew<vtkCellArray> vertices;
  for (vtkIdType i = 0; i < n; ++i)
  {
    points->SetPoint(i, isi.Points[2 * i], isi.Points[2 * i + 1], 0.0);
    for (int c = 0; c < isi.Channels; ++c)
    {
      colours->SetTypedComponent(i, c, isi.Colours[i * isi.Channels + c]);
    }
    source->SetTypedComponent(i, 0, isi.Source[2 * i]);
    source->SetTypedComponent(i, 1, isi.Source[2 * i + 1]);
    vertices->InsertNextCell(1, &i);
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetVerts(vertices);
  if (triangles)
  {
    vtkNew<vtkCellArray> polys;
    for (std::size_t t = 0; t + 2 < triangles->size(); t += 3)
    {
      const vtkIdType ids[3] = { static_cast<vtkIdType>((*triangles)[t]),
                                 static_cast<vtkIdType>((*triangles)[t + 1]),
                                 static_cast<vtkIdType>((*triangles)[t + 2]) };
      polys->InsertNextCell(3, ids);
    }
    data->SetPolys(polys);
  }
  data->GetPointData()->SetScalars(colours);
  data->GetPointData()->AddArray(source);
  return data;
}

ISI ISIFromPolyData(vtkPolyData* data, const std::string& what)
{
  if (!data)
  {
    throw InputError(what + ": no ISI given");
  }
  const vtkIdType n = data->GetNumberOfPoints();
  auto* colours = vtkUnsignedCharArray::SafeDownCast(data->GetPointData()->GetArray("Colors"));
  auto* source = vtkIntArray::SafeDownCast(data->GetPointData()->GetArray("SourcePixel"));
  if (!colours || colours->GetNumberOfTuples() != n || colours->GetNumberOfComponents() < 1 ||
      colours->GetNumberOfComponents() > 4)
  {
    throw InputError(what + ": an ISI needs a point array \"Colors\" of unsigned chars (1 to 4 "
                            "components)");
  }
  if (!source || source->GetNumberOfTuples() != n || source->GetNumberOfComponents() != 2)
  {
    throw InputError(what + ": an ISI needs a point array \"SourcePixel\" of 2 ints");
  }
  ISI isi;
  isi.Channels = colours->GetNumberOfComponents();
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    data->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]))
    {
      throw InputError(what + ": point " + std::to_string(i) + " is not finite");
    }
    isi.Points.push_back(p[0]);
    isi.Points.push_back(p[1]);
    for (int c = 0; c < isi.Channels; ++c)
    {
      isi.Colours.push_back(colours->GetTypedComponent(i, c));
    }
    isi.Source.push_back(source->GetTypedComponent(i, 0));
    isi.Source.push_back(source->GetTypedComponent(i, 1));
  }
  return isi;
}

ISI ISIFromVTKImage(vtkImageData* image, const std::string& what)
{
  const SynthesisImage pixels = SynthesisImageFromVTK(image, what);
  try
  {
    return ISIFromImage(pixels, true);
  }
  catch (const InputError& error)
  {
    throw InputError(what + ": " + error.what());
  }
}

vtkSmartPointer<vtkImageData> ImageToVTK(const SynthesisImage& image)
{
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->SetDimensions(image.Width, image.Height, 1);
  vtkNew<vtkUnsignedCharArray> pixels;
  pixels->SetName("Colors");
  pixels->SetNumberOfComponents(image.Channels);
  pixels->SetNumberOfTuples(static_cast<vtkIdType>(image.PixelCount()));
  for (int y = 0; y < image.Height; ++y)
  {
    const int row = image.Height - 1 - y; // VTK's rows run bottom-up
    for (int x = 0; x < image.Width; ++x)
    {
      const float* p = image.Pixel(x, y);
      for (int c = 0; c < image.Channels; ++c)
      {
        pixels->SetTypedComponent(static_cast<vtkIdType>(row) * image.Width + x, c,
                                  static_cast<unsigned char>(std::clamp(p[c], 0.0f, 255.0f)));
      }
    }
  }
  out->GetPointData()->SetScalars(pixels);
  return out;
}
}
