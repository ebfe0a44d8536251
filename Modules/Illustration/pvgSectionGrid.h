// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgSectionGrid.h
 * @brief The parameterisation of a cut's section and the region of every section pixel.
 *
 * Owada, "Practical Volume Graphics", section 4.4: "the y-axis is defined along the cutting
 * stroke and the x-axis is defined along the sweeping direction. The starting point of the
 * stroke becomes y = 0 and the corner of the model's bounding box nearest the screen becomes
 * x = 0. The imported surface mesh is scaled so that the size of the bounding box equals 1,
 * and the pixel size of the synthesized texture is 1/150 to 1/400." Here the size of the box
 * is its largest side, the pixel 1/300 of it by default, and the grid covers the box's depth
 * range (x) and the whole stroke (y). Pixel (i, j) is the point of the swept surface at depth
 * near + (i + 0.5) pixels and at arc length (j + 0.5) pixels along the stroke. For a
 * perspective camera the sweep follows the rays and the arc length is measured at the depth of
 * the box's centre.
 *
 * Each row of the section is one viewing ray (the sweep of one stroke point), so the region of
 * every pixel of a row follows from where that ray crosses the regions' meshes (watertight
 * crossings, pvgPointInMesh.h): a pixel lies inside a mesh when an odd number of crossings lie
 * nearer; its region is the innermost region whose mesh contains it.
 */
#ifndef pvgSectionGrid_h
#define pvgSectionGrid_h

#include "PVGIllustrationModule.h"
#include "pvgIllustrationModel.h"

#include <vector>

namespace pvg
{
struct SectionOptions
{
  /// Pixel size as a fraction of the model's size (the largest side of its bounding box).
  double PixelSize = 1.0 / 300.0;
  /// The stroke is resampled every this many display pixels, as the cutting surface is
  /// (pvg::StrokeSurfaceOptions::Spacing), so the grid lies on that surface.
  double StrokeSpacing = 4.0;
  /// The largest section side in pixels (a longer stroke or a finer pixel is refused).
  int MaximumSide = 4096;
};

class PVGILLUSTRATION_EXPORT SectionGrid
{
public:
  /**
   * The grid of `stroke` through `model`. Throws pvg::InputError when the stroke has fewer than
   * two distinct points, its camera is invalid, the model lies (partly) behind a perspective
   * camera, the section would exceed MaximumSide, or the pixel size is not in (0, 0.5].
   */
  SectionGrid(const IllustrationModel& model, const Stroke& stroke,
              const SectionOptions& options = SectionOptions());

  int Width() const { return this->Columns; }       ///< along the sweep (x)
  int Height() const { return this->Rows; }         ///< along the stroke (y)
  double PixelWorld() const { return this->Pixel; } ///< world size of a pixel
  double ModelSize() const { return this->Size; }
  double NearDepth() const { return this->Near; }

  /// The point of the swept surface at continuous pixel coordinates (pixel i's centre is i+0.5).
  Vec3 PointAt(double x, double y) const;
  /// Pixel coordinates (x, y) of a point on (or near) the swept surface.
  std::array<double, 2> ParameterOf(const Vec3& point) const;

  /// Per pixel (y * Width + x), the innermost region containing it, -1 for none.
  const std::vector<int>& Regions() const { return this->Region; }
  /// Pixels per region.
  std::vector<std::size_t> RegionPixels(std::size_t regions) const;

private:
  Point2 StrokeAt(double arc) const; // display point at a display arc length

  CameraFrame Frame;
  Polyline2 Path; // the stroke resampled, display pixels
  std::vector<double> Arc;
  double DisplayPerPixel = 1.0; // display arc length per section pixel
  double Pixel = 0.0, Size = 0.0, Near = 0.0;
  int Columns = 0, Rows = 0;
  std::vector<int> Region;
};
}

#endif
