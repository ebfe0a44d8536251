// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Contour stack JSON, bad input naming the slice and contour, contours cut from labels, INR.
#include "pvgContourStack.h"
#include "pvgContourTree.h"
#include "pvgError.h"
#include "pvgINRReader.h"
#include "pvgLabelContours.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

namespace
{
std::string ErrorOf(const std::string& json)
{
  try
  {
    pvg::ParseContourStack(json, "stack.json");
  }
  catch (const pvg::InputError& e)
  {
    return e.what();
  }
  return "";
}

const char* Square = "[[0,0],[10,0],[10,10],[0,10]]";
}

TEST(ContourStack, ParsesSortsAndRoundTrips)
{
  const std::string json = std::string("{\"slices\":[{\"z\":5,\"contours\":[") + Square +
    "]},{\"z\":1,\"contours\":[" + Square + ",[[2,2],[4,2],[4,4],[2,4]]]}]}";
  const pvg::ContourStack stack = pvg::ParseContourStack(json, "s");
  ASSERT_EQ(stack.Slices.size(), 2u);
  EXPECT_EQ(stack.Slices[0].Z, 1.0);
  EXPECT_EQ(stack.Slices[0].Contours.size(), 2u);
  EXPECT_EQ(pvg::ContourTree::FromContours(stack.Slices[0].Contours).Describe(), "(0 (1))");
  const pvg::ContourStack again = pvg::ParseContourStack(pvg::FormatContourStack(stack), "again");
  EXPECT_EQ(again.Slices[1].Contours[0], stack.Slices[1].Contours[0]);
  vtkNew<vtkPolyData> poly;
  pvg::ContourStackToPolyData(stack, poly);
  EXPECT_EQ(poly->GetNumberOfCells(), 3);
  const pvg::ContourStack back = pvg::ContourStackFromPolyData(poly);
  ASSERT_EQ(back.Slices.size(), 2u);
  EXPECT_EQ(back.Slices[0].Contours[1], stack.Slices[0].Contours[1]);
}

TEST(ContourStack, BadInputNamesSliceAndContour)
{
  EXPECT_NE(ErrorOf("{\"slices\":[{\"z\":0,\"contours\":[[[0,0],[1,1]]]}]}")
              .find("slice 0 (z 0), contour 0: fewer than 3"),
            std::string::npos);
  // A bow tie crosses itself.
  EXPECT_NE(ErrorOf("{\"slices\":[{\"z\":0,\"contours\":[[[0,0],[10,10],[10,0],[0,10]]]}]}")
              .find("contour 0: self-intersecting"),
            std::string::npos);
  // Touching itself at a vertex.
  EXPECT_NE(
    ErrorOf("{\"slices\":[{\"z\":0,\"contours\":[[[0,0],[10,0],[5,5],[10,10],[0,10],[5,5]]]}]}")
      .find("self-intersecting"),
    std::string::npos);
  // Two contours crossing, two touching.
  EXPECT_NE(ErrorOf(std::string("{\"slices\":[{\"z\":0,\"contours\":[") + Square +
                    ",[[5,5],[15,5],[15,15],[5,15]]]}]}")
              .find("contours 0 and 1 cross or touch"),
            std::string::npos);
  EXPECT_NE(ErrorOf(std::string("{\"slices\":[{\"z\":0,\"contours\":[") + Square +
                    ",[[10,0],[20,0],[20,10]]]}]}")
              .find("cross or touch"),
            std::string::npos);
  EXPECT_NE(ErrorOf(std::string("{\"slices\":[{\"z\":3,\"contours\":[") + Square +
                    "]},{\"z\":3,\"contours\":[]}]}")
              .find("slices 0 and 1 are both at z 3"),
            std::string::npos);
  EXPECT_NE(ErrorOf("{\"slices\":[{\"z\":\"a\"}]}").find("slices[0]: field 'z'"),
            std::string::npos);
  EXPECT_NE(ErrorOf("not json").find("not JSON"), std::string::npos);
  EXPECT_NE(
    ErrorOf("{\"slices\":[{\"z\":0,\"contours\":[[[0,0],[1,0],[2,0]]]}]}").find("contour 0"),
    std::string::npos);
}

