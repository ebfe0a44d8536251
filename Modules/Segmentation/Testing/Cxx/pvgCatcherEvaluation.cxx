// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// pvg-catcher-evaluation: the evaluation tables of Documentation/volume-catcher.md.
//
// On every head with a truth mask available here -- only the ITK example head
// (KmeansTest_T1UCharRaw.nii.gz, whose brain is KmeansTest_T1RawSkullStrip.nii.gz) -- strokes
// are made from the brain's projected outline from six anatomical and four oblique views
// (pvgEvaluationViews.h), jittered by up to 3 pixels, clockwise for odd seeds and
// counter-clockwise for even ones, and caught with each Q of a ladder. The jitter seeds are
// split in two: seeds 1..N are the tuning strokes (defaults were chosen on them only), seeds
// N+1..2N the reporting strokes, held out. Prints Markdown tables of mean and worst Dice, mean
// precision and mean recall per view (at the default Q) and per Q (over all views), for both
// halves, and whether the reporting half meets issue 14's acceptance.
//
//   pvg-catcher-evaluation [--seeds N] [--q Q,Q,...|auto] [--faithful] [--open] [--keep-holes]
//                          [--raw-srm] [--views anatomical|oblique|all]
//
//   --seeds N      N tuning and N reporting strokes per view (default 3)
//   --q LIST       the Q ladder (default 8,16,32,64,128; "auto" chooses per stroke)
//   --faithful     no background seeds outside the stroke: the dissertation's method
//   --open         three quarters of each outline as an open stroke (inside on its right)
//   --keep-holes   the raw region, without filling enclosed holes and closing thin sulci
//   --raw-srm      unseeded regions are dropped instead of assigned by continued merging
//   --all-seeds    keep foreground seeds where the transfer function shows nothing
//   --no-peel      keep the dark layer at the solid region's boundary (no PeelBoundary)
//   --gradient-weighting W   the silhouette's gradient weighting (default: the filter's)
//   --depth-bound F          background beyond F x half the path's width along the view (off)
#include "pvgDataLocator.h"
#include "pvgEvaluationViews.h"
#include "pvgOutlineStroke.h"
#include "pvgVolumeIO.h"
#include "vtkPVGStroke.h"
#include "vtkPVGTransferFunctionPreset.h"
#include "vtkPVGVolumeCatcher.h"

#include <vtkImageData.h>
#include <vtkNew.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace
{
struct Summary
{
  std::vector<pvg::testing::Overlap> Runs;

  void Add(const pvg::testing::Overlap& o) { this->Runs.push_back(o); }
  std::string Cells() const
  {
    double dice = 0, worst = 1, precision = 0, recall = 0;
    for (const auto& o : this->Runs)
    {
      dice += o.Dice;
      worst = std::min(worst, o.Dice);
      precision += o.Precision;
      recall += o.Recall;
    }
    const double n = std::max<std::size_t>(1, this->Runs.size());
    char cells[128];
    std::snprintf(cells, sizeof cells, " %.3f | %.3f | %.3f | %.3f |", dice / n, worst,
                  precision / n, recall / n);
    return cells;
  }
  double MeanDice() const
  {
    double s = 0;
    for (const auto& o : this->Runs)
      s += o.Dice;
    return s / std::max<std::size_t>(1, this->Runs.size());
  }
  double WorstDice() const
  {
    double w = 1;
    for (const auto& o : this->Runs)
      w = std::min(w, o.Dice);
    return w;
  }
  double MeanRecall() const
  {
    double s = 0;
    for (const auto& o : this->Runs)
      s += o.Recall;
    return s / std::max<std::size_t>(1, this->Runs.size());
  }
};

std::string QName(double q)
{
  return q == 0 ? std::string("auto") : std::to_string(int(q));
}

const char* Header = "| tuning: mean Dice | worst | precision | recall | reporting: mean Dice | "
                     "worst | precision | recall |";
const char* Rule = "|---|---|---|---|---|---|---|---|---|";
}

