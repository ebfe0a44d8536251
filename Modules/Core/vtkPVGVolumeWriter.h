// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPVGVolumeWriter
 * @brief   writes its input volume, keeping the patient header of the volume it came from
 *
 * A sink (no output) that writes its vtkImageData input with pvg::WriteVolume, choosing the
 * format by the file name's extension: NIfTI (.nii, .nii.gz), NRRD (.nrrd), MetaImage (.mha),
 * VTK XML image (.vti) or legacy VTK (.vtk). The patient header ("PVGDirection", see
 * vtkPVGVolumeReader) comes from HeaderImage when set, else from the input's own field data,
 * so a mask derived from a volume overlays it in ITK-SNAP or 3D Slicer. The file is written to
 * a temporary name and renamed: a failed write leaves any existing file untouched.
 *
 * Failures are reported with vtkErrorMacro, a false return of Write() and GetErrorMessage().
 *
 * @sa vtkPVGVolumeReader
 */
#ifndef vtkPVGVolumeWriter_h
#define vtkPVGVolumeWriter_h

#include "PVGCoreModule.h"
#include "vtkImageAlgorithm.h"

#include <string>

class vtkImageData;

class PVGCORE_EXPORT vtkPVGVolumeWriter : public vtkImageAlgorithm
{
public:
  static vtkPVGVolumeWriter* New();
  vtkTypeMacro(vtkPVGVolumeWriter, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file to write; its extension picks the format. Default nullptr (an error on Write).
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /// The volume whose patient header (direction; origin and spacing too when it has the
  /// input's dimensions) is written with the input. Default nullptr: the input's own header.
  virtual void SetHeaderImage(vtkImageData* image);
  vtkGetObjectMacro(HeaderImage, vtkImageData);
  ///@}

  /// Updates the input and writes it. Returns false (and reports an error) on failure.
  bool Write();

  /// The last error, one line starting with the file name ("" after a successful write).
  const char* GetErrorMessage() { return this->ErrorMessage.c_str(); }

protected:
  vtkPVGVolumeWriter();
  ~vtkPVGVolumeWriter() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  vtkImageData* HeaderImage = nullptr;
  std::string ErrorMessage;
  bool Written = false;

private:
  vtkPVGVolumeWriter(const vtkPVGVolumeWriter&) = delete;
  void operator=(const vtkPVGVolumeWriter&) = delete;
};

#endif
