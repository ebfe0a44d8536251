// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgISI.h
 * @brief Irregularly sampled images (ISIs, dissertation appendix A.2.1): coloured 2D points that
 *        remember the input pixel each came from.
 *
 * Coordinates are pixels, x right, y down, origin at the top-left corner of the image; the pixel
 * (u, v) (v counted from the top row) is the point (u + 0.5, v + 0.5). An ISI is distorted,
 * rotated and moved by moving its points: colours are never interpolated, so every point of a
 * synthesized ISI carries the exact colour of one input pixel (Owada's "no resampling").
 */
#ifndef pvgISI_h
#define pvgISI_h

#include "PVGDistortedSynthesisModule.h"
#include "pvgSynthesisImage.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace pvg
{
struct PVGDISTORTEDSYNTHESIS_EXPORT ISI
{
  int Channels = 0;                  ///< colour components per point, 1 to 4
  std::vector<double> Points;        ///< x, y per point
  std::vector<unsigned char> Colours; ///< Channels per point
  std::vector<std::int32_t> Source;  ///< the input pixel (u, v) of each point, v from the top

  std::size_t Size() const { return this->Points.size() / 2; }
  /// Appends point i of `other` at (x, y) (its colour and source pixel copied).
  void AppendFrom(const ISI& other, std::size_t i, double x, double y);
  /// Keeps the points whose `keep` value is non-zero, in order.
  void Keep(const std::vector<unsigned char>& keep);
};

/**
 * The ISI of an image: one point per pixel at its centre. `image` holds 8-bit values (0-255,
 * whole numbers) in 1 to 4 channels; `bottomUp` says its first row is the bottom one (VTK's
 * order), so that the ISI's y still runs down. Throws pvg::InputError for an empty image, more
 * than 4 channels, or values that are not 8-bit.
 */
PVGDISTORTEDSYNTHESIS_EXPORT ISI ISIFromImage(const SynthesisImage& image, bool bottomUp);

/// The image of an ISI's colours as a SynthesisImage (for the quality measures).
struct PVGDISTORTEDSYNTHESIS_EXPORT ISIRaster
{
  SynthesisImage Image;     ///< top row first
  std::vector<int> Covered; ///< per pixel 0 (background) or 1
  double CoveredFraction = 0.0;
};

/**
 * Rasterises triangles over the ISI's points (for instance its alpha shape's, AlphaShape::
 * Triangles) into a width x height image, top row first: each pixel centre inside a triangle
 * gets the barycentric mix of its three corners' colours (display only: the ISI is not
 * changed), others `background`. Deterministic: a pixel covered by several triangles takes the
 * first in order.
 */
PVGDISTORTEDSYNTHESIS_EXPORT ISIRaster RasterizeISI(const ISI& isi,
                                                    const std::vector<std::size_t>& triangles,
                                                    int width, int height,
                                                    float background = 255.0f);
}

#endif