TEST(ContourStack, ContoursFromLabels)
{
  // A ring (a disk with a hole) on slices 0..4 and a second disk on slices 2..4.
  vtkNew<vtkImageData> labels;
  labels->SetDimensions(40, 30, 5);
  labels->SetSpacing(0.5, 0.5, 2.0);
  labels->SetOrigin(10, 20, 30);
  labels->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* voxels = static_cast<unsigned char*>(labels->GetScalarPointer());
  for (int k = 0; k < 5; ++k)
  {
    for (int j = 0; j < 30; ++j)
    {
      for (int i = 0; i < 40; ++i)
      {
        const double r = std::hypot(i - 12.0, j - 15.0);
        unsigned char v = (r < 10.0 && r > 4.0) ? 1 : 0;
        if (k >= 2 && std::hypot(i - 32.0, j - 15.0) < 5.0)
        {
          v = 2;
        }
        voxels[i + 40 * (j + 30 * k)] = v;
      }
    }
  }
  const pvg::ContourStack stack = pvg::ContoursFromLabels(labels, { 0, 2, 4 });
  ASSERT_EQ(stack.Slices.size(), 3u);
  EXPECT_DOUBLE_EQ(stack.Slices[1].Z, 34.0);
  EXPECT_EQ(stack.Slices[0].Contours.size(), 2u);
  EXPECT_EQ(stack.Slices[2].Contours.size(), 3u);
  EXPECT_EQ(pvg::ContourTree::FromContours(stack.Slices[0].Contours).Describe().size(),
            std::string("(0 (1))").size());
  for (const auto& contour : stack.Slices[2].Contours)
  {
    EXPECT_LT(contour.size(), 80u);
    EXPECT_GE(contour.size(), 6u);
  }
  pvg::LabelContourOptions only2;
  only2.Label = 2;
  EXPECT_EQ(pvg::ContoursFromLabels(labels, { 4 }, only2).Slices[0].Contours.size(), 1u);
  EXPECT_EQ(pvg::EveryNthSlice(labels, 2), (std::vector<int>{ 0, 2, 4 }));
  EXPECT_THROW(pvg::ContoursFromLabels(labels, { 7 }), pvg::InputError);
}

TEST(ContourStack, ReadsINR)
{
  const std::string path = std::string(::testing::TempDir()) + "/pvg-test.inr";
  {
    std::string header =
      "#INRIMAGE-4#{\nXDIM=3\nYDIM=2\nZDIM=2\nVDIM=1\nTYPE=unsigned fixed\nPIXSIZE=16 bits\n"
      "SCALE=2**0\nCPU=sun\nVX=0.5\nVY=0.25\nVZ=2\n";
    header += std::string(256 - header.size() - 4, '\n') + "##}\n";
    ASSERT_EQ(header.size(), 256u);
    std::ofstream file(path, std::ios::binary);
    file << header;
    for (int i = 0; i < 12; ++i)
    {
      const unsigned char big[2] = { 0, static_cast<unsigned char>(i) };
      file.write(reinterpret_cast<const char*>(big), 2);
    }
  }
  auto image = pvg::ReadINRImage(path);
  int dims[3];
  image->GetDimensions(dims);
  EXPECT_EQ(dims[0], 3);
  EXPECT_EQ(dims[2], 2);
  EXPECT_DOUBLE_EQ(image->GetSpacing()[1], 0.25);
  EXPECT_EQ(image->GetScalarComponentAsDouble(2, 1, 1, 0), 11.0);
  std::remove(path.c_str());
  EXPECT_THROW(pvg::ReadINRImage(path), pvg::InputError);
}