int main(int argc, char* argv[])
{
  int seeds = 3;
  bool faithful = false, open = false, keepHoles = false, rawSRM = false;
  std::string views = "all";
  double weighting = -1.0;
  bool allSeeds = false;
  bool noPeel = false;
  double depthBound = 0.0;
  std::vector<double> ladder{ 8, 16, 32, 64, 128 };
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
    if (a == "--faithful")
      faithful = true;
    else if (a == "--open")
      open = true;
    else if (a == "--keep-holes")
      keepHoles = true;
    else if (a == "--raw-srm")
      rawSRM = true;
    else if (a == "--seeds")
      seeds = std::max(1, std::atoi(next().c_str()));
    else if (a == "--no-peel")
      noPeel = true;
    else if (a == "--depth-bound")
      depthBound = std::atof(next().c_str());
    else if (a == "--all-seeds")
      allSeeds = true;
    else if (a == "--gradient-weighting")
      weighting = std::atof(next().c_str());
    else if (a == "--views")
      views = next();
    else if (a == "--q")
    {
      ladder.clear();
      std::stringstream list(next());
      for (std::string q; std::getline(list, q, ',');)
        ladder.push_back(q == "auto" ? 0.0 : std::atof(q.c_str()));
    }
    else
    {
      std::cerr << "pvg-catcher-evaluation: unknown argument " << a
                << " (see the source's header)\n";
      return 2;
    }
  }
  const std::string t1 = pvg::FindDataFile("KmeansTest_T1UCharRaw.nii.gz");
  const std::string brainPath = pvg::FindDataFile("KmeansTest_T1RawSkullStrip.nii.gz");
  if (t1.empty() || brainPath.empty())
  {
    std::cerr << "pvg-catcher-evaluation: the ITK example head is not installed "
                 "(insighttoolkit5-examples)\n";
    return 2;
  }
  auto head = pvg::ReadVolume(t1);
  auto brain = pvg::ReadVolume(brainPath);
  vtkNew<vtkPVGTransferFunctionPreset> preset;
  preset->Load("mri-head");
  const double defaultQ = vtkNew<vtkPVGVolumeCatcher>()->GetQ();

  std::vector<pvg::testing::EvaluationView> chosen;
  for (const auto& v : pvg::testing::EvaluationViews(head))
  {
    const bool oblique = v.Name.find('>') != std::string::npos;
    if (views == "all" || (views == "oblique") == oblique)
      chosen.push_back(v);
  }
  // [view][q][half]
  std::map<std::string, std::map<double, Summary[2]>> cells;
  std::map<double, Summary[2]> perQ;
  const auto start = std::chrono::steady_clock::now();
  int catches = 0;
  for (const auto& view : chosen)
  {
    for (int seed = 1; seed <= 2 * seeds; ++seed)
    {
      const int half = seed <= seeds ? 0 : 1;
      pvg::Stroke drawn =
        pvg::testing::OutlineStroke(brain, view.View, 3.0, seed, open || seed % 2 == 1);
      if (open)
      {
        drawn.Points.resize(drawn.Points.size() * 3 / 4);
        drawn.Closed = false;
      }
      vtkNew<vtkPVGStroke> stroke;
      stroke->SetStroke(drawn);
      for (double q : ladder)
      {
        vtkNew<vtkPVGVolumeCatcher> catcher;
        catcher->SetInputData(head);
        catcher->SetStroke(stroke);
        catcher->SetPreset(preset);
        catcher->SetQ(q);
        catcher->GenerateSurfaceOff();
        catcher->SetSeedOutsideStroke(!faithful);
        catcher->SetKeepHoles(keepHoles);
        catcher->SetPeelBoundary(!noPeel);
        catcher->SetDepthBound(depthBound);
        catcher->SetAssignUnseededRegions(!rawSRM);
        catcher->SetDropInvisibleSeeds(!allSeeds);
        if (weighting >= 0.0)
          catcher->SetGradientWeighting(weighting);
        catcher->Update();
        ++catches;
        const pvg::testing::Overlap o = pvg::testing::CompareMasks(catcher->GetMask(), brain);
        cells[view.Name][q][half].Add(o);
        perQ[q][half].Add(o);
      }
    }
  }
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::cout
    << "Head: KmeansTest_T1UCharRaw.nii.gz against KmeansTest_T1RawSkullStrip.nii.gz (the only head"
       " with truth here). Strokes per view: "
    << seeds << " tuning (jitter seeds 1-" << seeds << ") and " << seeds << " reporting (seeds "
    << seeds + 1 << "-" << 2 * seeds << ")" << (open ? ", open (three quarters)" : "")
    << (faithful ? ", the dissertation's method" : "") << (keepHoles ? ", holes kept" : "")
    << (rawSRM ? ", unseeded regions dropped" : "") << (allSeeds ? ", invisible seeds kept" : "")
    << ".\n\n";
  const bool haveDefault = std::find(ladder.begin(), ladder.end(), defaultQ) != ladder.end();
  const double tableQ = haveDefault ? defaultQ : ladder.front();
  std::cout << "Per view, Q = " << QName(tableQ) << (haveDefault ? " (the default)" : "")
            << ":\n\n| view " << Header << "\n"
            << Rule << "\n";
  for (const auto& view : chosen)
  {
    const auto& c = cells[view.Name][tableQ];
    std::cout << "| " << view.Name << " |" << c[0].Cells() << c[1].Cells() << "\n";
  }
  std::cout << "| all views |" << perQ[tableQ][0].Cells() << perQ[tableQ][1].Cells() << "\n";
  std::cout << "\nPer Q, all " << chosen.size() << " views:\n\n| Q " << Header << "\n"
            << Rule << "\n";
  for (double q : ladder)
  {
    std::cout << "| " << QName(q) << " |" << perQ[q][0].Cells() << perQ[q][1].Cells() << "\n";
  }
  const Summary& report = perQ[tableQ][1];
  const bool accepted =
    report.MeanDice() >= 0.92 && report.WorstDice() >= 0.88 && report.MeanRecall() >= 0.90;
  std::printf(
    "\nReporting strokes at Q = %s: mean Dice %.3f (>= 0.92), worst %.3f (>= 0.88), recall %.3f "
    "(>= 0.90): %s. %d catches in %.1f s.\n",
    QName(tableQ).c_str(), report.MeanDice(), report.WorstDice(), report.MeanRecall(),
    accepted ? "met" : "NOT met", catches, seconds);
  return 0;
}
