// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPVGGimpPatternReader
 * @brief   reads a GIMP pattern (*.pat) into a 2D vtkImageData of unsigned chars
 *
 * GIMP's simple pattern format (a 24-byte big-endian header, the name, raw pixels; see
 * pvgGimpPattern.h). The output has 1 to 4 components in the point array "Pattern", rows
 * ordered like vtkPNGReader's (the pattern's top row last), spacing 1, origin 0. A bad file
 * gives vtkErrorMacro, an empty output and GetErrorMessage().
 */
#ifndef vtkPVGGimpPatternReader_h
#define vtkPVGGimpPatternReader_h

#include "PVGTextureSynthesisModule.h"
#include "vtkImageAlgorithm.h"

#include <string>

class PVGTEXTURESYNTHESIS_EXPORT vtkPVGGimpPatternReader : public vtkImageAlgorithm
{
public:
  static vtkPVGGimpPatternReader* New();
  vtkTypeMacro(vtkPVGGimpPatternReader, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The pattern file. Default none.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  /// The pattern's name from its header (after an update).
  const char* GetPatternName() { return this->PatternName.c_str(); }
  /// The last error ("" after a successful update).
  const char* GetErrorMessage() { return this->ErrorMessage.c_str(); }

protected:
  vtkPVGGimpPatternReader();
  ~vtkPVGGimpPatternReader() override = default;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;
  std::string PatternName;
  std::string ErrorMessage;

private:
  vtkPVGGimpPatternReader(const vtkPVGGimpPatternReader&) = delete;
  void operator=(const vtkPVGGimpPatternReader&) = delete;
};

#endif
