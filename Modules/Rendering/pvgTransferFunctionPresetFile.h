// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgTransferFunctionPresetFile.h
 * @brief Transfer functions in ParaView's colour-map preset JSON.
 *
 * A ParaView preset file is a JSON array of presets (a single object is accepted too), each
 * with "Name", "RGBPoints" ([x, r, g, b, ...]) and optionally "Points" (opacity as
 * [x, alpha, midpoint, sharpness, ...]) and "ColorSpace". ParaView applies a preset to the data
 * range of the array it colours; PVG does the same unless the preset carries the key
 * "AbsoluteRange": true (its x values are then data values, e.g. Hounsfield units for CT).
 */
#ifndef pvgTransferFunctionPresetFile_h
#define pvgTransferFunctionPresetFile_h

#include "PVGRenderingModule.h"

#include <array>
#include <string>
#include <vector>

namespace pvg
{
/// The most points a preset's "RGBPoints" or "Points" may hold. ParaView's own maps hold up
/// to a few hundred; VTK's transfer functions re-sort on every added point (quadratic), and
/// 4096 points load in well under a second, while 200,000 took minutes.
constexpr std::size_t MaximumPresetPoints = 4096;

struct PVGRENDERING_EXPORT TransferFunctionPreset
{
  std::string Name;
  std::string ColorSpace = "RGB";                   ///< RGB, HSV, Lab, Diverging (ParaView's names)
  std::vector<std::array<double, 4>> RGBPoints;     ///< x, r, g, b
  std::vector<std::array<double, 4>> OpacityPoints; ///< x, alpha, midpoint, sharpness
  bool AbsoluteRange = false;

  /// The x range the preset's points span.
  std::array<double, 2> PointRange() const;
  /// Maps an x of the preset to a data value, given the data's scalar range.
  double MapToData(double x, const double dataRange[2]) const;
};

/// Reads every preset of a ParaView preset file. Throws pvg::InputError naming the file and
/// the field ("presets.json: preset 0: field 'RGBPoints' must hold 4 numbers per point").
PVGRENDERING_EXPORT std::vector<TransferFunctionPreset> ReadPresetFile(const std::string& path);

/// Parses preset JSON text; `source` names it in messages.
PVGRENDERING_EXPORT std::vector<TransferFunctionPreset> ParsePresets(const std::string& text,
                                                                     const std::string& source);

/// Writes presets as a ParaView preset file (atomically).
PVGRENDERING_EXPORT void WritePresetFile(const std::string& path,
                                         const std::vector<TransferFunctionPreset>& presets);

/// The folder of presets shipped with PVG (Data/Presets).
PVGRENDERING_EXPORT std::string PresetDirectory();

/// Names of the shipped presets (file names without ".json"), sorted.
PVGRENDERING_EXPORT std::vector<std::string> ShippedPresetNames();

/**
 * Resolves a preset given by path or by the name of a shipped preset ("mri-head"); returns
 * the first preset of the file. Throws pvg::InputError listing the shipped names if neither.
 */
PVGRENDERING_EXPORT TransferFunctionPreset LoadPreset(const std::string& pathOrName);

/// The preset PVG chooses for a volume when none is given: by modality hints in its
/// scalar range (negative values down to about -1000 suggest CT in Hounsfield units).
PVGRENDERING_EXPORT std::string DefaultPresetName(const double scalarRange[2], int components);
}

#endif
