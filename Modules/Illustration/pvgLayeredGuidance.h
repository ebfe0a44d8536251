// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgLayeredGuidance.h
 * @brief The two control maps of a layered texture (dissertation, section 4.4.2, Figure 4.10).
 *
 * - Reference control map: the two strokes on the reference image (upper bound, depth 0; lower
 *   bound, depth 1), their ends joined by straight lines, carve out the part of the image that
 *   is used; a 2D thin-plate interpolation (phi = r^2 log r) of 0 along the upper stroke and 1
 *   along the lower one, sampled on every pixel, is the reference control map.
 * - Depth field: Turk & O'Brien's 3D variational interpolation (phi = r^3 with a linear term)
 *   of 0 on the upper bound and 1 on the lower bound of the model (a region's surface: its
 *   vertices; or a 3D polyline: points along it), each bound subsampled evenly (farthest-point
 *   sampling) to at most half of MaximumConstraints. Sampled on a section, it is the target
 *   control map.
 */
#ifndef pvgLayeredGuidance_h
#define pvgLayeredGuidance_h

#include "PVGIllustrationModule.h"
#include "pvgIllustrationModel.h"
#include "pvgThinPlate.h"

#include <vector>

namespace pvg
{
struct LayeredGuidanceOptions
{
  /// Spacing of the constraint points along the image strokes, in pixels.
  double ImageSpacing = 2.0;
  /// Constraints of the 3D depth field, both bounds together (a dense LU of this size is
  /// solved once per model: 2000 take about a second here).
  std::size_t MaximumConstraints = 2000;
  /// Points per polyline bound before subsampling: this many along its length.
  int PolylineSamples = 200;
};

/// The part of a reference image a layered texture uses, with its control map.
struct PVGILLUSTRATION_EXPORT LayeredReference
{
  int OffsetX = 0, OffsetY = 0;          ///< the crop's origin in the image (top-left)
  SynthesisImage Colour;                 ///< the crop: the carved part's bounding box
  SynthesisImage Control;                ///< reference control map on the crop (one channel)
  std::vector<unsigned char> Admissible; ///< per crop pixel: inside the carved polygon
};

/// The carved polygon: the upper stroke, then the lower one reversed (ends joined).
PVGILLUSTRATION_EXPORT Polyline2 CarvedPolygon(const RegionTexture& texture);

/// Point in polygon (even-odd rule) for image pixel centres.
PVGILLUSTRATION_EXPORT bool InsidePolygon(const Polyline2& polygon, double x, double y);

/// The reference control map of a layered texture. Throws pvg::InputError (naming `what`)
/// when the strokes are degenerate.
PVGILLUSTRATION_EXPORT LayeredReference
MakeLayeredReference(const RegionTexture& texture, const std::string& what,
                     const LayeredGuidanceOptions& options = LayeredGuidanceOptions());

/// The constraint points of one bound: the vertices of a region's surface or points along a
/// polyline, subsampled to at most `count`.
PVGILLUSTRATION_EXPORT std::vector<Vec3> BoundPoints(const IllustrationModel& model,
                                                     const ModelBound& bound, std::size_t count,
                                                     int polylineSamples);

/// The depth field of a layered region: 0 on its upper bound, 1 on its lower bound. Throws
/// pvg::InputError naming the region when the bounds are degenerate.
PVGILLUSTRATION_EXPORT ThinPlate3
MakeDepthField(const IllustrationModel& model, int region,
               const LayeredGuidanceOptions& options = LayeredGuidanceOptions());
}

#endif
