// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgSectionImage.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>

namespace pvg
{
namespace
{
unsigned char Byte(float value)
{
  return static_cast<unsigned char>(std::clamp(std::lround(value), 0L, 255L));
}
}

void SectionToImageData(const IllustrationSection& s, double pixelWorld, bool withColour,
                        vtkImageData* image)
{
  image->Initialize();
  image->SetDimensions(s.Width, s.Height, 1);
  const double spacing = pixelWorld * (1 << s.Level);
  image->SetSpacing(spacing, spacing, spacing);
  image->SetOrigin(0, 0, 0);
  const vtkIdType n = static_cast<vtkIdType>(s.Width) * s.Height;
  vtkNew<vtkIntArray> region, source;
  region->SetName("Region");
  region->SetNumberOfTuples(n);
  source->SetName("SourcePixel");
  source->SetNumberOfComponents(2);
  source->SetNumberOfTuples(n);
  vtkNew<vtkFloatArray> control;
  control->SetName("Control");
  control->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    region->SetValue(i, s.Region[i]);
    source->SetTypedComponent(i, 0, s.SourceX[i]);
    source->SetTypedComponent(i, 1, s.SourceY[i]);
    control->SetValue(i, s.Control[i]);
  }
  if (withColour)
  {
    vtkNew<vtkUnsignedCharArray> colour;
    colour->SetName("Colour");
    colour->SetNumberOfComponents(3);
    colour->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < 3 * n; ++i)
    {
      colour->SetValue(i, Byte(s.Colour.Values[i]));
    }
    image->GetPointData()->SetScalars(colour);
  }
  image->GetPointData()->AddArray(region);
  image->GetPointData()->AddArray(source);
  image->GetPointData()->AddArray(control);
  if (withColour && !s.Labels.Empty())
  {
    vtkNew<vtkUnsignedCharArray> labels;
    labels->SetName("Labels");
    labels->SetNumberOfComponents(3);
    labels->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < 3 * n; ++i)
    {
      labels->SetValue(i, Byte(s.Labels.Values[i]));
    }
    image->GetPointData()->AddArray(labels);
  }
}
}
