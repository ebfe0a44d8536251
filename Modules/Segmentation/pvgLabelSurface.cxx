// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgLabelSurface.h"

#include <algorithm>
#include <array>
#include <vector>

#include <vtkDataArray.h>
#include <vtkDiscreteFlyingEdges3D.h>
#include <vtkExtractVOI.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkTriangleMeshPointNormals.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowedSincPolyDataFilter.h>

namespace pvg
{
vtkSmartPointer<vtkPolyData> LabelSurface(vtkImageData* mask, double label, int iterations)
{
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  if (!mask || mask->GetNumberOfPoints() == 0)
  {
    return surface;
  }
  // Contour only the labelled voxels' bounding box (plus a voxel of margin): an object
  // usually fills a fraction of the volume.
  int extent[6];
  mask->GetExtent(extent);
  int box[6] = { extent[1] + 1, extent[0] - 1, extent[3] + 1,
                 extent[2] - 1, extent[5] + 1, extent[4] - 1 };
  vtkDataArray* labels = mask->GetPointData()->GetScalars();
  if (!labels)
  {
    return surface;
  }
  const int nx = extent[1] - extent[0] + 1, ny = extent[3] - extent[2] + 1,
            nz = extent[5] - extent[4] + 1;
  auto* bytes = vtkUnsignedCharArray::FastDownCast(labels);
  // Each slice's box in parallel (row by row, through the byte pointer where there is one),
  // then their union.
  std::vector<std::array<int, 6>> slices(static_cast<std::size_t>(nz));
  vtkSMPTools::For(0, nz, [&](vtkIdType k0, vtkIdType k1) {
    for (vtkIdType k = k0; k < k1; ++k)
    {
      std::array<int, 6>& b = slices[k];
      b = { extent[1] + 1, extent[0] - 1, extent[3] + 1, extent[2] - 1, 0, -1 };
      for (int j = 0; j < ny; ++j)
      {
        const vtkIdType row = vtkIdType(nx) * (j + vtkIdType(ny) * k);
        const unsigned char* in = bytes ? bytes->GetPointer(row) : nullptr;
        int first = -1, last = -1;
        for (int i = 0; i < nx; ++i)
        {
          if (in ? in[i] == label : labels->GetComponent(row + i, 0) == label)
          {
            first = first < 0 ? i : first;
            last = i;
          }
        }
        if (first >= 0)
        {
          b[0] = std::min(b[0], extent[0] + first);
          b[1] = std::max(b[1], extent[0] + last);
          b[2] = std::min(b[2], extent[2] + j);
          b[3] = std::max(b[3], extent[2] + j);
          b[4] = b[5] = extent[4] + int(k);
        }
      }
    }
  });
  for (const auto& b : slices)
  {
    if (b[5] < b[4])
    {
      continue;
    }
    for (int a = 0; a < 3; ++a)
    {
      box[2 * a] = std::min(box[2 * a], b[2 * a]);
      box[2 * a + 1] = std::max(box[2 * a + 1], b[2 * a + 1]);
    }
  }
  if (box[0] > box[1])
  {
    return surface;
  }
  for (int a = 0; a < 3; ++a)
  {
    box[2 * a] = std::max(extent[2 * a], box[2 * a] - 1);
    box[2 * a + 1] = std::min(extent[2 * a + 1], box[2 * a + 1] + 1);
  }
  vtkNew<vtkExtractVOI> crop;
  crop->SetInputData(mask);
  crop->SetVOI(box);
  vtkNew<vtkDiscreteFlyingEdges3D> edges;
  edges->SetInputConnection(crop->GetOutputPort());
  edges->SetValue(0, label);
  edges->ComputeNormalsOff();
  edges->ComputeGradientsOff();
  edges->ComputeScalarsOff();
  edges->Update();
  if (edges->GetOutput()->GetNumberOfPolys() == 0)
  {
    return surface;
  }
  vtkNew<vtkWindowedSincPolyDataFilter> smooth;
  smooth->SetInputConnection(edges->GetOutputPort());
  smooth->SetNumberOfIterations(iterations);
  smooth->SetPassBand(0.1);
  smooth->BoundarySmoothingOff();
  smooth->FeatureEdgeSmoothingOff();
  smooth->NonManifoldSmoothingOn();
  smooth->NormalizeCoordinatesOn();
  // Flying edges gives consistently oriented triangles: area-weighted point normals need no
  // consistency or splitting pass (vtkTriangleMeshPointNormals is the fast path for that).
  vtkNew<vtkTriangleMeshPointNormals> normals;
  normals->SetInputConnection(smooth->GetOutputPort());
  normals->Update();
  surface->ShallowCopy(normals->GetOutput());
  return surface;
}
}
