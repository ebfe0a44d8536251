// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgGimpPattern.h"

#include "pvgError.h"

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sys/stat.h>

namespace pvg
{
namespace
{
std::uint32_t BigEndian(const std::vector<unsigned char>& b, std::size_t at)
{
  return (std::uint32_t(b[at]) << 24) | (std::uint32_t(b[at + 1]) << 16) |
    (std::uint32_t(b[at + 2]) << 8) | std::uint32_t(b[at + 3]);
}

bool Exists(const std::string& path)
{
  struct stat s;
  return !path.empty() && ::stat(path.c_str(), &s) == 0;
}
}

GimpPattern ParseGimpPattern(const std::vector<unsigned char>& bytes, const std::string& what)
{
  if (bytes.size() < 24 || bytes[20] != 'G' || bytes[21] != 'P' || bytes[22] != 'A' ||
      bytes[23] != 'T')
  {
    throw InputError(what + ": not a GIMP pattern (no GPAT magic)");
  }
  const std::uint32_t headerSize = BigEndian(bytes, 0);
  const std::uint32_t version = BigEndian(bytes, 4);
  const std::uint32_t width = BigEndian(bytes, 8);
  const std::uint32_t height = BigEndian(bytes, 12);
  const std::uint32_t depth = BigEndian(bytes, 16);
  if (version != 1)
  {
    throw InputError(what + ": GIMP pattern version " + std::to_string(version) +
                     " (only version 1 exists)");
  }
  if (headerSize < 24 || headerSize > bytes.size())
  {
    throw InputError(what + ": GIMP pattern header size " + std::to_string(headerSize) +
                     " is out of range");
  }
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
  {
    throw InputError(what + ": GIMP pattern of " + std::to_string(width) + "x" +
                     std::to_string(height) + " pixels (1 to 16384 each way)");
  }
  if (depth < 1 || depth > 4)
  {
    throw InputError(what + ": GIMP pattern with " + std::to_string(depth) +
                     " bytes per pixel (1 to 4)");
  }
  const std::size_t pixels = static_cast<std::size_t>(width) * height * depth;
  if (bytes.size() - headerSize < pixels)
  {
    throw InputError(what + ": truncated GIMP pattern (" +
                     std::to_string(bytes.size() - headerSize) + " of " + std::to_string(pixels) +
                     " pixel bytes)");
  }
  GimpPattern pattern;
  std::string name(bytes.begin() + 24, bytes.begin() + headerSize);
  pattern.Name = name.substr(0, name.find('\0'));
  pattern.Width = static_cast<int>(width);
  pattern.Height = static_cast<int>(height);
  pattern.Bytes = static_cast<int>(depth);
  pattern.Pixels.assign(bytes.begin() + headerSize, bytes.begin() + headerSize + pixels);
  return pattern;
}

GimpPattern ReadGimpPattern(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    throw InputError(path + ": cannot open the file");
  }
  const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)),
                                         std::istreambuf_iterator<char>());
  if (in.bad())
  {
    throw InputError(path + ": cannot read the file");
  }
  return ParseGimpPattern(bytes, path);
}

std::string GimpPatternDirectory()
{
  if (const char* env = std::getenv("PVG_GIMP_PATTERNS"))
  {
    return Exists(env) ? std::string(env) : std::string();
  }
  const std::string installed = "/usr/share/gimp/2.0/patterns";
  return Exists(installed) ? installed : std::string();
}

std::string FindGimpPattern(const std::string& relativePath)
{
  const std::string folder = GimpPatternDirectory();
  const std::string path = folder + "/" + relativePath;
  return !folder.empty() && Exists(path) ? path : std::string();
}
}
