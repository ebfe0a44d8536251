// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgSynthesisImage.h
 * @brief The float images texture synthesis works on, and their Gaussian pyramids.
 *
 * Pixels are stored row by row with their channels interleaved; row 0 comes first in memory
 * (the VTK adapters keep VTK's bottom-up row order, synthesis does not care which way is up).
 * Colour values keep the units of the input (0-255 for 8-bit images), so that a synthesized
 * pixel of the finest level is an exact copy of a reference pixel.
 */
#ifndef pvgSynthesisImage_h
#define pvgSynthesisImage_h

#include "PVGTextureSynthesisModule.h"

#include <cstddef>
#include <vector>

namespace pvg
{
struct PVGTEXTURESYNTHESIS_EXPORT SynthesisImage
{
  int Width = 0;
  int Height = 0;
  int Channels = 0;
  std::vector<float> Values;

  SynthesisImage() = default;
  SynthesisImage(int width, int height, int channels, float value = 0.0f);

  bool Empty() const { return this->Width <= 0 || this->Height <= 0 || this->Channels <= 0; }
  std::size_t PixelCount() const { return static_cast<std::size_t>(this->Width) * this->Height; }
  float* Pixel(int x, int y)
  {
    return this->Values.data() + (static_cast<std::size_t>(y) * this->Width + x) * this->Channels;
  }
  const float* Pixel(int x, int y) const
  {
    return this->Values.data() + (static_cast<std::size_t>(y) * this->Width + x) * this->Channels;
  }
  /// The pixel at (x, y) with coordinates clamped to the image (edge pixels repeat outwards).
  const float* Clamped(int x, int y) const;
};

/**
 * One step down a Gaussian pyramid (Burt & Adelson 1983): blur with the binomial kernel
 * [1 4 6 4 1]/16 in x and y (edges clamped), then keep every second pixel. The result has
 * size ((W+1)/2, (H+1)/2); pixel (i, j) is centred on pixel (2i, 2j) of the input.
 */
PVGTEXTURESYNTHESIS_EXPORT SynthesisImage Downsample(const SynthesisImage& image);

/// Levels 0 (the image itself) to levels-1 (the coarsest), each Downsample of the one before.
PVGTEXTURESYNTHESIS_EXPORT std::vector<SynthesisImage> GaussianPyramid(const SynthesisImage& image,
                                                                       int levels);

/// A mask one pyramid level down: a coarse pixel is set when any of its 2x2 children is.
PVGTEXTURESYNTHESIS_EXPORT std::vector<unsigned char> DownsampleMask(
  const std::vector<unsigned char>& mask, int width, int height);
}

#endif
