// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPVGMeshCut
 * @brief   splits closed triangle meshes by a stroke swept along the view, or by a surface
 *
 * The cut of Owada's "Practical Volume Graphics": a volumetric illustration is cut by a
 * freeform stroke swept along the view direction (chapter 4, section 4.3), and the knife cuts
 * a model along its path and throws the part on the left away (chapter 7). Input port 0 takes
 * one or more closed triangle meshes (one connection per region of a nested model: a yolk
 * inside its white, a brain inside its scalp); they are cut together. The cutting surface is
 * either a stroke with its camera (SetStroke: vtkPVGStroke, swept along the viewing rays and
 * extended past the meshes' bounds) or, when connected, the triangle surface on input port 1
 * (a knife's path; open or closed, its border outside the meshes).
 *
 * The cut is CGAL's corefinement on an exact-constructions kernel (see pvgMeshCut.h): every
 * piece is closed and manifold, its volume exact up to one rounding, and the cut faces (caps)
 * are their own labelled patch. The output holds every piece with its own points and the
 * arrays of pvgPolyDataMesh.h: cell data "PieceId", "Cap", "Side" (-1 on the left of the
 * stroke, +1 on its right, 0 for a mesh the cut does not reach), "Source"; field data
 * "PieceVolume", "PieceSide", "PieceSource", "SourceVolume". A "Cap" array on the input is
 * kept, so chained cuts (a piece cut again) keep the earlier caps labelled. Choose pieces with
 * vtkPVGPieceSelection.
 *
 * Each input mesh is checked once (closed, manifold, consistently oriented, without
 * self-intersections; points with identical coordinates are merged) and kept until it
 * changes, so that cutting the same model with new strokes does not check it again. Bad input
 * (an open, non-manifold or self-intersecting mesh, a stroke that misses the model, a surface
 * that ends inside it) is reported with vtkErrorMacro, an empty output, and GetErrorMessage().
 *
 * @sa vtkPVGPieceSelection vtkPVGCloseHoles vtkPVGStroke
 */
#ifndef vtkPVGMeshCut_h
#define vtkPVGMeshCut_h

#include "PVGCuttingModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <memory>
#include <string>

class vtkPVGStroke;

class PVGCUTTING_EXPORT vtkPVGMeshCut : public vtkPolyDataAlgorithm
{
public:
  static vtkPVGMeshCut* New();
  vtkTypeMacro(vtkPVGMeshCut, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The cutting stroke with its camera; used when input port 1 is not connected.
  virtual void SetStroke(vtkPVGStroke* stroke);
  vtkGetObjectMacro(Stroke, vtkPVGStroke);
  ///@}

  /// Connects a cutting surface (a triangle surface) to input port 1; it overrides the stroke.
  void SetCuttingSurfaceConnection(vtkAlgorithmOutput* output)
  {
    this->SetInputConnection(1, output);
  }
  void SetCuttingSurfaceData(vtkDataObject* data) { this->SetInputData(1, data); }

  ///@{
  /// Resampling interval of the stroke along its length, in display pixels. Default 4.
  vtkSetClampMacro(StrokeSpacing, double, 0.0, 1000.0);
  vtkGetMacro(StrokeSpacing, double);
  ///@}

  ///@{
  /// Whether each input mesh is checked for self-intersections when it is first seen (CGAL's
  /// exact test over the whole mesh). Corefinement checks near the cut in any case. Default on.
  vtkSetMacro(CheckSelfIntersection, bool);
  vtkGetMacro(CheckSelfIntersection, bool);
  vtkBooleanMacro(CheckSelfIntersection, bool);
  ///@}

  /// Number of pieces of the last cut.
  int GetNumberOfPieces() { return this->NumberOfPieces; }

  /// The last error, one line ("" after a successful update).
  const char* GetErrorMessage() { return this->ErrorMessage.c_str(); }

  /// Includes the stroke's modification time.
  vtkMTimeType GetMTime() override;

protected:
  vtkPVGMeshCut();
  ~vtkPVGMeshCut() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkPVGStroke* Stroke = nullptr;
  double StrokeSpacing = 4.0;
  bool CheckSelfIntersection = true;
  int NumberOfPieces = 0;
  std::string ErrorMessage;

private:
  struct Cache;
  std::unique_ptr<Cache> Solids;
  vtkPVGMeshCut(const vtkPVGMeshCut&) = delete;
  void operator=(const vtkPVGMeshCut&) = delete;
};

#endif
