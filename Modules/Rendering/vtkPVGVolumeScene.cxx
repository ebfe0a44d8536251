// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPVGVolumeScene.h"

#include "pvgAnatomicalView.h"
#include "pvgTransferFunctionPresetFile.h"
#include "vtkPVGTransferFunctionPreset.h"

#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkObjectFactory.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkSMPTools.h>
#include <vtkGPUVolumeRayCastMapper.h>
#include <vtkSmartVolumeMapper.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkPVGVolumeScene);

namespace
{
// vtkSmartVolumeMapper keeps its GPU ray caster protected; the image sample distance of the
// interactive quality is set on it (the smart mapper forwards only the ray sample distance).
class SmartMapper : public vtkSmartVolumeMapper
{
public:
  static SmartMapper* New();
  vtkTypeMacro(SmartMapper, vtkSmartVolumeMapper);
  vtkGPUVolumeRayCastMapper* GetGPU() { return this->GPUMapper; }

protected:
  SmartMapper() = default;
  ~SmartMapper() override = default;

private:
  SmartMapper(const SmartMapper&) = delete;
  void operator=(const SmartMapper&) = delete;
};
vtkStandardNewMacro(SmartMapper);
}

vtkPVGVolumeScene::vtkPVGVolumeScene()
  : Preset(vtkSmartPointer<vtkPVGTransferFunctionPreset>::New())
  , Mapper(vtkSmartPointer<SmartMapper>::New())
  , Volume(vtkSmartPointer<vtkVolume>::New())
{
  this->Volume->SetMapper(this->Mapper);
  vtkVolumeProperty* property = this->Volume->GetProperty();
  property->SetInterpolationTypeToLinear();
  property->ShadeOn();
  property->SetAmbient(0.3);
  property->SetDiffuse(0.7);
  property->SetSpecular(0.1);
  property->SetSpecularPower(10.0);
}

vtkPVGVolumeScene::~vtkPVGVolumeScene() = default;

void vtkPVGVolumeScene::SetInputData(vtkImageData* image)
{
  this->Input = image;
  this->Modified();
}

vtkImageData* vtkPVGVolumeScene::GetInput()
{
  return this->Input;
}

void vtkPVGVolumeScene::SetPreset(vtkPVGTransferFunctionPreset* preset)
{
  if (preset)
  {
    this->Preset = preset;
    this->PresetChosen = true;
    this->Modified();
  }
}

vtkPVGTransferFunctionPreset* vtkPVGVolumeScene::GetPreset()
{
  return this->Preset;
}

bool vtkPVGVolumeScene::LoadPreset(const char* pathOrName)
{
  vtkNew<vtkPVGTransferFunctionPreset> preset;
  if (!preset->Load(pathOrName))
  {
    vtkErrorMacro(<< preset->GetErrorMessage());
    return false;
  }
  this->SetPreset(preset);
  return true;
}

vtkVolume* vtkPVGVolumeScene::GetVolume()
{
  return this->Volume;
}

vtkSmartVolumeMapper* vtkPVGVolumeScene::GetMapper()
{
  return this->Mapper;
}

void vtkPVGVolumeScene::GetScalarRange(double range[2])
{
  range[0] = 0.0;
  range[1] = 1.0;
  vtkDataArray* scalars = this->Input ? this->Input->GetPointData()->GetScalars() : nullptr;
  if (!scalars)
  {
    return;
  }
  if (scalars->GetNumberOfComponents() >= 3)
  {
    // Colour data: the preset acts on luminance (or alpha), which spans the type's range.
    range[1] = 255.0;
    return;
  }
  scalars->GetRange(range, 0);
  if (range[1] <= range[0])
  {
    range[1] = range[0] + 1.0;
  }
}

namespace
{
// RGB to RGBA with alpha = luminance (ITU-R BT.601 weights, as the dissertation's eq. in 6.3.1).
struct AddLuminanceAlpha
{
  vtkDataArray* Rgb;
  vtkUnsignedCharArray* Rgba;
  void operator()(vtkIdType begin, vtkIdType end)
  {
    double c[3];
    for (vtkIdType i = begin; i < end; ++i)
    {
      this->Rgb->GetTuple(i, c);
      const double r = std::clamp(c[0], 0.0, 255.0), g = std::clamp(c[1], 0.0, 255.0),
                   b = std::clamp(c[2], 0.0, 255.0);
      const double luminance = 0.299 * r + 0.587 * g + 0.114 * b;
      this->Rgba->SetTypedTuple(
        i,
        std::array<unsigned char, 4>{ static_cast<unsigned char>(r), static_cast<unsigned char>(g),
                                      static_cast<unsigned char>(b),
                                      static_cast<unsigned char>(std::lround(luminance)) }
          .data());
    }
  }
};
}

