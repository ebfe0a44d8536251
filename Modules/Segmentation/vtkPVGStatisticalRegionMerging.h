// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPVGStatisticalRegionMerging
 * @brief   constrained Statistical Region Merging of a volume from seed points
 *
 * R. Nock and F. Nielsen, "Statistical Region Merging", IEEE PAMI 26(11), 2004, over the
 * voxels' 6-neighbourhood, with pairs sorted by intensity difference and the merge predicate of
 * complexity Q; semi-supervised: no merge joins a region holding a foreground seed with one
 * holding a background seed (see pvgRegionMerging.h). Input 0 is the volume (grey; colour
 * data is segmented on Alpha x luminance), quantised to 256 levels over its range (1st to
 * 99.9th percentile for wide ranges). Input 1 (SetConstraintsConnection) holds the seed points
 * with a point array "Constraint" (1 foreground, 2 background), as vtkPVGStrokeConstraints
 * makes them. The output is an unsigned char mask, 1 for the union of the regions holding
 * foreground seeds, with the input's geometry and header.
 */
#ifndef vtkPVGStatisticalRegionMerging_h
#define vtkPVGStatisticalRegionMerging_h

#include "PVGSegmentationModule.h"
#include "vtkImageAlgorithm.h"

#include <string>

class PVGSEGMENTATION_EXPORT vtkPVGStatisticalRegionMerging : public vtkImageAlgorithm
{
public:
  static vtkPVGStatisticalRegionMerging* New();
  vtkTypeMacro(vtkPVGStatisticalRegionMerging, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The seed points (any vtkPointSet with a "Constraint" point array).
  void SetConstraintsConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetConstraintsData(vtkDataObject* data) { this->SetInputData(1, data); }

  ///@{
  /// The complexity parameter Q: larger gives more, smaller regions. Default 32.
  vtkSetClampMacro(Q, double, 1e-6, 1e6);
  vtkGetMacro(Q, double);
  ///@}

  /// Regions left after the last update, and merges the seeds refused.
  vtkIdType GetNumberOfRegions() { return this->NumberOfRegions; }
  vtkIdType GetNumberOfRefusedMerges() { return this->RefusedMerges; }
  const char* GetErrorMessage() { return this->ErrorMessage.c_str(); }

protected:
  vtkPVGStatisticalRegionMerging();
  ~vtkPVGStatisticalRegionMerging() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Q; // defaults from pvg::RegionMergingOptions, in the constructor
  vtkIdType NumberOfRegions = 0;
  vtkIdType RefusedMerges = 0;
  std::string ErrorMessage;

private:
  vtkPVGStatisticalRegionMerging(const vtkPVGStatisticalRegionMerging&) = delete;
  void operator=(const vtkPVGStatisticalRegionMerging&) = delete;
};

#endif
