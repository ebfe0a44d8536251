// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// What pvg synthesize --method patch and pvg stitch write: an ISI rasterised into a PNG through
// its alpha shape's triangles, and the ISI itself as a .vtp (pvgISIVTK.h). Both go to an
// AtomicFile's temporary name (the command's transaction commits them).
#ifndef pvgISIOutputs_h
#define pvgISIOutputs_h

#include "pvgAtomicFile.h"
#include "pvgISI.h"

#include <cstddef>
#include <string>
#include <vector>

namespace pvg
{
namespace cli
{
/// Writes `image` (top row first, 8-bit values) as a PNG to the file's temporary name.
void WriteISIPicture(const SynthesisImage& image, AtomicFile& file);
/// Writes the ISI with its triangles as VTK XML polydata to the file's temporary name.
void WriteISIPoints(const ISI& isi, const std::vector<std::size_t>& triangles, AtomicFile& file);
/// An exemplar argument: "gimp:Wood/wood2.pat" names an installed GIMP pattern; anything else
/// is a path. Throws pvg::InputError when a gimp: pattern is not installed.
std::string ResolveExemplar(const std::string& argument);
}
}

#endif
