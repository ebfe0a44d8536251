// pvg-catcher-evaluation: the tables of Dice against Q in Documentation/volume-catcher.md.
//
// On the ITK example head (KmeansTest_T1UCharRaw.nii.gz, brain from KmeansTest_T1RawSkullStrip),
// strokes are made from the brain's projected outline from each anatomical view, jittered by up
// to 3 pixels with several seeds, and caught with each Q of a ladder and with Q chosen per
// stroke. Prints a Markdown table of mean (min) Dice. Run: build/bin/pvg-catcher-evaluation
#include "pvgAnatomicalView.h"
#include "pvgDataLocator.h"
#include "pvgOutlineStroke.h"
#include "pvgVolumeIO.h"
#include "vtkPVGStroke.h"
#include "vtkPVGTransferFunctionPreset.h"
#include "vtkPVGVolumeCatcher.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <vector>

int main(int argc, char* argv[])
{
  const std::string t1 = pvg::FindDataFile("KmeansTest_T1UCharRaw.nii.gz");
  const std::string brainPath = pvg::FindDataFile("KmeansTest_T1RawSkullStrip.nii.gz");
  if (t1.empty() || brainPath.empty())
  {
    std::cerr << "pvg-catcher-evaluation: the ITK example head is not installed (insighttoolkit5-examples)\n";
    return 2;
  }
  // pvg-catcher-evaluation [SEEDS] [--faithful]: --faithful turns off PVG's background seeds
  // outside the stroke, giving the dissertation's method.
  // --open: three quarters of each outline as an open stroke, drawn clockwise (inside right).
  int seeds = 3;
  bool faithful = false, open = false;
  for (int i = 1; i < argc; ++i)
  {
    if (std::string(argv[i]) == "--faithful")
      faithful = true;
    else if (std::string(argv[i]) == "--open")
      open = true;
    else
      seeds = std::atoi(argv[i]);
  }
  auto head = pvg::ReadVolume(t1);
  auto brain = pvg::ReadVolume(brainPath);
  const std::vector<double> ladder{ 4, 8, 16, 32, 64, 128, 256, 0 };
  vtkNew<vtkPVGTransferFunctionPreset> preset;
  preset->Load("mri-head");
  double bounds[6];
  head->GetBounds(bounds);

  std::cout << "| view |";
  for (double q : ladder)
  {
    std::cout << (q == 0 ? std::string(" chosen per stroke |") : " Q = " + std::to_string(int(q)) + " |");
  }
  std::cout << "\n|---|";
  for (std::size_t k = 0; k < ladder.size(); ++k)
  {
    std::cout << "---|";
  }
  std::cout << "\n";
  std::vector<std::vector<double>> all(ladder.size());
  for (const std::string& view : pvg::AnatomicalViewNames())
  {
    const pvg::Camera camera = pvg::AnatomicalCamera(
      pvg::ParseAnatomicalView(view), bounds, pvg::PatientDirection(head), 800, 600);
    std::cout << "| " << view << " |";
    std::vector<std::string> chosen;
    for (std::size_t k = 0; k < ladder.size(); ++k)
    {
      double sum = 0.0, low = 1.0;
      for (int seed = 1; seed <= seeds; ++seed)
      {
        vtkNew<vtkPVGStroke> stroke;
        pvg::Stroke drawn = pvg::testing::OutlineStroke(brain, camera, 3.0, seed, open || seed % 2 == 1);
        if (open)
        {
          drawn.Points.resize(drawn.Points.size() * 3 / 4);
          drawn.Closed = false;
        }
        stroke->SetStroke(drawn);
        vtkNew<vtkPVGVolumeCatcher> catcher;
        catcher->SetInputData(head);
        catcher->SetStroke(stroke);
        catcher->SetPreset(preset);
        catcher->SetQ(ladder[k]);
        catcher->GenerateSurfaceOff();
        catcher->SetSeedOutsideStroke(!faithful);
        catcher->Update();
        const double d = pvg::testing::Dice(catcher->GetMask(), brain);
        sum += d;
        low = std::min(low, d);
        all[k].push_back(d);
        if (ladder[k] == 0)
        {
          chosen.push_back(std::to_string(int(catcher->GetQUsed())));
        }
      }
      char cell[64];
      std::snprintf(cell, sizeof cell, " %.3f (%.3f) |", sum / seeds, low);
      std::cout << cell;
    }
    std::cout << " Q chosen:";
    for (const auto& q : chosen)
    {
      std::cout << " " << q;
    }
    std::cout << "\n";
  }
  std::cout << "| all views |";
  for (const auto& column : all)
  {
    double sum = 0.0;
    for (double d : column)
    {
      sum += d;
    }
    char cell[64];
    std::snprintf(cell, sizeof cell, " %.3f (%.3f) |", sum / column.size(),
      *std::min_element(column.begin(), column.end()));
    std::cout << cell;
  }
  std::cout << "\n\nCells: mean (min) Dice over " << seeds << " jittered strokes per view.\n";
  return 0;
}
