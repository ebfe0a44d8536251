// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPVGVolumeScene
 * @brief   a volume rendered with vtkSmartVolumeMapper and a PVG transfer-function preset
 *
 * Builds the vtkVolume that PVG's views show: vtkSmartVolumeMapper (GPU ray casting where
 * OpenGL allows, CPU otherwise), linear interpolation, shading, and a transfer function from a
 * vtkPVGTransferFunctionPreset stretched over the input's scalar range. Grey volumes use the
 * preset's colour and opacity. RGB volumes are shown in their own colours with opacity from
 * the preset applied to luminance (0.299 R + 0.587 G + 0.114 B); RGBA volumes as they are.
 *
 * It also places cameras at anatomical views (left, right, anterior, posterior, superior,
 * inferior) using the patient orientation the volume was read with (field data
 * "PVGDirection", 9 values, row-major, ITK's LPS direction cosines; identity if absent).
 *
 * @sa vtkPVGTransferFunctionPreset
 */
#ifndef vtkPVGVolumeScene_h
#define vtkPVGVolumeScene_h

#include "PVGRenderingModule.h"
#include "vtkObject.h"
#include "vtkSmartPointer.h"

class vtkCamera;
class vtkImageData;
class vtkPVGTransferFunctionPreset;
class vtkRenderer;
class vtkSmartVolumeMapper;
class vtkVolume;

class PVGRENDERING_EXPORT vtkPVGVolumeScene : public vtkObject
{
public:
  static vtkPVGVolumeScene* New();
  vtkTypeMacro(vtkPVGVolumeScene, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The volume to render (1, 3 or 4 components).
  void SetInputData(vtkImageData* image);
  vtkImageData* GetInput();
  ///@}

  ///@{
  /// The transfer function; by default one chosen for the data (see DefaultPresetName).
  void SetPreset(vtkPVGTransferFunctionPreset* preset);
  vtkPVGTransferFunctionPreset* GetPreset();
  ///@}

  /// Loads a preset by path or shipped name; false (and an error) if it cannot be read.
  bool LoadPreset(const char* pathOrName);

  /// The vtkVolume to add to a renderer. Call Update() after changing input or preset.
  vtkVolume* GetVolume();
  vtkSmartVolumeMapper* GetMapper();

  /// Rebuilds mapper input and transfer function from the input and the preset.
  void Update();

  /// Sets `camera` to an anatomical view of the input ("left", ..., "inferior") for a window of
  /// width x height pixels. Returns false (camera unchanged) for an unknown name or no input.
  bool SetAnatomicalView(vtkCamera* camera, const char* view, int width, int height);

  /// The patient direction matrix of an image (row-major 3x3), identity when it carries none.
  static void GetPatientDirection(vtkImageData* image, double direction[9]);

  /// Scalar range of the first component over which presets are stretched.
  void GetScalarRange(double range[2]);

  ///@{
  /**
   * Interactive quality, for the frames drawn while the view changes (a level of detail in the
   * sense of VTK's interactive and still update rates): rays every
   * InteractiveImageSampleDistance pixels, sampled at the finest voxel spacing, instead of every
   * pixel at a third of it; InteractiveImageSampleDistance² × 3 fewer samples. Default off
   * (full quality). Takes effect at the next render; no Update() needed.
   */
  void SetInteractive(bool interactive);
  bool GetInteractive() { return this->Interactive; }
  ///@}

  ///@{
  /// Pixels between rays at interactive quality. Default 3.
  vtkSetClampMacro(InteractiveImageSampleDistance, double, 1.0, 10.0);
  vtkGetMacro(InteractiveImageSampleDistance, double);
  ///@}

protected:
  vtkPVGVolumeScene();
  ~vtkPVGVolumeScene() override;

private:
  vtkPVGVolumeScene(const vtkPVGVolumeScene&) = delete;
  void operator=(const vtkPVGVolumeScene&) = delete;

  vtkSmartPointer<vtkImageData> Input;
  vtkSmartPointer<vtkImageData> RenderedImage; ///< the input, or RGBA made from RGB
  vtkSmartPointer<vtkPVGTransferFunctionPreset> Preset;
  bool PresetChosen = false;
  vtkSmartPointer<vtkSmartVolumeMapper> Mapper;
  vtkSmartPointer<vtkVolume> Volume;
  bool Interactive = false;
  double InteractiveImageSampleDistance = 3.0;
  double FinestSpacing = 0.0; ///< of the input, set by Update()

  void ApplyQuality();
};

#endif
