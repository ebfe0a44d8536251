// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Test images for PVG::TextureSynthesis: real textures found where installed, synthetic ones.
#ifndef pvgSynthesisTestImages_h
#define pvgSynthesisTestImages_h

#include "pvgSynthesisImage.h"

#include <cstdint>
#include <string>
#include <vector>

namespace pvg
{
namespace synthtest
{
/// A GIMP pattern below GimpPatternDirectory() ("Stone/granite1.pat"), or an empty image when
/// absent.
SynthesisImage Pattern(const std::string& relativePath);

/// An image file (.png or .pat) read through pvg::ReadExemplarImage, or empty when absent.
SynthesisImage ImageFile(const std::string& path);

/// The ITK example cryosection VisibleWomanHeadSlice.png (pvg::FindDataFile), or empty.
SynthesisImage HeadSlice();

/// Uniform noise, 3 channels 0..255, from a fixed seed.
SynthesisImage Noise(int width, int height, std::uint32_t seed);

/// The layered test reference: 10 horizontal bands of distinct colours (band b = rows where
/// 10 y / height == b), each modulated by the texture `texture` (its luminance, tiled).
SynthesisImage BandedReference(const SynthesisImage& texture, int width, int height);

/// The band colour table of BandedReference, and the band nearest to a colour.
const std::vector<std::vector<float>>& BandColours();
int NearestBand(const float* rgb);
}
}

#endif
