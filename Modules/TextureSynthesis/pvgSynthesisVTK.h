// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgSynthesisVTK.h
 * @brief Between vtkImageData and the synthesis cores: 2D images in and out, exemplar files.
 */
#ifndef pvgSynthesisVTK_h
#define pvgSynthesisVTK_h

#include "PVGTextureSynthesisModule.h"
#include "pvgGimpPattern.h"
#include "pvgSynthesisImage.h"

#include <vtkSmartPointer.h>

#include <string>

class vtkImageData;

namespace pvg
{
/// The point scalars of a 2D image (one slice, 1 to 4 components) as floats, VTK's row order
/// kept. Throws pvg::InputError naming `what` when there are no scalars or the image is 3D.
PVGTEXTURESYNTHESIS_EXPORT SynthesisImage SynthesisImageFromVTK(vtkImageData* image,
                                                                const std::string& what);

/// A GIMP pattern as a vtkImageData of unsigned chars (array "Pattern"), rows flipped so that
/// the pattern's top row is VTK's last (VTK images start at the bottom left, like vtkPNGReader's).
PVGTEXTURESYNTHESIS_EXPORT vtkSmartPointer<vtkImageData> GimpPatternToVTK(
  const GimpPattern& pattern);

/// Reads an exemplar: a PNG (vtkPNGReader) or a GIMP pattern (.pat). Throws pvg::InputError
/// naming the file when it is missing, unreadable, of another kind, or empty.
PVGTEXTURESYNTHESIS_EXPORT vtkSmartPointer<vtkImageData> ReadExemplarImage(const std::string& path);
}

#endif
