// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgIllustrationModelParsing.h
 * @brief Private to PVG::Illustration: the JSON helpers of the model file's reader, shared by
 *        pvgIllustrationModel.cxx (the document, regions, nesting) and
 *        pvgIllustrationTexture.cxx (a region's texture and its guidance).
 */
#ifndef pvgIllustrationModelParsing_h
#define pvgIllustrationModelParsing_h

#include "pvgIllustrationModel.h"

#include <nlohmann/json.hpp>

#include <string>

namespace pvg
{
namespace modelfile
{
// Limits (Documentation/formats.md, "Illustration model"): a model of hundreds of regions is
// not what the method is for; guidance of a million points is not drawn by hand.
constexpr std::size_t MaximumRegions = 256;
constexpr std::size_t MaximumGuidancePoints = 100000;
constexpr double CoordinateLimit = 1e15;
// Three pyramid levels need a 12x12 reference at least (3 pixels at the coarsest level).
constexpr int MinimumRectangle = 12;

/// Throws pvg::InputError "SOURCE: WHAT".
[[noreturn]] void Fail(const std::string& source, const std::string& what);
/// The member `key` of an object, or nullptr.
const nlohmann::json* Find(const nlohmann::json& object, const char* key);
/// A non-empty string member ("" when absent and not required).
std::string String(const nlohmann::json& object, const char* key, const std::string& source,
                   const std::string& field, bool required = true);
/// A region's texture object, its images read (files resolved against `base`).
RegionTexture ParseTexture(const nlohmann::json& value, const std::string& source,
                           const std::string& field, const std::string& base);
}
}

#endif
