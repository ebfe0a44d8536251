// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgIllustrationQuality.h
 * @brief The acceptance measures of issue 11 on a synthesized section, per region and type.
 *
 * - Isotropic (section 4.4.1): the patch-coherence energy of the region's pixels against the
 *   reference rectangle (mean over 7x7 patches lying wholly in the region, every `stride`-th
 *   position), the rectangle's leave-one-out energy, and the largest verbatim copy (a
 *   4-connected set of pixels with one source offset) as a share of the rectangle
 *   (pvgSynthesisQuality.h). The section should not exceed the leave-one-out energy, and no
 *   copy should exceed a quarter of the rectangle.
 * - Layered (4.4.2): faithfulness to depth, through the source map: the share of the region's
 *   pixels whose source pixel's reference control value lies within one of `bands` depth bands
 *   of the pixel's target control value (issue 11: at least 95 % with 10 bands). This is the
 *   colour-coded band test without a special image: the reference control map is the depth the
 *   image's pixels carry.
 * - Oriented (4.4.3): the structure-tensor orientation (sigma 2.5 px) of the pixels where the
 *   flow runs within pi/8 of the section plane (slant >= 3 pi / 8, "along") against the flow
 *   projected there (the share within 15 degrees; issue 11: at least 80 % on a section along
 *   the flow), and the global coherence of the pixels where it runs within pi/8 of the normal
 *   (slant <= pi/8, "across": no dominant orientation, low).
 */
#ifndef pvgIllustrationQuality_h
#define pvgIllustrationQuality_h

#include "PVGIllustrationModule.h"
#include "pvgIllustrationSection.h"

namespace pvg
{
struct PVGILLUSTRATION_EXPORT RegionQuality
{
  std::size_t Region = 0;
  TextureType Type = TextureType::Isotropic;
  std::size_t Pixels = 0;
  // Isotropic.
  double Energy = -1, LeaveOneOut = -1, LargestCopyShare = -1;
  std::size_t LargestCopy = 0;
  // Layered.
  std::size_t WithinOneBand = 0;
  // Oriented.
  std::size_t AlongPixels = 0, AlongFollowing = 0, AcrossPixels = 0;
  double AlongCoherence = -1, AcrossCoherence = -1;
};

/**
 * The measures of region `region` on a full-resolution section (Level 0) of `grid`. Throws
 * pvg::InputError for a coarse section or a region without pixels. `stride` is that of the
 * energies (3 in the tables).
 */
PVGILLUSTRATION_EXPORT RegionQuality MeasureRegionQuality(const PreparedIllustration& prepared,
                                                          const SectionGrid& grid,
                                                          const IllustrationSection& section,
                                                          std::size_t region, int stride = 3,
                                                          int bands = 10);
}

#endif
