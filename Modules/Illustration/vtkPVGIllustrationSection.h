// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPVGIllustrationSection
 * @brief   cuts a volumetric illustration model by a stroke and synthesizes its section
 *
 * Owada, "Practical Volume Graphics", chapter 4 (Owada et al., "Volumetric illustration:
 * designing 3D models with internal textures", SIGGRAPH 2004). A source: the model file
 * (SetModelFileName, pvgIllustrationModel.h; read, validated and analysed once per file and
 * modification time) and a stroke with its camera (SetStroke). Output port 0 is the section
 * (vtkImageData, x along the sweep from the bounding-box corner nearest the screen, y along the
 * stroke from its start; spacing one section pixel, in model units): point scalars "Colour"
 * (unsigned char RGB), "Region" (int, -1 outside the model), "SourcePixel" (int, 2 components:
 * the reference image pixel each came from, top-left origin, -1 where none), "Control" (float:
 * the target control map of layered regions, -1 elsewhere) and, when a region has an annotation
 * image, "Labels" (unsigned char RGB). Output port 1 is the cut's pieces (vtkPolyData with
 * the arrays of vtkPVGMeshCut: PieceId, Cap, Side, Source = the region's index).
 *
 * The same model and stroke always give the same section, with any number of threads.
 * Oriented textures are synthesized as isotropic ones (their flow is not used yet).
 *
 * @sa vtkPVGMeshCut vtkPVGTextureSynthesis vtkPVGStroke
 */
#ifndef vtkPVGIllustrationSection_h
#define vtkPVGIllustrationSection_h

#include "PVGIllustrationModule.h"
#include "vtkAlgorithm.h"

#include <memory>
#include <string>

class vtkImageData;
class vtkPolyData;
class vtkPVGStroke;

class PVGILLUSTRATION_EXPORT vtkPVGIllustrationSection : public vtkAlgorithm
{
public:
  static vtkPVGIllustrationSection* New();
  vtkTypeMacro(vtkPVGIllustrationSection, vtkAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The illustration model file (JSON). Default none.
  vtkSetStdStringFromCharMacro(ModelFileName);
  vtkGetCharFromStdStringMacro(ModelFileName);
  ///@}

  ///@{
  /// The cutting stroke with its camera. Default none.
  virtual void SetStroke(vtkPVGStroke* stroke);
  vtkGetObjectMacro(Stroke, vtkPVGStroke);
  ///@}

  ///@{
  /// Pixel size as a fraction of the model's size (largest side of its bounding box).
  /// Default 1/300 (pvg::SectionOptions).
  vtkSetClampMacro(PixelSize, double, 1e-4, 0.5);
  vtkGetMacro(PixelSize, double);
  ///@}

  ///@{
  /// Synthesize the coarsest level only (a quarter of the size: the progressive preview).
  /// Default off.
  vtkSetMacro(Coarse, bool);
  vtkGetMacro(Coarse, bool);
  vtkBooleanMacro(Coarse, bool);
  ///@}

  /// The section output (port 0) and the pieces (port 1).
  vtkImageData* GetOutput();
  vtkPolyData* GetPiecesOutput();

  /// The last error, one line ("" after a successful update).
  const char* GetErrorMessage() { return this->ErrorMessage.c_str(); }

  vtkMTimeType GetMTime() override;
  vtkTypeBool ProcessRequest(vtkInformation*, vtkInformationVector**,
                             vtkInformationVector*) override;

protected:
  vtkPVGIllustrationSection();
  ~vtkPVGIllustrationSection() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*);

  std::string ModelFileName;
  vtkPVGStroke* Stroke = nullptr;
  double PixelSize;
  bool Coarse = false;
  std::string ErrorMessage;

private:
  vtkPVGIllustrationSection(const vtkPVGIllustrationSection&) = delete;
  void operator=(const vtkPVGIllustrationSection&) = delete;

  struct Cache;
  std::unique_ptr<Cache> Prepared;
};

#endif
