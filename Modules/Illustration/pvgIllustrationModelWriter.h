// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgIllustrationModelWriter.h
 * @brief Writes a volumetric illustration model back to its JSON file, paths relative to it.
 *
 * The model file (Documentation/formats.md, "Illustration model"; Owada, "Practical Volume
 * Graphics", chapter 4: the designer's regions, texture types, reference images and guidance)
 * is what the studio's Illustration workflow edits and saves. A model read with
 * pvg::ReadIllustrationModel and written here reads back to the same regions, textures and
 * guidance (tested). Paths: "gimp:" and "data:" names are kept as written (they name installed
 * files); every other mesh, image and labels path is written relative to the folder of the
 * file written (absolute only where no relative path exists).
 */
#ifndef pvgIllustrationModelWriter_h
#define pvgIllustrationModelWriter_h

#include "PVGIllustrationModule.h"
#include "pvgIllustrationModel.h"

#include <nlohmann/json.hpp>

#include <string>

namespace pvg
{
/// The model as the JSON document of its file; paths as written (relative to the model's own
/// folder). Layered textures get no "rect", the others no layered guidance.
PVGILLUSTRATION_EXPORT nlohmann::json IllustrationModelToJson(const IllustrationModel& model);

/**
 * A model document whose relative paths (mesh, image, labels) were written relative to
 * `fromDirectory`, rewritten relative to `toDirectory` (both made absolute first). gimp:,
 * data: and absolute paths are kept. Throws pvg::InputError when `document` is not a model
 * document (no "regions" array).
 */
PVGILLUSTRATION_EXPORT nlohmann::json RelocateModelPaths(const nlohmann::json& document,
                                                         const std::string& fromDirectory,
                                                         const std::string& toDirectory);

/// JSON text as PVG's illustration files are written: keys in the documented order, short
/// values (points, rectangles) on one line, long ones one element a line. Parses back equal.
PVGILLUSTRATION_EXPORT std::string FormatIllustrationJson(const nlohmann::json& document);

/// The text of a model file (FormatIllustrationJson).
PVGILLUSTRATION_EXPORT std::string FormatIllustrationModel(const nlohmann::json& document);

/**
 * Writes `document` (paths relative to `fromDirectory`) to `path`, paths made relative to the
 * file's folder, through pvg::AtomicFile (a temporary file renamed when complete: never half
 * written). Throws pvg::Error when the folder does not exist or the file cannot be written.
 */
PVGILLUSTRATION_EXPORT void WriteIllustrationModel(const nlohmann::json& document,
                                                   const std::string& fromDirectory,
                                                   const std::string& path);
}

#endif
