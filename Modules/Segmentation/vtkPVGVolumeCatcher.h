// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPVGVolumeCatcher
 * @brief   one stroke over a volume rendering in, the 3D region inside it out
 *
 * Owada's volume catcher ("Practical Volume Graphics", chapter 6) as one filter, wiring
 * the sweep lattice, silhouette coefficients, stroke depth, constraints and constrained
 * Statistical Region Merging (see pvgVolumeCatcher.h for the stages and what PVG adds).
 *
 * Input: the volume (grey or RGB(A)). Set the stroke (with the camera it was drawn over) and
 * optionally the transfer-function preset of the view, so the silhouette is found in what the
 * person saw. Outputs:
 *  - port 0: the label mask (unsigned char, 1 inside), the input's geometry and header;
 *  - port 1: the region's surface (discrete flying edges, windowed-sinc smoothing, normals);
 *  - port 2: the 3D path (a polyline) and the constraints (vertices, "Constraint" array:
 *    1 foreground, 2 background).
 * Figures of the last update: GetVoxelCount(), GetVolumeMM3(), GetQUsed(), GetTimingsJSON().
 * Progress: UpdateProgress with SetProgressText naming the stage being run (sweep surface,
 * silhouette coefficients, stroke depth, constraints, sorting voxel pairs, region merging,
 * filling holes, surface), so a studio or a CLI can show where a long catch is.
 *
 * Correction strokes: SetMode(Add or Subtract) and SetCurrentMask() with the current result.
 * Bad input (no stroke, stroke missing the volume, camera inside it, empty or constant volume)
 * gives vtkErrorMacro, empty outputs and GetErrorMessage().
 */
#ifndef vtkPVGVolumeCatcher_h
#define vtkPVGVolumeCatcher_h

#include "PVGSegmentationModule.h"
#include "vtkImageAlgorithm.h"

#include <string>

class vtkPVGStroke;
class vtkPVGTransferFunctionPreset;
class vtkPolyData;

