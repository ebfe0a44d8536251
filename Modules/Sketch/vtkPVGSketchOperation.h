// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPVGSketchOperation
 * @brief   base of the sketch modeler's operations: strokes in, one undo step on a model
 *
 * An operation of Owada's volumetric sketch modeler (dissertation, section 3.3) takes strokes
 * with the cameras they were drawn over (vtkPVGStroke) and applies them to a
 * vtkPVGSketchModel as one undoable step. Apply() returns false and sets ErrorMessage (one
 * line) on bad input (a stroke that misses the model, a self-crossing contour, an extrusion
 * with no surface under it), and the model is then unchanged. ChangedVoxels reports the
 * size of the last successful step.
 */
#ifndef vtkPVGSketchOperation_h
#define vtkPVGSketchOperation_h

#include "PVGSketchModule.h"
#include "vtkObject.h"

#include <string>

class vtkPVGSketchModel;

class PVGSKETCH_EXPORT vtkPVGSketchOperation : public vtkObject
{
public:
  vtkTypeMacro(vtkPVGSketchOperation, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Applies the operation to a model. Returns false on bad input (model unchanged).
  bool Apply(vtkPVGSketchModel* model);
  /// The last error, one line ("" after a success).
  const char* GetErrorMessage() { return this->ErrorMessage.c_str(); }
  /// Voxels the last successful Apply changed (0 before).
  vtkIdType GetChangedVoxels() { return this->ChangedVoxels; }

protected:
  vtkPVGSketchOperation();
  ~vtkPVGSketchOperation() override;
  /// Runs the operation on the model's core; throws pvg::InputError. Returns changed voxels.
  virtual vtkIdType Run(vtkPVGSketchModel* model) = 0;

  std::string ErrorMessage;
  vtkIdType ChangedVoxels = 0;

private:
  vtkPVGSketchOperation(const vtkPVGSketchOperation&) = delete;
  void operator=(const vtkPVGSketchOperation&) = delete;
};

#endif
