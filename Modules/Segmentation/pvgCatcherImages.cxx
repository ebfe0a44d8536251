// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgCatcherImages.h"
#include "pvgLargeBuffer.h"

#include "pvgError.h"
#include "pvgTransferFunctionPresetFile.h"
#include "vtkPVGTransferFunctionPreset.h"

#include <vtkArrayDispatch.h>
#include <vtkColorTransferFunction.h>
#include <vtkDataArrayRange.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkSMPTools.h>

#include <algorithm>
#include <cmath>

namespace pvg
{
namespace
{
vtkDataArray* Scalars(vtkImageData* image)
{
  vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
  if (!scalars || scalars->GetNumberOfTuples() == 0)
  {
    throw InputError("the volume has no voxel values");
  }
  return scalars;
}

double Luminance(double r, double g, double b)
{
  return 0.299 * r + 0.587 * g + 0.114 * b;
}
}

std::vector<float> GreyValues(vtkImageData* image)
{
  vtkDataArray* scalars = Scalars(image);
  const vtkIdType n = scalars->GetNumberOfTuples();
  const int components = scalars->GetNumberOfComponents();
  std::vector<float> grey = LargeVector<float>(static_cast<std::size_t>(n));
  // Typed arrays of every VTK scalar type are read through their pointer (a virtual call per
  // voxel took about a tenth of a catch at 256^3); anything else through the generic API.
  using Dispatcher = vtkArrayDispatch::DispatchByValueType<vtkArrayDispatch::AllTypes>;
  auto typed = [&](auto* array) {
    vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
      const auto range = vtk::DataArrayTupleRange(array, begin, end);
      vtkIdType i = begin;
      for (const auto tuple : range)
      {
        if (components < 3)
        {
          grey[i++] = static_cast<float>(tuple[0]);
          continue;
        }
        const double alpha = components >= 4 ? double(tuple[3]) / 255.0 : 1.0;
        grey[i++] = static_cast<float>(
          alpha * Luminance(double(tuple[0]), double(tuple[1]), double(tuple[2])));
      }
    });
  };
  if (!Dispatcher::Execute(scalars, typed))
  {
    typed(scalars);
  }
  return grey;
}

std::vector<float> PerceivedValues(vtkImageData* image, const TransferFunctionPreset* preset)
{
  std::vector<float> grey = GreyValues(image);
  return preset ? PerceivedValues(grey, image, preset) : grey;
}

std::vector<float> PerceivedValues(const std::vector<float>& grey, vtkImageData* image,
                                   const TransferFunctionPreset* preset)
{
  if (!preset)
  {
    return grey;
  }
  vtkDataArray* scalars = Scalars(image);
  if (grey.size() != static_cast<std::size_t>(scalars->GetNumberOfTuples()))
  {
    throw Error("perceived values: the grey values do not match the image");
  }
  const bool colour = scalars->GetNumberOfComponents() >= 3;
  // The view's range (vtkPVGVolumeScene): colour data in 0-255, grey data over its own range.
  double range[2] = { 0.0, 255.0 };
  if (!colour)
  {
    scalars->GetRange(range, 0);
    range[1] = std::max(range[1], range[0] + 1.0);
  }
  vtkNew<vtkPVGTransferFunctionPreset> tf;
  tf->SetPreset(*preset);
  vtkNew<vtkColorTransferFunction> colours;
  vtkNew<vtkPiecewiseFunction> opacity;
  tf->BuildColorTransferFunction(colours, range[0], range[1]);
  tf->BuildOpacityFunction(opacity, range[0], range[1]);
  // Tabulate once: evaluating VTK's functions per voxel would dominate the catcher's time.
  const int size = 4096;
  std::vector<float> table(size);
  for (int k = 0; k < size; ++k)
  {
    const double v = range[0] + (range[1] - range[0]) * k / (size - 1);
    double rgb[3];
    colours->GetColor(v, rgb);
    const double seen = colour ? v : 255.0 * Luminance(rgb[0], rgb[1], rgb[2]);
    table[k] = static_cast<float>(opacity->GetValue(v) * seen);
  }
  const double scale = (size - 1) / (range[1] - range[0]);
  std::vector<float> seen = LargeVector<float>(grey.size());
  vtkSMPTools::For(0, static_cast<vtkIdType>(grey.size()), [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end; ++i)
    {
      // Clamped, then rounded half up (as lround then clamp, without the library call).
      const double t = std::clamp((grey[i] - range[0]) * scale, 0.0, double(size - 1));
      const std::size_t whole = static_cast<std::size_t>(t);
      seen[i] = table[whole + (t - double(whole) >= 0.5 ? 1 : 0)];
    }
  });
  return seen;
}

ScalarGrid GridOf(vtkImageData* image, const std::vector<float>& values)
{
  ScalarGrid grid = GeometryOf(image);
  grid.Values = values.data();
  return grid;
}

ScalarGrid GeometryOf(vtkImageData* image)
{
  ScalarGrid grid;
  image->GetDimensions(grid.Dims.data());
  image->GetSpacing(grid.Spacing.data());
  image->GetOrigin(grid.Origin.data());
  int extent[6];
  image->GetExtent(extent);
  for (int a = 0; a < 3; ++a)
  {
    grid.Origin[a] += extent[2 * a] * grid.Spacing[a]; // the first voxel, whatever the extent
  }
  return grid;
}
}
