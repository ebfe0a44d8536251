// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPVGTransferFunctionPreset
 * @brief   a volume-rendering transfer function read from ParaView preset JSON
 *
 * Loads a colour map and opacity function from a ParaView colour-map preset file
 * ("RGBPoints", "Points", "ColorSpace"), or a preset shipped with PVG by name (see
 * Data/Presets: "mri-head", "mri-brain", "ct-bone", "ct-skin", "grey-ramp", "rgb-colour").
 * Like ParaView, a preset is stretched over the data range of the volume it colours, unless it
 * sets "AbsoluteRange": true (CT presets, in Hounsfield units).
 *
 * @sa vtkPVGVolumeScene
 */
#ifndef vtkPVGTransferFunctionPreset_h
#define vtkPVGTransferFunctionPreset_h

#include "PVGRenderingModule.h"
#include "vtkObject.h"

#ifndef __VTK_WRAP__
#include "pvgTransferFunctionPresetFile.h"
#endif

#include <string>

class vtkColorTransferFunction;
class vtkPiecewiseFunction;
class vtkVolumeProperty;

class PVGRENDERING_EXPORT vtkPVGTransferFunctionPreset : public vtkObject
{
public:
  static vtkPVGTransferFunctionPreset* New();
  vtkTypeMacro(vtkPVGTransferFunctionPreset, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Loads the first preset of a ParaView preset file, or a shipped preset by name. Returns
  /// false (preset unchanged, ErrorMessage set) on a missing or malformed file.
  bool Load(const char* pathOrName);
  const char* GetErrorMessage() { return this->ErrorMessage.c_str(); }
  /// The preset's "Name" ("grey-ramp" before anything is loaded).
  const char* GetName() { return this->Preset.Name.c_str(); }
  /// Whether x values are data values (true) or stretched over the data range (false).
  bool GetAbsoluteRange() { return this->Preset.AbsoluteRange; }

  /// Fills `colors` for data spanning [rangeMin, rangeMax].
  void BuildColorTransferFunction(vtkColorTransferFunction* colors, double rangeMin,
                                  double rangeMax);
  /// Fills `opacity` for data spanning [rangeMin, rangeMax]; a preset without "Points" gives a
  /// linear ramp from transparent to opaque.
  void BuildOpacityFunction(vtkPiecewiseFunction* opacity, double rangeMin, double rangeMax);
  /// Sets component 0 of `property`: colour, scalar opacity.
  void ApplyTo(vtkVolumeProperty* property, double rangeMin, double rangeMax);

#ifndef __VTK_WRAP__
  const pvg::TransferFunctionPreset& GetPreset() const
  {
    return this->Preset;
  }
  void SetPreset(const pvg::TransferFunctionPreset& preset);
#endif

protected:
  vtkPVGTransferFunctionPreset();
  ~vtkPVGTransferFunctionPreset() override;

private:
  vtkPVGTransferFunctionPreset(const vtkPVGTransferFunctionPreset&) = delete;
  void operator=(const vtkPVGTransferFunctionPreset&) = delete;

  pvg::TransferFunctionPreset Preset;
  std::string ErrorMessage;
};

#endif
