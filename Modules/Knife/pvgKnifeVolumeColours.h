// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgKnifeVolumeColours.h
 * @brief The caps of a mesh made from a volume (a caught brain, a CT organ) coloured by the
 * volume seen through a transfer function.
 *
 * Owada, "Practical Volume Graphics", section 7.2 (cross-sections show the inside): at every
 * cap vertex the volume's first component is sampled trilinearly (the voxel values at the
 * voxel centres, origin + index x spacing, clamped at the volume's faces) and mapped through
 * the colour of a transfer-function preset (pvgTransferFunctionPresetFile.h; the presets of
 * `pvg render`, stretched over the volume's scalar range unless "AbsoluteRange", evaluated by
 * vtkColorTransferFunction as the volume renderer evaluates them).
 */
#ifndef pvgKnifeVolumeColours_h
#define pvgKnifeVolumeColours_h

#include "PVGKnifeModule.h"
#include "pvgKnifeCapTexture.h"

#include <array>
#include <memory>
#include <string>
#include <vector>

class vtkImageData;

namespace pvg
{
/// A scalar volume in plain C++: voxel values (component 0) at origin + index x spacing.
struct PVGKNIFE_EXPORT ScalarVolume
{
  std::array<int, 3> Dimensions{ 0, 0, 0 };
  Vec3 Origin{ 0, 0, 0 };
  Vec3 Spacing{ 1, 1, 1 };
  std::vector<float> Values; ///< x fastest
  std::array<double, 2> Range{ 0, 0 };

  /// Trilinear interpolation at a point of data coordinates, clamped to the volume's box.
  double Sample(const Vec3& point) const;
  /// The smallest voxel side.
  double SmallestSpacing() const;
};

/// Component 0 of an image as a ScalarVolume. Throws pvg::InputError (naming `source`) for an
/// empty image or one without scalars.
PVGKNIFE_EXPORT ScalarVolume ScalarVolumeFromImage(vtkImageData* image, const std::string& source);

/// A transfer function's colour as a function of the value; built once, used serially.
class PVGKNIFE_EXPORT VolumeColourMap
{
public:
  /// `presetName`: a preset file or shipped name; "" chooses as `pvg render` does
  /// (pvg::DefaultPresetName). Throws pvg::InputError for an unknown preset.
  VolumeColourMap(const std::string& presetName, const std::array<double, 2>& range,
                  int components = 1);
  ~VolumeColourMap();
  VolumeColourMap(const VolumeColourMap&) = delete;
  VolumeColourMap& operator=(const VolumeColourMap&) = delete;

  Colour3 operator()(double value) const;
  const std::string& PresetName() const { return this->Name; }

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;
  std::string Name;
};

/**
 * The colour function of the caps of a mesh whose points are `toData` (row-major 4x4 affine,
 * model to the volume's data coordinates; pvg::DataToSpaceMatrix inverted for a mesh in LPS or
 * RAS) away from `volume`'s data coordinates. `map` must outlive the function.
 */
PVGKNIFE_EXPORT CapColourFunction VolumeCapColours(const ScalarVolume& volume,
                                                   const VolumeColourMap& map,
                                                   const std::array<double, 16>& toData);

/// The identity of VolumeCapColours' `toData`.
PVGKNIFE_EXPORT std::array<double, 16> IdentityMatrix4();
}

#endif
