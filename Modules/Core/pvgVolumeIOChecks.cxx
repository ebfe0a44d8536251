// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Checks a volume file's header makes sense before any reader allocates or decodes: the sizes
// it claims against the bytes the file holds, the NIfTI transforms ITK would assert on, and
// gzip streams read to their end so that a bad CRC is an error rather than voxels.
#include "pvgError.h"
#include "pvgVolumeIOInternal.h"

#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace fs = std::filesystem;

namespace pvg
{
namespace volumeio
{
namespace
{
// A NIfTI-1 header (348 bytes) in host byte order; offsets from the NIfTI-1 standard
// (nifti1.h): dim at 40, bitpix 72, pixdim 76, vox_offset 108, scl_slope 112, scl_inter 116,
// qform_code 252, sform_code 254, quatern_b..qoffset_z 256-279, srow_x/y/z 280-327.
struct NiftiHeader
{
  short Dim[8];
  short Bitpix;
  float Pixdim[8];
  float VoxOffset;
  float Slope, Intercept;
  short QformCode, SformCode;
  float Quatern[6];
  float Srow[12];
};

/// Decodes a NIfTI-1 header as the NIfTI library ITK uses does: a header is NIfTI-1 when its
/// sizeof_hdr is 348 or its magic (offset 344) is "n+1" or "ni1"; its byte order is the one in
/// which dim[0] is 1-7 (sizeof_hdr decides only where dim[0] is 0: need_nhdr_swap). False for
/// what is not NIfTI-1 (NIfTI-2, or no byte order fits), which ITK then checks itself.
/// Found by fuzz-volume-nii: this took the byte order from sizeof_hdr alone and gave up where
/// that was neither 348 nor its swap, while ITK read such a header on (magic and dim[0] fine),
/// so a NaN in its sform (code 1285) reached vnl's assertion and aborted the process.
bool DecodeNiftiHeader(const unsigned char* raw, NiftiHeader& h)
{
  int size;
  std::memcpy(&size, raw, 4);
  short dim0;
  std::memcpy(&dim0, raw + 40, 2);
  const auto swap16 = [](short v) {
    return static_cast<short>(((v & 0xff) << 8) | ((v >> 8) & 0xff));
  };
  const auto swap32 = [](int v) {
    const unsigned u = static_cast<unsigned>(v);
    return static_cast<int>((u >> 24) | ((u >> 8) & 0xff00u) | ((u << 8) & 0xff0000u) | (u << 24));
  };
  const bool magic = (std::memcmp(raw + 344, "n+1", 4) == 0 || std::memcmp(raw + 344, "ni1", 4) == 0);
  if (!magic && size != 348 && swap32(size) != 348)
  {
    return false;
  }
  bool swap;
  if (dim0 != 0)
  {
    if (dim0 >= 1 && dim0 <= 7)
    {
      swap = false;
    }
    else if (swap16(dim0) >= 1 && swap16(dim0) <= 7)
    {
      swap = true;
    }
    else
    {
      return false;
    }
  }
  else if (size == 348 || swap32(size) == 348)
  {
    swap = size != 348;
  }
  else
  {
    return false;
  }
  auto get = [&](int offset, int bytes, void* out) {
    unsigned char value[8];
    std::memcpy(value, raw + offset, bytes);
    if (swap)
    {
      std::reverse(value, value + bytes);
    }
    std::memcpy(out, value, bytes);
  };
  for (int i = 0; i < 8; ++i)
  {
    get(40 + 2 * i, 2, &h.Dim[i]);
    get(76 + 4 * i, 4, &h.Pixdim[i]);
  }
  get(72, 2, &h.Bitpix);
  get(108, 4, &h.VoxOffset);
  get(112, 4, &h.Slope);
  get(116, 4, &h.Intercept);
  get(252, 2, &h.QformCode);
  get(254, 2, &h.SformCode);
  for (int i = 0; i < 6; ++i)
  {
    get(256 + 4 * i, 4, &h.Quatern[i]);
  }
  for (int i = 0; i < 12; ++i)
  {
    get(280 + 4 * i, 4, &h.Srow[i]);
  }
  return true;
}

// The voxel bytes a NIfTI-1 header claims, after checking its fields; throws for bad ones.
std::uint64_t CheckNiftiHeader(const std::string& path, const NiftiHeader& h)
{
  if (h.Dim[0] < 1 || h.Dim[0] > 7)
  {
    throw InputError(path + ": bad NIfTI header (dim[0] = " + std::to_string(h.Dim[0]) + ")");
  }
  std::array<std::int64_t, 3> dims{ 1, 1, 1 };
  std::uint64_t extra = 1;
  for (int i = 1; i <= h.Dim[0]; ++i)
  {
    if (h.Dim[i] < 0)
    {
      throw InputError(path + ": bad NIfTI header (dim[" + std::to_string(i) +
                       "] = " + std::to_string(h.Dim[i]) + ")");
    }
    const std::int64_t d = std::max<std::int64_t>(h.Dim[i], 1);
    if (i <= 3)
    {
      dims[i - 1] = d;
    }
    else
    {
      extra *= static_cast<std::uint64_t>(d);
    }
  }
  if (h.Bitpix <= 0 || h.Bitpix % 8 != 0 || h.Bitpix > 256)
  {
    throw InputError(path + ": bad NIfTI header (bitpix = " + std::to_string(h.Bitpix) + ")");
  }
  const std::uint64_t bytes =
    CheckVolumeSize(path, dims, 1, 1) * static_cast<std::uint64_t>(h.Bitpix / 8);
  if (extra > 1 && (extra > MaximumVoxels || bytes * extra > MaximumVoxelBytes))
  {
    throw InputError(path + ": too large (more than 4 GiB of voxel data over its time points)");
  }
  for (int i = 1; i <= std::min<int>(h.Dim[0], 3); ++i)
  {
    if (!std::isfinite(h.Pixdim[i]))
    {
      throw InputError(path + ": bad NIfTI header (pixdim[" + std::to_string(i) +
                       "] is not finite)");
    }
  }
  if (!std::isfinite(h.VoxOffset) || h.VoxOffset < 0.0f || h.VoxOffset > 1e9f)
  {
    throw InputError(path + ": bad NIfTI header (vox_offset is not a valid file offset)");
  }
  if (!std::isfinite(h.Slope) || !std::isfinite(h.Intercept))
  {
    throw InputError(path + ": bad NIfTI header (scl_slope or scl_inter is not finite)");
  }
  // ITK's vnl matrix code asserts (aborting the process) on a NaN or Inf in a transform.
  if (h.QformCode > 0 &&
      !std::all_of(h.Quatern, h.Quatern + 6, [](float v) { return std::isfinite(v); }))
  {
    throw InputError(path + ": bad NIfTI header (the qform holds a value that is not finite)");
  }
  if (h.SformCode > 0 &&
      !std::all_of(h.Srow, h.Srow + 12, [](float v) { return std::isfinite(v); }))
  {
    throw InputError(path + ": bad NIfTI header (the sform holds a value that is not finite)");
  }
  return bytes * extra;
}

// Bytes of a NRRD sample type ("short", "unsigned char", "int16_t", ...); 0 for block or unknown.
int NrrdTypeSize(const std::string& type)
{
  if (type.empty() || type.find("block") != std::string::npos)
  {
    return 0;
  }
  if (type.find("char") != std::string::npos || type.find("8") != std::string::npos)
  {
    return 1;
  }
  if (type.find("short") != std::string::npos || type.find("16") != std::string::npos)
  {
    return 2;
  }
  if (type.find("long") != std::string::npos || type.find("64") != std::string::npos ||
      type == "double")
  {
    return 8;
  }
  if (type.find("int") != std::string::npos || type.find("32") != std::string::npos ||
      type == "float")
  {
    return 4;
  }
  return 0;
}

// Inflates a zlib or gzip stream starting at `offset` of a file without keeping its output:
// the bytes it yields, up to `enough`. Sets `reason` when the stream is corrupt.
std::uint64_t InflatedBytes(const std::string& path, std::uint64_t offset, std::uint64_t enough,
                            std::string& reason)
{
  std::ifstream in(path, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(offset));
  z_stream stream;
  std::memset(&stream, 0, sizeof(stream));
  if (!in || inflateInit2(&stream, 32 + MAX_WBITS) != Z_OK) // 32: zlib or gzip header
  {
    reason = "cannot read the compressed data";
    return 0;
  }
  std::vector<unsigned char> input(1 << 16), output(1 << 18);
  std::uint64_t total = 0;
  int status = Z_OK;
  while (status != Z_STREAM_END && total < enough)
  {
    if (stream.avail_in == 0)
    {
      in.read(reinterpret_cast<char*>(input.data()), static_cast<std::streamsize>(input.size()));
      stream.avail_in = static_cast<uInt>(in.gcount());
      stream.next_in = input.data();
      if (stream.avail_in == 0)
      {
        reason = "the compressed data ends early";
        break;
      }
    }
    stream.next_out = output.data();
    stream.avail_out = static_cast<uInt>(output.size());
    status = inflate(&stream, Z_NO_FLUSH);
    total += output.size() - stream.avail_out;
    if (status != Z_OK && status != Z_STREAM_END && status != Z_BUF_ERROR)
    {
      reason = stream.msg ? stream.msg : "corrupt compressed data";
      break;
    }
  }
  inflateEnd(&stream);
  return total;
}

std::string Trim(const std::string& text)
{
  const auto first = text.find_first_not_of(" \t\r");
  const auto last = text.find_last_not_of(" \t\r");
  return first == std::string::npos ? std::string() : text.substr(first, last - first + 1);
}
}

void CheckGzipIntegrity(const std::string& path)
{
  gzFile file = gzopen(path.c_str(), "rb");
  if (!file)
  {
    throw InputError(path + ": cannot open the file");
  }
  std::vector<unsigned char> buffer(1 << 18);
  int n = 0;
  while ((n = gzread(file, buffer.data(), static_cast<unsigned>(buffer.size()))) > 0)
  {
  }
  int code = Z_OK;
  const char* message = gzerror(file, &code);
  const std::string reason = message && *message ? message : "corrupt data";
  gzclose(file);
  if (n < 0 || (code != Z_OK && code != Z_STREAM_END))
  {
    // zlib says "incorrect data check" for a bad CRC, "unexpected end of file" when cut short.
    throw InputError(path + ": corrupt gzip data (" + reason + ")");
  }
}

void CheckNiftiFile(const std::string& path)
{
  const bool compressed = EndsWith(Lower(path), ".gz");
  unsigned char raw[348];
  std::uint64_t headerBytes = 0;
  if (compressed)
  {
    gzFile file = gzopen(path.c_str(), "rb");
    if (!file)
    {
      throw InputError(path + ": cannot open the file");
    }
    const int n = gzread(file, raw, sizeof(raw));
    gzclose(file);
    headerBytes = n > 0 ? static_cast<std::uint64_t>(n) : 0;
  }
  else
  {
    std::ifstream in(path, std::ios::binary);
    in.read(reinterpret_cast<char*>(raw), sizeof(raw));
    headerBytes = static_cast<std::uint64_t>(in.gcount());
  }
  NiftiHeader header;
  if (headerBytes < sizeof(raw) || !DecodeNiftiHeader(raw, header))
  {
    // NIfTI-2 (540-byte header) and others: ITK checks those itself.
    if (compressed)
    {
      CheckGzipIntegrity(path);
    }
    return;
  }
  const std::uint64_t bytes = CheckNiftiHeader(path, header);
  const std::uint64_t start = static_cast<std::uint64_t>(std::max(header.VoxOffset, 348.0f));
  if (!compressed)
  {
    const std::uint64_t size = FileSize(path);
    if (size < start + bytes)
    {
      throw InputError(path + ": truncated file (expected " + std::to_string(bytes) +
                       " bytes of voxel data, found " +
                       std::to_string(size > start ? size - start : 0) + ")");
    }
    return;
  }
  // Compressed: the payload cannot expand more than deflate allows, then the whole stream is
  // read once (no allocation of its size) to count it and check its CRC.
  CheckPayloadFits(path, bytes, FileSize(path), DeflateMaximumRatio, "the file");
  gzFile file = gzopen(path.c_str(), "rb");
  if (!file)
  {
    throw InputError(path + ": cannot open the file");
  }
  std::vector<unsigned char> buffer(1 << 18);
  std::uint64_t total = 0;
  int n = 0;
  while ((n = gzread(file, buffer.data(), static_cast<unsigned>(buffer.size()))) > 0)
  {
    total += static_cast<std::uint64_t>(n);
  }
  int code = Z_OK;
  const char* message = gzerror(file, &code);
  const std::string reason = message && *message ? message : "corrupt data";
  gzclose(file);
  if (total < start + bytes)
  {
    throw InputError(path + ": truncated file (expected " + std::to_string(bytes) +
                     " bytes of voxel data, found " +
                     std::to_string(total > start ? total - start : 0) + ")");
  }
  if (n < 0 || (code != Z_OK && code != Z_STREAM_END))
  {
    throw InputError(path + ": corrupt gzip data (" + reason + ")");
  }
}

void CheckMetaImageHeader(const std::string& path)
{
  // MetaIO reads NDims as a number and then reads each array field (DimSize, ElementSpacing,
  // ...) as that many values, unchecked: "NDims =-2pa= 1 0 1" (fuzz-volume-mha) looped in
  // MET_Read past the 20 s bound. Each NDims line (keys before ElementDataFile, as MetaIO
  // reads them: "Key = Value") must hold one whole number from 1 to 10.
  // Each key is copied into MetaIO's 255-byte field name (MET_InitReadField, strcpy): a key of
  // 255 bytes or more, or a line of as many without '=', overflowed it (fuzz-volume-mha: a
  // fortified strcpy aborted the process).
  std::ifstream in(path, std::ios::binary);
  std::string line;
  for (int i = 0; i < 4096 && std::getline(in, line); ++i)
  {
    const auto equals = line.find('=');
    if ((equals == std::string::npos ? line.size() : equals) >= 255)
    {
      throw InputError(path + ": bad MetaImage header (line " + std::to_string(i + 1) +
                       " has a key of 255 bytes or more)");
    }
    if (equals == std::string::npos)
    {
      continue;
    }
    const std::string key = Trim(line.substr(0, equals));
    if (key == "ElementDataFile")
    {
      return; // the voxels (LOCAL) or the data file's name follow
    }
    if (key != "NDims")
    {
      continue;
    }
    const std::string value = Trim(line.substr(equals + 1));
    char* end = nullptr;
    errno = 0;
    const long n = std::strtol(value.c_str(), &end, 10);
    if (value.empty() || *end != '\0' || errno == ERANGE || n < 1 || n > 10)
    {
      throw InputError(path + ": bad MetaImage header (NDims = '" + value.substr(0, 40) +
                       "', not a whole number from 1 to 10)");
    }
  }
}

void CheckNrrdFile(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::string line, encoding = "raw", dataFile, type;
  std::vector<std::int64_t> sizes;
  std::uint64_t headerEnd = 0;
  bool ended = false;
  for (int i = 0; i < 4096 && std::getline(in, line); ++i)
  {
    headerEnd += line.size() + 1;
    line = Trim(line);
    if (line.empty())
    {
      ended = true;
      break;
    }
    if (line[0] == '#')
    {
      continue;
    }
    const auto colon = line.find(':');
    if (colon == std::string::npos)
    {
      continue;
    }
    const std::string key = Lower(Trim(line.substr(0, colon)));
    std::string value = Trim(line.substr(colon + 1));
    if (!value.empty() && value[0] == '=')
    {
      continue; // a key/value pair ("key:=value"), not a field
    }
    if (key == "encoding")
    {
      encoding = Lower(value);
    }
    else if (key == "type")
    {
      type = Lower(value);
    }
    else if (key == "sizes")
    {
      std::istringstream words(value);
      std::string word;
      while (words >> word && sizes.size() < 16)
      {
        char* end = nullptr;
        errno = 0;
        const long long size = std::strtoll(word.c_str(), &end, 10);
        sizes.push_back(*end != '\0' || errno == ERANGE ? -1 : size);
      }
    }
    else if (key == "data file" || key == "datafile")
    {
      dataFile = value;
    }
    else if (key == "line skip" || key == "lineskip" || key == "byte skip" || key == "byteskip")
    {
      return; // skipped bytes of unknown length: leave the check to the reader
    }
  }
  // The bytes the header claims: every axis (components too) times the sample type.
  const int sample = NrrdTypeSize(type);
  if (sizes.empty() || sample == 0)
  {
    return; // no sizes or a block type: ITK says what is wrong
  }
  std::uint64_t bytes = static_cast<std::uint64_t>(sample);
  for (std::int64_t size : sizes)
  {
    if (size < 1 || size > MaximumDimension)
    {
      throw InputError(path + ": bad NRRD sizes (each must lie in [1, " +
                       std::to_string(MaximumDimension) + "])");
    }
    bytes *= static_cast<std::uint64_t>(size);
    if (bytes > MaximumVoxelBytes)
    {
      throw InputError(path +
                       ": too large (its sizes claim more than 4 GiB of voxel data; PVG loads at "
                       "most 2^30 voxels and 4 GiB)");
    }
  }
  double ratio = 1.0;
  if (encoding == "gzip" || encoding == "gz")
  {
    ratio = DeflateMaximumRatio;
  }
  else if (encoding == "hex")
  {
    ratio = 0.5; // two characters a byte
  }
  else if (encoding != "raw")
  {
    return; // text and bzip2: no tight bound; the size limit still holds
  }
  std::uint64_t available = 0;
  std::string what = "the file";
  if (dataFile.empty())
  {
    if (!ended)
    {
      throw InputError(path + ": the NRRD header has no end (no blank line) and no data file");
    }
    const std::uint64_t size = FileSize(path);
    available = size > headerEnd ? size - headerEnd : 0;
  }
  else
  {
    if (dataFile == "LIST" || dataFile.find('%') != std::string::npos ||
        dataFile.find(' ') != std::string::npos)
    {
      return; // several data files: the reader checks each
    }
    const fs::path file = fs::path(dataFile).is_absolute()
      ? fs::path(dataFile)
      : fs::path(path).parent_path() / dataFile;
    std::error_code ec;
    if (!fs::is_regular_file(file, ec))
    {
      throw InputError(path + ": its data file " + dataFile + " is missing");
    }
    available = FileSize(file.string());
    what = "its data file " + dataFile;
  }
  CheckPayloadFits(path, bytes, available, ratio, what);
  if (ratio == DeflateMaximumRatio)
  {
    // Within deflate's bound, the stream itself says how much it holds: inflate it once,
    // keeping nothing, before ITK allocates what the header claims.
    std::string reason;
    const std::string file = dataFile.empty()
      ? path
      : (fs::path(dataFile).is_absolute() ? fs::path(dataFile)
                                          : fs::path(path).parent_path() / dataFile)
          .string();
    const std::uint64_t inflated =
      InflatedBytes(file, dataFile.empty() ? headerEnd : 0, bytes, reason);
    if (inflated < bytes)
    {
      throw InputError(path + ": truncated or corrupt file (the header claims " +
                       std::to_string(bytes) + " bytes of voxel data; its gzip data holds " +
                       std::to_string(inflated) + (reason.empty() ? "" : ": " + reason) + ")");
    }
  }
}
}
}
