// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgStructureTensor.h
 * @brief Local orientation of an image by its structure tensor, to measure oriented synthesis.
 *
 * The structure tensor (Bigun & Granlund 1987; Kass & Witkin 1987): J = G_sigma * (grad L
 * grad L^T) of the luminance L (the mean of the colour channels, central differences). Its
 * major eigenvector is the dominant gradient direction; the structure (stripes, fibres) runs
 * across it, at the angle 0.5 atan2(2 Jxy, Jxx - Jyy) + pi/2. Its coherence
 * (l1 - l2) / (l1 + l2) = sqrt((Jxx - Jyy)^2 + 4 Jxy^2) / (Jxx + Jyy) is 1 for perfect stripes
 * and 0 for an isotropic neighbourhood. Pixel coordinates: x to the right, y down the rows.
 * Used by the illustration's oriented faithfulness (the acceptance of section 4.4.3).
 */
#ifndef pvgStructureTensor_h
#define pvgStructureTensor_h

#include "PVGTextureSynthesisModule.h"
#include "pvgSynthesisImage.h"

#include <vector>

namespace pvg
{
struct PVGTEXTURESYNTHESIS_EXPORT StructureTensorField
{
  int Width = 0, Height = 0;
  std::vector<float> Jxx, Jxy, Jyy; ///< the smoothed tensor per pixel
  /// The structure's orientation per pixel, radians in [0, pi) (across the dominant gradient).
  double Orientation(std::size_t i) const;
  double Coherence(std::size_t i) const;
};

/**
 * The tensor of `image` smoothed by a Gaussian of `sigma` pixels (truncated at 3 sigma), over
 * the pixels where `mask` (optional, the image's size) is set: gradients need both neighbours
 * in the mask, and the smoothing is normalised over the masked pixels it covers. Throws
 * pvg::InputError for an empty image, a mask of another size or sigma outside (0, 32].
 */
PVGTEXTURESYNTHESIS_EXPORT StructureTensorField StructureTensor(
  const SynthesisImage& image, double sigma, const std::vector<unsigned char>* mask = nullptr);

/// The coherence of the tensor summed over the pixels of `mask` (all when null): near 0 when
/// no orientation dominates the image as a whole.
PVGTEXTURESYNTHESIS_EXPORT double GlobalCoherence(const StructureTensorField& field,
                                                  const std::vector<unsigned char>* mask = nullptr);

/// The smallest angle between two orientations (radians, modulo pi): 0 to pi/2.
PVGTEXTURESYNTHESIS_EXPORT double OrientationDifference(double a, double b);
}

#endif
