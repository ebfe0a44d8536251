// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPVGContourStackReader
 * @brief   Reads a contour stack JSON file into closed polylines.
 *
 * The contour stack format (Documentation/formats.md) is `{"slices":[{"z":z,
 * "contours":[[[x,y],...], ...]},
 * ...]}` in world units. The output has one closed polyline per contour at its slice's z,
 * with cell data "slice" and "contour" (indices after sorting the slices by z). Bad input
 * (a contour crossing itself or another, fewer than 3 points, two slices at one height) is an
 * error naming the slice and contour, and an empty output; GetErrorMessage() returns it.
 *
 * Input of vtkPVGContourTopology and vtkPVGContourStackMesher, which follow Owada's
 * topology enumerator (dissertation "Practical Volume Graphics", chapter 5).
 */
#ifndef vtkPVGContourStackReader_h
#define vtkPVGContourStackReader_h

#include "PVGTopologyModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <string>

class PVGTOPOLOGY_EXPORT vtkPVGContourStackReader : public vtkPolyDataAlgorithm
{
public:
  static vtkPVGContourStackReader* New();
  vtkTypeMacro(vtkPVGContourStackReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The JSON file. Default: none.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  /// The last error, "" when the last update succeeded.
  const char* GetErrorMessage() const { return this->ErrorText.c_str(); }

protected:
  vtkPVGContourStackReader();
  ~vtkPVGContourStackReader() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  std::string ErrorText;

private:
  vtkPVGContourStackReader(const vtkPVGContourStackReader&) = delete;
  void operator=(const vtkPVGContourStackReader&) = delete;
};

#endif
