// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgLabelSurface.h
 * @brief The surface of a label mask: discrete flying edges, light smoothing, normals.
 */
#ifndef pvgLabelSurface_h
#define pvgLabelSurface_h

#include "PVGSegmentationModule.h"

#include <vtkSmartPointer.h>

class vtkImageData;
class vtkPolyData;

namespace pvg
{
/**
 * Extracts the boundary of the voxels labelled `label` with vtkDiscreteFlyingEdges3D and
 * smooths it with vtkWindowedSincPolyDataFilter (`iterations`, pass band 0.1: light and
 * non-shrinking), then computes point normals. An empty mask gives an empty surface.
 */
PVGSEGMENTATION_EXPORT vtkSmartPointer<vtkPolyData> LabelSurface(vtkImageData* mask,
                                                                 double label = 1.0,
                                                                 int iterations = 10);
}

#endif
