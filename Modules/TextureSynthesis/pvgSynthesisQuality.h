// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgSynthesisQuality.h
 * @brief Measures of a synthesized texture against its reference: the patch-coherence energy,
 *        the reference's own leave-one-out energy, and the largest verbatim copy.
 *
 * Patch-coherence energy (the measure texture optimisation minimises, Kwatra et al., SIGGRAPH
 * 2005): the mean, over the image's 7x7 patches, of the squared colour distance per channel
 * value (sum of squared differences / (49 x channels)) to the nearest 7x7 patch of the
 * reference. The reference's leave-one-out energy is the same with each reference patch matched
 * against the reference's other patches more than 3 pixels away in x or y: how far a patch of
 * the texture lies from the rest of it, the scale an honest synthesis is held to.
 *
 * Nearest patches are found exactly: reference patches are ordered by the sum S of their channel
 * means and searched outwards from the query's S until (n / channels) dS^2 passes the best
 * distance (n = 49; Cauchy-Schwarz gives |a - b|^2 >= n sum_c dmean_c^2 >= (n / channels) dS^2),
 * each candidate pruned by its mean bound and by partial distances; in parallel with
 * vtkSMPTools, so results do not
 * depend on the thread count. `stride` > 1 evaluates the patches at every stride-th position in
 * x and y (a regular subsample of the mean), against all reference patches.
 */
#ifndef pvgSynthesisQuality_h
#define pvgSynthesisQuality_h

#include "PVGTextureSynthesisModule.h"
#include "pvgSynthesisImage.h"

#include <cstddef>
#include <vector>

namespace pvg
{
/**
 * Patch-coherence energy of `image` against `reference` (same channel count). With `source`
 * (per pixel, -1 = not synthesized) only patches lying wholly on synthesized pixels count.
 * Throws pvg::InputError when either image is smaller than 7x7, channels differ, or no patch
 * qualifies.
 */
PVGTEXTURESYNTHESIS_EXPORT double PatchCoherenceEnergy(const SynthesisImage& image,
                                                       const SynthesisImage& reference,
                                                       int stride = 1,
                                                       const std::vector<int>* source = nullptr);

/// The reference's leave-one-out energy (patches more than 3 px apart). Throws for under 15x15.
PVGTEXTURESYNTHESIS_EXPORT double LeaveOneOutEnergy(const SynthesisImage& reference,
                                                    int stride = 1);

struct PVGTEXTURESYNTHESIS_EXPORT VerbatimCopy
{
  std::size_t Pixels = 0; ///< pixels of the largest copy
  int OffsetX = 0;        ///< its source offset (reference minus output position)
  int OffsetY = 0;
  int X0 = 0, Y0 = 0, X1 = -1, Y1 = -1; ///< its bounding box in the output
};

/**
 * The largest verbatim copy in a source map: the largest 4-connected set of output pixels that
 * share one source offset (reference position minus output position). `source` holds per output
 * pixel the reference pixel index (y * referenceWidth + x), -1 where nothing was synthesized.
 */
PVGTEXTURESYNTHESIS_EXPORT VerbatimCopy LargestVerbatimCopy(const std::vector<int>& source,
                                                            int width, int height,
                                                            int referenceWidth);
}

#endif
