// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgKnifeVolumeColours.h"

#include "pvgError.h"
#include "pvgTransferFunctionPresetFile.h"
#include "vtkPVGTransferFunctionPreset.h"

#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <algorithm>
#include <cmath>

namespace pvg
{
double ScalarVolume::Sample(const Vec3& point) const
{
  // Continuous index, clamped to [0, n - 1] on each axis; trilinear between the 8 neighbours.
  int i0[3];
  double f[3];
  for (int k = 0; k < 3; ++k)
  {
    const double u =
      std::clamp((point[k] - this->Origin[k]) / this->Spacing[k], 0.0,
                 static_cast<double>(this->Dimensions[k] - 1));
    i0[k] = std::min(static_cast<int>(std::floor(u)), std::max(this->Dimensions[k] - 2, 0));
    f[k] = this->Dimensions[k] > 1 ? u - i0[k] : 0.0;
  }
  const std::size_t nx = this->Dimensions[0];
  const std::size_t nxy = nx * this->Dimensions[1];
  const int dx = this->Dimensions[0] > 1 ? 1 : 0;
  const int dy = this->Dimensions[1] > 1 ? 1 : 0;
  const int dz = this->Dimensions[2] > 1 ? 1 : 0;
  auto at = [&](int a, int b, int c) {
    return static_cast<double>(
      this->Values[(i0[0] + a) + (i0[1] + b) * nx + (i0[2] + c) * nxy]);
  };
  const double c00 = at(0, 0, 0) * (1 - f[0]) + at(dx, 0, 0) * f[0];
  const double c10 = at(0, dy, 0) * (1 - f[0]) + at(dx, dy, 0) * f[0];
  const double c01 = at(0, 0, dz) * (1 - f[0]) + at(dx, 0, dz) * f[0];
  const double c11 = at(0, dy, dz) * (1 - f[0]) + at(dx, dy, dz) * f[0];
  const double c0 = c00 * (1 - f[1]) + c10 * f[1];
  const double c1 = c01 * (1 - f[1]) + c11 * f[1];
  return c0 * (1 - f[2]) + c1 * f[2];
}

double ScalarVolume::SmallestSpacing() const
{
  return std::min({ std::abs(this->Spacing[0]), std::abs(this->Spacing[1]),
                    std::abs(this->Spacing[2]) });
}

ScalarVolume ScalarVolumeFromImage(vtkImageData* image, const std::string& source)
{
  vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
  if (!image || !scalars || image->GetNumberOfPoints() == 0)
  {
    throw InputError(source + ": the volume has no voxels");
  }
  ScalarVolume volume;
  int dims[3];
  image->GetDimensions(dims);
  double origin[3], spacing[3];
  image->GetOrigin(origin);
  image->GetSpacing(spacing);
  for (int k = 0; k < 3; ++k)
  {
    volume.Dimensions[k] = dims[k];
    volume.Origin[k] = origin[k];
    volume.Spacing[k] = spacing[k];
    if (!(spacing[k] > 0))
    {
      throw InputError(source + ": the volume's spacing must be positive");
    }
  }
  const vtkIdType n = image->GetNumberOfPoints();
  volume.Values.resize(static_cast<std::size_t>(n));
  double range[2] = { 1e300, -1e300 };
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double v = scalars->GetComponent(i, 0);
    volume.Values[static_cast<std::size_t>(i)] = static_cast<float>(v);
    range[0] = std::min(range[0], v);
    range[1] = std::max(range[1], v);
  }
  volume.Range = { range[0], range[1] };
  return volume;
}

struct VolumeColourMap::Internals
{
  vtkNew<vtkColorTransferFunction> Colours;
};

VolumeColourMap::VolumeColourMap(const std::string& presetName,
                                 const std::array<double, 2>& range, int components)
  : Impl(new Internals)
{
  const std::string name =
    presetName.empty() ? DefaultPresetName(range.data(), components) : presetName;
  vtkNew<vtkPVGTransferFunctionPreset> preset;
  preset->SetPreset(LoadPreset(name)); // throws pvg::InputError listing the shipped names
  preset->BuildColorTransferFunction(this->Impl->Colours, range[0], range[1]);
  this->Name = preset->GetName();
}

VolumeColourMap::~VolumeColourMap() = default;

Colour3 VolumeColourMap::operator()(double value) const
{
  Colour3 rgb{ 0, 0, 0 };
  this->Impl->Colours->GetColor(value, rgb.data());
  return rgb;
}

std::array<double, 16> IdentityMatrix4()
{
  return { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
}

CapColourFunction VolumeCapColours(const ScalarVolume& volume, const VolumeColourMap& map,
                                   const std::array<double, 16>& toData)
{
  return [&volume, &map, toData](const Vec3& p) {
    Vec3 q{ 0, 0, 0 };
    for (int r = 0; r < 3; ++r)
    {
      q[r] = toData[4 * r] * p[0] + toData[4 * r + 1] * p[1] + toData[4 * r + 2] * p[2] +
        toData[4 * r + 3];
    }
    return map(volume.Sample(q));
  };
}
}
