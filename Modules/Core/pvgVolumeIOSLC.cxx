// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// SLC volumes (the format of VTK's classic examples), read by PVG itself: VTK's vtkSLCReader
// neither checks the header's sizes against the file nor bounds its run-length decoder, so a
// truncated file came back as zeros and a header claiming 1000^3 as a 1 GB volume.
//
// The layout (as VTK's reader and writer use it): an ASCII header of whitespace-separated
// fields: magic 11111, dimensions x y z, bits per voxel (8), spacing x y z, unit type, data
// origin, data modification, compression (0 raw, 1 run-length); then "W H X" and an RGB icon
// of three W x H planes; then per slice either x*y raw bytes or "N X" and N bytes of runs.
// A run byte holds a count in its low 7 bits (0 ends the slice); with the high bit set that
// many literal bytes follow, otherwise one byte repeated that many times.
#include "pvgError.h"
#include "pvgVolumeIOInternal.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <vector>

namespace pvg
{
namespace volumeio
{
namespace
{
// A cursor over the file's bytes that refuses to read past the end.
class SlcCursor
{
public:
  SlcCursor(const std::string& path, const std::vector<unsigned char>& bytes)
    : Path(path)
    , Bytes(bytes)
  {
  }

  std::string Token(const char* what)
  {
    while (this->Position < this->Bytes.size() && std::isspace(this->Bytes[this->Position]))
    {
      ++this->Position;
    }
    std::string token;
    while (this->Position < this->Bytes.size() && !std::isspace(this->Bytes[this->Position]) &&
           token.size() < 64)
    {
      token += static_cast<char>(this->Bytes[this->Position++]);
    }
    if (token.empty())
    {
      throw InputError(this->Path + ": truncated SLC header (no " + what + ")");
    }
    return token;
  }

  long long Integer(const char* what)
  {
    const std::string token = this->Token(what);
    char* end = nullptr;
    errno = 0;
    const long long value = std::strtoll(token.c_str(), &end, 10);
    if (*end != '\0' || errno == ERANGE)
    {
      throw InputError(this->Path + ": bad SLC header (" + what + " '" + token +
                       "' is not an integer)");
    }
    return value;
  }

  double Real(const char* what)
  {
    const std::string token = this->Token(what);
    char* end = nullptr;
    const double value = std::strtod(token.c_str(), &end);
    if (*end != '\0' || !std::isfinite(value))
    {
      throw InputError(this->Path + ": bad SLC header (" + what + " '" + token +
                       "' is not a finite number)");
    }
    return value;
  }

  /// Skips whitespace and one marker character; binary data starts right after it.
  bool Marker(char marker)
  {
    while (this->Position < this->Bytes.size() && std::isspace(this->Bytes[this->Position]))
    {
      ++this->Position;
    }
    if (this->Position < this->Bytes.size() && this->Bytes[this->Position] == marker)
    {
      ++this->Position;
      return true;
    }
    return false;
  }

