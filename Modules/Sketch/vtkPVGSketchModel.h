// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPVGSketchModel
 * @brief   the voxel model of the volumetric sketch modeler, with undo and its surfaces
 *
 * vtkPVGSketchModel holds Owada's volumetric sketch model (dissertation, chapter 3): a grid of
 * Size^3 voxels (default 256, from 16 to 512) that always spans the cube [-1, 1]^3 in world
 * coordinates, each Empty (0), Active (1) or Deactivated (2, section 3.3.3). Operations
 * (vtkPVGSketchCreate, vtkPVGSketchExtrude, vtkPVGSketchSweep, vtkPVGSketchCut) change it;
 * each is one undo step stored as a diff of the changed voxels per 16^3 brick (2 bytes per
 * voxel), and Undo restores the grid bit for bit. GetSurface() returns the surface of the
 * Active voxels, re-extracted only in the bricks that changed (see pvgSketchSurface.h);
 * GetDeactivatedSurface() that of the Deactivated ones, for dashed silhouettes.
 *
 * @sa vtkPVGSketchCreate vtkPVGSketchExtrude vtkPVGSketchSweep vtkPVGSketchCut
 */
#ifndef vtkPVGSketchModel_h
#define vtkPVGSketchModel_h

#include "PVGSketchModule.h"
#include "vtkObject.h"

#include <string>

class vtkImageData;
class vtkMultiBlockDataSet;
class vtkPolyData;

namespace pvg
{
class SketchModel;
}

class PVGSKETCH_EXPORT vtkPVGSketchModel : public vtkObject
{
public:
  static vtkPVGSketchModel* New();
  vtkTypeMacro(vtkPVGSketchModel, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Empties the model and its history at `size`^3 voxels (the "New" button). Returns false
  /// (and sets ErrorMessage) when size is outside [16, 512]. The default model is 256^3.
  bool Initialize(int size);
  int GetSize();
  /// World distance between voxels: 2 / (Size - 1).
  double GetSpacing();

  ///@{
  /// Undo or redo one operation; false when there is none.
  bool Undo();
  bool Redo();
  bool CanUndo();
  bool CanRedo();
  /// Number of operations that can be undone.
  int GetNumberOfUndoSteps();
  /// Memory of the undo and redo diffs in bytes.
  vtkIdType GetHistoryBytes();
  ///@}

  /// Turns every Deactivated voxel Active again (a click on empty space). False when none.
  bool Reactivate();

  ///@{
  /// Voxel counts and single voxels (0 empty, 1 active, 2 deactivated; 0 outside the grid).
  vtkIdType GetNumberOfActiveVoxels();
  vtkIdType GetNumberOfDeactivatedVoxels();
  int GetVoxel(int i, int j, int k);
  ///@}

  /// Copies the voxels into an unsigned char image (Size^3 points, origin -1, spacing
  /// GetSpacing(), scalars named "SketchState").
  void GetVolume(vtkImageData* volume);

  /// The surface of the Active voxels, updated incrementally (do not modify it; it stays valid
  /// until the next call after a change).
  vtkPolyData* GetSurface();
  /// The surface of the Deactivated voxels, updated incrementally.
  vtkPolyData* GetDeactivatedSurface();
  ///@{
  /// The same surfaces for display: one block per 16^3 brick, each the brick's piece as it is
  /// (points, "Normals", triangles; nullptr where the brick has none), rebuilt only where an
  /// edit changed the bricks, so that an edit's display cost follows the bricks it changed.
  /// Render with vtkCompositePolyDataMapper2; GetSurface() merges (welds) for export.
  vtkMultiBlockDataSet* GetSurfacePieces();
  vtkMultiBlockDataSet* GetDeactivatedSurfacePieces();
  ///@}
  /// Bricks re-extracted by the last surface update.
  int GetNumberOfUpdatedBricks() { return this->UpdatedBricks; }

  /// The last error, one line ("" after a success).
  const char* GetErrorMessage() { return this->ErrorMessage.c_str(); }

#ifndef __VTK_WRAP__
  pvg::SketchModel& GetModel()
  {
    return *this->Model;
  }
  void SetErrorMessage(const std::string& message)
  {
    this->ErrorMessage = message;
  }
#endif

protected:
  vtkPVGSketchModel();
  ~vtkPVGSketchModel() override;

private:
  vtkPVGSketchModel(const vtkPVGSketchModel&) = delete;
  void operator=(const vtkPVGSketchModel&) = delete;

  pvg::SketchModel* Model;
  std::string ErrorMessage;
  int UpdatedBricks = 0;
};

#endif
