// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPVGKnifeCut
 * @brief   cuts, peels and deforms a closed mesh with the knife's recorded gestures, or cuts it
 *          by a freeform stroke
 *
 * The knife of Owada's "Practical Volume Graphics", chapter 7. Input: one closed, manifold
 * triangle mesh without self-intersections. Either a freeform stroke (SetStroke) is swept
 * along its view and the part on its left thrown away, or a knife script (SetScriptText, the
 * JSON of Documentation/formats.md, "Knife script") is replayed: the knife is put, oriented,
 * moved in normal or skin-peel mode, paused to snick and deform, and released; one part is
 * thrown away (skin peel: the peeled layer; normal mode: the smaller side; after a deformation
 * nothing). See pvgKnifeSession.h for the gestures and pvgKnifePath.h for the path.
 *
 * Output port 0: the kept pieces (a deformed flap included) with cell data "Cap" (1 on cut
 * faces) and "PieceId"; output port 1: the pieces thrown away. GetMode(), GetRadius() and
 * GetPathLength() describe the last cut. Bad input (an open or non-manifold mesh, a malformed
 * script, gestures that never touch the model) is reported with vtkErrorMacro, empty outputs
 * and GetErrorMessage().
 *
 * @sa vtkPVGMeshCut vtkPVGPieceSelection vtkPVGStroke
 */
#ifndef vtkPVGKnifeCut_h
#define vtkPVGKnifeCut_h

#include "PVGKnifeModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <string>

class vtkPVGStroke;

class PVGKNIFE_EXPORT vtkPVGKnifeCut : public vtkPolyDataAlgorithm
{
public:
  static vtkPVGKnifeCut* New();
  vtkTypeMacro(vtkPVGKnifeCut, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The freeform cutting stroke with its camera; used when no script text is set. Default none.
  virtual void SetStroke(vtkPVGStroke* stroke);
  vtkGetObjectMacro(Stroke, vtkPVGStroke);
  ///@}

  ///@{
  /// The knife script's JSON text; when set it is replayed instead of the stroke. Default "".
  void SetScriptText(const std::string& text);
  std::string GetScriptText() const { return this->ScriptText; }
  ///@}

  /// Reads the script text from a file; false (and GetErrorMessage) when it cannot be read.
  bool LoadScript(const char* path);

  /// Mode of the last cut: "stroke", "normal" or "skin-peel" ("" before an update).
  const char* GetMode() { return this->Mode.c_str(); }
  /// Skin peel's layer thickness r of the last cut (0 otherwise).
  double GetRadius() { return this->Radius; }
  /// Length of the last cut's blade path inside the model (world units).
  double GetPathLength() { return this->PathLength; }
  /// The volume of the input mesh.
  double GetOriginalVolume() { return this->OriginalVolume; }

  /// The last error, one line ("" after a successful update).
  const char* GetErrorMessage() { return this->ErrorMessage.c_str(); }

  /// Includes the stroke's modification time.
  vtkMTimeType GetMTime() override;

protected:
  vtkPVGKnifeCut();
  ~vtkPVGKnifeCut() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkPVGStroke* Stroke = nullptr;
  std::string ScriptText;
  std::string Mode;
  double Radius = 0.0;
  double PathLength = 0.0;
  double OriginalVolume = 0.0;
  std::string ErrorMessage;

private:
  vtkPVGKnifeCut(const vtkPVGKnifeCut&) = delete;
  void operator=(const vtkPVGKnifeCut&) = delete;
};

#endif
