// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgSketchSurface.h
 * @brief The surface of the sketch model, re-extracted brick by brick (dissertation, 3.4).
 *
 * Owada polygonises the volume with Marching Cubes and smooths the result. PVG extracts, per
 * 16^3 brick, the 0.49 level of the voxel indicator (one state: Active, or Deactivated for the
 * dashed silhouettes) filtered by the separable [1 2 1]/4 kernel, with vtkFlyingEdges3D over
 * the brick's cells and an apron of SketchSurfaceReach voxels (pvgSketchGrid.h). The filter is the smoothing: it is non-shrinking on
 * flat and gently curved parts (the 0.5 level of a binary step stays midway between voxels),
 * local, and so seams between bricks coincide exactly. Each brick owns the cells whose lower
 * corner lies in it (brick 0 also the cells before the grid's first plane, and the grid is
 * empty beyond its border, so surfaces close). Only dirty bricks are re-extracted; the pieces
 * are merged into one vtkPolyData whose points on brick faces are welded by their lattice
 * edge, so that the mesh is a closed manifold wherever the voxels are.
 *
 * Shading (issue 15): the once-blurred level set still shows the voxel steps as terraces under
 * a light. Each vertex is therefore moved by one Newton step, at most half a voxel, onto the
 * 0.49 level of the indicator blurred twice more (variance 1.5 voxel^2 in all), and carries that
 * field's normalised gradient as its normal ("Normals" on the mesh): the distance-field normal
 * of the model, smooth across the terraces and across brick seams (both bricks compute the same
 * field values there). Vertices stay within one voxel of the voxels' boundary.
 */
#ifndef pvgSketchSurface_h
#define pvgSketchSurface_h

#include "PVGSketchModule.h"
#include "pvgSketchGrid.h"

#include <vtkSmartPointer.h>

#include <cstdint>
#include <vector>

class vtkMultiBlockDataSet;
class vtkPolyData;

namespace pvg
{
class PVGSKETCH_EXPORT SketchSurface
{
public:
  /// The surface around voxels of `state` (VoxelActive or VoxelDeactivated).
  explicit SketchSurface(std::uint8_t state = VoxelActive);

  /// Re-extracts the given bricks (all of them after a resize). Returns how many had surface.
  std::size_t Update(const SketchGrid& grid, const std::vector<int>& bricks);

  /// The merged mesh (triangles, float points, normals), its brick faces welded: for export and
  /// topology. Rebuilt when an update changed something; its cost follows the whole surface.
  vtkSmartPointer<vtkPolyData> Mesh();

  /**
   * The pieces as they are, for display: a vtkMultiBlockDataSet with one block per brick (in
   * brick order), a vtkPolyData of the brick's triangles with points and "Normals", or nullptr
   * where the brick has no surface. Pieces are not welded to their neighbours (seam points
   * coincide exactly, so shading is seamless). Only the blocks of bricks re-extracted since
   * the last call are rebuilt: an edit's display cost follows the bricks it changed.
   */
  vtkMultiBlockDataSet* Pieces();
  /// Blocks rebuilt by the last Pieces() call.
  std::size_t LastPiecesRebuilt() const { return this->Rebuilt; }

  std::size_t TriangleCount() const;

  ///@{
  /// Smooth shading (default on): each vertex moves by at most half a voxel onto the 0.49
  /// level of the indicator blurred twice by [1 2 1] (no terraces), and its normal is that
  /// field's gradient. Off: vertices stay on the once-blurred level and normals come from its
  /// gradient. Changing it re-extracts every brick at the next Update.
  void SetSmooth(bool smooth);
  bool GetSmooth() const { return this->Smooth; }
  ///@}
  /// Bricks extracted by the last Update (those with both states present around them).
  std::size_t LastExtracted() const { return this->Extracted; }

private:
  struct Piece
  {
    std::vector<float> Points;
    std::vector<float> Normals;     ///< unit outward normals, from the smoothed field
    std::vector<std::int64_t> Keys; ///< lattice edge of points on the brick's faces, else -1
    std::vector<vtkIdType> Triangles;
  };
  void Extract(const SketchGrid& grid, int brick, Piece& piece) const;

  std::uint8_t State;
  bool Smooth = true;
  int GridSize = 0;
  std::vector<Piece> Bricks;
  std::vector<std::uint8_t> Stale; ///< per brick: its block must be rebuilt
  vtkSmartPointer<vtkMultiBlockDataSet> Blocks;
  std::size_t Rebuilt = 0;
  vtkSmartPointer<vtkPolyData> Merged;
  bool Modified = true;
  std::size_t Extracted = 0;
};
}

#endif
