// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgDistortedSynthesis.h
 * @brief Patch-based distorted texture synthesis on ISIs (dissertation, appendix A; patch
 *        placement after Kwatra et al., "Graphcut Textures", SIGGRAPH 2003).
 *
 * Registration: while the output is not covered, the first uncovered pixel u (scan order) gets a
 * patch centred at u + (r/2, r/2), r = S(u) size / 2 its half-width, so that it overlaps the
 * synthesized part (above and left) and the empty part; then `RefinementPatches` patches are
 * centred on the seam nodes of largest cost. Each patch is distorted point by point into the
 * field (pvg::DistortPatch) and takes the exemplar block, among `Candidates` random ones, whose
 * colours best match (sum of squared differences) the nearest synthesized points in the overlap
 * (Kwatra's sub-patch matching; the first patch takes the first candidate). It is stitched with
 * pvg::StitchISIs against the synthesized points near it (its bounding box grown by 3 alpha:
 * alpha-shape triangles have diameter at most 2 alpha, so the local shape equals the global one
 * over the patch); refinement patches tie their nodes within r/3 of the centre to themselves.
 * Patch points outside the output grown by alpha are dropped.
 *
 * Alpha is AlphaFactor times the field's largest scale: a unit grid's triangles have
 * circumradius 0.71, so the factor 1 leaves 40 % for the point-by-point stretch.
 * Deterministic: candidates come from a std::mt19937_64 seeded with Seed; everything else is
 * sequential.
 */
#ifndef pvgDistortedSynthesis_h
#define pvgDistortedSynthesis_h

#include "PVGDistortedSynthesisModule.h"
#include "pvgDistortionField.h"
#include "pvgISI.h"
#include "pvgISISeam.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace pvg
{
struct PVGDISTORTEDSYNTHESIS_EXPORT DistortedSynthesisOptions
{
  int Width = 256;
  int Height = 256;
  int PatchSize = 32;          ///< exemplar pixels per patch side (capped by the exemplar)
  double AlphaFactor = 1.0;    ///< alpha = AlphaFactor x the field's largest scale
  double Gamma = 1.0;          ///< rotation weight of the patch distortion
  int Iterations = 4;          ///< steepest-descent steps per point
  int Candidates = 32;         ///< exemplar blocks tried per patch
  int RefinementPatches = -1;  ///< patches over the worst seams; -1: a quarter of the covering ones
  std::uint64_t Seed = 0;
  const DistortionField* Field = nullptr; ///< null: no distortion
  /**
   * The kiwi constraint (appendix A.3, figure A.6): per output pixel (Width x Height, top row
   * first) the exemplar level a patch centred there must come from; the patch's exemplar block
   * is drawn among those whose centre's level is nearest (in 1/32 bins). With ExemplarLevel null
   * the levels are rows ("rows pinned"): an exemplar pixel's level is (v + 0.5) / height, the
   * output is only the band where the level lies in [0, 1] (other pixels are not covered and
   * patch points there are dropped), and a patch whose centre is too near the band's edge for a
   * block to match is moved along the level's gradient until one does, so that the exemplar's
   * top row lies on level 0 and its bottom row on level 1 (the field's scale should then be
   * 1 / (|grad level| height): pvg::PinnedCurvyField). Null: blocks drawn anywhere.
   */
  const std::vector<double>* TargetLevel = nullptr;
  /// Per exemplar pixel (row-major, top row first) its level in [0, 1], or a negative value
  /// where the exemplar may not be used (blocks are drawn only where every pixel is usable).
  const std::vector<double>* ExemplarLevel = nullptr;
  /// Output pixels to cover (Width x Height, non-zero: cover); null: all. Patches still reach
  /// past it by their own extent.
  const std::vector<unsigned char>* Mask = nullptr;
  /// Called after each patch (the output so far, patches placed); return false to stop.
  std::function<bool(const ISI&, int)> PatchDone;
};

struct PVGDISTORTEDSYNTHESIS_EXPORT DistortedSynthesisResult
{
  ISI Output;
  std::vector<std::size_t> Triangles; ///< the output's alpha shape, for rendering
  std::vector<SeamNode> Seams;        ///< the remaining seam nodes
  double Alpha = 0.0;
  int CoveringPatches = 0;
  int RefinementPatches = 0;
  double SeamCost = 0.0;     ///< sum of the placed patches' cut costs
  int Cuts = 0;              ///< graph cuts made (patches that overlapped the output)
  int DualCuts = 0;          ///< of which by the dual shortest path (the rest Boykov-Kolmogorov)
  double MeanDistortionEnergy = 0.0;
  double CoveredFraction = 0.0; ///< of output pixel centres inside the output's alpha shape
  // Seconds per stage.
  double DistortSeconds = 0.0;
  double MatchSeconds = 0.0;
  double StitchSeconds = 0.0;
  double MergeSeconds = 0.0;
  double ShapeSeconds = 0.0;
  bool Aborted = false;
};

/**
 * Synthesizes a Width x Height ISI from `exemplar` (the ISI of an image, ISIFromImage: its
 * points' Source pixels index it). Throws pvg::InputError for an empty exemplar, a size of zero
 * or above 16384, a patch size under 4, an option out of range.
 */
PVGDISTORTEDSYNTHESIS_EXPORT DistortedSynthesisResult SynthesizeDistorted(
  const ISI& exemplar, int exemplarWidth, int exemplarHeight,
  const DistortedSynthesisOptions& options);
}

#endif
