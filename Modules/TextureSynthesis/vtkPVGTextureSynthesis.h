// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPVGTextureSynthesis
 * @brief   synthesizes a 2D texture like a reference image, recording where each pixel came from
 *
 * Pixel-based synthesis after Wei & Levoy, "Fast texture synthesis using tree-structured vector
 * quantization" (SIGGRAPH 2000): a Gaussian pyramid of Levels levels, the coarsest matched by
 * 3x3 square neighbourhoods, the finer ones by 5x5 L-shaped causal neighbourhoods plus the 3x3
 * square of the level below; candidates by k-coherence (Tong et al., SIGGRAPH 2002) with an
 * exhaustive search where none is admissible. With both control maps given the synthesis is
 * layered (Owada's dissertation "Practical Volume Graphics", section 4.4.2): neighbourhoods are
 * rotated so that the two control maps' gradients agree, pixels are visited by depth, and only
 * reference pixels of the same depth level (of DepthLevels) are searched. See
 * pvgTextureSynthesis.h.
 *
 * Inputs: port 0 the reference (vtkImageData, 2D, 1 to 4 components); optional port 1 the
 * reference control map and port 2 the target control map (one component each, values 0 at the
 * upper bound to 1 at the lower; the first the reference's size, the second the output's);
 * optional port 3 a mask (non-zero = synthesize) of the output's size. The output's size is
 * the target control map's or the mask's when given, OutputSize otherwise.
 *
 * Output: a 2D vtkImageData with point arrays "Colors" (the reference's scalar type and
 * components, each pixel copied from a reference pixel; zero outside the mask) and
 * "SourceMap" (two ints: the reference pixel's i, j; -1 outside the mask), field data
 * "LevelSeconds" (per pyramid level) and "ExhaustiveSearches". With FinestLevel > 0 the output
 * is that pyramid level (the coarse preview), with spacing 2^FinestLevel and source indices of
 * that level of the reference's pyramid.
 *
 * The same inputs and Seed give the same bytes whatever the number of threads. The reference's
 * analysis (pyramid, k-coherence sets) is kept between updates while the reference, its control
 * map, Levels, CoherenceK and DepthLevels do not change.
 */
#ifndef vtkPVGTextureSynthesis_h
#define vtkPVGTextureSynthesis_h

#include "PVGTextureSynthesisModule.h"
#include "vtkImageAlgorithm.h"

#include <memory>
#include <string>

namespace pvg
{
class TextureExemplar;
}

class PVGTEXTURESYNTHESIS_EXPORT vtkPVGTextureSynthesis : public vtkImageAlgorithm
{
public:
  static vtkPVGTextureSynthesis* New();
  vtkTypeMacro(vtkPVGTextureSynthesis, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Optional inputs: reference control map (port 1), target control map (port 2), mask (port 3).
  void SetReferenceControlData(vtkDataObject* data) { this->SetInputData(1, data); }
  void SetReferenceControlConnection(vtkAlgorithmOutput* output)
  {
    this->SetInputConnection(1, output);
  }
  void SetTargetControlData(vtkDataObject* data) { this->SetInputData(2, data); }
  void SetTargetControlConnection(vtkAlgorithmOutput* output)
  {
    this->SetInputConnection(2, output);
  }
  void SetMaskData(vtkDataObject* data) { this->SetInputData(3, data); }
  void SetMaskConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(3, output); }
  ///@}

  ///@{
  /// Output size in pixels when neither a target control map nor a mask gives it. Default 300 x
  /// 300.
  vtkSetVector2Macro(OutputSize, int);
  vtkGetVector2Macro(OutputSize, int);
  ///@}

  ///@{
  /// Seed of the coarsest level's noise. Default 0.
  vtkSetMacro(Seed, unsigned int);
  vtkGetMacro(Seed, unsigned int);
  ///@}

  ///@{
  /// Pyramid levels. Default 3 (Wei & Levoy; the dissertation).
  vtkSetClampMacro(Levels, int, 1, 6);
  vtkGetMacro(Levels, int);
  ///@}

  ///@{
  /// K of the k-coherence candidate sets. Default 4.
  vtkSetClampMacro(CoherenceK, int, 1, 32);
  vtkGetMacro(CoherenceK, int);
  ///@}

  ///@{
  /// Depth levels of layered synthesis. Default 32 (the dissertation).
  vtkSetClampMacro(DepthLevels, int, 2, 1024);
  vtkGetMacro(DepthLevels, int);
  ///@}

  ///@{
  /// The pyramid level delivered: 0 (default) the full size, Levels-1 the coarse preview.
  vtkSetClampMacro(FinestLevel, int, 0, 5);
  vtkGetMacro(FinestLevel, int);
  ///@}

  /// The last error ("" after a successful update).
  const char* GetErrorMessage() { return this->ErrorMessage.c_str(); }

protected:
  vtkPVGTextureSynthesis();
  ~vtkPVGTextureSynthesis() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int OutputSize[2] = { 300, 300 };
  unsigned int Seed = 0;
  int Levels = 3;
  int CoherenceK = 4;
  int DepthLevels = 32;
  int FinestLevel = 0;
  std::string ErrorMessage;

private:
  vtkPVGTextureSynthesis(const vtkPVGTextureSynthesis&) = delete;
  void operator=(const vtkPVGTextureSynthesis&) = delete;

  void OutputDimensions(vtkInformationVector** inputVector, int size[2]);
  std::unique_ptr<pvg::TextureExemplar> Exemplar;
  std::string ExemplarKey; // what the cached analysis was made from
};

#endif
