// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgLatticeGrid.h"

#include "pvgError.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkStructuredGrid.h>

namespace pvg
{
SweepLattice LatticeFromGrid(vtkStructuredGrid* grid)
{
  if (!grid || grid->GetNumberOfPoints() == 0)
  {
    throw InputError("the sweep lattice is empty");
  }
  vtkDataArray* normals = grid->GetPointData()->GetNormals();
  vtkFieldData* field = grid->GetFieldData();
  vtkDataArray* step = field->GetArray("LatticeStep");
  vtkDataArray* pixels = field->GetArray("PixelsPerStep");
  vtkDataArray* closed = field->GetArray("Closed");
  vtkDataArray* display = field->GetArray("StrokeDisplayPoints");
  if (!normals || !step || !pixels || !closed || !display)
  {
    throw InputError("the input is not a sweep lattice of vtkPVGStrokeSweep (arrays missing)");
  }
  int dims[3];
  grid->GetDimensions(dims);
  SweepLattice lattice;
  lattice.DepthSamples = dims[0];
  lattice.StrokeSamples = dims[1];
  lattice.Step = step->GetTuple1(0);
  lattice.PixelsPerStep = pixels->GetTuple1(0);
  lattice.Closed = closed->GetTuple1(0) != 0.0;
  const vtkIdType n = grid->GetNumberOfPoints();
  lattice.Points.resize(n);
  lattice.Normals.resize(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    grid->GetPoint(i, lattice.Points[i].data());
    normals->GetTuple(i, lattice.Normals[i].data());
  }
  for (vtkIdType j = 0; j < display->GetNumberOfTuples(); ++j)
  {
    lattice.DisplayPoints.push_back({ display->GetComponent(j, 0), display->GetComponent(j, 1) });
  }
  if (auto* depth = grid->GetPointData()->GetArray("Depth"))
  {
    lattice.NearDepth = depth->GetTuple1(0);
  }
  return lattice;
}
}
