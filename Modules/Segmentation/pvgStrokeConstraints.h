// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgStrokeConstraints.h
 * @brief Foreground and background constraints around a stroke's 3D path, and its inside.
 *
 * Owada, "Practical Volume Graphics", section 6.3.2: each point of the 3D path is offset by
 * +-e D/|D|, D = view vector x path tangent, e = 2R; the points on the right-hand side of the
 * drawing direction are foreground constraints, the others background. PVG detects the
 * orientation of closed strokes instead of demanding clockwise ones: a counter-clockwise loop
 * has its inside on the left, and the sides swap.
 */
#ifndef pvgStrokeConstraints_h
#define pvgStrokeConstraints_h

#include "PVGSegmentationModule.h"
#include "pvgCamera.h"
#include "pvgDepthPath.h"
#include "pvgRegionMerging.h"
#include "pvgSilhouette.h"
#include "pvgStrokeGeometry.h"
#include "pvgSweepLattice.h"

#include <cstdint>
#include <vector>

namespace pvg
{
struct StrokeConstraints
{
  std::vector<Vec3> Path;       ///< the 3D path, one point per lattice column
  std::vector<Vec3> Foreground; ///< path points offset to the inside
  std::vector<Vec3> Background; ///< path points offset to the outside
  bool InsideOnRight = true;    ///< false for a counter-clockwise closed stroke
};

/**
 * Constraints around a 3D path: each point offset by `offset` (e) along D = view x tangent,
 * the view vector taken from the camera's eye (or its direction, for parallel projection).
 */
PVGSEGMENTATION_EXPORT StrokeConstraints OffsetPath(const std::vector<Vec3>& path, bool closed,
                                                    bool insideOnRight, const Camera& camera,
                                                    double offset);

/// The 3D path of a depth path on its lattice, and its constraints offset by `offset` (e);
/// the inside is on the right unless the closed stroke runs counter-clockwise.
PVGSEGMENTATION_EXPORT StrokeConstraints MakeStrokeConstraints(const SweepLattice& lattice,
                                                               const DepthPath& path,
                                                               const Stroke& stroke, double offset);

/**
 * One SeedLabel per voxel: the voxel nearest each constraint point gets its label; a voxel
 * claimed by both sides gets none. Points outside the grid are ignored.
 */
PVGSEGMENTATION_EXPORT std::vector<std::uint8_t> SeedVolume(const ScalarGrid& grid,
                                                            const StrokeConstraints& constraints);

/// Where a voxel's centre projects, relative to a closed stroke (InsideStrokeMask).
enum StrokeZone : std::uint8_t
{
  OutsideZone = 0, ///< beyond the ring: not looked at
  RingZone = 1,    ///< outside the stroke by more than the error margin: background
  MarginZone = 2,  ///< within the error margin outside the stroke: undecided
  InsideZone = 3   ///< inside the stroke: inside the sweep surface
};

/**
 * The StrokeZone of each voxel, projecting its centre through the stroke's camera. Inside
 * the closed stroke is the inside of the sweep surface (section 6.3.2: "only those voxels
 * inside of the sweep surface are returned"); a voxel up to `marginPixels` outside may still
 * belong to the object (the hand strays), one further out, up to `ringPixels`, does not.
 */
PVGSEGMENTATION_EXPORT std::vector<std::uint8_t> InsideStrokeMask(const ScalarGrid& grid,
                                                                  const Stroke& stroke,
                                                                  double marginPixels,
                                                                  double ringPixels);

/**
 * The depth bound along the view (issue 14, precision): a closed stroke says where the object
 * is across the view; along it, the 3D path (the silhouette, where the view grazes the object)
 * says where it is. The object is taken to be no deeper than it is wide: zone voxels (inside
 * or within the margin) whose depth along the view lies more than `factor` times half the
 * path's smaller extent across the view (along the camera's right or up axis) in front of the
 * path's nearest point or behind its farthest become RingZone (background seeds). Returns
 * how many changed; `factor` <= 0 changes nothing.
 */
PVGSEGMENTATION_EXPORT std::size_t BoundZonesAlongView(const ScalarGrid& grid,
                                                       const Camera& camera,
                                                       const std::vector<Vec3>& path,
                                                       double factor,
                                                       std::vector<std::uint8_t>& zones);

/**
 * For an open stroke: RingZone for each voxel whose centre projects into the band from
 * `marginPixels` to `marginPixels + widthPixels` on the left of the drawing direction (the
 * outside: the right-hand side is inside), OutsideZone elsewhere.
 */
PVGSEGMENTATION_EXPORT std::vector<std::uint8_t> OutsideBandMask(const ScalarGrid& grid,
                                                                 const Stroke& stroke,
                                                                 double marginPixels,
                                                                 double widthPixels);
}

#endif
