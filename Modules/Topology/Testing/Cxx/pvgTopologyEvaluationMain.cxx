// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// pvg-topology-evaluation: contour topology on whole organs against shape-based
// interpolation (Documentation/contour-topology.md). Cases: CGAL's liver every 8 mm (axial);
// the ITK example head's skull strip every 9 mm axial and every 8 mm coronal. Each with the
// evidence ranking and the dissertation's. Data missing: the case is skipped, saying so.
//   build/bin/pvg-topology-evaluation [--smoothing loop|interpolating|none]
//       [--rank evidence|dissertation] [--only CASE-SUBSTRING] [LIVER.inr.gz]
// With PVG_DEBUG_PAIRS set, the intersecting triangles of each initial mesh and the chosen
// operators per interspace go to stderr.
#include "pvgDataLocator.h"
#include "pvgError.h"
#include "pvgINRReader.h"
#include "pvgTopologyEvaluation.h"
#include "pvgVolumeIO.h"

#include <vtkImageData.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>

int main(int argc, char* argv[])
{
  bool explicitLiver = false;
  std::string only; // --only SUBSTRING: the cases whose name holds it
  std::string rank; // --rank evidence|dissertation: that ranking only
  std::string liver = std::string(PVG_CGAL_DEMO_DEFAULT) + "/liver.inr.gz";
  pvg::StackSmoothing smoothing = pvg::StackSmoothing::Loop;
  std::string smoothingName = "loop";
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--smoothing" && i + 1 < argc)
    {
      smoothingName = argv[++i];
      if (smoothingName == "loop")
      {
        smoothing = pvg::StackSmoothing::Loop;
      }
      else if (smoothingName == "interpolating")
      {
        smoothing = pvg::StackSmoothing::Interpolating;
      }
      else if (smoothingName == "none")
      {
        smoothing = pvg::StackSmoothing::None;
      }
      else
      {
        std::cerr << "pvg-topology-evaluation: --smoothing loop|interpolating|none, not "
                  << smoothingName << "\n";
        return 2;
      }
    }
    else if (arg == "--rank" && i + 1 < argc)
    {
      rank = argv[++i];
    }
    else if (arg == "--only" && i + 1 < argc)
    {
      only = argv[++i];
    }
    else
    {
      liver = arg;
      explicitLiver = true;
    }
  }
  if (const char* env = std::getenv("PVG_CGAL_DEMO_DATA"); env && !explicitLiver)
  {
    liver = std::string(env) + "/liver.inr.gz";
  }
  struct Case
  {
    std::string Name;
    vtkSmartPointer<vtkImageData> Binary;
    double Every;
  };
  std::vector<Case> cases;
  try
  {
    if (std::ifstream(liver).good())
    {
      auto labels = pvg::ReadINRImage(liver);
      cases.push_back({ "liver, axial every 8 mm", pvg::evaluation::BinaryAlongZ(labels, 2), 8.0 });
    }
    else
    {
      std::cout << "skipped: " << liver << " not found (pvg_fetch_cgal_demo_data)\n";
    }
    const std::string head = pvg::FindDataFile("KmeansTest_T1RawSkullStrip.nii.gz");
    if (!head.empty())
    {
      auto labels = pvg::ReadVolume(head);
      cases.push_back(
        { "skull strip, axial every 9 mm", pvg::evaluation::BinaryAlongZ(labels, 2), 9.0 });
      cases.push_back(
        { "skull strip, coronal every 8 mm", pvg::evaluation::BinaryAlongZ(labels, 1), 8.0 });
    }
    else
    {
      std::cout
        << "skipped: KmeansTest_T1RawSkullStrip.nii.gz not found (insighttoolkit5-examples)\n";
    }
    std::cout << "smoothing: " << smoothingName << "\n";
    std::cout
      << "| case | ranking | slices | components | self-intersecting | Dice | precision | recall | "
         "shape-based Dice | precision | recall | s "
         "|\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const Case& c : cases)
    {
      if (!only.empty() && c.Name.find(only) == std::string::npos)
      {
        continue;
      }
      for (auto ranking : { pvg::TopologyRanking::Evidence, pvg::TopologyRanking::Dissertation })
      {
        if (!rank.empty() && rank != pvg::TopologyRankingName(ranking))
        {
          continue;
        }
        const auto row = pvg::evaluation::Evaluate(c.Name, c.Binary, c.Every, ranking, smoothing);
        std::printf("| %s | %s | %d | %d | %s | %.4f | %.4f | %.4f | %.4f | %.4f | %.4f | %.1f |\n",
                    row.Case.c_str(), row.Ranking.c_str(), row.Slices, row.Components,
                    row.SelfIntersecting
                      ? ("yes (" + std::to_string(row.IntersectingPairs) + " pairs)").c_str()
                      : "no",
                    row.Topology.Dice, row.Topology.Precision, row.Topology.Recall,
                    row.Baseline.Dice, row.Baseline.Precision, row.Baseline.Recall, row.Seconds);
        std::fflush(stdout);
        std::cerr << "  initial mesh: " << row.InitialIntersectingPairs
                  << " intersecting pairs, at z " << row.InitialPairHeights << "\n";
      }
    }
  }
  catch (const pvg::Error& e)
  {
    std::cerr << "pvg-topology-evaluation: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
