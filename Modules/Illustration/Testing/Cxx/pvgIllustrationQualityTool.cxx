// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Not a test: the illustration quality table of Documentation/volumetric-illustration.md.
//   pvg-illustration-quality DATA/Illustration
// For every example model (Data/Illustration/<name>.json) and each of its shipped strokes
// (<name>-*.json), and three strokes made from the first by turning it about its middle on the
// screen by 35, -60 and 90 degrees: cut at the dissertation's resolution (pixel 1/300) and
// measure every region (pvg::MeasureRegionQuality: isotropic energy and largest verbatim copy,
// layered faithfulness to depth, oriented faithfulness to the flow). Then the same on models
// whose images are gimp-data patterns kept out of every choice of defaults (held out): the
// egg's white and the meat's cross-section re-textured. Prints Markdown tables.
#include "pvgDataLocator.h"
#include "pvgError.h"
#include "pvgIllustrationModel.h"
#include "pvgIllustrationQuality.h"
#include "pvgIllustrationSection.h"
#include "pvgJsonFormats.h"
#include "pvgAtomicFile.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <vector>

namespace
{
pvg::Stroke Turned(const pvg::Stroke& stroke, double degrees)
{
  pvg::Stroke turned = stroke;
  const pvg::Point2 a = stroke.Points.front(), b = stroke.Points.back();
  const double mx = 0.5 * (a[0] + b[0]), my = 0.5 * (a[1] + b[1]);
  const double c = std::cos(degrees * M_PI / 180), s = std::sin(degrees * M_PI / 180);
  for (pvg::Point2& p : turned.Points)
  {
    const double x = p[0] - mx, y = p[1] - my;
    p = { mx + c * x - s * y, my + s * x + c * y };
  }
  return turned;
}

std::string Fixed(double v, int digits = 1)
{
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, v);
  return text;
}

struct Row
{
  std::string Model, Stroke;
  int Width = 0, Height = 0;
  pvg::RegionQuality Q;
  std::string Region, Image;
};

void Measure(const pvg::IllustrationModel& model, const std::string& name,
             const std::vector<std::pair<std::string, pvg::Stroke>>& strokes,
             std::vector<Row>& rows)
{
  const pvg::PreparedIllustration prepared(model, pvg::IllustrationOptions());
  for (const auto& [label, stroke] : strokes)
  {
    pvg::IllustrationCut cut;
    try
    {
      cut = pvg::CutIllustration(prepared, stroke, label);
    }
    catch (const pvg::InputError& e)
    {
      std::cerr << name << ", " << label << ": " << e.what() << "\n";
      continue;
    }
    for (std::size_t r = 0; r < model.Regions.size(); ++r)
    {
      if (cut.Section.Reports[r].Pixels < 200)
      {
        continue;
      }
      Row row;
      row.Model = name;
      row.Stroke = label;
      row.Width = cut.Section.Width;
      row.Height = cut.Section.Height;
      row.Region = model.Regions[r].Name;
      row.Image = model.Regions[r].Texture.Image;
      row.Q = pvg::MeasureRegionQuality(prepared, *cut.Grid, cut.Section, r);
      rows.push_back(row);
    }
  }
}

void Print(const std::vector<Row>& rows)
{
  std::cout << "\n| model | stroke | section | region (image) | type | pixels | measure | value | "
               "bound |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const Row& r : rows)
  {
    const std::string head = "| " + r.Model + " | " + r.Stroke + " | " + std::to_string(r.Width) +
      "x" + std::to_string(r.Height) + " | " + r.Region + " (`" + r.Image + "`) | ";
    const pvg::RegionQuality& q = r.Q;
    if (q.Type == pvg::TextureType::Isotropic)
    {
      std::cout << head << "isotropic | " << q.Pixels << " | energy / leave-one-out; largest copy | "
                << Fixed(q.Energy) << " / " << Fixed(q.LeaveOneOut) << "; "
                << Fixed(100 * q.LargestCopyShare, 1) << " % | energy <= l-o-o; copy < 25 % |\n";
    }
    else if (q.Type == pvg::TextureType::Layered)
    {
      std::cout << head << "layered | " << q.Pixels << " | within one of 10 depth bands | "
                << Fixed(100.0 * q.WithinOneBand / q.Pixels) << " % | >= 95 % |\n";
    }
    else
    {
      std::cout << head << "oriented | " << q.Pixels << " | along: within 15 deg (coherence); "
                << "across: coherence | ";
      if (q.AlongPixels > 0)
      {
        std::cout << Fixed(100.0 * q.AlongFollowing / q.AlongPixels) << " % of " << q.AlongPixels
                  << " (" << Fixed(q.AlongCoherence, 2) << ")";
      }
      else
      {
        std::cout << "no pixel along";
      }
      std::cout << "; ";
      if (q.AcrossPixels > 0)
      {
        std::cout << Fixed(q.AcrossCoherence, 2) << " (" << q.AcrossPixels << " px)";
      }
      else
      {
        std::cout << "no pixel across";
      }
      std::cout << " | along >= 80 %; across low |\n";
    }
  }
}

