// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgCatcherImages.h
 * @brief The grey volumes the catcher works on, made from a vtkImageData.
 *
 * Dissertation 6.3.1, step 4: colour data becomes grey as
 * Gray = Alpha x (0.299 Red + 0.587 Green + 0.114 Blue); where the view applies a transfer
 * function, the post-transfer-function colour is used, because the person traces what they
 * see: Gray = opacity(v) x luminance(colour(v)).
 */
#ifndef pvgCatcherImages_h
#define pvgCatcherImages_h

#include "PVGSegmentationModule.h"
#include "pvgSilhouette.h"

#include <vector>

class vtkImageData;

namespace pvg
{
struct TransferFunctionPreset;

/// Grey values: the scalars of a 1-component image; Alpha x luminance of RGB(A) (alpha 1 for
/// RGB; alpha and colour taken as 0-255 for 8-bit data). Throws pvg::InputError without scalars.
PVGSEGMENTATION_EXPORT std::vector<float> GreyValues(vtkImageData* image);

/// What a person sees through `preset` (stretched over the data's range as the view does);
/// GreyValues when preset is null.
PVGSEGMENTATION_EXPORT std::vector<float> PerceivedValues(vtkImageData* image,
                                                          const TransferFunctionPreset* preset);

/// The same from grey values GreyValues(image) made already (the catcher needs both).
PVGSEGMENTATION_EXPORT std::vector<float> PerceivedValues(const std::vector<float>& grey,
                                                          vtkImageData* image,
                                                          const TransferFunctionPreset* preset);

/// The image's geometry (dimensions, spacing, the first voxel's position) as a ScalarGrid
/// without values.
PVGSEGMENTATION_EXPORT ScalarGrid GeometryOf(vtkImageData* image);

/// A ScalarGrid viewing `values` with the image's geometry.
PVGSEGMENTATION_EXPORT ScalarGrid GridOf(vtkImageData* image, const std::vector<float>& values);
}

#endif
