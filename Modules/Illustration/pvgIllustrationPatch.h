// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgIllustrationPatch.h
 * @brief A region's section by the patch method (`"method": "patch"`): distorted texture
 *        synthesis on irregularly sampled images (Owada, "Practical Volume Graphics", appendix A,
 *        PVG::DistortedSynthesis) in place of the pixel method of section 4.4.
 *
 * - isotropic: the rectangle of the reference as an ISI, laid down at the texture's `scale`
 *   (a uniform field: the scale distorts the points, the reference is not resampled);
 * - layered: the crop between the image strokes, its admissible pixels only; the field's
 *   orientation turns the reference's depth gradient (its mean direction) onto the target's
 *   (the region's depth field sampled on the section), its scale is the ratio of their
 *   magnitudes (times `scale`), and each patch is drawn among the exemplar blocks whose centre
 *   depth matches the target depth at the patch's centre (the kiwi constraint's level binning).
 *
 * Each section pixel of the region then takes the colour and source pixel of the synthesized
 * point nearest its centre: no colour is blended, so every pixel colour is a reference colour.
 */
#ifndef pvgIllustrationPatch_h
#define pvgIllustrationPatch_h

#include "PVGIllustrationModule.h"
#include "pvgIllustrationModel.h"
#include "pvgLayeredGuidance.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace pvg
{
struct PVGILLUSTRATION_EXPORT PatchRegionResult
{
  /// Per section pixel (width x height, full size): the reference image pixel (x, y) whose
  /// colour it took, -1 for pixels outside the region (or none near).
  std::vector<int> SourceX, SourceY;
  int Patches = 0;
  int Cuts = 0, DualCuts = 0;
  int PatchSize = 0;        ///< exemplar pixels per patch side used
  std::size_t Unfilled = 0; ///< region pixels with no synthesized point within reach
};

/**
 * Synthesizes the region's pixels (`mask`, width x height) of a section by the patch method.
 * `control` is the target depth field on the section (layered; null for isotropic). `progress`
 * (optional) gets the fraction done and returns false to stop (then pvg::Error is thrown).
 * Throws pvg::InputError (naming `what`) when the reference leaves no usable patch.
 */
PVGILLUSTRATION_EXPORT PatchRegionResult SynthesizePatchRegion(
  const RegionTexture& texture, const std::string& what, const std::vector<unsigned char>& mask,
  int width, int height, const std::vector<float>* control, std::uint64_t seed,
  const LayeredGuidanceOptions& guidance, const std::function<bool(double)>& progress);
}

#endif
