// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgTextureSynthesis.h
 * @brief Pixel-based texture synthesis: Wei & Levoy's multi-resolution neighbourhood search
 *        (SIGGRAPH 2000) with k-coherence candidates (Tong et al., SIGGRAPH 2002), isotropic
 *        or controlled by a pair of control maps (layered textures, dissertation section 4.4.2).
 *
 * The output pyramid is synthesized coarsest level first:
 * - the coarsest level starts as noise (every pixel a random reference pixel, Wei & Levoy's
 *   initialisation) and is refined in two passes, each pixel matched by its 3x3 square
 *   neighbourhood (the noise not yet visited included);
 * - every finer level is matched by the causal 5x5 L-shaped neighbourhood of the pixels
 *   already synthesized on it (12 pixels) plus the 3x3 square of the coarser level (9 pixels).
 *   Layered synthesis uses the dissertation's 5x3 rectangle (3 along the depth gradient, 5
 *   across it) instead, restricted to pixels already synthesized.
 * Candidates for a pixel are the sources of its synthesized neighbours shifted by their offset
 * (Ashikhmin's coherent candidates), the child of its coarser pixel's source, and the k-coherence
 * set of each (the K reference pixels most alike). Where no candidate is admissible (layered: none
 * of the right depth level; masked regions without synthesized neighbours) the search is
 * exhaustive over the admissible reference pixels.
 *
 * Layered synthesis (a target control map given, the exemplar analysed with a reference control
 * map): each neighbourhood is sampled in the frame of its control map's gradient, which rotates
 * the target neighbourhood so that the two gradients agree; pixels are synthesized in order of
 * their target depth; only reference pixels of the target pixel's depth level (32 levels) are
 * searched.
 *
 * Oriented synthesis (a target direction given): each target neighbourhood is rotated so that
 * the reference's x axis (its flow) lies along the target pixel's direction; combined with a
 * control map it searches only the reference pixels of the target pixel's control level (the
 * illustration stacks the slices of its reference volume there, one level per slant).
 *
 * Deterministic: the random initialisation is a hash of the seed, the level and the pixel, the
 * scan is sequential, and every tie is broken by pixel index; so the same inputs and seed give
 * identical output whatever the thread count.
 */
#ifndef pvgTextureSynthesis_h
#define pvgTextureSynthesis_h

#include "PVGTextureSynthesisModule.h"
#include "pvgSynthesisImage.h"
#include "pvgTextureExemplar.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace pvg
{
/// One synthesized pyramid level.
struct PVGTEXTURESYNTHESIS_EXPORT SynthesisLevel
{
  int Level = 0;        ///< 0 is the finest (the requested size)
  SynthesisImage Image; ///< colours, copied from the exemplar's level
  std::vector<int>
    Source; ///< per pixel the exemplar pixel (y * width + x at this level); -1 outside the mask
  double Seconds = 0.0; ///< time spent on this level
};

struct PVGTEXTURESYNTHESIS_EXPORT SynthesisOptions
{
  int Width = 300;
  int Height = 300;
  std::uint64_t Seed = 0;
  int CoarsePasses = 2; ///< refinement passes over the noise of the coarsest level
  int FinestLevel = 0;  ///< stop after this level; Levels()-1 gives the coarse preview only
  /// Layered synthesis: the target control map (one channel, Width x Height). Needs an exemplar
  /// analysed with a reference control map.
  const SynthesisImage* TargetControl = nullptr;
  /// Oriented synthesis (dissertation, section 4.4.3): per output pixel a unit vector (two
  /// channels, Width x Height), the direction the reference's x axis takes in the output there.
  /// Every neighbourhood is sampled rotated into that frame, the reference's in its own axes
  /// (so a control map then only restricts the search to its level, its gradient is unused).
  const SynthesisImage* TargetDirection = nullptr;
  /// With a target control map: visit pixels in order of their control value (the
  /// dissertation's layered synthesis); false keeps scanline order.
  bool OrderByControl = true;
  /// Pixels to synthesize (Width x Height, non-zero = synthesize); all when null.
  const std::vector<unsigned char>* Mask = nullptr;
  /// Called after each level, coarsest first (progressive display); return false to stop.
  std::function<bool(const SynthesisLevel&)> LevelDone;
  /// Called now and then with the fraction done; return false to stop.
  std::function<bool(double)> Progress;
};

struct PVGTEXTURESYNTHESIS_EXPORT SynthesisResult
{
  SynthesisLevel Output;            ///< the last level synthesized (FinestLevel unless aborted)
  std::vector<double> LevelSeconds; ///< per level, indexed by level
  std::size_t ExhaustiveSearches = 0;
  std::size_t CandidatesEvaluated = 0;
  bool Aborted = false;
};

/// Output size of a pyramid level: each level halves, rounding up.
PVGTEXTURESYNTHESIS_EXPORT void LevelSize(int width, int height, int level, int& levelWidth,
                                          int& levelHeight);

/**
 * Synthesizes a texture like the exemplar. Throws pvg::InputError for a size of zero or above
 * 16384, a target control map or mask of the wrong size, a target control map without a
 * layered exemplar (or a layered exemplar used with a target control map missing is fine:
 * isotropic synthesis), a target direction of the wrong size or not finite, FinestLevel out of
 * range.
 */
PVGTEXTURESYNTHESIS_EXPORT SynthesisResult SynthesizeTexture(const TextureExemplar& exemplar,
                                                             const SynthesisOptions& options);
}

#endif
