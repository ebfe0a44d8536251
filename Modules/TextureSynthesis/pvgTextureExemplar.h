// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgTextureExemplar.h
 * @brief A reference image analysed once for pixel-based synthesis: its Gaussian pyramid, the
 *        k-coherence candidate sets per level, and (layered) its control map's depth levels.
 *
 * Analysis is separate from synthesis because one reference serves many syntheses (every cut
 * of an illustration model). Per pyramid level it holds:
 * - the k-coherence sets of Tong et al., "Synthesis of bidirectional texture functions on
 *   arbitrary surfaces" (SIGGRAPH 2002): for every pixel, the K pixels whose 5x5 neighbourhoods
 *   are closest, more than 2 pixels away from it. Found exactly in an 8-dimensional principal
 *   component projection of the neighbourhoods with a k-d tree (2K nearest), then re-ranked by
 *   the full neighbourhood distance;
 * - for layered synthesis (dissertation, section 4.4.2): the reference control map, the
 *   direction of its gradient, and its values quantised into depth levels (32 by default),
 *   with the pixels of each level indexed beforehand.
 */
#ifndef pvgTextureExemplar_h
#define pvgTextureExemplar_h

#include "PVGTextureSynthesisModule.h"
#include "pvgSynthesisImage.h"

#include <vector>

namespace pvg
{
struct PVGTEXTURESYNTHESIS_EXPORT ExemplarOptions
{
  int Levels = 3;       ///< pyramid levels (the dissertation: three)
  int CoherenceK = 4;   ///< K of the k-coherence sets (Tong et al. use 1 to 11)
  int DepthLevels = 32; ///< quantisation of the control map (the dissertation: 32)
};

struct PVGTEXTURESYNTHESIS_EXPORT ExemplarLevel
{
  SynthesisImage Colour;
  int K = 0;
  std::vector<int> Similar; ///< K per pixel, nearest first, -1 where fewer exist

  // Layered synthesis only (empty otherwise).
  std::vector<float> Control;   ///< control map (depth, 0 at the upper bound, 1 at the lower)
  std::vector<float> GradientX; ///< unit gradient direction of the control map ((1, 0) where flat)
  std::vector<float> GradientY;
  std::vector<int> Depth; ///< quantised control value, 0 .. DepthLevels-1; -1 not admissible
  std::vector<std::vector<int>> Buckets; ///< the pixels of each depth level, by index
};

/// The depth level of a control value: floor(v * levels), v clamped to [0, 1].
PVGTEXTURESYNTHESIS_EXPORT int DepthLevelOf(float value, int levels);

class PVGTEXTURESYNTHESIS_EXPORT TextureExemplar
{
public:
  /**
   * Analyses `reference`. `control`, when given, is the reference control map (one channel, the
   * reference's size) and makes the exemplar usable for layered synthesis. Throws
   * pvg::InputError for an empty or too small reference (the coarsest level needs 3x3
   * pixels), a control map of another size or with non-finite values, or options out of range.
   * Uses vtkSMPTools; the result does not depend on the number of threads.
   *
   * `admissible` (layered only; one value per reference pixel, non-zero = may be copied) keeps
   * pixels out of every depth level: the part of a reference image outside the two strokes of
   * a layered texture (dissertation, section 4.3.6). A coarser level's pixel is admissible when
   * any of its children is. Such pixels still serve as neighbours.
   */
  explicit TextureExemplar(const SynthesisImage& reference, const ExemplarOptions& options = {},
                           const SynthesisImage* control = nullptr,
                           const std::vector<unsigned char>* admissible = nullptr);

  int Levels() const { return static_cast<int>(this->Pyramid.size()); }
  bool Layered() const { return !this->Pyramid.front().Control.empty(); }
  const ExemplarLevel& Level(int level) const { return this->Pyramid[level]; }
  const ExemplarOptions& Options() const { return this->Settings; }
  int Channels() const { return this->Pyramid.front().Colour.Channels; }

private:
  ExemplarOptions Settings;
  std::vector<ExemplarLevel> Pyramid;
};
}

#endif
