// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPVGTransferFunctionPreset.h"

#include "pvgError.h"

#include <vtkColorTransferFunction.h>
#include <vtkObjectFactory.h>
#include <vtkPiecewiseFunction.h>
#include <vtkVolumeProperty.h>

vtkStandardNewMacro(vtkPVGTransferFunctionPreset);

vtkPVGTransferFunctionPreset::vtkPVGTransferFunctionPreset()
{
  // Until something is loaded: a grey ramp, as ParaView's default volume rendering.
  this->Preset.Name = "grey-ramp";
  this->Preset.RGBPoints = { { 0.0, 0.0, 0.0, 0.0 }, { 1.0, 1.0, 1.0, 1.0 } };
  this->Preset.OpacityPoints = { { 0.0, 0.0, 0.5, 0.0 }, { 1.0, 1.0, 0.5, 0.0 } };
}

vtkPVGTransferFunctionPreset::~vtkPVGTransferFunctionPreset() = default;

bool vtkPVGTransferFunctionPreset::Load(const char* pathOrName)
{
  pvg::TransferFunctionPreset loaded;
  if (!pvg::CaptureError([&] { loaded = pvg::LoadPreset(pathOrName ? pathOrName : ""); },
                         this->ErrorMessage))
  {
    vtkErrorMacro(<< this->ErrorMessage);
    return false;
  }
  this->SetPreset(loaded);
  return true;
}

void vtkPVGTransferFunctionPreset::SetPreset(const pvg::TransferFunctionPreset& preset)
{
  this->Preset = preset;
  this->Modified();
}

void vtkPVGTransferFunctionPreset::BuildColorTransferFunction(vtkColorTransferFunction* colors,
                                                              double rangeMin, double rangeMax)
{
  if (!colors)
  {
    return;
  }
  const double range[2] = { rangeMin, rangeMax };
  colors->RemoveAllPoints();
  const std::string& space = this->Preset.ColorSpace;
  if (space == "HSV")
  {
    colors->SetColorSpaceToHSV();
  }
  else if (space == "Lab" || space == "CIELAB")
  {
    colors->SetColorSpaceToLab();
  }
  else if (space == "Diverging")
  {
    colors->SetColorSpaceToDiverging();
  }
  else
  {
    colors->SetColorSpaceToRGB();
  }
  for (const auto& p : this->Preset.RGBPoints)
  {
    colors->AddRGBPoint(this->Preset.MapToData(p[0], range), p[1], p[2], p[3]);
  }
}

void vtkPVGTransferFunctionPreset::BuildOpacityFunction(vtkPiecewiseFunction* opacity,
                                                        double rangeMin, double rangeMax)
{
  if (!opacity)
  {
    return;
  }
  const double range[2] = { rangeMin, rangeMax };
  opacity->RemoveAllPoints();
  if (this->Preset.OpacityPoints.empty())
  {
    opacity->AddPoint(rangeMin, 0.0);
    opacity->AddPoint(rangeMax, 1.0);
    return;
  }
  for (const auto& p : this->Preset.OpacityPoints)
  {
    opacity->AddPoint(this->Preset.MapToData(p[0], range), p[1], p[2], p[3]);
  }
}

void vtkPVGTransferFunctionPreset::ApplyTo(vtkVolumeProperty* property, double rangeMin,
                                           double rangeMax)
{
  if (!property)
  {
    return;
  }
  vtkColorTransferFunction* colors = property->GetRGBTransferFunction(0);
  this->BuildColorTransferFunction(colors, rangeMin, rangeMax);
  property->SetColor(0, colors);
  vtkPiecewiseFunction* opacity = property->GetScalarOpacity(0);
  this->BuildOpacityFunction(opacity, rangeMin, rangeMax);
  property->SetScalarOpacity(0, opacity);
}

void vtkPVGTransferFunctionPreset::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Name: " << this->Preset.Name << "\n";
  os << indent << "ColorSpace: " << this->Preset.ColorSpace << "\n";
  os << indent << "RGBPoints: " << this->Preset.RGBPoints.size() << "\n";
  os << indent << "OpacityPoints: " << this->Preset.OpacityPoints.size() << "\n";
  os << indent << "AbsoluteRange: " << this->Preset.AbsoluteRange << "\n";
}