  std::size_t Remaining() const { return this->Bytes.size() - this->Position; }
  const unsigned char* Here() const { return this->Bytes.data() + this->Position; }
  void Skip(std::size_t n) { this->Position += n; }

private:
  std::string Path;
  const std::vector<unsigned char>& Bytes;
  std::size_t Position = 0;
};

// Decodes one run-length slice into `out` (exactly `size` bytes); throws if the runs overflow
// the slice, run past their data, or end short of it.
void DecodeSlice(const std::string& path, int z, const unsigned char* in, std::size_t length,
                 unsigned char* out, std::size_t size)
{
  std::size_t read = 0, written = 0;
  while (true)
  {
    if (read >= length)
    {
      break; // no end marker: the slice ends with its data
    }
    const unsigned char control = in[read++];
    const std::size_t count = control & 0x7f;
    if (count == 0)
    {
      break;
    }
    if (written + count > size)
    {
      throw InputError(path + ": corrupt SLC slice " + std::to_string(z) +
                       " (its runs overflow the slice)");
    }
    if (control & 0x80)
    {
      if (read + count > length)
      {
        throw InputError(path + ": corrupt SLC slice " + std::to_string(z) +
                         " (a run passes its data)");
      }
      std::memcpy(out + written, in + read, count);
      read += count;
    }
    else
    {
      if (read >= length)
      {
        throw InputError(path + ": corrupt SLC slice " + std::to_string(z) +
                         " (a run passes its data)");
      }
      std::memset(out + written, in[read++], count);
    }
    written += count;
  }
  if (written != size)
  {
    throw InputError(path + ": truncated SLC slice " + std::to_string(z) + " (" +
                     std::to_string(written) + " of " + std::to_string(size) + " voxels)");
  }
}
}

vtkSmartPointer<vtkImageData> ReadSlc(const std::string& path)
{
  // Only the file's size is read ahead of checks: an SLC never expands more than 127
  // voxels per 2 bytes, so its file bounds the volume before anything else is allocated.
  const std::uint64_t fileSize = FileSize(path);
  if (fileSize > 2 * MaximumVoxelBytes)
  {
    throw InputError(path + ": too large for an SLC file (" + std::to_string(fileSize) + " bytes)");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    throw InputError(path + ": cannot open the file");
  }
  std::vector<unsigned char> bytes(static_cast<std::size_t>(fileSize));
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (static_cast<std::uint64_t>(in.gcount()) != fileSize)
  {
    throw InputError(path + ": cannot read the file");
  }
  SlcCursor cursor(path, bytes);
  if (cursor.Integer("magic number") != 11111)
  {
    throw InputError(path + ": not an SLC file (its magic number is not 11111)");
  }
  std::array<std::int64_t, 3> dims{};
  for (auto& d : dims)
  {
    d = cursor.Integer("dimension");
  }
  const long long bits = cursor.Integer("bits per voxel");
  double spacing[3];
  for (double& s : spacing)
  {
    s = cursor.Real("spacing");
  }
  cursor.Integer("unit type");
  cursor.Integer("data origin");
  cursor.Integer("data modification");
  const long long compression = cursor.Integer("compression");
  if (bits != 8)
  {
    throw InputError(path + ": SLC files of " + std::to_string(bits) +
                     " bits per voxel are not supported (8 are)");
  }
  if (compression != 0 && compression != 1)
  {
    throw InputError(path + ": unknown SLC compression " + std::to_string(compression));
  }
  const std::uint64_t voxels = CheckVolumeSize(path, dims, 1, 1);
  const long long iconWidth = cursor.Integer("icon width");
  const long long iconHeight = cursor.Integer("icon height");
  if (!cursor.Marker('X'))
  {
    throw InputError(path + ": bad SLC header (no 'X' after the icon size)");
  }
  if (iconWidth < 0 || iconHeight < 0 || iconWidth > MaximumDimension ||
      iconHeight > MaximumDimension ||
      static_cast<std::uint64_t>(iconWidth * iconHeight) * 3 > cursor.Remaining())
  {
    throw InputError(path + ": truncated SLC file (its icon of " + std::to_string(iconWidth) +
                     " x " + std::to_string(iconHeight) + " does not fit the file)");
  }
  cursor.Skip(static_cast<std::size_t>(iconWidth * iconHeight) * 3);
  const double ratio = compression == 1 ? 63.5 : 1.0;
  CheckPayloadFits(path, voxels, cursor.Remaining(), ratio, "the file after its header");

  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(static_cast<int>(dims[0]), static_cast<int>(dims[1]),
                       static_cast<int>(dims[2]));
  image->SetSpacing(spacing);
  image->SetOrigin(0.0, 0.0, 0.0);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  image->GetPointData()->GetScalars()->SetName("Scalars");
  auto* voxel = static_cast<unsigned char*>(image->GetScalarPointer());
  const std::size_t plane = static_cast<std::size_t>(dims[0] * dims[1]);
  for (int z = 0; z < dims[2]; ++z)
  {
    if (compression == 0)
    {
      if (cursor.Remaining() < plane)
      {
        throw InputError(path + ": truncated SLC file (slice " + std::to_string(z) + " of " +
                         std::to_string(dims[2]) + " is incomplete)");
      }
      std::memcpy(voxel + z * plane, cursor.Here(), plane);
      cursor.Skip(plane);
      continue;
    }
    const long long length = cursor.Integer("compressed slice size");
    if (!cursor.Marker('X'))
    {
      throw InputError(path + ": corrupt SLC file (no 'X' after the size of slice " +
                       std::to_string(z) + ")");
    }
    if (length < 0 || static_cast<std::uint64_t>(length) > cursor.Remaining())
    {
      throw InputError(path + ": truncated SLC file (slice " + std::to_string(z) + " claims " +
                       std::to_string(length) + " bytes, " + std::to_string(cursor.Remaining()) +
                       " remain)");
    }
    DecodeSlice(path, z, cursor.Here(), static_cast<std::size_t>(length), voxel + z * plane, plane);
    cursor.Skip(static_cast<std::size_t>(length));
  }
  return image;
}
}
}