void vtkPVGVolumeScene::Update()
{
  vtkDataArray* scalars = this->Input ? this->Input->GetPointData()->GetScalars() : nullptr;
  if (!scalars)
  {
    vtkErrorMacro(<< "no input volume with scalars to render");
    return;
  }
  const int components = scalars->GetNumberOfComponents();
  double range[2];
  this->GetScalarRange(range);
  if (!this->PresetChosen)
  {
    this->Preset->Load(pvg::DefaultPresetName(range, components).c_str());
  }

  vtkVolumeProperty* property = this->Volume->GetProperty();
  if (components == 3)
  {
    vtkNew<vtkUnsignedCharArray> rgba;
    rgba->SetName(scalars->GetName() ? scalars->GetName() : "RGBA");
    rgba->SetNumberOfComponents(4);
    rgba->SetNumberOfTuples(scalars->GetNumberOfTuples());
    AddLuminanceAlpha convert{ scalars, rgba };
    vtkSMPTools::For(0, scalars->GetNumberOfTuples(), convert);
    this->RenderedImage = vtkSmartPointer<vtkImageData>::New();
    this->RenderedImage->CopyStructure(this->Input);
    this->RenderedImage->GetPointData()->SetScalars(rgba);
  }
  else
  {
    this->RenderedImage = this->Input;
  }

  if (components >= 3)
  {
    // Dependent components: colour from the data, opacity from the preset on the alpha channel.
    property->IndependentComponentsOff();
    vtkNew<vtkPiecewiseFunction> opacity;
    this->Preset->BuildOpacityFunction(opacity, range[0], range[1]);
    property->SetScalarOpacity(opacity);
    property->ShadeOff();
  }
  else
  {
    property->IndependentComponentsOn();
    this->Preset->ApplyTo(property, range[0], range[1]);
    property->ShadeOn();
  }
  double spacing[3];
  this->Input->GetSpacing(spacing);
  const double finest = std::min({ spacing[0], spacing[1], spacing[2] });
  property->SetScalarOpacityUnitDistance(finest);
  this->Mapper->SetInputData(this->RenderedImage);
  this->Mapper->SetBlendModeToComposite();
  // Fixed sampling at a third of the finest spacing: reproducible images, and fine enough that
  // steep opacity ramps do not show as wood-grain rings. Interactive quality: see SetInteractive.
  this->Mapper->SetAutoAdjustSampleDistances(0);
  this->Mapper->SetInteractiveAdjustSampleDistances(0);
  this->FinestSpacing = finest;
  this->ApplyQuality();
  this->Volume->Modified();
}

void vtkPVGVolumeScene::SetInteractive(bool interactive)
{
  if (interactive != this->Interactive)
  {
    this->Interactive = interactive;
    this->ApplyQuality();
  }
}

void vtkPVGVolumeScene::ApplyQuality()
{
  if (this->FinestSpacing <= 0.0)
  {
    return;
  }
  // Interactive: rays every InteractiveImageSampleDistance pixels (VTK interpolates the image)
  // sampled at the finest spacing; still: every pixel, a third of the finest spacing.
  this->Mapper->SetSampleDistance(this->FinestSpacing / (this->Interactive ? 1.0 : 3.0));
  if (vtkGPUVolumeRayCastMapper* gpu = static_cast<SmartMapper*>(this->Mapper.Get())->GetGPU())
  {
    gpu->SetAutoAdjustSampleDistances(0);
    gpu->SetImageSampleDistance(this->Interactive ? this->InteractiveImageSampleDistance : 1.0);
  }
}

void vtkPVGVolumeScene::GetPatientDirection(vtkImageData* image, double direction[9])
{
  for (int i = 0; i < 9; ++i)
  {
    direction[i] = (i % 4 == 0) ? 1.0 : 0.0;
  }
  vtkDataArray* array = image ? image->GetFieldData()->GetArray("PVGDirection") : nullptr;
  if (array && array->GetNumberOfValues() == 9)
  {
    for (int i = 0; i < 9; ++i)
    {
      direction[i] =
        array->GetComponent(i / array->GetNumberOfComponents(), i % array->GetNumberOfComponents());
    }
  }
}

bool vtkPVGVolumeScene::SetAnatomicalView(vtkCamera* camera, const char* view, int width,
                                          int height)
{
  if (!camera || !this->Input)
  {
    vtkErrorMacro(<< "SetAnatomicalView needs a camera and an input volume");
    return false;
  }
  try
  {
    const pvg::AnatomicalView which = pvg::ParseAnatomicalView(view ? view : "");
    double bounds[6];
    this->Input->GetBounds(bounds);
    pvg::Direction3 direction;
    GetPatientDirection(this->Input, direction.data());
    pvg::ApplyCamera(pvg::AnatomicalCamera(which, bounds, direction, width, height), camera);
    return true;
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    return false;
  }
}

void vtkPVGVolumeScene::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Input: " << this->Input.Get() << "\n";
  os << indent << "Preset: " << (this->Preset ? this->Preset->GetName() : "(none)") << "\n";
  os << indent << "Interactive: " << (this->Interactive ? "On" : "Off") << "\n";
  os << indent << "InteractiveImageSampleDistance: " << this->InteractiveImageSampleDistance
     << "\n";
}
