// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgLabelSurface.h"

#include <algorithm>

#include <vtkDataArray.h>
#include <vtkDiscreteFlyingEdges3D.h>
#include <vtkExtractVOI.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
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
  const int nx = extent[1] - extent[0] + 1, ny = extent[3] - extent[2] + 1;
  auto* bytes = vtkUnsignedCharArray::FastDownCast(labels);
  for (vtkIdType id = 0, n = labels->GetNumberOfTuples(); id < n; ++id)
  {
    if (bytes ? bytes->GetValue(id) == label : labels->GetComponent(id, 0) == label)
    {
      const int ijk[3] = { extent[0] + int(id % nx), extent[2] + int((id / nx) % ny),
                           extent[4] + int(id / (vtkIdType(nx) * ny)) };
      for (int a = 0; a < 3; ++a)
      {
        box[2 * a] = std::min(box[2 * a], ijk[a]);
        box[2 * a + 1] = std::max(box[2 * a + 1], ijk[a]);
      }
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
