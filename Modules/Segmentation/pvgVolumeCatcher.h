// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgVolumeCatcher.h
 * @brief Owada's volume catcher as one plain C++ pipeline: a stroke in, a 3D region out.
 *
 * Stages (dissertation, chapter 6): the stroke's sweep lattice (6.3.1, steps 1-3); silhouette
 * coefficients from the Gaussian-blurred gradient (step 4); the stroke's depth by dynamic
 * programming (step 5); constraints offset from the 3D path (6.3.2); constrained Statistical
 * Region Merging; for a closed stroke, the voxels inside the sweep surface.
 *
 * Beyond the paper:
 *  - Robustness to Q: for a closed stroke, the voxels that project well outside the stroke
 *    (beyond the error margin) are background seeds, so a region reached by a stray foreground
 *    seed cannot spill through the air around the object. With them, Dice on the ITK head
 *    moves within 0.89-0.91 as Q goes from 4 to 256 (Documentation/volume-catcher.md); the
 *    default Q = 32 was chosen from that table. Q = 0 chooses Q per stroke instead: SRM runs
 *    for a ladder of Q on one shared pair list and the most stable result wins (ChooseStableQ).
 *  - Correction strokes: Add unions the new stroke's region with the current mask (adding the
 *    same stroke twice changes nothing); Subtract removes the new region, the rest of the mask
 *    becoming background seeds.
 *  - For a closed stroke SRM runs only on voxels that project inside the stroke or in a ring
 *    6 pixels wide beyond its error margin, and only on their bounding box.
 *  - Recall (issue 14): regions SRM left unseeded inside a closed stroke's domain are not
 *    dropped but assigned by continuing the constrained merging to completion; the air inside
 *    the outline still reaches the background seeds of the ring first, at a difference near 0.
 *  - A solid region: the result is closed by a ball of radius R (the error margin in world
 *    units), clipped to the stroke again and its enclosed holes are filled, unless KeepHoles.
 */
#ifndef pvgVolumeCatcher_h
#define pvgVolumeCatcher_h

