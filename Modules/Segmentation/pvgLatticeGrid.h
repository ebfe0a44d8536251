// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgLatticeGrid.h
 * @brief Between the sweep lattice as vtkStructuredGrid (vtkPVGStrokeSweep's output) and the
 *        plain pvg::SweepLattice the cores work on.
 */
#ifndef pvgLatticeGrid_h
#define pvgLatticeGrid_h

#include "PVGSegmentationModule.h"
#include "pvgSweepLattice.h"

class vtkStructuredGrid;

namespace pvg
{
/// Reads points, "Normals", and the field data "LatticeStep", "PixelsPerStep", "Closed",
/// "StrokeDisplayPoints" written by vtkPVGStrokeSweep. Throws pvg::InputError if any is missing.
PVGSEGMENTATION_EXPORT SweepLattice LatticeFromGrid(vtkStructuredGrid* grid);
}

#endif
