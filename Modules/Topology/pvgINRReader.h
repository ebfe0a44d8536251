// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgINRReader.h
 * @brief Reads INRIMAGE-4 volumes (.inr, .inr.gz), the format of CGAL's demo images.
 *
 * The header is text, "#INRIMAGE-4#{\nXDIM=.. YDIM=.. ZDIM=.. VDIM=1\nTYPE=unsigned fixed
 * PIXSIZE=8 bits SCALE=2**0 CPU=decm VX=.. VY=.. VZ=.. ##}\n", padded to a multiple of 256
 * bytes; raw voxels follow (x fastest). CPU decm/alpha/pc are little endian, sun/sgi big.
 */
#ifndef pvgINRReader_h
#define pvgINRReader_h

#include "PVGTopologyModule.h"

#include <vtkSmartPointer.h>

#include <string>

class vtkImageData;

namespace pvg
{
/// Throws pvg::InputError naming the file and the problem.
PVGTOPOLOGY_EXPORT vtkSmartPointer<vtkImageData> ReadINRImage(const std::string& path);
/// Whether the path ends in .inr or .inr.gz.
PVGTOPOLOGY_EXPORT bool IsINRPath(const std::string& path);
}

#endif
