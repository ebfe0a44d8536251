// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgOrientedGuidance.h
 * @brief The guidance of an oriented texture: its flow field and the slices of its reference
 *        volume by slant.
 *
 * Owada, "Practical Volume Graphics", section 4.4.3:
 * - the *reference volume* (64^3) is the top face of the reference cube, synthesized from the
 *   selected rectangle (an isotropic image of the fibres' cross-section), swept vertically, so
 *   that every horizontal slice is that face and the flow is vertical everywhere. Here it is not
 *   stored: a point (x, y, z) of the volume is the top face's pixel (x, y);
 * - the *flow field* is "one thin-plate interpolation per xyz component" of the arrows,
 *   "combined and normalised"; where it vanishes (a singular point) the pixel gets a random
 *   orientation, here a pseudo-random one keyed to the position (so the same cut gives the same
 *   bytes);
 * - each section pixel is matched against "a slanted 2D square region at the centre of the
 *   reference volume", 45x45, whose slant (the angle between its normal and the flow) equals
 *   that of the section at the pixel; the slices are cached "using discretized slant angles as
 *   keys (a discretization step is pi/32)". Here all 17 slices (slant 0, pi/32, ..., pi/2) are
 *   made once per model, each rotated so that the flow projected onto it runs along its x
 *   axis; the section pixel's neighbourhood is rotated so that the flow projected onto the
 *   section runs along the same axis (pvg::SynthesisOptions::TargetDirection).
 *
 * A slice of slant t through the volume's centre c: its x axis b = (0, cos t, sin t) (the
 * projected flow), its y axis a = (1, 0, 0); the volume does not vary with z, so the slice's
 * pixel (i, j) is the top face at (c + j - 22, c + (i - 22) cos t), bilinear. At slant 0 it is
 * the top face itself (across the fibres); at pi/2 every column repeats one row of it: stripes
 * along the flow.
 */
#ifndef pvgOrientedGuidance_h
#define pvgOrientedGuidance_h

#include "PVGIllustrationModule.h"
#include "pvgIllustrationModel.h"
#include "pvgTextureExemplar.h"
#include "pvgThinPlate.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace pvg
{
struct OrientedOptions
{
  int VolumeSize = 64;     ///< the reference volume's side (the dissertation: 64)
  int SliceSize = 45;      ///< the slices' side (the dissertation: 45, inside the volume)
  int SlantSteps = 16;     ///< slant bins over [0, pi/2]: a step of pi/32 (the dissertation)
  int Padding = 3;         ///< edge pixels repeated around each stacked slice (never copied)
  double Singular = 1e-3;  ///< below this length the interpolated flow is singular
  double RandomCell = 1.0 / 64; ///< the random orientation is constant on cells of this size
                                ///< (a fraction of the model's size: the volume's voxel)
};

/// The most arrows a flow field interpolates; more are subsampled (pvg::FarthestPointSubset).
constexpr std::size_t MaximumFlowArrows = 2000;

/**
 * The flow of an oriented region from its arrows (each taken as a unit vector): one 3D
 * thin-plate interpolation (phi = r^3 with a linear term) per component. Arrows that do not
 * determine a 3D linear term fall back, in this order: all in one plane (arrows drawn on one
 * section, the dissertation's usual case) to a 2D thin-plate (r^2 log r) in that plane, the
 * field constant across it; on one line or two arrows to Shepard's inverse-distance weights
 * (power 2); a single arrow to a constant field.
 */
class PVGILLUSTRATION_EXPORT FlowField
{
public:
  FlowField() = default;
  /// `modelSize` scales the random cells. Throws pvg::InputError without arrows.
  FlowField(const std::vector<FlowArrow>& arrows, double modelSize,
            const OrientedOptions& options = {});
  /// The unit flow at p; `singular` (optional) tells whether it is the random orientation.
  Vec3 Evaluate(const Vec3& p, bool* singular = nullptr) const;
  /// "thin-plate 3D", "thin-plate 2D (coplanar arrows)", "inverse distance", "constant".
  const std::string& Method() const { return this->Kind; }

private:
  Vec3 Interpolate(const Vec3& p) const;

  std::string Kind;
  std::vector<FlowArrow> Arrows; // directions normalised
  std::optional<ThinPlate3> Volume[3];
  std::optional<ThinPlate2> Plane[3];
  Vec3 PlaneOrigin{}, PlaneU{}, PlaneV{};
  double Cell = 1.0 / 64, Singular = 1e-3;
};

/// The slant bin of an angle in [0, pi/2]: round(slant / step), step = (pi/2) / steps.
PVGILLUSTRATION_EXPORT int SlantBin(double slant, int steps);

/// The reference volume's slices by slant, stacked side by side for one exemplar.
struct PVGILLUSTRATION_EXPORT OrientedReference
{
  SynthesisImage Top;          ///< the volume's top face (VolumeSize^2, the exemplar's channels)
  std::vector<int> TopSource;  ///< per top pixel, the rectangle's exemplar pixel it came from
  int Bins = 0;                ///< slices (SlantSteps + 1)
  int SliceStride = 0;         ///< SliceSize + 2 Padding: slice b starts at column b * stride
  SynthesisImage Slices;       ///< Bins slices side by side, padded
  SynthesisImage Control;      ///< per stacked pixel its bin's control value (b + 0.5) / Bins
  std::vector<unsigned char> Admissible; ///< 0 on the padding
  std::vector<int> Source;     ///< per stacked pixel the rectangle exemplar's pixel (nearest)
};

/**
 * Synthesizes the top face from `rectangle` (level 0 of the region's isotropic exemplar, Wei &
 * Levoy with k-coherence, seeded by `seed`) and slices the swept volume at every slant bin.
 */
PVGILLUSTRATION_EXPORT OrientedReference MakeOrientedReference(const TextureExemplar& rectangle,
                                                               std::uint64_t seed,
                                                               const OrientedOptions& options = {});

/// One pixel of an oriented section's guidance.
struct OrientedTarget
{
  float DirectionX = 1.0f, DirectionY = 0.0f; ///< the projected flow in section pixels (unit)
  int Bin = 0;                                ///< the slant bin
  bool Singular = false;                      ///< the flow was the random orientation
};

/**
 * The guidance of a section pixel at point p, with ex and ey the unit 3D directions of the
 * section's x (sweep) and y (stroke) axes there: the slant is the angle between the section's
 * normal ex x ey and the flow, the direction the flow projected onto (ex, ey), (1, 0) where that
 * projection vanishes (across the fibres, where every direction is alike).
 */
PVGILLUSTRATION_EXPORT OrientedTarget OrientedTargetAt(const FlowField& flow, const Vec3& p,
                                                       const Vec3& ex, const Vec3& ey,
                                                       int steps);
}

#endif
