// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgVolumeIO.h
 * @brief Read and write volumes in the formats PVG's users bring, keeping the patient header.
 *
 * Formats, chosen by extension (a folder is a DICOM series):
 *   NIfTI (.nii, .nii.gz), NRRD (.nrrd, .nhdr), MetaImage (.mha, .mhd), VTK XML image (.vti),
 *   legacy VTK structured points (.vtk), SLC (.slc, read only), DICOM series (folder, read only).
 * NIfTI, NRRD, MetaImage and DICOM go through ITK; the VTK formats through VTK's readers.
 *
 * PVG keeps a volume in data coordinates (origin + index x spacing, as vtkImageData holds
 * them: Documentation/architecture.md, "Coordinate frames"). The file's patient orientation is
 * carried in the image's field data: "PVGDirection"    9 doubles, row-major, ITK's direction
 * cosines in LPS (identity if none), "PVGSourceFormat" the format read ("nifti", "nrrd",
 * "metaimage", "vti", "vtk", "slc", "dicom"), and WriteVolume writes it back, so a mask derived
 * from a volume overlays it in ITK-SNAP or 3D Slicer. Grey (any scalar type) and RGB(A) volumes are
 * read; RGB stays 3 components.
 */
#ifndef pvgVolumeIO_h
#define pvgVolumeIO_h

#include "PVGCoreModule.h"

#include <vtkSmartPointer.h>

#include <array>
#include <string>
#include <vector>

class vtkImageData;

namespace pvg
{
/// Reads a volume. Throws pvg::InputError with one line naming the file and the problem
/// (missing, unknown extension, truncated, not an image, empty).
PVGCORE_EXPORT vtkSmartPointer<vtkImageData> ReadVolume(const std::string& path);

/**
 * Writes a volume, choosing the format by extension (NIfTI, NRRD, MetaImage, VTI, legacy VTK).
 * The patient header comes from the image's own field data, or from `header` when given (the
 * volume a mask was derived from). Written to a temporary name and renamed: a failure leaves
 * any existing file untouched. Throws pvg::Error naming the file.
 */
PVGCORE_EXPORT void WriteVolume(const std::string& path, vtkImageData* image,
                                vtkImageData* header = nullptr);

/**
 * Writes a volume as a DICOM series (one file per slice, IM0001.dcm, ...) into a new folder,
 * with the patient header as in WriteVolume. Voxels must be integers of at most 32 bits. The
 * series is written into a temporary folder and renamed: the folder must not exist yet.
 * Throws pvg::Error naming the folder.
 */
PVGCORE_EXPORT void WriteDicomSeries(const std::string& folder, vtkImageData* image,
                                     vtkImageData* header = nullptr);

/// Whether a path looks like a volume PVG reads (by extension, or a folder for DICOM).
PVGCORE_EXPORT bool IsVolumePath(const std::string& path);

/// Extensions WriteVolume accepts, e.g. ".nii.gz".
PVGCORE_EXPORT std::vector<std::string> WritableVolumeExtensions();

/// The patient direction of an image (row-major, LPS); identity when it carries none.
PVGCORE_EXPORT std::array<double, 9> PatientDirection(vtkImageData* image);
/// Stores a patient direction in an image's field data ("PVGDirection").
PVGCORE_EXPORT void SetPatientDirection(vtkImageData* image,
                                        const std::array<double, 9>& direction);
/// Copies PVG's header arrays ("PVGDirection", "PVGSourceFormat") from one image to another.
PVGCORE_EXPORT void CopyVolumeHeader(vtkImageData* from, vtkImageData* to);
}

#endif
