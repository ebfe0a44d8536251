// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPVGMeshReader
 * @brief   reads a surface mesh: VTP, STL, OBJ, PLY or OFF, chosen by extension
 *
 * Reads with pvg::ReadMesh: VTK's readers for .vtp, .stl, .obj and .ply, PVG's own for .off
 * (ASCII OFF with comments and polygons of any size; VTK 9.1 has no OFF reader). A file that
 * cannot be read is reported with vtkErrorMacro, an empty output and GetErrorMessage().
 *
 * @sa vtkPVGMeshWriter
 */
#ifndef vtkPVGMeshReader_h
#define vtkPVGMeshReader_h

#include "PVGCoreModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <string>

class PVGCORE_EXPORT vtkPVGMeshReader : public vtkPolyDataAlgorithm
{
public:
  static vtkPVGMeshReader* New();
  vtkTypeMacro(vtkPVGMeshReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file to read. Default nullptr (an error on update).
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  /// The last error, one line starting with the file name ("" after a successful update).
  const char* GetErrorMessage() { return this->ErrorMessage.c_str(); }

protected:
  vtkPVGMeshReader();
  ~vtkPVGMeshReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  std::string ErrorMessage;

private:
  vtkPVGMeshReader(const vtkPVGMeshReader&) = delete;
  void operator=(const vtkPVGMeshReader&) = delete;
};

#endif
