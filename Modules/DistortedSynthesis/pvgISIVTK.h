// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgISIVTK.h
 * @brief ISIs as vtkPolyData and back, and 8-bit images for them.
 *
 * An ISI's vtkPolyData: points (x, y, 0) in ISI pixel coordinates (x right, y down, origin at
 * the image's top-left corner), point scalars "Colors" (unsigned char, 1 to 4 components) and
 * "SourcePixel" (two ints: the input pixel's column and row, rows counted from the top); one
 * vertex cell per point, and the alpha shape's triangles as polygons when they are given.
 */
#ifndef pvgISIVTK_h
#define pvgISIVTK_h

#include "PVGDistortedSynthesisModule.h"
#include "pvgISI.h"

#include <vtkSmartPointer.h>

#include <string>

class vtkImageData;
class vtkPolyData;

namespace pvg
{
/// The polydata of an ISI; `triangles` (point index triples) become its polygons.
PVGDISTORTEDSYNTHESIS_EXPORT vtkSmartPointer<vtkPolyData> ISIToPolyData(
  const ISI& isi, const std::vector<std::size_t>* triangles = nullptr);
/// The ISI of such polydata. Throws pvg::InputError naming `what` when "Colors" (unsigned
/// char, 1 to 4 components) or "SourcePixel" (2 components) is missing or of the wrong size.
PVGDISTORTEDSYNTHESIS_EXPORT ISI ISIFromPolyData(vtkPolyData* data, const std::string& what);
/// The ISI of a 2D vtkImageData with 8-bit scalars (VTK's bottom-up rows made top-down).
/// Throws pvg::InputError naming `what` for a missing, 3D or non-8-bit image.
PVGDISTORTEDSYNTHESIS_EXPORT ISI ISIFromVTKImage(vtkImageData* image, const std::string& what);
/// A top-down SynthesisImage as an 8-bit vtkImageData (rows flipped to VTK's order).
PVGDISTORTEDSYNTHESIS_EXPORT vtkSmartPointer<vtkImageData> ImageToVTK(const SynthesisImage& image);
}

#endif
