// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// pvg stitch: two registered photographs stitched along a point-based graph-cut seam
// (dissertation, appendix A.3, figure A.7): the result is a set of original samples.
#include "pvgAlphaShape.h"
#include "pvgAtomicFile.h"
#include "pvgCommand.h"
#include "pvgCommandLine.h"
#include "pvgError.h"
#include "pvgISIOutputs.h"
#include "pvgISISeam.h"
#include "pvgISIVTK.h"
#include "pvgJsonValue.h"
#include "pvgSynthesisVTK.h"

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>

namespace
{
const char* Usage =
  "usage: pvg stitch A.png B.png --homography H.json --png OUT.png [--points OUT.vtp]\n"
  "                  [--report REPORT.json] [--alpha R]\n\n"
  "Stitches two registered images along a minimum-cost seam found over their pixels as point\n"
  "sets (the graph cut of Graphcut Textures extended to irregularly sampled images, the\n"
  "dissertation's appendix A): B's pixel centres are mapped into A's frame by the homography,\n"
  "nothing is resampled, and the result is a set of original samples drawn through its alpha\n"
  "shape. The output covers both images (its origin at their top-left corner).\n\n"
  "  --homography FILE  {\"matrix\": [[h11, h12, h13], [h21, h22, h23], [h31, h32, h33]]}: B's\n"
  "                     pixel coordinates (x right, y down, origin top-left) into A's (required)\n"
  "  --png FILE         the stitched picture (required)\n"
  "  --points FILE      the stitched ISI (.vtp: points, Colors, SourcePixel, triangles; A's\n"
  "                     points first: the report's points_from_a says how many)\n"
  "  --report FILE      JSON: sizes, offset, overlap, graph, cut cost, seconds per stage\n"
  "  --alpha R          alpha radius in output pixels (default: 1 x B's largest pixel spacing\n"
  "                     after the homography, at least 1)\n\n"
  "Bad input exits 2 with one line; nothing is written.\n";

using Matrix = std::array<std::array<double, 3>, 3>;

Matrix ParseHomography(const std::string& path)
{
  const nlohmann::json doc = pvg::ParseJson(pvg::ReadTextFile(path), path);
  if (!doc.is_object() || !doc.contains("matrix") || !doc["matrix"].is_array() ||
      doc["matrix"].size() != 3)
  {
    throw pvg::InputError(path + ": needs {\"matrix\": [[h11, h12, h13], [h21, h22, h23], "
                                 "[h31, h32, h33]]}");
  }
  Matrix h{};
  for (int r = 0; r < 3; ++r)
  {
    const nlohmann::json& row = doc["matrix"][r];
    if (!row.is_array() || row.size() != 3)
    {
      throw pvg::InputError(path + ": field 'matrix[" + std::to_string(r) + "]' must hold 3 numbers");
    }
    for (int c = 0; c < 3; ++c)
    {
      h[r][c] = pvg::JsonReal(row[c], path,
                              "matrix[" + std::to_string(r) + "][" + std::to_string(c) + "]", 1e9);
    }
  }
  const double det = h[0][0] * (h[1][1] * h[2][2] - h[1][2] * h[2][1]) -
    h[0][1] * (h[1][0] * h[2][2] - h[1][2] * h[2][0]) +
    h[0][2] * (h[1][0] * h[2][1] - h[1][1] * h[2][0]);
  if (!(std::abs(det) > 1e-12))
  {
    throw pvg::InputError(path + ": the homography is singular");
  }
  return h;
}

bool Map(const Matrix& h, double x, double y, double& mx, double& my)
{
  const double w = h[2][0] * x + h[2][1] * y + h[2][2];
  if (!(w > 1e-9))
  {
    return false;
  }
  mx = (h[0][0] * x + h[0][1] * y + h[0][2]) / w;
  my = (h[1][0] * x + h[1][1] * y + h[1][2]) / w;
  return std::isfinite(mx) && std::isfinite(my);
}

double Since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

int Stitch(const pvg::cli::Arguments& args)
{
  const pvg::cli::ParsedArguments parsed(args, { "homography", "png", "points", "report", "alpha" },
                                         {});
  parsed.ExpectPositionals(2, 2, "two images A and B (see 'pvg stitch --help')");
  const std::string pathA = pvg::cli::ResolveExemplar(parsed.Positionals()[0]);
  const std::string pathB = pvg::cli::ResolveExemplar(parsed.Positionals()[1]);
  const auto homographyPath = parsed.Value("homography");
  if (!homographyPath)
  {
    throw pvg::InputError("option --homography H.json is required");
  }
  const auto pngPath = parsed.Value("png");
  if (!pngPath)
  {
    throw pvg::InputError("option --png OUT.png is required");
  }
  const auto pointsPath = parsed.Value("points");
  if (pointsPath && (pointsPath->size() < 4 || pointsPath->substr(pointsPath->size() - 4) != ".vtp"))
  {
    throw pvg::InputError("option --points writes a .vtp file, not '" + *pointsPath + "'");
  }
  double alpha = 0.0;
  if (const auto value = parsed.Number("alpha"))
  {
    if (!(*value > 0.0 && *value <= 1000.0))
    {
      throw pvg::InputError("option --alpha needs a radius above 0 and at most 1000");
    }
    alpha = *value;
  }
  parsed.CheckOutputs({ { "png", pvg::cli::OutputKind::Png },
                        { "points", pvg::cli::OutputKind::Mesh },
                        { "report", pvg::cli::OutputKind::Json } });
  pvg::AtomicFile png(*pngPath);
  std::unique_ptr<pvg::AtomicFile> points =
    pointsPath ? std::make_unique<pvg::AtomicFile>(*pointsPath) : nullptr;
  const Matrix h = ParseHomography(*homographyPath);

  auto start = std::chrono::steady_clock::now();
  const vtkSmartPointer<vtkImageData> imageA = pvg::ReadExemplarImage(pathA);
  const vtkSmartPointer<vtkImageData> imageB = pvg::ReadExemplarImage(pathB);
  pvg::ISI a = pvg::ISIFromVTKImage(imageA, pathA);
  pvg::ISI b = pvg::ISIFromVTKImage(imageB, pathB);
  if (a.Channels != b.Channels)
  {
    throw pvg::InputError(pathB + ": has " + std::to_string(b.Channels) + " channels, " + pathA +
                          " has " + std::to_string(a.Channels));
  }
  int dimsA[3], dimsB[3];
  imageA->GetDimensions(dimsA);
  imageB->GetDimensions(dimsB);
  // B's pixel centres into A's frame, and B's largest pixel spacing there.
  double spacing = 0.0;
  for (std::size_t i = 0; i < b.Size(); ++i)
  {
    const double x = b.Points[2 * i], y = b.Points[2 * i + 1];
    double mx, my, ux, uy, vx, vy;
    if (!Map(h, x, y, mx, my) || !Map(h, x + 1, y, ux, uy) || !Map(h, x, y + 1, vx, vy))
    {
      throw pvg::InputError(*homographyPath + ": maps pixel (" + std::to_string(b.Source[2 * i]) +
                            ", " + std::to_string(b.Source[2 * i + 1]) +
                            ") of B to infinity or behind the camera");
    }
    spacing = std::max({ spacing, std::hypot(ux - mx, uy - my), std::hypot(vx - mx, vy - my) });
    b.Points[2 * i] = mx;
    b.Points[2 * i + 1] = my;
  }
  if (alpha == 0.0)
  {
    alpha = std::max(1.0, spacing);
  }
  // The output frame covers both.
  double x0 = 0.0, y0 = 0.0, x1 = dimsA[0], y1 = dimsA[1];
  for (std::size_t i = 0; i < b.Size(); ++i)
  {
    x0 = std::min(x0, b.Points[2 * i] - 0.5);
    x1 = std::max(x1, b.Points[2 * i] + 0.5);
    y0 = std::min(y0, b.Points[2 * i + 1] - 0.5);
    y1 = std::max(y1, b.Points[2 * i + 1] + 0.5);
  }
  const double ox = -std::floor(x0), oy = -std::floor(y0);
  const int width = static_cast<int>(std::ceil(x1 + ox)), height = static_cast<int>(std::ceil(y1 + oy));
  if (width > 16384 || height > 16384)
  {
    throw pvg::InputError(*homographyPath + ": the stitched image would be " +
                          std::to_string(width) + "x" + std::to_string(height) +
                          " (at most 16384x16384)");
  }
  for (pvg::ISI* isi : { &a, &b })
  {
    for (std::size_t i = 0; i < isi->Size(); ++i)
    {
      isi->Points[2 * i] += ox;
      isi->Points[2 * i + 1] += oy;
    }
  }
  const double readSeconds = Since(start);

  start = std::chrono::steady_clock::now();
  pvg::StitchOptions options;
  options.Alpha = alpha;
  const pvg::StitchResult stitch = pvg::StitchISIs(a, b, options);
  const double seamSeconds = Since(start);
  start = std::chrono::steady_clock::now();
  const pvg::ISI merged = pvg::MergeISIs(a, b, stitch);
  const std::vector<std::size_t> triangles =
    pvg::AlphaShape(merged.Points.data(), merged.Size(), alpha).Triangles();
  const pvg::ISIRaster raster = pvg::RasterizeISI(merged, triangles, width, height, 255.0f);
  const double drawSeconds = Since(start);
  std::size_t fromA = 0;
  for (const unsigned char k : stitch.KeepOld)
  {
    fromA += k;
  }

  nlohmann::json figures;
  figures["a"] = pathA;
  figures["b"] = pathB;
  figures["a_size"] = { dimsA[0], dimsA[1] };
  figures["b_size"] = { dimsB[0], dimsB[1] };
  figures["size"] = { width, height };
  figures["offset"] = { ox, oy };
  figures["alpha"] = alpha;
  figures["overlap_a"] = stitch.OverlapOld;
  figures["overlap_b"] = stitch.OverlapNew;
  figures["graph_nodes"] = stitch.GraphNodes;
  figures["graph_edges"] = stitch.GraphEdges;
  figures["nodes_from"] = stitch.NewIsDenser ? "b" : "a";
  figures["cut_cost"] = stitch.CutCost;
  figures["seam_nodes"] = stitch.Seam.size();
  figures["points_from_a"] = fromA;
  figures["points_from_b"] = merged.Size() - fromA;
  figures["covered_fraction"] = raster.CoveredFraction;
  figures["seconds_per_stage"] = { { "read", readSeconds },
                                   { "seam", seamSeconds },
                                   { "draw", drawSeconds } };
  pvg::cli::WriteISIPicture(raster.Image, png);
  if (points)
  {
    pvg::cli::WriteISIPoints(merged, triangles, *points);
  }
  if (const auto reportPath = parsed.Value("report"))
  {
    pvg::WriteTextFile(*reportPath, figures.dump(2) + "\n");
  }
  png.Commit();
  if (points)
  {
    points->Commit();
  }
  std::cout << figures.dump(2) << "\n";
  return pvg::cli::ExitSuccess;
}

const pvg::cli::Registration registration(
  { "stitch", "stitch two registered images along a point-based graph-cut seam", Usage, Stitch });
}
