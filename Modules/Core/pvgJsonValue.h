// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgJsonValue.h
 * @brief Parsing JSON text and reading its numbers within limits, for every PVG JSON format.
 *
 * Valid JSON may still be unusable: `1e999` is valid JSON but overflows a double (nlohmann
 * throws out_of_range.406 for it, which is not a syntax error), `4294967360` read as an `int`
 * wraps to 64, and a text file may be a device that never ends. Every PVG format (strokes,
 * cameras, contour stacks, sketch scripts, presets) parses through ParseJson and reads its
 * numbers with JsonReal / JsonInteger, so each of these is one pvg::InputError naming the
 * source and the field. Limits are documented in Documentation/formats.md ("Limits").
 */
#ifndef pvgJsonValue_h
#define pvgJsonValue_h

#include "PVGCoreModule.h"

#include <nlohmann/json.hpp>

#include <string>

namespace pvg
{
/// Parses JSON text. Syntax errors, numbers beyond a double's range and any other parser
/// failure become pvg::InputError "SOURCE: not valid JSON (...)".
PVGCORE_EXPORT nlohmann::json ParseJson(const std::string& text, const std::string& source);

/// A finite number with |value| <= limit, or InputError "SOURCE: field 'FIELD' must be ...".
PVGCORE_EXPORT double JsonReal(const nlohmann::json& value, const std::string& source,
                               const std::string& field, double limit = 1e15);

/// An integer in [lo, hi] written as a JSON integer (or a real with no fraction), checked
/// before any conversion, so 4294967360 is refused rather than taken as 64.
PVGCORE_EXPORT long long JsonInteger(const nlohmann::json& value, const std::string& source,
                                     const std::string& field, long long lo, long long hi);
}

#endif