class PVGSEGMENTATION_EXPORT vtkPVGVolumeCatcher : public vtkImageAlgorithm
{
public:
  static vtkPVGVolumeCatcher* New();
  vtkTypeMacro(vtkPVGVolumeCatcher, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Modes
  {
    REPLACE = 0,
    ADD = 1,
    SUBTRACT = 2
  };

  ///@{
  /// The stroke and its camera. Required.
  virtual void SetStroke(vtkPVGStroke* stroke);
  vtkGetObjectMacro(Stroke, vtkPVGStroke);
  ///@}

  ///@{
  /// The view's transfer function (optional): gradients are taken of what it shows.
  virtual void SetPreset(vtkPVGTransferFunctionPreset* preset);
  vtkGetObjectMacro(Preset, vtkPVGTransferFunctionPreset);
  ///@}

  ///@{
  /// SRM's complexity parameter Q. Default 32 (measured on real heads); 0 chooses Q per
  /// stroke from the ladder 8..256 by stability (six SRM runs instead of one).
  vtkSetClampMacro(Q, double, 0.0, 1.0e6);
  vtkGetMacro(Q, double);
  ///@}

  ///@{
  /// The stroke's error margin in pixels; sets the blur radius. Default 5 (the dissertation).
  vtkSetClampMacro(ErrorMargin, double, 0.5, 100.0);
  vtkGetMacro(ErrorMargin, double);
  ///@}

  ///@{
  /// Continuity c of the depth path. Default 1.
  vtkSetClampMacro(Continuity, int, 0, 100);
  vtkGetMacro(Continuity, int);
  ///@}

  ///@{
  /// Weight of the gradient magnitude in the silhouette coefficient (see SilhouetteOptions).
  vtkSetClampMacro(GradientWeighting, double, 0.0, 4.0);
  vtkGetMacro(GradientWeighting, double);
  ///@}

  ///@{
  /// For closed strokes, make voxels that project well outside the stroke background seeds
  /// (PVG's addition; off gives the dissertation's method). Default on.
  vtkSetMacro(SeedOutsideStroke, bool);
  vtkGetMacro(SeedOutsideStroke, bool);
  vtkBooleanMacro(SeedOutsideStroke, bool);
  ///@}

  ///@{
  /// For closed strokes, assign the regions that region merging left without a seed inside
  /// the stroke to the foreground or the background by continuing the constrained merging to
  /// completion (issue 14: darker tissue inside the outline is caught). Off gives the
  /// dissertation's result, which drops them. Default on.
  vtkSetMacro(AssignUnseededRegions, bool);
  vtkGetMacro(AssignUnseededRegions, bool);
  vtkBooleanMacro(AssignUnseededRegions, bool);
  ///@}

  ///@{
  /// Drop the foreground constraint points that fall where the view's transfer function (the
  /// preset) shows nothing: the person traced something visible (pvg::CatcherOptions).
  /// Without a preset nothing is dropped. Default on.
  vtkSetMacro(DropInvisibleSeeds, bool);
  vtkGetMacro(DropInvisibleSeeds, bool);
  vtkBooleanMacro(DropInvisibleSeeds, bool);
  ///@}

  ///@{
  /// Return the raw region (tissue only). By default the region is solid: closed by a ball of
  /// the error margin's size in world units, clipped to the stroke, its enclosed holes filled.
  /// Default off.
  vtkSetMacro(KeepHoles, bool);
  vtkGetMacro(KeepHoles, bool);
  vtkBooleanMacro(KeepHoles, bool);

  /// Peel the dark layer (CSF, meninges, skull) at the solid region's boundary within the error
  /// margin, cut at Otsu's threshold of that band (pvg::PeelDarkBoundary; issue 14's precision).
  /// Default on; ignored with KeepHoles.
  vtkSetMacro(PeelBoundary, bool);
  vtkGetMacro(PeelBoundary, bool);
  vtkBooleanMacro(PeelBoundary, bool);

  /// The depth bound along the view, as a factor of half the silhouette path's smaller width
  /// (pvg::BoundZonesAlongView; an experiment, measured in volume-catcher.md). Default 0: off.
  vtkSetClampMacro(DepthBound, double, 0.0, 100.0);
  vtkGetMacro(DepthBound, double);
  ///@}

  ///@{
  /// REPLACE (default), ADD or SUBTRACT; the last two need SetCurrentMask().
  vtkSetClampMacro(Mode, int, REPLACE, SUBTRACT);
  vtkGetMacro(Mode, int);
  ///@}

  ///@{
  /// The current result that a correction stroke adds to or subtracts from.
  virtual void SetCurrentMask(vtkImageData* mask);
  vtkGetObjectMacro(CurrentMask, vtkImageData);
  ///@}

  ///@{
  /// Whether to extract the surface (port 1). Default on.
  vtkSetMacro(GenerateSurface, bool);
  vtkGetMacro(GenerateSurface, bool);
  vtkBooleanMacro(GenerateSurface, bool);
  ///@}

  vtkImageData* GetMask() { return this->GetOutput(0); }
  vtkPolyData* GetSurface();
  vtkPolyData* GetPathAndConstraints();

  /// Figures of the last update.
  vtkIdType GetVoxelCount() { return this->VoxelCount; }
  double GetVolumeMM3() { return this->VolumeMM3; }
  double GetQUsed() { return this->QUsed; }
  int GetNumberOfPathPoints() { return this->PathPoints; }
  /// {"sweep": ms, "silhouette": ms, ..., "surface": ms, "total": ms}
  std::string GetTimingsJSON() { return this->TimingsJSON; }
  const char* GetErrorMessage() { return this->ErrorMessage.c_str(); }

  vtkMTimeType GetMTime() override;

protected:
  vtkPVGVolumeCatcher();
  ~vtkPVGVolumeCatcher() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkPVGStroke* Stroke = nullptr;
  vtkPVGTransferFunctionPreset* Preset = nullptr;
  vtkImageData* CurrentMask = nullptr;
  // Defaults from pvg::CatcherOptions, in the constructor.
  double Q;
  double ErrorMargin;
  int Continuity;
  double GradientWeighting;
  bool SeedOutsideStroke;
  bool AssignUnseededRegions;
  bool DropInvisibleSeeds;
  bool KeepHoles;
  bool PeelBoundary;
  double DepthBound;
  int Mode = REPLACE;
  bool GenerateSurface = true;

  vtkIdType VoxelCount = 0;
  double VolumeMM3 = 0.0;
  double QUsed = 0.0;
  int PathPoints = 0;
  std::string TimingsJSON;
  std::string ErrorMessage;

private:
  vtkPVGVolumeCatcher(const vtkPVGVolumeCatcher&) = delete;
  void operator=(const vtkPVGVolumeCatcher&) = delete;
};

#endif
