// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The acceptance of issue 15 on whole organs (Documentation/contour-topology.md, evaluation):
// the best candidate by evidence has one component and no self-intersection, and its voxel
// Dice against the labels between the outer slices is at least shape-based interpolation's
// minus 0.005, on the liver of libcgal-demo every 8 mm and on the ITK example head's skull
// strip every 9 mm axial and every 8 mm coronal (held out when the ranking and the saddles
// were developed). The floors below are what was reached, rounded down in the third decimal,
// so a change that loses accuracy fails. Data absent: skipped, saying so.
#include "pvgDataLocator.h"
#include "pvgINRReader.h"
#include "pvgTopologyEvaluation.h"
#include "pvgVolumeIO.h"

#include <vtkImageData.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <iostream>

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
    if (std::ifstream(folder + "/liver.inr.gz").good())
    {
      return folder + "/liver.inr.gz";
    }
  }
  return "";
}

void Accept(const pvg::evaluation::Row& row, double floor)
{
  std::cout << row.Case << ": " << row.Components << " component(s), Dice "
            << row.Topology.Dice << " (precision " << row.Topology.Precision << ", recall "
            << row.Topology.Recall << "), shape-based " << row.Baseline.Dice << "\n";
  EXPECT_EQ(row.Components, 1) << row.Case;
  EXPECT_FALSE(row.SelfIntersecting) << row.Case << ": " << row.IntersectingPairs << " pairs";
  EXPECT_GE(row.Topology.Dice, row.Baseline.Dice - 0.005) << row.Case;
  EXPECT_GE(row.Topology.Dice, floor) << row.Case;
}
}

TEST(TopologyAcceptance, LiverEveryEightMillimetres)
{
  const std::string path = LiverPath();
  if (path.empty())
  {
    GTEST_SKIP() << "liver.inr.gz not found: set PVG_CGAL_DEMO_DATA or run pvg_fetch_cgal_demo_data";
  }
  auto binary = pvg::evaluation::BinaryAlongZ(pvg::ReadINRImage(path), 2);
  Accept(pvg::evaluation::Evaluate("liver, axial every 8 mm", binary, 8.0,
                                   pvg::TopologyRanking::Evidence),
         0.983);
}

TEST(TopologyAcceptance, SkullStripAxialAndCoronal)
{
  const std::string head = pvg::FindDataFile("KmeansTest_T1RawSkullStrip.nii.gz");
  if (head.empty())
  {
    GTEST_SKIP() << "KmeansTest_T1RawSkullStrip.nii.gz not found (insighttoolkit5-examples)";
  }
  auto labels = pvg::ReadVolume(head);
  Accept(pvg::evaluation::Evaluate("skull strip, axial every 9 mm",
                                   pvg::evaluation::BinaryAlongZ(labels, 2), 9.0,
                                   pvg::TopologyRanking::Evidence),
         0.988);
  Accept(pvg::evaluation::Evaluate("skull strip, coronal every 8 mm",
                                   pvg::evaluation::BinaryAlongZ(labels, 1), 8.0,
                                   pvg::TopologyRanking::Evidence),
         0.987);
}
