// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Meshes of the example models that are made from installed data or by formula:
// - the head: the scalp and brain surfaces of the ITK example T1 head
//   (KmeansTest_T1UCharRaw.nii.gz) and its skull-stripped brain labels
//   (KmeansTest_T1RawSkullStrip.nii.gz), read with PVG's volume reader;
// - the piece of meat: a rounded slab (a superellipsoid).
#ifndef pvgIllustrationExampleMeshes_h
#define pvgIllustrationExampleMeshes_h

#include "pvgCamera.h"
#include "pvgMeshCut.h"

#include <string>

namespace pvg
{
namespace test
{
struct HeadMeshes
{
  IndexedMesh Scalp, Brain;
  double Threshold = 0.0; ///< the head's intensity threshold (Otsu's, on the smoothed T1)
};

/**
 * The head's surfaces. Each is a mask made solid (the background is what a flood fill from
 * the border reaches through the mask's complement: cavities such as the ventricles are
 * filled; the scalp's slice by slice, as the volume cuts the head off at the neck, and joined
 * with the brain grown by two voxels so that the surfaces keep apart), averaged 2x2x1 (4 x 4 x 3 mm voxels), Gaussian smoothed (sigma 1 voxel), padded
 * with empty voxels, contoured at 0.49 with vtkFlyingEdges3D and reduced to its largest
 * connected piece: a closed surface. The scalp's mask: the T1 above Otsu's threshold of its
 * Gaussian-smoothed (sigma 1 voxel) intensities; the brain's: the non-zero labels.
 * Throws pvg::InputError when a file does not read.
 */
HeadMeshes MakeHeadMeshes(const std::string& t1Path, const std::string& brainPath);

/// A rounded slab: the superellipsoid |x/a|^4 + |y/b|^4 + |z/c|^4 = 1 (a sphere's vertices
/// moved onto it along their own directions).
IndexedMesh RoundedSlab(double a, double b, double c, int rings, int segments);
}
}

#endif
