// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPVGISISeam.h"

#include "pvgAlphaShape.h"
#include "pvgFilterError.h"
#include "pvgISISeam.h"
#include "pvgISIVTK.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkPVGISISeam);

vtkPVGISISeam::vtkPVGISISeam()
{
  this->SetNumberOfInputPorts(2);
}

vtkPVGISISeam::~vtkPVGISISeam() = default;

int vtkPVGISISeam::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkPVGISISeam::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                               vtkInformationVector* outputVector)
{
  vtkPolyData* oldData = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* newData = vtkPolyData::GetData(inputVector[1]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  return pvg::RunRequest(this, outputVector, this->ErrorMessage, [&] {
    const pvg::ISI old = pvg::ISIFromPolyData(oldData, "the old ISI (port 0)");
    const pvg::ISI patch = pvg::ISIFromPolyData(newData, "the new ISI (port 1)");
    pvg::StitchOptions options;
    options.Alpha = this->Alpha;
    const pvg::StitchResult stitch = pvg::StitchISIs(old, patch, options);
    const pvg::ISI merged = pvg::MergeISIs(old, patch, stitch);
    const std::vector<std::size_t> triangles =
      pvg::AlphaShape(merged.Points.data(), merged.Size(), this->Alpha).Triangles();
    output->ShallowCopy(pvg::ISIToPolyData(merged, &triangles));
    for (const auto& [name, value] :
         { std::pair<const char*, double>{ "CutCost", stitch.CutCost },
           { "GraphNodes", static_cast<double>(stitch.GraphNodes) },
           { "SeamNodes", static_cast<double>(stitch.Seam.size()) } })
    {
      vtkNew<vtkDoubleArray> array;
      array->SetName(name);
      array->InsertNextValue(value);
      output->GetFieldData()->AddArray(array);
    }
  });
}

void vtkPVGISISeam::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Alpha: " << this->Alpha << "\n";
}
