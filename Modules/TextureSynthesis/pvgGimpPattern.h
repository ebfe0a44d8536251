// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgGimpPattern.h
 * @brief GIMP's pattern files (*.pat): a 24-byte big-endian header, the pattern's name, raw pixels.
 *
 * Header (GIMP's devel-docs/pat.txt): header size (24 + name bytes), version (1), width, height,
 * bytes per pixel (1 grey, 2 grey+alpha, 3 RGB, 4 RGBA), the magic "GPAT"; then the name,
 * UTF-8 and NUL-terminated, filling the header; then width x height pixels, top row first.
 * Debian's gimp-data installs GIMP's patterns under /usr/share/gimp/2.0/patterns.
 */
#ifndef pvgGimpPattern_h
#define pvgGimpPattern_h

#include "PVGTextureSynthesisModule.h"

#include <string>
#include <vector>

namespace pvg
{
struct PVGTEXTURESYNTHESIS_EXPORT GimpPattern
{
  std::string Name;
  int Width = 0;
  int Height = 0;
  int Bytes = 0;                     ///< channels: 1 to 4
  std::vector<unsigned char> Pixels; ///< top row first, channels interleaved
};

/// Reads a GIMP pattern. Throws pvg::InputError naming the file: unreadable, not a pattern
/// (magic, version, header size), a size of zero or above 16384, 0 or > 4 bytes per pixel,
/// truncated.
PVGTEXTURESYNTHESIS_EXPORT GimpPattern ReadGimpPattern(const std::string& path);

/// Parses a pattern from memory (what ReadGimpPattern does after reading the file); `what`
/// names the source in error messages.
PVGTEXTURESYNTHESIS_EXPORT GimpPattern ParseGimpPattern(const std::vector<unsigned char>& bytes,
                                                        const std::string& what);

/// The folder of GIMP's installed patterns: $PVG_GIMP_PATTERNS, else /usr/share/gimp/2.0/patterns
/// when it exists, else "".
PVGTEXTURESYNTHESIS_EXPORT std::string GimpPatternDirectory();

/// A pattern by its path below that folder ("Stone/granite1.pat"), or "" when absent.
PVGTEXTURESYNTHESIS_EXPORT std::string FindGimpPattern(const std::string& relativePath);
}

#endif
