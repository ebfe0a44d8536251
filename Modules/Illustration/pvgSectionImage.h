// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgSectionImage.h
 * @brief A synthesized section as vtkImageData: the filter's output and `pvg illustrate`'s
 * source map share one layout.
 */
#ifndef pvgSectionImage_h
#define pvgSectionImage_h

#include "PVGIllustrationModule.h"
#include "pvgIllustrationSection.h"

class vtkImageData;

namespace pvg
{
/**
 * Fills `image` (re-initialised) with the section's grid (spacing `pixelWorld` times the
 * section's level scale, origin 0) and its point arrays "Region", "SourcePixel" (2 components)
 * and "Control"; with `withColour`, also the "Colour" scalars and, where the section has
 * labels, "Labels" (RGB, rounded and clamped to 0..255).
 */
PVGILLUSTRATION_EXPORT void SectionToImageData(const IllustrationSection& section,
                                               double pixelWorld, bool withColour,
                                               vtkImageData* image);
}

#endif
