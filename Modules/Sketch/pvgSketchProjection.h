// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgSketchProjection.h
 * @brief Between the screen and the voxel grid: boxes, picking the surface, cut regions.
 *
 * The sketch operations take strokes in display pixels with their cameras
 * (Documentation/formats.md). These helpers bound the voxels a screen region can reach, find where
 * a stroke lies on the visible (active) surface, and build the screen region a cutting stroke
 * removes (dissertation, section 3.4: "both ends of the cutting stroke are extended until they
 * intersect or reach the edges of the screen"; the region to the left of the stroke is deleted).
 */
#ifndef pvgSketchProjection_h
#define pvgSketchProjection_h

#include "PVGSketchModule.h"
#include "pvgSketchGrid.h"
#include "pvgSketchRaster.h"
#include "pvgStrokeGeometry.h"

#include <optional>
#include <vector>

namespace pvg
{
/// The voxels that project into the screen rectangle [x0, x1] x [y0, y1] at depths within
/// [near, far] (a box around the frustum piece), clipped to the grid.
PVGSKETCH_EXPORT VoxelBox ScreenBoxToVoxels(const SketchGrid& grid, const CameraFrame& frame,
                                            double x0, double y0, double x1, double y1, double near,
                                            double far);

/// Camera coordinates (right, up, depth from the eye) of voxel (i, j, k): linear in the indices,
/// so an operation walks them with nine multiply-adds per voxel instead of a world point and
/// three dot products.
struct PVGSKETCH_EXPORT VoxelCameraMap
{
  VoxelCameraMap(const SketchGrid& grid, const CameraFrame& frame);
  Vec3 At(double i, double j, double k) const
  {
    return { this->Base[0] + i * this->Step[0][0] + j * this->Step[1][0] + k * this->Step[2][0],
             this->Base[1] + i * this->Step[0][1] + j * this->Step[1][1] + k * this->Step[2][1],
             this->Base[2] + i * this->Step[0][2] + j * this->Step[1][2] + k * this->Step[2][2] };
  }
  Vec3 Base;
  Vec3 Step[3];
};

/**
 * The screen rectangle and the depth range that the voxels of an inclusive index box project
 * to: screen = {x0, y0, x1, y1}, depth = {near, far}. The projection of a box in front of the
 * eye lies in the convex hull of its corners' projections (a perspective projection keeps
 * segments straight), so the corners bound it. Returns false when a corner is not in front of
 * the eye (depth <= 0): then nothing is bounded.
 */
PVGSKETCH_EXPORT bool ScreenBoundsOfBox(const CameraFrame& frame, const VoxelCameraMap& map,
                                        const int lo[3], const int hi[3], double screen[4],
                                        double depth[2]);

/// The voxels within a world-space box given by corner points (any number of them).
PVGSKETCH_EXPORT VoxelBox PointsToVoxels(const SketchGrid& grid, const std::vector<Vec3>& points,
                                         int margin = 2);

/// First point where the ray through a display point enters an Active voxel, refined to the
/// boundary; empty when the ray misses (Deactivated voxels are transparent).
PVGSKETCH_EXPORT std::optional<Vec3> PickSurface(const SketchGrid& grid, const CameraFrame& frame,
                                                 double x, double y);

/// The 3D points of a stroke on the active surface (resampled every `spacing` pixels). Throws
/// pvg::InputError naming `what` when more than a tenth of the points miss the model.
PVGSKETCH_EXPORT std::vector<Vec3> StrokeOnSurface(const SketchGrid& grid, const Stroke& stroke,
                                                   const std::string& what, double spacing = 3.0);

/**
 * The screen region to the left of an open cutting stroke, as a mask that also covers the
 * projection of the whole grid (so that voxels off screen are classified too). The ends are
 * extended along their directions until they meet each other or leave the screen; the region
 * is then closed along the screen border. Throws pvg::InputError on a stroke of under 2 points
 * or of no length.
 */
PVGSKETCH_EXPORT Mask2 LeftOfStroke(const SketchGrid& grid, const Stroke& stroke);

/// Removes every Active or Deactivated voxel that projects into `region` (from `camera`):
/// state `to` is written instead (Empty for a cut), only over voxels of state `from`
/// (0: both Active and Deactivated). Returns the number of changed voxels.
PVGSKETCH_EXPORT std::size_t ApplyScreenRegion(SketchGrid& grid, const Camera& camera,
                                               const Mask2& region, std::uint8_t from,
                                               std::uint8_t to, bool inside = true);

/// Principal axes of a point set: centroid and the unit normal of the best-fit plane.
PVGSKETCH_EXPORT void FitPlane(const std::vector<Vec3>& points, Vec3& centroid, Vec3& normal);
}

#endif
