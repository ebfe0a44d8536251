// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkPVGTextureSynthesis in a pipeline: arrays, exact copies, the coarse preview, errors.
#include "pvgSynthesisTestImages.h"
#include "vtkPVGTextureSynthesis.h"

#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObject.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

namespace
{
vtkNew<vtkImageData> Reference(int w, int h)
{
  const pvg::SynthesisImage noise = pvg::synthtest::Noise(w, h, 9);
  vtkNew<vtkImageData> image;
  image->SetDimensions(w, h, 1);
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(static_cast<vtkIdType>(w) * h);
  for (std::size_t i = 0; i < noise.Values.size(); ++i)
  {
    rgb->SetValue(static_cast<vtkIdType>(i), static_cast<unsigned char>(noise.Values[i]));
  }
  image->GetPointData()->SetScalars(rgb);
  return image;
}

vtkNew<vtkImageData> Ramp(int w, int h)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(w, h, 1);
  vtkNew<vtkFloatArray> v;
  v->SetNumberOfTuples(static_cast<vtkIdType>(w) * h);
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      v->SetValue(y * w + x, static_cast<float>(y) / (h - 1));
    }
  }
  image->GetPointData()->SetScalars(v);
  return image;
}

TEST(TextureSynthesisFilter, OutputsColoursAndSourceMap)
{
  auto reference = Reference(36, 30);
  vtkNew<vtkPVGTextureSynthesis> filter;
  filter->SetInputData(reference);
  filter->SetOutputSize(50, 40);
  filter->SetSeed(3);
  filter->Update();
  vtkImageData* out = filter->GetOutput();
  int dims[3];
  out->GetDimensions(dims);
  EXPECT_EQ(dims[0], 50);
  EXPECT_EQ(dims[1], 40);
  auto* colours = vtkUnsignedCharArray::SafeDownCast(out->GetPointData()->GetArray("Colors"));
  auto* source = vtkIntArray::SafeDownCast(out->GetPointData()->GetArray("SourceMap"));
  ASSERT_NE(colours, nullptr);
  ASSERT_NE(source, nullptr);
  auto* ref = vtkUnsignedCharArray::SafeDownCast(reference->GetPointData()->GetScalars());
  for (vtkIdType i = 0; i < 50 * 40; ++i)
  {
    const int sx = source->GetTypedComponent(i, 0), sy = source->GetTypedComponent(i, 1);
    ASSERT_TRUE(sx >= 0 && sx < 36 && sy >= 0 && sy < 30);
    for (int j = 0; j < 3; ++j)
    {
      ASSERT_EQ(colours->GetTypedComponent(i, j), ref->GetTypedComponent(sy * 36 + sx, j));
    }
  }
  ASSERT_NE(out->GetFieldData()->GetArray("LevelSeconds"), nullptr);
  EXPECT_EQ(out->GetFieldData()->GetArray("LevelSeconds")->GetNumberOfTuples(), 3);

  filter->SetFinestLevel(2);
  filter->Update();
  out->GetDimensions(dims);
  EXPECT_EQ(dims[0], 13);
  EXPECT_EQ(dims[1], 10);
  EXPECT_EQ(out->GetSpacing()[0], 4.0);
}

TEST(TextureSynthesisFilter, LayeredTakesItsSizeFromTheTargetControlMap)
{
  auto reference = Reference(40, 40);
  auto refControl = Ramp(40, 40);
  auto target = Ramp(30, 20);
  vtkNew<vtkPVGTextureSynthesis> filter;
  filter->SetInputData(reference);
  filter->SetReferenceControlData(refControl);
  filter->SetTargetControlData(target);
  filter->Update();
  int dims[3];
  filter->GetOutput()->GetDimensions(dims);
  EXPECT_EQ(dims[0], 30);
  EXPECT_EQ(dims[1], 20);
  EXPECT_STREQ(filter->GetErrorMessage(), "");
}

TEST(TextureSynthesisFilter, ReportsBadInput)
{
  vtkObject::GlobalWarningDisplayOff();
  vtkNew<vtkPVGTextureSynthesis> filter;
  filter->SetInputData(Reference(40, 40));
  filter->SetTargetControlData(Ramp(30, 20)); // no reference control map
  filter->Update();
  EXPECT_NE(std::string(filter->GetErrorMessage()).find("both"), std::string::npos);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);

  vtkNew<vtkPVGTextureSynthesis> small;
  small->SetInputData(Reference(8, 8));
  small->Update();
  EXPECT_NE(std::string(small->GetErrorMessage()).find("at least"), std::string::npos);
  vtkObject::GlobalWarningDisplayOn();
}
}
