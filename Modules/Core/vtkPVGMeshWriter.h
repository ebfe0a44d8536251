// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPVGMeshWriter
 * @brief   writes its input surface mesh as VTP, STL, OBJ, PLY or OFF, chosen by extension
 *
 * A sink (no output) that writes its vtkPolyData input with pvg::WriteMesh. STL gets its
 * polygons triangulated; triangle strips are turned into triangles for every format but VTP.
 * The file is written to a temporary name and renamed: a failed write leaves any existing
 * file untouched. Failures are reported with vtkErrorMacro, a false return of Write() and
 * GetErrorMessage().
 *
 * @sa vtkPVGMeshReader
 */
#ifndef vtkPVGMeshWriter_h
#define vtkPVGMeshWriter_h

#include "PVGCoreModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <string>

class PVGCORE_EXPORT vtkPVGMeshWriter : public vtkPolyDataAlgorithm
{
public:
  static vtkPVGMeshWriter* New();
  vtkTypeMacro(vtkPVGMeshWriter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file to write; its extension picks the format. Default nullptr (an error on Write).
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  /// Updates the input and writes it. Returns false (and reports an error) on failure.
  bool Write();

  /// The last error, one line starting with the file name ("" after a successful write).
  const char* GetErrorMessage() { return this->ErrorMessage.c_str(); }

protected:
  vtkPVGMeshWriter();
  ~vtkPVGMeshWriter() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  std::string ErrorMessage;
  bool Written = false;

private:
  vtkPVGMeshWriter(const vtkPVGMeshWriter&) = delete;
  void operator=(const vtkPVGMeshWriter&) = delete;
};

#endif
