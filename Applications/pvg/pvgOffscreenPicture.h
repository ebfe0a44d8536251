// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgOffscreenPicture.h
 * @brief Pictures the `pvg` commands render offscreen (render, topology --png, sketch --png).
 */
#ifndef pvgOffscreenPicture_h
#define pvgOffscreenPicture_h

#include <string>

class vtkRenderer;

namespace pvg
{
class AtomicFile;

namespace cli
{
/// Throws pvg::InputError unless there is an X display: Debian's VTK renders through GLX.
void RequireDisplay();

/// Renders `renderer` offscreen in a width x height window and writes the picture as PNG to the
/// temporary name of `file`, then commits it. Throws pvg::Error naming the file on failure.
void WritePicture(vtkRenderer* renderer, int width, int height, AtomicFile& file);
/// The same, to a path.
void WritePicture(vtkRenderer* renderer, int width, int height, const std::string& path);
}
}

#endif
