// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPVGImageToISI.h"

#include "pvgAlphaShape.h"
#include "pvgFilterError.h"
#include "pvgISIVTK.h"

#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkPVGImageToISI);

vtkPVGImageToISI::vtkPVGImageToISI() = default;
vtkPVGImageToISI::~vtkPVGImageToISI() = default;

int vtkPVGImageToISI::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

int vtkPVGImageToISI::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                  vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  return pvg::RunRequest(this, outputVector, this->ErrorMessage, [&] {
    const pvg::ISI isi = pvg::ISIFromVTKImage(input, "vtkPVGImageToISI input");
    std::vector<std::size_t> triangles;
    if (this->Alpha > 0.0)
    {
      triangles = pvg::AlphaShape(isi.Points.data(), isi.Size(), this->Alpha).Triangles();
    }
    output->ShallowCopy(pvg::ISIToPolyData(isi, this->Alpha > 0.0 ? &triangles : nullptr));
  });
}

void vtkPVGImageToISI::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Alpha: " << this->Alpha << "\n";
}