std::string Retextured(const std::string& text, const std::string& from, const std::string& to)
{
  std::string out = text;
  const std::size_t at = out.find(from);
  if (at == std::string::npos)
  {
    throw pvg::Error("the model has no texture '" + from + "'");
  }
  return out.replace(at, from.size(), to);
}
}

int main(int argc, char* argv[])
{
  if (argc != 2)
  {
    std::cerr << "usage: pvg-illustration-quality DATA/Illustration\n";
    return 2;
  }
  const std::string folder = argv[1];
  try
  {
    std::map<std::string, std::vector<std::pair<std::string, pvg::Stroke>>> strokes;
    std::vector<std::string> models;
    for (const auto& entry : std::filesystem::directory_iterator(folder))
    {
      const std::string stem = entry.path().stem().string();
      if (entry.path().extension() != ".json")
      {
        continue;
      }
      const std::size_t dash = stem.find('-');
      if (dash == std::string::npos)
      {
        models.push_back(stem);
      }
      else
      {
        strokes[stem.substr(0, dash)].push_back(
          { stem.substr(dash + 1), pvg::ReadStrokeFile(entry.path().string()) });
      }
    }
    std::sort(models.begin(), models.end());
    std::vector<Row> rows;
    for (const std::string& name : models)
    {
      auto& list = strokes[name];
      std::sort(list.begin(), list.end(),
                [](const auto& a, const auto& b) { return a.first < b.first; });
      if (list.empty())
      {
        continue;
      }
      const pvg::Stroke first = list.front().second;
      for (double degrees : { 35.0, -60.0, 90.0 })
      {
        list.push_back({ list.front().first + " turned " + Fixed(degrees, 0), Turned(first, degrees) });
      }
      Measure(pvg::ReadIllustrationModel(folder + "/" + name + ".json"), name, list, rows);
    }
    std::cout << "## Example models\n";
    Print(rows);

    // Held out: gimp-data patterns no default was chosen on (texture-synthesis.md's held-out
    // folders), none used by an example model.
    rows.clear();
    const std::string egg = pvg::ReadTextFile(folder + "/egg.json");
    for (const char* pattern : { "Food/java", "Fabric/burlap", "Animal/leopard", "Plant/leaves" })
    {
      const std::string text = Retextured(egg, "\"gimp:Paper/crinklepaper.pat\", \"rect\": [0, 0, 128, 128]",
                                          std::string("\"gimp:") + pattern + ".pat\", \"rect\": [0, 0, 48, 48]");
      Measure(pvg::ParseIllustrationModel(text, "egg with " + std::string(pattern), folder),
              "egg, white " + std::string(pattern), { strokes["egg"][0], strokes["egg"][1] }, rows);
    }
    const std::string meat = pvg::ReadTextFile(folder + "/meat.json");
    for (const char* pattern : { "Food/java", "Fabric/burlap" })
    {
      const std::string text = Retextured(meat, "\"gimp:Animal/leather.pat\"",
                                          std::string("\"gimp:") + pattern + ".pat\"");
      Measure(pvg::ParseIllustrationModel(text, "meat with " + std::string(pattern), folder),
              "meat, " + std::string(pattern), strokes["meat"], rows);
    }
    std::cout << "\n## Held-out patterns\n";
    Print(rows);
  }
  catch (const pvg::Error& e)
  {
    std::cerr << e.what() << "\n";
    return 1;
  }
  return 0;
}
