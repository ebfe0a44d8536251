// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPVGPieceSelection
 * @brief   keeps some pieces of a cut: by side of the stroke, by id, or the largest
 *
 * Takes the output of vtkPVGMeshCut and passes on the triangles of the chosen pieces with
 * their arrays (points compacted). Owada's freeform stroke cut throws away the part on the
 * left of the stroke ("Practical Volume Graphics", section 7.2, after Teddy): the default,
 * SelectSide with Side +1, keeps the right-hand part (and the meshes the stroke did not reach
 * are kept too, with KeepUncut, default on). SelectPiece keeps one PieceId; SelectLargest keeps
 * the piece of largest volume. Invert passes on exactly what is not selected (the discarded
 * part). Input without a "PieceId" cell array is an error (vtkErrorMacro, empty output).
 *
 * @sa vtkPVGMeshCut
 */
#ifndef vtkPVGPieceSelection_h
#define vtkPVGPieceSelection_h

#include "PVGCuttingModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <string>

class PVGCUTTING_EXPORT vtkPVGPieceSelection : public vtkPolyDataAlgorithm
{
public:
  static vtkPVGPieceSelection* New();
  vtkTypeMacro(vtkPVGPieceSelection, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Modes
  {
    SELECT_SIDE = 0,
    SELECT_PIECE = 1,
    SELECT_LARGEST = 2
  };

  ///@{
  /// What is selected. Default SELECT_SIDE.
  vtkSetClampMacro(Mode, int, SELECT_SIDE, SELECT_LARGEST);
  vtkGetMacro(Mode, int);
  void SetModeToSide() { this->SetMode(SELECT_SIDE); }
  void SetModeToPiece() { this->SetMode(SELECT_PIECE); }
  void SetModeToLargest() { this->SetMode(SELECT_LARGEST); }
  ///@}

  ///@{
  /// Side kept in SELECT_SIDE mode: -1 (left of the stroke) or +1 (right). Default +1.
  vtkSetClampMacro(Side, int, -1, 1);
  vtkGetMacro(Side, int);
  ///@}

  ///@{
  /// In SELECT_SIDE mode, also keep pieces the cut did not reach (Side 0). Default on.
  vtkSetMacro(KeepUncut, bool);
  vtkGetMacro(KeepUncut, bool);
  vtkBooleanMacro(KeepUncut, bool);
  ///@}

  ///@{
  /// The piece kept in SELECT_PIECE mode. Default 0.
  vtkSetClampMacro(PieceId, int, 0, VTK_INT_MAX);
  vtkGetMacro(PieceId, int);
  ///@}

  ///@{
  /// Pass on what is not selected instead. Default off.
  vtkSetMacro(Invert, bool);
  vtkGetMacro(Invert, bool);
  vtkBooleanMacro(Invert, bool);
  ///@}

  /// The last error, one line ("" after a successful update).
  const char* GetErrorMessage() { return this->ErrorMessage.c_str(); }

protected:
  vtkPVGPieceSelection() = default;
  ~vtkPVGPieceSelection() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Mode = SELECT_SIDE;
  int Side = 1;
  bool KeepUncut = true;
  int PieceId = 0;
  bool Invert = false;
  std::string ErrorMessage;

private:
  vtkPVGPieceSelection(const vtkPVGPieceSelection&) = delete;
  void operator=(const vtkPVGPieceSelection&) = delete;
};

#endif
