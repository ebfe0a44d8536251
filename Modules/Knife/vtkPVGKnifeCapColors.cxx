// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPVGKnifeCapColors.h"

#include "pvgError.h"
#include "pvgFilterError.h"
#include "pvgKnifeCapTexture.h"
#include "pvgKnifePieces.h"
#include "pvgKnifeVolumeColours.h"
#include "pvgPolyDataMesh.h"

#include "vtkAlgorithm.h"
#include "vtkCellData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkPVGKnifeCapColors);

vtkPVGKnifeCapColors::vtkPVGKnifeCapColors()
{
  this->SetNumberOfInputPorts(2);
}

void vtkPVGKnifeCapColors::SetVolumeData(vtkImageData* volume)
{
  this->SetInputData(1, volume);
}

int vtkPVGKnifeCapColors::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 0 ? "vtkPolyData" : "vtkImageData");
  return 1;
}

namespace
{
vtkSmartPointer<vtkUnsignedCharArray> ColourArray(const std::vector<std::array<float, 3>>& colours)
{
  auto array = vtkSmartPointer<vtkUnsignedCharArray>::New();
  array->SetName(pvg::arrays::Colour);
  array->SetNumberOfComponents(3);
  array->SetNumberOfTuples(static_cast<vtkIdType>(colours.size()));
  for (std::size_t i = 0; i < colours.size(); ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      array->SetValue(static_cast<vtkIdType>(3 * i + k),
                      static_cast<unsigned char>(
                        std::lround(255.0f * std::clamp(colours[i][k], 0.0f, 1.0f))));
    }
  }
  return array;
}
}

int vtkPVGKnifeCapColors::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                      vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkImageData* image = vtkImageData::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->PresetUsed.clear();
  return pvg::RunRequest(this, outputVector, this->ErrorMessage, [&]() {
    if (!input || !image)
    {
      throw pvg::InputError("knife caps: give the pieces (port 0) and the volume (port 1)");
    }
    pvg::IndexedMesh mesh = pvg::IndexedMeshFromPolyData(input, "pieces");
    const pvg::ScalarVolume volume = pvg::ScalarVolumeFromImage(image, "volume");
    int components = image->GetNumberOfScalarComponents();
    const pvg::VolumeColourMap map(this->Preset, volume.Range, components);
    pvg::KnifeCapTextureOptions options;
    options.EdgeLength =
      this->CapEdgeLength > 0 ? this->CapEdgeLength : volume.SmallestSpacing();
    options.SurfaceColour = { this->SurfaceColor[0], this->SurfaceColor[1],
                              this->SurfaceColor[2] };
    // Refine with the origin of every triangle, to carry the input's cell arrays over.
    std::vector<int> origin;
    pvg::RefineCaps(mesh, options.EdgeLength, options.MaximumTriangles, &origin);
    std::vector<std::array<float, 3>> pointColours, cellColours;
    pvg::TextureCaps(mesh, pvg::VolumeCapColours(volume, map, pvg::IdentityMatrix4()), options,
                     pointColours, cellColours); // already refined: no further pass
    vtkNew<vtkPolyData> result;
    pvg::IndexedMeshToPolyData(mesh, result);
    vtkCellData* in = input->GetCellData();
    vtkCellData* out = result->GetCellData();
    for (int a = 0; a < in->GetNumberOfArrays(); ++a)
    {
      vtkDataArray* source = in->GetArray(a);
      if (!source || !source->GetName() || std::string(source->GetName()) == pvg::arrays::Cap ||
          std::string(source->GetName()) == pvg::arrays::Colour)
      {
        continue;
      }
      vtkSmartPointer<vtkDataArray> copy;
      copy.TakeReference(source->NewInstance());
      copy->SetName(source->GetName());
      copy->SetNumberOfComponents(source->GetNumberOfComponents());
      copy->SetNumberOfTuples(static_cast<vtkIdType>(origin.size()));
      for (std::size_t t = 0; t < origin.size(); ++t)
      {
        copy->SetTuple(static_cast<vtkIdType>(t), origin[t], source);
      }
      out->AddArray(copy);
    }
    result->GetPointData()->SetScalars(ColourArray(pointColours));
    out->SetScalars(ColourArray(cellColours));
    output->ShallowCopy(result);
    this->PresetUsed = map.PresetName();
  });
}

void vtkPVGKnifeCapColors::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Preset: " << (this->Preset.empty() ? "(as pvg render chooses)" : this->Preset)
     << "\n";
  os << indent << "CapEdgeLength: " << this->CapEdgeLength << "\n";
  os << indent << "SurfaceColor: " << this->SurfaceColor[0] << " " << this->SurfaceColor[1]
     << " " << this->SurfaceColor[2] << "\n";
  os << indent << "PresetUsed: " << this->PresetUsed << "\n";
}
