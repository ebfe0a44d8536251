// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgSketchModel.h
 * @brief The sketch model: voxel grid, operations as undoable steps, incremental surfaces.
 *
 * One object for the whole of Owada's volumetric sketch modeler (dissertation, chapter 3):
 * every operation is one history entry; an operation that fails or changes nothing throws
 * pvg::InputError and leaves the grid as it was. The surfaces of the Active and Deactivated
 * voxels are re-extracted only in the bricks an operation touched.
 */
#ifndef pvgSketchModel_h
#define pvgSketchModel_h

#include "PVGSketchModule.h"
#include "pvgSketchExtrude.h"
#include "pvgSketchGrid.h"
#include "pvgSketchSurface.h"
#include "pvgSketchSweep.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

class vtkMultiBlockDataSet;
class vtkPolyData;

namespace pvg
{
class PVGSKETCH_EXPORT SketchModel
{
public:
  explicit SketchModel(int size = 256);

  /// Empties the model and its history at a (new) size: the "New" button.
  void Reset(int size);
  SketchGrid& Grid() { return *this->Voxels; }
  const SketchGrid& Grid() const { return *this->Voxels; }

  /// Each returns the number of changed voxels; throws pvg::InputError (model unchanged).
  std::size_t Create(const std::vector<Stroke>& contours);
  ExtrudeResult Extrude(const Stroke& contour, const Stroke& silhouette,
                        const ExtrudeOptions& options = ExtrudeOptions());
  SweepResult Sweep(const std::vector<Stroke>& contours, const Stroke& path);
  std::size_t Cut(const Stroke& stroke);
  std::size_t Deactivate(const Stroke& stroke);
  std::size_t Reactivate();
  bool Undo() { return this->Voxels->Undo(); }
  bool Redo() { return this->Voxels->Redo(); }

  /// Runs `work` as one operation named `name`; throws pvg::InputError with `nothing` when
  /// it changes no voxel. Any exception rolls the grid back.
  std::size_t Run(const std::string& name, const std::function<void()>& work,
                  const std::string& nothing);

  /// Re-extracts the dirty bricks of both surfaces. Returns the number of bricks re-extracted.
  std::size_t UpdateSurfaces();
  /// The surface of the Active voxels (updated first).
  vtkSmartPointer<vtkPolyData> Surface();
  /// The surface of the Deactivated voxels (updated first), for dashed silhouettes.
  vtkSmartPointer<vtkPolyData> DeactivatedSurface();
  /// The surfaces for display, brick pieces as they are (updated first; SketchSurface::Pieces):
  /// an edit costs what its bricks cost, where Surface() re-merges the whole mesh.
  vtkMultiBlockDataSet* SurfacePieces();
  vtkMultiBlockDataSet* DeactivatedSurfacePieces();
  /// Blocks of the Active surface rebuilt by the last SurfacePieces().
  std::size_t LastPiecesRebuilt() const { return this->ActiveSurface.LastPiecesRebuilt(); }

private:
  std::unique_ptr<SketchGrid> Voxels;
  SketchSurface ActiveSurface{ VoxelActive };
  SketchSurface HiddenSurface{ VoxelDeactivated };
};
}

#endif