#include "PVGSegmentationModule.h"
#include "pvgDepthPath.h"
#include "pvgMaskMorphology.h"
#include "pvgRegionMerging.h"
#include "pvgSilhouette.h"
#include "pvgStrokeConstraints.h"

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace pvg
{
enum class CatchMode
{
  Replace,
  Add,
  Subtract
};

struct CatcherOptions
{
  double Q = RegionMergingOptions{}.Q; ///< 0: choose per stroke from CandidateQ (ChooseStableQ)
  std::vector<double> CandidateQ{ 8, 16, 32, 64, 128, 256 }; ///< the ladder for Q = 0
  double ErrorMarginPixels = 5.0;                            ///< sets the blur radius R
  int Continuity = 1;                                        ///< c of the depth path
  double StepFraction = 0.003;                               ///< lattice step / sphere diameter
  double GradientFloor = SilhouetteOptions{}.GradientFloor;
  double GradientWeighting = SilhouetteOptions{}.GradientWeighting; ///< see SilhouetteOptions
  /// For closed strokes: voxels projecting well outside the stroke are background seeds.
  bool SeedOutsideStroke = true;
  /// For closed strokes: regions SRM left without a seed inside the stroke's domain join the
  /// foreground or the background by continued merging (RegionMergingOptions::AssignUnseeded).
  bool AssignUnseeded = true;
  /// Drop foreground seeds where the view's transfer function shows nothing (the perceived
  /// value is 0): the person traced something visible. Needs CatcherInput::Perceived.
  bool DropInvisibleSeeds = true;
  /// Return the raw region; by default it is made solid: closed by a ball whose radius is the
  /// error margin in world units (R), clipped to the stroke, its enclosed holes filled.
  bool KeepHoles = false;
  /// Peel the dark layer at the region's boundary within the error margin R (CSF, meninges
  /// and skull caught in front of and behind the structure along the view): PeelDarkBoundary.
  /// Measured on the tuning strokes only (Documentation/volume-catcher.md). Not with KeepHoles.
  bool PeelBoundary = true;
  /// For closed strokes, off (0) by default: zone voxels deeper along the view than this
  /// factor times half the silhouette path's smaller width beyond the path's depth range are
  /// background seeds (BoundZonesAlongView). Measured, not adopted: 1.5 raised the view from
  /// above from Dice 0.88 to 0.93, 1.0 collapsed two views (seeds inside the brain), 2.0 did
  /// nothing (Documentation/volume-catcher.md).
  double DepthBound = 0.0;
};

struct CatcherInput
{
  std::array<int, 3> Dims{ 0, 0, 0 };
  std::array<double, 3> Spacing{ 1, 1, 1 };
  std::array<double, 3> Origin{ 0, 0, 0 }; ///< of the first voxel
  /// The data SRM segments (grey, or luminance of colour), one value per voxel, x fastest.
  /// The catcher frees it once quantised, to keep its peak memory low.
  std::vector<float> Grey;
  /// What the person sees (post transfer function), for the gradients; empty: use Grey.
  /// Freed once the silhouette coefficients are computed.
  std::vector<float> Perceived;
  Stroke TheStroke;
  CatchMode Mode = CatchMode::Replace;
  const std::vector<std::uint8_t>* CurrentMask = nullptr; ///< for Add and Subtract
};

struct StageTiming
{
  std::string Stage;
  double Milliseconds = 0.0;
};

struct CatcherResult
{
  std::vector<std::uint8_t> Mask; ///< 1 inside the region
  std::size_t Voxels = 0;
  SweepLattice Lattice;
  std::vector<float> Silhouette;
  DepthPath Path;
  StrokeConstraints Constraints;
  double BlurRadius = 0.0; ///< R, world units
  double Offset = 0.0;     ///< e = 2R
  double QUsed = 0.0;
  std::vector<std::pair<double, std::size_t>> VoxelsPerQ; ///< for the Q ladder
  std::size_t DroppedSeeds = 0;    ///< foreground seeds in what the view shows transparent
  std::size_t AssignedRegions = 0; ///< unseeded SRM regions assigned by continued merging
  std::size_t ClosedVoxels = 0;    ///< added by the closing
  std::size_t FilledVoxels = 0;    ///< added by filling enclosed holes
  std::size_t PeeledVoxels = 0;    ///< removed by the boundary peel
  std::size_t DepthBounded = 0;    ///< zone voxels beyond the depth bound made background
  std::vector<StageTiming> Timings;
};

/// Called as the catch goes on: the fraction done (0 to 1) and the stage being entered.
using CatcherProgress = std::function<void(double fraction, const char* stage)>;

/// Runs the catcher, consuming the input's arrays. Throws pvg::InputError for unusable input
/// (see BuildSweepLattice; an empty or constant volume; no constraint inside the volume).
PVGSEGMENTATION_EXPORT CatcherResult CatchVolume(CatcherInput input,
                                                 const CatcherOptions& options = CatcherOptions(),
                                                 const CatcherProgress& progress = nullptr);

/// The intensity range SRM quantises to 256 levels: the data's range when it spans at most
/// 256 integer levels, else the 0.1 and 99.9 percentiles.
PVGSEGMENTATION_EXPORT std::pair<float, float> SegmentationRange(const ScalarGrid& grid);

/**
 * The index of the most stable result on a Q ladder: the one whose Dice overlap with its
 * neighbours on the ladder (the smaller of the two; one at the ends) is largest, ties to the
 * larger Q. Results with no voxel never win unless all are empty.
 */
PVGSEGMENTATION_EXPORT std::size_t ChooseStableQ(
  const std::vector<std::vector<std::uint8_t>>& masks);

/// Dice overlap 2|A n B| / (|A| + |B|) of two masks (1 when both are empty).
PVGSEGMENTATION_EXPORT double Dice(const std::vector<std::uint8_t>& a,
                                   const std::vector<std::uint8_t>& b);
}

#endif
