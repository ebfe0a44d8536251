// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// ParaView preset JSON: parsing, stretching over the data range, shipped presets, errors.
#include "pvgError.h"
#include "pvgTransferFunctionPresetFile.h"
#include "vtkPVGTransferFunctionPreset.h"

#include <vtkColorTransferFunction.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkVolumeProperty.h>

#include <gtest/gtest.h>

namespace
{
// The shape ParaView writes when a colour map is exported from its preset dialog.
const char* ParaViewExport = R"([
  {
    "ColorSpace" : "Diverging",
    "Creator" : "ParaView",
    "Name" : "Cool to Warm",
    "NanColor" : [ 1, 1, 0 ],
    "Points" : [ 0, 0, 0.5, 0, 1, 1, 0.5, 0 ],
    "RGBPoints" : [ 0, 0.23, 0.299, 0.754, 0.5, 0.865, 0.865, 0.865, 1, 0.706, 0.016, 0.15 ]
  }
])";
}

TEST(TransferFunctionPreset, ParsesParaViewExports)
{
  const auto presets = pvg::ParsePresets(ParaViewExport, "cool.json");
  ASSERT_EQ(presets.size(), 1u);
  EXPECT_EQ(presets[0].Name, "Cool to Warm");
  EXPECT_EQ(presets[0].ColorSpace, "Diverging");
  ASSERT_EQ(presets[0].RGBPoints.size(), 3u);
  EXPECT_DOUBLE_EQ(presets[0].RGBPoints[1][0], 0.5);
  ASSERT_EQ(presets[0].OpacityPoints.size(), 2u);
  EXPECT_FALSE(presets[0].AbsoluteRange);
}

TEST(TransferFunctionPreset, StretchesOverTheDataRangeUnlessAbsolute)
{
  vtkNew<vtkPVGTransferFunctionPreset> preset;
  preset->SetPreset(pvg::ParsePresets(ParaViewExport, "cool.json")[0]);
  vtkNew<vtkColorTransferFunction> colors;
  preset->BuildColorTransferFunction(colors, 100.0, 300.0);
  double range[2];
  colors->GetRange(range);
  EXPECT_DOUBLE_EQ(range[0], 100.0);
  EXPECT_DOUBLE_EQ(range[1], 300.0);
  double mid[3];
  colors->GetColor(200.0, mid);
  EXPECT_NEAR(mid[0], 0.865, 1e-4);

  auto absolute = pvg::ParsePresets(
    R"({"Name":"ct","AbsoluteRange":true,"RGBPoints":[-1000,0,0,0,2000,1,1,1],"Points":[-1000,0,0.5,0,2000,1,0.5,0]})",
    "ct.json")[0];
  preset->SetPreset(absolute);
  vtkNew<vtkPiecewiseFunction> opacity;
  preset->BuildOpacityFunction(opacity, 0.0, 255.0);
  opacity->GetRange(range);
  EXPECT_DOUBLE_EQ(range[0], -1000.0);
  EXPECT_DOUBLE_EQ(range[1], 2000.0);
}

TEST(TransferFunctionPreset, ShippedPresetsAllLoad)
{
  const auto names = pvg::ShippedPresetNames();
  ASSERT_GE(names.size(), 4u) << "presets folder: " << pvg::PresetDirectory();
  for (const auto& name : names)
  {
    vtkNew<vtkPVGTransferFunctionPreset> preset;
    EXPECT_TRUE(preset->Load(name.c_str())) << name << ": " << preset->GetErrorMessage();
    vtkNew<vtkVolumeProperty> property;
    preset->ApplyTo(property, 0.0, 255.0);
    EXPECT_GT(property->GetRGBTransferFunction(0)->GetSize(), 1) << name;
    EXPECT_GT(property->GetScalarOpacity(0)->GetSize(), 1) << name;
  }
}

TEST(TransferFunctionPreset, MalformedPresetsAreRefused)
{
  auto message = [](const char* text) {
    try
    {
      pvg::ParsePresets(text, "p.json");
    }
    catch (const pvg::InputError& e)
    {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message("{").find("not valid JSON"), std::string::npos);
  EXPECT_NE(message("[]").find("no preset"), std::string::npos);
  EXPECT_NE(message(R"({"Name":"x"})").find("'RGBPoints' is missing"), std::string::npos);
  EXPECT_NE(message(R"({"RGBPoints":[0,1,1]})").find("4 numbers per point"), std::string::npos);
  EXPECT_NE(message(R"({"RGBPoints":[1,0,0,0,0,1,1,1]})").find("increasing"), std::string::npos);
  EXPECT_NE(message(R"({"RGBPoints":[0,0,0,2,1,1,1,1]})").find("[0, 1]"), std::string::npos);
  EXPECT_NE(message(R"([{"RGBPoints":[0,0,0,0,1,1,1,1]},{"RGBPoints":"x"}])").find("preset 1"),
            std::string::npos);

  vtkNew<vtkPVGTransferFunctionPreset> preset;
  const std::string before = preset->GetName();
  EXPECT_FALSE(preset->Load("no-such-preset"));
  EXPECT_NE(std::string(preset->GetErrorMessage()).find("mri-head"), std::string::npos)
    << "the message lists the shipped presets";
  EXPECT_EQ(before, preset->GetName()) << "a failed load leaves the preset as it was";
}
