// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgPatientSpace.h
 * @brief Meshes in a volume's patient frame: data coordinates to LPS or RAS and back.
 *
 * Inside PVG a volume lives in data coordinates, x = origin + index * spacing (as vtkImageData
 * holds them), and its file's direction cosines travel in field data "PVGDirection"
 * (pvgVolumeIO.h). ITK maps an index to its physical, LPS point as
 *
 *     p = origin + D * (spacing .* index)          (itk::ImageBase::TransformIndexToPhysicalPoint)
 *
 * so a point x in data coordinates is p = origin + D * (x - origin) in LPS, and RAS is LPS with
 * its first two axes negated. A mesh written for a volume is in LPS by default, so that it
 * overlays the volume in 3D Slicer and ITK-SNAP; its header says so (Documentation/formats.md).
 * A reflection (det D < 0) reverses the triangles' winding so that outward normals stay
 * outward.
 */
#ifndef pvgPatientSpace_h
#define pvgPatientSpace_h

#include "PVGCoreModule.h"

#include <vtkSmartPointer.h>

#include <array>
#include <optional>
#include <string>

class vtkImageData;
class vtkPolyData;

namespace pvg
{
/// The frames a mesh written for a volume can be in.
enum class MeshSpace
{
  Data, ///< the volume's data coordinates (origin + index * spacing), PVG's world
  LPS,  ///< patient left-posterior-superior, ITK's and DICOM's physical frame (the default)
  RAS   ///< patient right-anterior-superior, NIfTI's and Slicer's internal frame
};

/// The space meshes for a volume are written in unless asked otherwise.
constexpr MeshSpace DefaultMeshSpace = MeshSpace::LPS;

/// The name of the field-data string array (and header tag) that says a mesh's space, as
/// 3D Slicer writes it: "SPACE" = "LPS" or "RAS"; no tag for data coordinates.
constexpr const char* MeshSpaceTag = "SPACE";

/// "lps", "ras" or "data" (any case). Throws pvg::InputError for anything else.
PVGCORE_EXPORT MeshSpace ParseMeshSpace(const std::string& name);

/// "LPS", "RAS" or "data".
PVGCORE_EXPORT const char* MeshSpaceName(MeshSpace space);

/// The 4x4 matrix (row-major) taking the volume's data coordinates to `space`.
PVGCORE_EXPORT std::array<double, 16> DataToSpaceMatrix(vtkImageData* volume, MeshSpace space);

/**
 * A copy of `mesh` (in the volume's data coordinates) in `space`: points and normals
 * transformed, the winding reversed under a reflection, field data "SPACE" set (removed for
 * MeshSpace::Data). Throws pvg::InputError if the volume is missing or its direction is
 * singular.
 */
PVGCORE_EXPORT vtkSmartPointer<vtkPolyData> MeshToSpace(vtkPolyData* mesh, vtkImageData* volume,
                                                        MeshSpace space);

/// The inverse of MeshToSpace: a mesh in `space` back in the volume's data coordinates.
PVGCORE_EXPORT vtkSmartPointer<vtkPolyData> MeshFromSpace(vtkPolyData* mesh, vtkImageData* volume,
                                                          MeshSpace space);

/// The space a mesh's field data "SPACE" names; none when it has no tag.
PVGCORE_EXPORT std::optional<MeshSpace> MeshSpaceOf(vtkPolyData* mesh);

/// Sets (or, for MeshSpace::Data, removes) a mesh's field data "SPACE".
PVGCORE_EXPORT void SetMeshSpace(vtkPolyData* mesh, MeshSpace space);

/**
 * The space a mesh file's header names: "SPACE=LPS" or "SPACE=RAS" in the STL header or the
 * first comment lines of OBJ, PLY and OFF, field data "SPACE" in VTP. None when the file has
 * no tag (PVG before patient space, and most other programs, wrote data coordinates). For a
 * VTP, pass the mesh already read from it (`read`) to spare reading it again.
 */
PVGCORE_EXPORT std::optional<MeshSpace> MeshFileSpace(const std::string& path,
                                                      vtkPolyData* read = nullptr);

/**
 * Reads a mesh (pvg::ReadMesh) and brings it into `volume`'s data coordinates for display
 * over it, by the space its header names (untagged files are taken as data coordinates).
 */
PVGCORE_EXPORT vtkSmartPointer<vtkPolyData> ReadMeshForVolume(const std::string& path,
                                                              vtkImageData* volume);
}

#endif
