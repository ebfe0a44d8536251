// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPVGKnifeCapColors
 * @brief   colours the caps of knife pieces by the volume the mesh was made from, seen
 *          through a transfer-function preset
 *
 * Owada, "Practical Volume Graphics", section 7.2: the cross-sections of a mesh made from a
 * volume (a caught brain, a CT organ) show that volume. Input port 0: pieces with the cell
 * array "Cap" (vtkPVGKnifeCut's outputs, vtkPVGMeshCut's); input port 1: the volume
 * (vtkImageData; component 0 is sampled) in whose data coordinates the mesh lies. The caps are
 * refined (every cap edge longer than CapEdgeLength bisected, with the triangle across it, so
 * the pieces stay closed and their volumes unchanged) and every cap vertex is coloured by the
 * trilinearly sampled value through the preset's colour function (pvgKnifeVolumeColours.h,
 * pvgKnifeCapTexture.h). Output: the refined pieces with point and cell scalars "Colour"
 * (unsigned char RGB: the preset's colour on caps, SurfaceColor elsewhere) and the input's
 * cell arrays (each new triangle carries those of the triangle it was cut from).
 *
 * @sa vtkPVGKnifeCut vtkPVGTransferFunctionPreset
 */
#ifndef vtkPVGKnifeCapColors_h
#define vtkPVGKnifeCapColors_h

#include "PVGKnifeModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <string>

class vtkImageData;

class PVGKNIFE_EXPORT vtkPVGKnifeCapColors : public vtkPolyDataAlgorithm
{
public:
  static vtkPVGKnifeCapColors* New();
  vtkTypeMacro(vtkPVGKnifeCapColors, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The volume (input port 1).
  void SetVolumeConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetVolumeData(vtkImageData* volume);

  ///@{
  /// A transfer-function preset: a ParaView preset file or a shipped name ("mri-head").
  /// Default "": chosen as `pvg render` chooses (pvg::DefaultPresetName).
  vtkSetStdStringFromCharMacro(Preset);
  vtkGetCharFromStdStringMacro(Preset);
  ///@}

  ///@{
  /// Cap edges longer than this are bisected (model units). Default 0: the volume's smallest
  /// voxel side (finer sampling of a trilinear field shows little more).
  vtkSetMacro(CapEdgeLength, double);
  vtkGetMacro(CapEdgeLength, double);
  ///@}

  ///@{
  /// The colour of the outer surface. Default (0.55, 0.75, 0.35), the knife's green.
  vtkSetVector3Macro(SurfaceColor, double);
  vtkGetVector3Macro(SurfaceColor, double);
  ///@}

  /// The preset used by the last update (its name).
  const char* GetPresetUsed() { return this->PresetUsed.c_str(); }
  /// The last error, one line ("" after a successful update).
  const char* GetErrorMessage() { return this->ErrorMessage.c_str(); }

protected:
  vtkPVGKnifeCapColors();
  ~vtkPVGKnifeCapColors() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkPVGKnifeCapColors(const vtkPVGKnifeCapColors&) = delete;
  void operator=(const vtkPVGKnifeCapColors&) = delete;

  std::string Preset;
  double CapEdgeLength = 0.0;
  double SurfaceColor[3] = { 0.55, 0.75, 0.35 };
  std::string PresetUsed;
  std::string ErrorMessage;
};

#endif
