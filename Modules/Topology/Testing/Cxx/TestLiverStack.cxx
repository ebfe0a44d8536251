// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Contours from real data: the liver label map of libcgal-demo (liver.inr.gz), cut every 8 mm,
// meshes to a closed surface. Located at PVG_CGAL_DEMO_DATA or build/ExternalData/cgal-demo
// (Utilities/pvg-environment.sh: pvg_fetch_cgal_demo_data); skipped when absent.
#include "pvgContourTree.h"
#include "pvgINRReader.h"
#include "pvgLabelContours.h"
#include "pvgStackMesher.h"
#include "pvgStackTopology.h"

#include <vtkImageData.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>

namespace
{
std::string LiverPath()
{
  std::vector<std::string> folders;
  if (const char* env = std::getenv("PVG_CGAL_DEMO_DATA"))
  {
    folders.push_back(env);
  }
  folders.push_back(PVG_CGAL_DEMO_DEFAULT);
  for (const std::string& folder : folders)
  {
    for (const char* name :
         { "/liver.inr.gz", "/data/images/liver.inr.gz", "/images/liver.inr.gz" })
    {
      if (std::ifstream(folder + name).good())
      {
        return folder + name;
      }
    }
  }
  return "";
}
}

TEST(LiverStack, EveryEightMillimetresMeshesClosed)
{
  const std::string path = LiverPath();
  if (path.empty())
  {
    GTEST_SKIP()
      << "liver.inr.gz not found: set PVG_CGAL_DEMO_DATA or run pvg_fetch_cgal_demo_data";
  }
  auto labels = pvg::ReadINRImage(path);
  const int step = int(std::lround(8.0 / labels->GetSpacing()[2]));
  const std::vector<int> slices = pvg::EveryNthSlice(labels, step);
  ASSERT_GT(slices.size(), 10u);
  const pvg::ContourStack stack = pvg::ContoursFromLabels(labels, slices);
  int most = 0;
  for (const auto& slice : stack.Slices)
  {
    most = std::max(most, int(slice.Contours.size()));
  }
  EXPECT_GE(most, 2) << "the liver has more than one section on some slice";
  const auto results = pvg::EnumerateStack(stack, {});
  ASSERT_EQ(results.size(), stack.Slices.size() - 1);
  std::vector<pvg::TopologyCandidate> chosen;
  for (const auto& r : results)
  {
    ASSERT_FALSE(r.Top.empty());
    chosen.push_back(r.Top[0]);
  }
  const auto mesh = pvg::MeshContourStack(stack, chosen);
  const auto check = pvg::CheckMesh(mesh);
  EXPECT_TRUE(check.Closed);
  EXPECT_TRUE(check.Manifold);
  EXPECT_TRUE(check.Oriented);
  EXPECT_EQ(check.EulerCharacteristic, pvg::ExpectedEulerCharacteristic(stack, chosen));
  std::cout << "liver: " << stack.Slices.size() << " slices, up to " << most << " contours, "
            << check.Faces << " triangles, " << check.Components << " component(s), Euler "
            << check.EulerCharacteristic << "\n";
}
