// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The header words of a VTK XML file's binary data arrays (VTK's "VTK XML formats" in the file
// formats document: header_type, compressor, format="binary"|"appended", AppendedData's
// encoding), checked against what the file holds before VTK's reader allocates from them.
#include "pvgXmlDataChecks.h"

#include "pvgError.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace pvg
{
namespace xmlio
{
namespace
{
/// A byte count held as a double, in whole digits. Header words sum beyond 2^64 (fuzz-volume-vti:
/// 2.6e19 compressed bytes), where a cast to an integer type is undefined (UBSan).
std::string Whole(double value)
{
  std::ostringstream out;
  out << std::fixed << std::setprecision(0) << value;
  return out.str();
}

constexpr double DeflateMaximumRatio = 1032.0;

/// The value of attribute `name` in the tag text `tag` ("" when absent).
std::string Attribute(const std::string& tag, const std::string& name)
{
  const std::string key = " " + name + "=\"";
  const std::size_t at = tag.find(key);
  if (at == std::string::npos)
  {
    // Attributes may follow a newline or a tab as well as a space.
    for (const char separator : { '\n', '\t', '\r' })
    {
      const std::size_t other = tag.find(separator + name + "=\"");
      if (other != std::string::npos)
      {
        const std::size_t start = other + name.size() + 3;
        const std::size_t end = tag.find('"', start);
        return end == std::string::npos ? std::string() : tag.substr(start, end - start);
      }
    }
    return std::string();
  }
  const std::size_t start = at + key.size();
  const std::size_t end = tag.find('"', start);
  return end == std::string::npos ? std::string() : tag.substr(start, end - start);
}

int Base64Value(char c)
{
  if (c >= 'A' && c <= 'Z')
    return c - 'A';
  if (c >= 'a' && c <= 'z')
    return c - 'a' + 26;
  if (c >= '0' && c <= '9')
    return c - '0' + 52;
  if (c == '+')
    return 62;
  if (c == '/')
    return 63;
  return -1;
}

/// Decodes up to `bytes` bytes of base64 from text[start...], skipping whitespace; stops at the
/// first character that is no base64 digit ('=' padding ends a group). Returns what it decoded.
std::vector<unsigned char> DecodeBase64(const std::string& text, std::size_t start,
                                        std::size_t bytes, std::size_t* consumed = nullptr)
{
  std::vector<unsigned char> out;
  unsigned int accumulator = 0;
  int bits = 0;
  std::size_t i = start;
  for (; i < text.size() && out.size() < bytes; ++i)
  {
    const char c = text[i];
    if (c == ' ' || c == '\n' || c == '\r' || c == '\t')
    {
      continue;
    }
    const int value = Base64Value(c);
    if (value < 0)
    {
      break;
    }
    accumulator = (accumulator << 6) | static_cast<unsigned int>(value);
    bits += 6;
    if (bits >= 8)
    {
      bits -= 8;
      out.push_back(static_cast<unsigned char>((accumulator >> bits) & 0xff));
    }
  }
  // A header is encoded on its own, padded to a whole group: skip to the group's end.
  while (i < text.size() && text[i] == '=')
  {
    ++i;
  }
  if (consumed)
  {
    *consumed = i - start;
  }
  return out;
}

std::uint64_t Word(const std::vector<unsigned char>& bytes, std::size_t index, int size,
                   bool bigEndian)
{
  std::uint64_t value = 0;
  for (int b = 0; b < size; ++b)
  {
    const std::size_t at = index * static_cast<std::size_t>(size) +
      static_cast<std::size_t>(bigEndian ? b : size - 1 - b);
    value = (value << 8) | bytes[at];
  }
  return value;
}

struct Layout
{
  int WordSize = 4;
  bool BigEndian = false;
  bool Compressed = false;
};

/// Checks the header of one array whose encoded bytes start at text[start] and may run to
/// text[end]. `base64` says how they are encoded; `name` names the array in messages.
void CheckHeader(const std::string& path, const std::string& name, const Layout& layout,
                 const std::string& text, std::size_t start, std::size_t end, bool base64)
{
  const std::size_t available = end > start ? end - start : 0;
  // Decoded bytes the encoded span can hold at most.
  const double capacity = base64 ? static_cast<double>(available) * 3.0 / 4.0 : available;
  auto fail = [&](const std::string& what) {
    throw InputError(path + ": data array '" + name + "' " + what +
                     " (a damaged binary header in this VTK XML file)");
  };
  auto words = [&](std::size_t count, std::size_t* consumed) {
    const std::size_t bytes = count * static_cast<std::size_t>(layout.WordSize);
    if (static_cast<double>(bytes) > capacity)
    {
      fail("has a header of " + std::to_string(bytes) + " bytes, more than the file holds");
    }
    std::vector<unsigned char> decoded;
    if (base64)
    {
      decoded = DecodeBase64(text, start, bytes, consumed);
    }
    else
    {
      decoded.assign(text.begin() + static_cast<std::ptrdiff_t>(start),
                     text.begin() + static_cast<std::ptrdiff_t>(start + bytes));
      *consumed = bytes;
    }
    if (decoded.size() < bytes)
    {
      fail("has a truncated or malformed header");
    }
    return decoded;
  };
  std::size_t consumed = 0;
  if (!layout.Compressed)
  {
    const auto head = words(1, &consumed);
    const double size = static_cast<double>(Word(head, 0, layout.WordSize, layout.BigEndian));
    if (size > capacity)
    {
      fail("announces " + Whole(size) +
           " bytes, more than the file holds");
    }
    return;
  }
  const auto first = words(1, &consumed);
  const std::uint64_t blocks = Word(first, 0, layout.WordSize, layout.BigEndian);
  if (static_cast<double>(blocks) * layout.WordSize > capacity)
  {
    fail("announces " + std::to_string(blocks) + " compressed blocks, more than the file holds");
  }
  const auto head = words(3 + static_cast<std::size_t>(blocks), &consumed);
  const double blockSize = static_cast<double>(Word(head, 1, layout.WordSize, layout.BigEndian));
  const double lastSize = static_cast<double>(Word(head, 2, layout.WordSize, layout.BigEndian));
  // VTK divides by the block size (fuzz-mesh-vtp: a header of 0 blocks of size 0 was SIGFPE);
  // its writers give the block size even for no blocks, and a last block within it.
  if (blockSize <= 0.0 || lastSize > blockSize || (blocks == 0 && lastSize != 0.0))
  {
    fail("has inconsistent block sizes (" + std::to_string(blocks) + " blocks of " +
         Whole(blockSize) + " bytes, the last " +
         Whole(lastSize) + ")");
  }
  double compressed = 0.0;
  for (std::size_t b = 0; b < blocks; ++b)
  {
    compressed += static_cast<double>(Word(head, 3 + b, layout.WordSize, layout.BigEndian));
  }
  const double left = capacity - (base64 ? static_cast<double>(consumed) * 3.0 / 4.0 : consumed);
  if (compressed > left)
  {
    fail("announces " + Whole(compressed) +
         " compressed bytes, more than the file holds");
  }
  const double uncompressed = blocks == 0
    ? 0.0
    : (static_cast<double>(blocks) - 1.0) * blockSize + (lastSize > 0 ? lastSize : blockSize);
  if (uncompressed > DeflateMaximumRatio * compressed + 64.0)
  {
    fail("announces " + Whole(uncompressed) + " bytes from " +
         Whole(compressed) +
         " compressed, beyond deflate's 1032:1");
  }
}
}

void CheckDataArrayHeaders(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t fileTag = text.find("<VTKFile");
  if (fileTag == std::string::npos)
  {
    return; // VTK's reader says what it is not
  }
  const std::string file = text.substr(fileTag, text.find('>', fileTag) - fileTag);
  Layout layout;
  layout.WordSize = Attribute(file, "header_type") == "UInt64" ? 8 : 4;
  layout.BigEndian = Attribute(file, "byte_order") == "BigEndian";
  layout.Compressed = !Attribute(file, "compressor").empty();

  // The appended block: after '_' up to the closing tag (or the end of the file).
  std::size_t appended = std::string::npos;
  std::size_t appendedEnd = text.size();
  bool appendedBase64 = true;
  const std::size_t appendedTag = text.find("<AppendedData");
  if (appendedTag != std::string::npos)
  {
    const std::size_t close = text.find('>', appendedTag);
    const std::string tag = text.substr(appendedTag, close - appendedTag);
    appendedBase64 = Attribute(tag, "encoding") != "raw";
    // Where VTK's parser starts it (vtkXMLDataParser::FindAppendedDataPosition): after the
    // tag's '>' and any white space it skips one character, taken to be the '_', whatever it
    // is. Found by fuzz-volume-vti (out of memory): "   enc_" there made VTK read the block
    // count from "nc_\x01" (22,963,054 blocks) where this check had looked after the '_'.
    appended = close == std::string::npos ? std::string::npos
                                          : text.find_first_not_of(" \t\r\n", close + 1);
    if (appended != std::string::npos && text[appended] != '_')
    {
      throw InputError(path + ": the appended data of this VTK XML file does not start with '_'");
    }
    if (appended != std::string::npos)
    {
      ++appended;
      const std::size_t closing = text.rfind("</AppendedData>");
      if (closing != std::string::npos && closing > appended)
      {
        appendedEnd = closing;
      }
    }
  }
  // A piece's counts (NumberOfPoints, NumberOfPolys, ...): VTK allocates them before reading
  // (fuzz-mesh-vtp: NumberOfLines="0941204071 3.06..." asked 7.5 GB). Each must be a whole
  // count that the file can hold, at most deflate's 1032 values a byte.
  const double most = DeflateMaximumRatio * static_cast<double>(text.size());
  for (std::size_t at = text.find("<Piece", fileTag); at != std::string::npos && at < appendedTag;
       at = text.find("<Piece", at + 1))
  {
    const std::size_t close = text.find('>', at);
    const std::string tag = text.substr(at, close == std::string::npos ? 0 : close - at);
    for (std::size_t name = tag.find("NumberOf"); name != std::string::npos;
         name = tag.find("NumberOf", name + 1))
    {
      const std::size_t equals = tag.find("=\"", name);
      const std::size_t end = equals == std::string::npos ? equals : tag.find('"', equals + 2);
      if (end == std::string::npos)
      {
        break;
      }
      const std::string attribute = tag.substr(name, equals - name);
      const std::string value = tag.substr(equals + 2, end - equals - 2);
      char* stop = nullptr;
      const double count = std::strtod(value.c_str(), &stop);
      const bool whole = !value.empty() && *stop == '\0' &&
        value.find_first_not_of("0123456789") == std::string::npos;
      if (!whole || count > most)
      {
        throw InputError(path + ": piece attribute " + attribute + "=\"" + value.substr(0, 24) +
                         (value.size() > 24 ? "..." : "") + "\" is not a count this file can hold" +
                         " (a damaged VTK XML file)");
      }
      name = end;
    }
  }
  for (std::size_t at = text.find("<DataArray", fileTag);
       at != std::string::npos && at < appendedTag; at = text.find("<DataArray", at + 1))
  {
    const std::size_t close = text.find('>', at);
    if (close == std::string::npos)
    {
      break;
    }
    const std::string tag = text.substr(at, close - at);
    const std::string format = Attribute(tag, "format");
    const std::string name = Attribute(tag, "Name");
    // VTK 9.1 reads an array with an offset from the appended data whatever its format says
    // (fuzz-volume-vti: format="jappended" with a garbled header, 2 GB allocated).
    if (format == "appended" || !Attribute(tag, "offset").empty())
    {
      if (appended == std::string::npos)
      {
        throw InputError(path + ": data array '" + name +
                         "' is appended but the file has no appended data");
      }
      const std::string offset = Attribute(tag, "offset");
      char* end = nullptr;
      const unsigned long long value = std::strtoull(offset.c_str(), &end, 10);
      if (offset.empty() || *end != '\0' || value >= appendedEnd - appended)
      {
        throw InputError(path + ": data array '" + name + "' has an offset ('" + offset +
                         "') outside the appended data");
      }
      CheckHeader(path, name, layout, text, appended + value, appendedEnd, appendedBase64);
    }
    else if (format == "binary" && tag.back() != '/')
    {
      // Inline base64 right after the tag, up to the next element (VTK writes InformationKey
      // children after it) or the closing tag.
      const std::size_t data = close + 1;
      const std::size_t next = text.find('<', data);
      CheckHeader(path, name, layout, text, data, next == std::string::npos ? text.size() : next,
                  true);
    }
  }
}
}
}
