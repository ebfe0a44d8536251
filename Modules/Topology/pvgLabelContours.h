// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgLabelContours.h
 * @brief A contour stack cut from a label volume at chosen slices: the outlines of the
 * voxels with a label (or any non-zero label) on each chosen z slice, by marching squares
 * (vtkFlyingEdges2D) and vtkStripper, simplified (Douglas-Peucker) to a reasonable count.
 */
#ifndef pvgLabelContours_h
#define pvgLabelContours_h

#include "PVGTopologyModule.h"
#include "pvgContourStack.h"

#include <string>
#include <vector>

class vtkImageData;

namespace pvg
{
struct LabelContourOptions
{
  int Label = -1;            ///< -1: every non-zero voxel
  double Tolerance = -1.0;   ///< simplification in world units; < 0: half the in-plane spacing
  double MinimumArea = -1.0; ///< smaller contours are dropped; < 0: 4 pixels
};

/// Slice indices of every `step`-th slice holding the label (first and last included).
PVGTOPOLOGY_EXPORT std::vector<int> EveryNthSlice(vtkImageData* labels, int step, int label = -1);
/// The stack at the given z indices (validated; a slice without the label has no contours).
/// Throws pvg::InputError naming the slice when an index is outside the volume.
PVGTOPOLOGY_EXPORT ContourStack
ContoursFromLabels(vtkImageData* labels, const std::vector<int>& slices,
                   const LabelContourOptions& options = LabelContourOptions());
}

#endif
