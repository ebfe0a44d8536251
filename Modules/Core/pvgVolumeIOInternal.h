// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgVolumeIOInternal.h
 * @brief Internal to PVG::Core: what the volume IO backends share (not installed).
 *
 * pvgVolumeIO.cxx chooses the backend by extension; pvgVolumeIOITK.cxx (NIfTI, NRRD,
 * MetaImage, DICOM: the only file with ITK's image IO), pvgVolumeIOVTK.cxx (VTI, legacy VTK),
 * pvgVolumeIOSLC.cxx (SLC) and pvgVolumeIOChecks.cxx (header checks made before any reader
 * allocates: sizes against the file, NIfTI transforms, gzip integrity) implement it.
 */
#ifndef pvgVolumeIOInternal_h
#define pvgVolumeIOInternal_h

#include <vtkSmartPointer.h>

#include <array>
#include <cstdint>
#include <string>

class vtkImageData;

namespace pvg
{
namespace volumeio
{
enum class Format
{
  Unknown,
  Nifti,
  Nrrd,
  MetaImage,
  Vti,
  LegacyVtk,
  Slc,
  Dicom
};

/// "nifti", "nrrd", ... as stored in "PVGSourceFormat".
const char* FormatName(Format format);
/// "NIfTI", "NRRD", ... for messages.
const char* FormatTitle(Format format);
std::string Lower(std::string text);
bool EndsWith(const std::string& text, const std::string& end);
void SetSourceFormat(vtkImageData* image, const std::string& format);
/// Moves a VTK 9 image direction matrix into PVG's header, leaving data coordinates axis-aligned.
void TakeImageDirection(vtkImageData* image);

// --- limits (Documentation/formats.md, "Limits") -------------------------------------------
/// Largest volume PVG loads: 2^30 voxels (1024^3) and 4 GiB of voxel data. The catcher keeps
/// several volume-sized arrays (gradient, labels, ...), so this keeps a run within memory.
constexpr std::uint64_t MaximumVoxels = std::uint64_t(1) << 30;
constexpr std::uint64_t MaximumVoxelBytes = std::uint64_t(4) << 30;
/// Largest samples along one axis.
constexpr std::int64_t MaximumDimension = 65535;
/// Deflate (gzip, zlib) expands at most 1032:1 (RFC 1951: a 258-byte match per 2 bits at
/// best); a compressed payload smaller than bytes / 1032 cannot hold the voxels it claims.
constexpr double DeflateMaximumRatio = 1032.0;

/// Throws pvg::InputError unless each dimension lies in [1, MaximumDimension] and the volume
/// fits the limits. `components` and `componentBytes` describe one voxel. Returns the bytes.
std::uint64_t CheckVolumeSize(const std::string& path,
                              const std::array<std::int64_t, 3>& dimensions,
                              std::int64_t components, std::int64_t componentBytes);

/// The size of a file in bytes (0 when it cannot be read).
std::uint64_t FileSize(const std::string& path);

/// Throws pvg::InputError when `bytes` of voxel data cannot come from `available` bytes of a
/// file, `ratio` being the largest expansion its encoding allows (1 for raw data).
void CheckPayloadFits(const std::string& path, std::uint64_t bytes, std::uint64_t available,
                      double ratio, const std::string& what);

// --- backends ------------------------------------------------------------------------------
vtkSmartPointer<vtkImageData> ReadWithITK(const std::string& path, Format format);
vtkSmartPointer<vtkImageData> ReadDicomSeries(const std::string& path);
void WriteWithITK(const std::string& path, const std::string& temporary, Format format,
                  vtkImageData* image, vtkImageData* header);

vtkSmartPointer<vtkImageData> ReadVti(const std::string& path);
vtkSmartPointer<vtkImageData> ReadLegacyVtk(const std::string& path);
void WriteWithVTK(const std::string& path, const std::string& temporary, Format format,
                  vtkImageData* image, vtkImageData* header);

vtkSmartPointer<vtkImageData> ReadSlc(const std::string& path);

// --- checks made before a reader allocates (pvgVolumeIOChecks.cxx) ----------------------------
/// A NIfTI-1 file: header fields (dimensions, spacing, qform and sform finite: ITK's vnl
/// aborts the process on a NaN in the sform), the voxel payload present in full, and for
/// .nii.gz the whole gzip stream intact (its CRC and length checked).
void CheckNiftiFile(const std::string& path);
/// A NRRD file (.nrrd or .nhdr), before ITK reads it: its sizes within the limits, and its
/// data (attached or detached) large enough for them under its encoding.
void CheckNrrdFile(const std::string& path);
/// A MetaImage header (.mha or .mhd), before MetaIO reads it: NDims a whole number 1-10.
void CheckMetaImageHeader(const std::string& path);
/// A gzip file read to its end: throws unless the stream and its CRC are intact.
void CheckGzipIntegrity(const std::string& path);
}
}

#endif
