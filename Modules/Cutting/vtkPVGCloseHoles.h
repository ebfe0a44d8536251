// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPVGCloseHoles
 * @brief   fills the holes of a scanned triangle mesh so that it can be cut
 *
 * A preparation step for vtkPVGMeshCut, which needs closed meshes: scans such as the Stanford
 * bunny are open where the scanner did not see (the bunny's base has five holes). Merges
 * points with identical coordinates and fills every hole with CGAL's triangulate_hole (Liepa,
 * "Filling holes in meshes", SGP 2003). The output is the input's triangles plus the new ones;
 * GetNumberOfHolesClosed() says how many holes there were. Non-manifold input or input with
 * cells other than triangles is an error (vtkErrorMacro, empty output, GetErrorMessage()).
 *
 * @sa vtkPVGMeshCut
 */
#ifndef vtkPVGCloseHoles_h
#define vtkPVGCloseHoles_h

#include "PVGCuttingModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <string>

class PVGCUTTING_EXPORT vtkPVGCloseHoles : public vtkPolyDataAlgorithm
{
public:
  static vtkPVGCloseHoles* New();
  vtkTypeMacro(vtkPVGCloseHoles, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Holes filled by the last update.
  int GetNumberOfHolesClosed() { return this->NumberOfHolesClosed; }

  /// The last error, one line ("" after a successful update).
  const char* GetErrorMessage() { return this->ErrorMessage.c_str(); }

protected:
  vtkPVGCloseHoles() = default;
  ~vtkPVGCloseHoles() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int NumberOfHolesClosed = 0;
  std::string ErrorMessage;

private:
  vtkPVGCloseHoles(const vtkPVGCloseHoles&) = delete;
  void operator=(const vtkPVGCloseHoles&) = delete;
};

#endif
