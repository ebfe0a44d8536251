// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgTopologyEvaluation.h
 * @brief Evaluation of contour topology on label volumes (Testing only): a stack cut from the
 * labels every few millimetres along an axis, the top candidate meshed and voxelised on the
 * label grid, and its voxel Dice, precision and recall against the labels between the outer
 * slices, beside the baseline of shape-based interpolation (Raya and Udupa 1990; Herman,
 * Zheng and Bucholtz 1992): per cut slice the signed Euclidean distance to the label's
 * outline, interpolated linearly between slices, inside where negative.
 */
#ifndef pvgTopologyEvaluation_h
#define pvgTopologyEvaluation_h

#include "pvgStackMesher.h"
#include "pvgStackRanking.h"

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkImageData;
class vtkPolyData;

namespace pvg
{
namespace evaluation
{
/// A binary volume (unsigned char 0/1) with the labels' geometry, `axis` (0 x, 1 y, 2 z) moved
/// to z by a permutation (x, y, z) -> for axis 1: (x, z, y); for axis 0: (y, z, x).
vtkSmartPointer<vtkImageData> BinaryAlongZ(vtkImageData* labels, int axis);

struct Overlap
{
  double Dice = 0.0, Precision = 0.0, Recall = 0.0;
};
/// Voxels of z index in [z0, z1] of two binary volumes of one geometry.
Overlap Compare(vtkImageData* truth, vtkImageData* result, int z0, int z1);

/// Shape-based interpolation of `truth`'s slices `slices` (sorted z indices).
vtkSmartPointer<vtkImageData> ShapeBasedInterpolation(vtkImageData* truth,
                                                      const std::vector<int>& slices);
/// The voxel centres inside a closed surface on `reference`'s grid (parity along z).
vtkSmartPointer<vtkImageData> Voxelise(vtkPolyData* surface, vtkImageData* reference);

struct Row
{
  std::string Case;
  std::string Ranking;
  int Slices = 0;
  int Components = 0;
  bool SelfIntersecting = false;
  std::size_t IntersectingPairs = 0;
  std::size_t InitialIntersectingPairs = 0; ///< of the initial mesh
  std::string InitialPairHeights;           ///< z of the first intersecting pairs there
  Overlap Topology, Baseline;
  double Seconds = 0.0;
};
/// The whole evaluation of one case and ranking.
Row Evaluate(const std::string& name, vtkImageData* binary, double everyMillimetres,
             TopologyRanking ranking, StackSmoothing smoothing = StackSmoothing::Loop);
}
}

#endif
