// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPVGDistortedSynthesis
 * @brief   patch-based distorted texture synthesis on irregularly sampled images
 *
 * Owada's dissertation "Practical Volume Graphics", appendix A: patches of the exemplar are
 * placed as in Kwatra et al.'s "Graphcut Textures" (SIGGRAPH 2003), distorted point by point
 * into a field of scale and orientation, and stitched along minimum cuts over their alpha
 * shapes; every output point is an exemplar pixel at a distorted position (no resampling).
 * See pvgDistortedSynthesis.h for the method and pvgDistortionField.h for the field.
 *
 * Input: the exemplar, a 2D vtkImageData with 8-bit scalars (1 to 4 components). The field:
 * CurvesJson (CURVES.json text, the curvy field tool) or FieldJson (FIELD.json text), neither
 * for no distortion (Documentation/formats.md). Output: the ISI as vtkPolyData (pvgISIVTK.h):
 * points in output pixels (x right, y down), "Colors", "SourcePixel", vertices, and the alpha
 * shape's triangles as polygons; field data "Alpha", "CoveringPatches", "RefinementPatches",
 * "SeamCost", "CoveredFraction", "StageSeconds" (distort, match, stitch, merge, shape).
 * The same inputs and Seed give the same output.
 */
#ifndef vtkPVGDistortedSynthesis_h
#define vtkPVGDistortedSynthesis_h

#include "PVGDistortedSynthesisModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <string>

class PVGDISTORTEDSYNTHESIS_EXPORT vtkPVGDistortedSynthesis : public vtkPolyDataAlgorithm
{
public:
  static vtkPVGDistortedSynthesis* New();
  vtkTypeMacro(vtkPVGDistortedSynthesis, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Output size in pixels. Default 256 x 256.
  vtkSetVector2Macro(OutputSize, int);
  vtkGetVector2Macro(OutputSize, int);
  ///@}
  ///@{
  /// Exemplar pixels per patch side. Default 32.
  vtkSetMacro(PatchSize, int);
  vtkGetMacro(PatchSize, int);
  ///@}
  ///@{
  /// Alpha radius over the field's largest scale. Default 1.
  vtkSetMacro(AlphaFactor, double);
  vtkGetMacro(AlphaFactor, double);
  ///@}
  ///@{
  /// Weight of the rotation error in the patch distortion. Default 1.
  vtkSetMacro(Gamma, double);
  vtkGetMacro(Gamma, double);
  ///@}
  ///@{
  /// Exemplar blocks tried per patch. Default 32.
  vtkSetMacro(Candidates, int);
  vtkGetMacro(Candidates, int);
  ///@}
  ///@{
  /// Patches over the worst seams after covering; -1 (default) a quarter of the covering ones.
  vtkSetMacro(RefinementPatches, int);
  vtkGetMacro(RefinementPatches, int);
  ///@}
  ///@{
  /// Seed of the candidate blocks. Default 0.
  vtkSetMacro(Seed, unsigned int);
  vtkGetMacro(Seed, unsigned int);
  ///@}
  ///@{
  /// CURVES.json text (the curvy field). Default empty.
  vtkSetStdStringFromCharMacro(CurvesJson);
  vtkGetCharFromStdStringMacro(CurvesJson);
  ///@}
  ///@{
  /// FIELD.json text (a uniform or sampled field). Default empty.
  vtkSetStdStringFromCharMacro(FieldJson);
  vtkGetCharFromStdStringMacro(FieldJson);
  ///@}

  /// The last error ("" after a successful update).
  const char* GetErrorMessage() { return this->ErrorMessage.c_str(); }

protected:
  vtkPVGDistortedSynthesis();
  ~vtkPVGDistortedSynthesis() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int OutputSize[2];
  int PatchSize;
  double AlphaFactor;
  double Gamma;
  int Candidates;
  int RefinementPatches;
  unsigned int Seed = 0;
  std::string CurvesJson;
  std::string FieldJson;
  std::string ErrorMessage;

private:
  vtkPVGDistortedSynthesis(const vtkPVGDistortedSynthesis&) = delete;
  void operator=(const vtkPVGDistortedSynthesis&) = delete;
};

#endif
