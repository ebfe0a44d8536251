// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgLabelContours.h"

#include "pvgError.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFlyingEdges2D.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStripper.h>

#include <algorithm>
#include <cmath>

namespace pvg
{
namespace
{
bool Inside(double value, int label)
{
  return label < 0 ? value != 0.0 : std::lround(value) == label;
}

std::vector<Polygon2> SliceOutlines(vtkImageData* labels, int k, int label)
{
  int extent[6];
  labels->GetExtent(extent);
  double origin[3], spacing[3];
  labels->GetOrigin(origin);
  labels->GetSpacing(spacing);
  const int nx = extent[1] - extent[0] + 1, ny = extent[3] - extent[2] + 1;
  // The slice's mask with a zero border, so every outline closes.
  vtkNew<vtkImageData> mask;
  mask->SetDimensions(nx + 2, ny + 2, 1);
  mask->SetSpacing(spacing[0], spacing[1], 1.0);
  mask->SetOrigin(origin[0] + (extent[0] - 1) * spacing[0],
                  origin[1] + (extent[2] - 1) * spacing[1], 0.0);
  mask->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* out = static_cast<unsigned char*>(mask->GetScalarPointer());
  std::fill(out, out + std::size_t(nx + 2) * (ny + 2), 0);
  vtkDataArray* scalars = labels->GetPointData()->GetScalars();
  bool any = false;
  for (int j = 0; j < ny; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      const vtkIdType id = i + vtkIdType(nx) * (j + vtkIdType(ny) * (k - extent[4]));
      if (Inside(scalars->GetComponent(id, 0), label))
      {
        out[(i + 1) + std::size_t(nx + 2) * (j + 1)] = 1;
        any = true;
      }
    }
  }
  std::vector<Polygon2> outlines;
  if (!any)
  {
    return outlines;
  }
  vtkNew<vtkFlyingEdges2D> contour;
  contour->SetInputData(mask);
  contour->SetValue(0, 0.5);
  vtkNew<vtkStripper> stripper;
  stripper->SetInputConnection(contour->GetOutputPort());
  stripper->JoinContiguousSegmentsOn();
  stripper->SetMaximumLength(1 << 30);
  stripper->Update();
  vtkPolyData* lines = stripper->GetOutput();
  vtkIdType npts;
  const vtkIdType* ids;
  vtkCellArray* cells = lines->GetLines();
  for (cells->InitTraversal(); cells->GetNextCell(npts, ids);)
  {
    if (npts < 4 || ids[0] != ids[npts - 1])
    {
      continue; // open pieces cannot occur with the border; skip defensively
    }
    Polygon2 polygon;
    for (vtkIdType i = 0; i + 1 < npts; ++i)
    {
      double p[3];
      lines->GetPoint(ids[i], p);
      polygon.push_back({ p[0], p[1] });
    }
    outlines.push_back(RemoveDuplicateVertices(polygon));
  }
  return outlines;
}
}

std::vector<int> EveryNthSlice(vtkImageData* labels, int step, int label)
{
  int extent[6];
  labels->GetExtent(extent);
  const int nx = extent[1] - extent[0] + 1, ny = extent[3] - extent[2] + 1;
  vtkDataArray* scalars = labels->GetPointData()->GetScalars();
  int first = -1, last = -1;
  for (int k = extent[4]; k <= extent[5]; ++k)
  {
    bool any = false;
    const vtkIdType base = vtkIdType(nx) * ny * (k - extent[4]);
    for (vtkIdType id = 0; id < vtkIdType(nx) * ny && !any; ++id)
    {
      any = Inside(scalars->GetComponent(base + id, 0), label);
    }
    if (any)
    {
      first = first < 0 ? k : first;
      last = k;
    }
  }
  std::vector<int> slices;
  if (first < 0 || step <= 0)
  {
    return slices;
  }
  for (int k = first; k <= last; k += step)
  {
    slices.push_back(k);
  }
  if (slices.back() != last && last - slices.back() >= step / 2)
  {
    slices.push_back(last);
  }
  return slices;
}

ContourStack ContoursFromLabels(vtkImageData* labels, const std::vector<int>& slices,
                                const LabelContourOptions& options)
{
  if (!labels || !labels->GetPointData()->GetScalars())
  {
    throw InputError("label volume: no voxels");
  }
  int extent[6];
  labels->GetExtent(extent);
  double origin[3], spacing[3];
  labels->GetOrigin(origin);
  labels->GetSpacing(spacing);
  const double tolerance =
    options.Tolerance >= 0.0 ? options.Tolerance : 0.5 * std::min(spacing[0], spacing[1]);
  const double minimumArea =
    options.MinimumArea >= 0.0 ? options.MinimumArea : 4.0 * spacing[0] * spacing[1];
  ContourStack stack;
  for (int k : slices)
  {
    if (k < extent[4] || k > extent[5])
    {
      throw InputError("slice " + std::to_string(k) + " is outside the volume (z indices " +
                       std::to_string(extent[4]) + " to " + std::to_string(extent[5]) + ")");
    }
    std::vector<Polygon2> outlines;
    for (Polygon2& outline : SliceOutlines(labels, k, options.Label))
    {
      if (outline.size() >= 3 && std::abs(SignedArea(outline)) >= minimumArea)
      {
        outlines.push_back(std::move(outline));
      }
    }
    // Simplify, halving the tolerance while the simplified outlines touch or cross.
    ContourSlice slice{ origin[2] + k * spacing[2], {} };
    for (double t = tolerance;; t *= 0.5)
    {
      ContourStack one;
      one.Slices.push_back(ContourSlice{ slice.Z, {} });
      for (const Polygon2& outline : outlines)
      {
        one.Slices[0].Contours.push_back(t > 0.01 * tolerance ? SimplifyPolygon(outline, t)
                                                              : outline);
      }
      try
      {
        ValidateContourStack(one, "labels");
        slice = one.Slices[0];
        break;
      }
      catch (const InputError&)
      {
        if (t <= 0.01 * tolerance)
        {
          throw InputError("labels: the outlines of slice " + std::to_string(k) +
                           " touch each other");
        }
      }
    }
    stack.Slices.push_back(std::move(slice));
  }
  ValidateContourStack(stack, "labels");
  return stack;
}
}
