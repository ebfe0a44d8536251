// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgJsonFormats.h
 * @brief Read, write and validate PVG's JSON formats (Documentation/formats.md).
 *
 * Camera: {"position":[x,y,z], "focal_point":[x,y,z], "view_up":[x,y,z], "view_angle":30,
 *          "parallel_projection":false, "parallel_scale":1, "clipping_range":[n,f],
 *          "window_size":[w,h]}
 * Stroke: {"camera":{...}, "points":[[x,y],...], "closed":true|false}, display pixels,
 *          origin bottom-left; "closed" may be left out (ends within 20 px make it closed).
 *
 * Parsing throws pvg::InputError whose one-line message names the source and the field,
 * e.g. "stroke.json: field 'camera.window_size' must be an array of 2 positive integers".
 */
#ifndef pvgJsonFormats_h
#define pvgJsonFormats_h

#include "PVGCoreModule.h"
#include "pvgCamera.h"
#include "pvgStrokeGeometry.h"

#include <string>

namespace pvg
{
/// Parses camera JSON text; `source` names it in error messages (a file name, "camera").
PVGCORE_EXPORT Camera ParseCamera(const std::string& text, const std::string& source);
PVGCORE_EXPORT std::string FormatCamera(const Camera& camera);
PVGCORE_EXPORT Camera ReadCameraFile(const std::string& path);
/// Written atomically (temporary name, then rename).
PVGCORE_EXPORT void WriteCameraFile(const std::string& path, const Camera& camera);

PVGCORE_EXPORT Stroke ParseStroke(const std::string& text, const std::string& source);
PVGCORE_EXPORT std::string FormatStroke(const Stroke& stroke);
PVGCORE_EXPORT Stroke ReadStrokeFile(const std::string& path);
PVGCORE_EXPORT void WriteStrokeFile(const std::string& path, const Stroke& stroke);
}

#endif
