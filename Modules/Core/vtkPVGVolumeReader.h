// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPVGVolumeReader
 * @brief   reads a volume in any format PVG knows, with its patient header
 *
 * Reads NIfTI (.nii, .nii.gz), NRRD (.nrrd, .nhdr), MetaImage (.mha, .mhd), VTK XML image
 * (.vti), legacy VTK structured points (.vtk), SLC (.slc) or a DICOM series (a folder) with
 * pvg::ReadVolume: NIfTI, NRRD, MetaImage and DICOM through ITK, the others through VTK's
 * readers. The output is in data coordinates (origin + index x spacing) and carries the file's
 * patient orientation in its field data: "PVGDirection" (9 doubles, row-major, LPS) and
 * "PVGSourceFormat" (the format read). RGB volumes stay 3-component.
 *
 * A file that cannot be read (missing, truncated, not an image, unknown extension) is reported
 * with vtkErrorMacro, an empty output and GetErrorMessage(); the reader never crashes.
 *
 * @sa vtkPVGVolumeWriter
 */
#ifndef vtkPVGVolumeReader_h
#define vtkPVGVolumeReader_h

#include "PVGCoreModule.h"
#include "vtkImageAlgorithm.h"
#include "vtkSmartPointer.h"

#include <string>

class vtkImageData;

class PVGCORE_EXPORT vtkPVGVolumeReader : public vtkImageAlgorithm
{
public:
  static vtkPVGVolumeReader* New();
  vtkTypeMacro(vtkPVGVolumeReader, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file (or DICOM folder) to read. Default nullptr (an error on update).
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  /// The last error, one line starting with the file name ("" after a successful update).
  const char* GetErrorMessage() { return this->ErrorMessage.c_str(); }

protected:
  vtkPVGVolumeReader();
  ~vtkPVGVolumeReader() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  std::string ErrorMessage;
  /// The volume read for the current FileName, kept between the two passes of an update.
  vtkSmartPointer<vtkImageData> Volume;
  vtkMTimeType VolumeTime = 0;

private:
  vtkPVGVolumeReader(const vtkPVGVolumeReader&) = delete;
  void operator=(const vtkPVGVolumeReader&) = delete;
};

#endif
