// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgKnifeIllustration.h"

#include "pvgCamera.h"
#include "pvgError.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pvg
{
namespace
{
double Distance3(const Vec3& a, const Vec3& b)
{
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

double ModelSize(const std::array<double, 6>& b)
{
  return std::max({ b[1] - b[0], b[3] - b[2], b[5] - b[4] });
}

/// Whether knife coordinates (y, z) lie in the box [y0, y1] x [z0, z1].
bool Inside(const Point2& p, const std::array<double, 4>& box)
{
  return p[0] >= box[0] && p[0] <= box[1] && p[1] >= box[2] && p[1] <= box[3];
}
}

IndexedMesh IllustrationOuterSurface(const IllustrationModel& model)
{
  IndexedMesh surface;
  for (const IllustrationRegion& region : model.Regions)
  {
    if (region.Parent >= 0)
    {
      continue;
    }
    const int offset = static_cast<int>(surface.Points.size());
    surface.Points.insert(surface.Points.end(), region.Surface.Points.begin(),
                          region.Surface.Points.end());
    for (const auto& t : region.Surface.Triangles)
    {
      surface.Triangles.push_back({ t[0] + offset, t[1] + offset, t[2] + offset });
    }
  }
  return surface;
}

Colour3 IllustrationSurfaceColour(const IllustrationModel& model)
{
  for (const IllustrationRegion& region : model.Regions)
  {
    if (region.Parent < 0)
    {
      return ReferenceMeanColour(region.Texture);
    }
  }
  return { 0.55, 0.75, 0.35 };
}

Stroke SectionStrokeOfCut(const KnifeCutRecord& record, const IllustrationModel& model,
                          const Stroke* strokeCut)
{
  if (record.Mode == "stroke")
  {
    if (!strokeCut)
    {
      throw InputError("knife: a stroke cut's section needs its stroke");
    }
    return *strokeCut;
  }
  const std::array<double, 6> bounds = model.Bounds();
  const double size = ModelSize(bounds);
  const KnifeFrame& frame = record.Frame;
  // The model's box in knife coordinates (y, z), with a margin.
  std::array<double, 4> box{ 1e300, -1e300, 1e300, -1e300 };
  for (int c = 0; c < 8; ++c)
  {
    const Vec3 corner{ bounds[c & 1], bounds[2 + ((c >> 1) & 1)], bounds[4 + ((c >> 2) & 1)] };
    const Vec3 local = frame.ToLocal(corner);
    box = { std::min(box[0], local[1]), std::max(box[1], local[1]), std::min(box[2], local[2]),
            std::max(box[3], local[2]) };
  }
  const double margin = 0.02 * size;
  box = { box[0] - margin, box[1] + margin, box[2] - margin, box[3] + margin };
  // The swept path (extended far past the model) resampled finely and clipped to the box.
  const Polyline2 fine = ResampleEvenly(record.Swept, size / 500.0, false);
  std::ptrdiff_t first = -1, last = -1;
  for (std::size_t i = 0; i < fine.size(); ++i)
  {
    if (Inside(fine[i], box))
    {
      first = first < 0 ? static_cast<std::ptrdiff_t>(i) : first;
      last = static_cast<std::ptrdiff_t>(i);
    }
  }
  if (first < 0 || last <= first)
  {
    throw InputError("knife: the cut's path does not cross the illustration model");
  }
  first = std::max<std::ptrdiff_t>(first - 1, 0);
  last = std::min<std::ptrdiff_t>(last + 1, static_cast<std::ptrdiff_t>(fine.size()) - 1);

  // A parallel view along the knife's x: right = X x up = Y for up = -Z (section 4.4's
  // sweep is the view direction, so the section's x runs along the knife's x).
  Stroke stroke;
  Camera& camera = stroke.Camera;
  camera.ParallelProjection = true;
  camera.ParallelScale = size;
  camera.WindowSize = { 1000, 1000 };
  camera.FocalPoint = frame.Origin;
  for (int k = 0; k < 3; ++k)
  {
    camera.Position[k] = frame.Origin[k] - 4.0 * size * frame.X[k];
    camera.ViewUp[k] = -frame.Z[k];
  }
  camera.ClippingRange = { 0.01 * size, 10.0 * size };
  const CameraFrame view(camera);
  for (std::ptrdiff_t i = first; i <= last; ++i)
  {
    const Vec3 world = frame.ToWorld(0.0, fine[i][0], fine[i][1]);
    const auto d = view.Project(world);
    stroke.Points.push_back({ d[0], d[1] });
  }
  stroke.Closed = false;
  return stroke;
}

std::vector<KnifeSection> KnifeSections(const PreparedIllustration& prepared,
                                        const KnifeOutcome& outcome, const Stroke* strokeCut)
{
  std::vector<KnifeSection> sections;
  SectionOptions options = prepared.Options().Section;
  options.StrokeSpacing = 1.0; // the clipped path is already fine: follow it
  for (const KnifeCutRecord& record : outcome.Cuts)
  {
    KnifeSection section;
    section.SectionStroke = SectionStrokeOfCut(record, prepared.Model(), strokeCut);
    if (record.Mode == "stroke")
    {
      options.StrokeSpacing = prepared.Options().Section.StrokeSpacing; // as the cut was made
    }
    section.Grid = std::make_unique<SectionGrid>(prepared.Model(), section.SectionStroke, options);
    section.Section = SynthesizeSection(prepared, *section.Grid, section.SectionStroke);
    sections.push_back(std::move(section));
  }
  return sections;
}

SectionSample SampleSections(const std::vector<KnifeSection>& sections, const Vec3& point)
{
  SectionSample best;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (std::size_t s = 0; s < sections.size(); ++s)
  {
    const KnifeSection& k = sections[s];
    const std::array<double, 2> uv = k.Grid->ParameterOf(point);
    const double distance = Distance3(k.Grid->PointAt(uv[0], uv[1]), point);
    if (distance >= bestDistance)
    {
      continue;
    }
    bestDistance = distance;
    best = SectionSample();
    best.Cut = s;
    best.Distance = distance;
    // The section at a coarser level has fewer pixels: scale the grid's coordinates.
    const IllustrationSection& image = k.Section;
    const double scale = static_cast<double>(image.Width) / std::max(k.Grid->Width(), 1);
    const double u = uv[0] * scale - 0.5, v = uv[1] * scale - 0.5;
    const int i0 = static_cast<int>(std::floor(u)), j0 = static_cast<int>(std::floor(v));
    double weight = 0.0;
    Colour3 sum{ 0, 0, 0 };
    int region = -1;
    double regionWeight = -1.0;
    auto visit = [&](int i, int j, double w) {
      if (i < 0 || j < 0 || i >= image.Width || j >= image.Height || w <= 0.0)
      {
        return;
      }
      const std::size_t p = static_cast<std::size_t>(j) * image.Width + i;
      if (image.Region[p] < 0)
      {
        return;
      }
      for (int c = 0; c < 3; ++c)
      {
        sum[c] += w * image.Colour.Pixel(i, j)[c] / 255.0;
      }
      weight += w;
      if (w > regionWeight)
      {
        regionWeight = w;
        region = image.Region[p];
      }
    };
    const double fu = u - i0, fv = v - j0;
    visit(i0, j0, (1 - fu) * (1 - fv));
    visit(i0 + 1, j0, fu * (1 - fv));
    visit(i0, j0 + 1, (1 - fu) * fv);
    visit(i0 + 1, j0 + 1, fu * fv);
    // On the section's border (a cap vertex on the model's surface) the nearest pixel of a
    // region within 4 pixels.
    for (int radius = 1; weight <= 0.0 && radius <= 4; ++radius)
    {
      for (int dj = -radius; dj <= radius; ++dj)
      {
        for (int di = -radius; di <= radius; ++di)
        {
          if (std::max(std::abs(di), std::abs(dj)) == radius)
          {
            visit(static_cast<int>(std::lround(u)) + di, static_cast<int>(std::lround(v)) + dj,
                  1.0 / (1.0 + di * di + dj * dj));
          }
        }
      }
    }
    if (weight > 0.0)
    {
      best.Colour = { sum[0] / weight, sum[1] / weight, sum[2] / weight };
      best.Region = region;
    }
  }
  return best;
}

CapColourFunction IllustrationCapColours(const std::vector<KnifeSection>& sections)
{
  return [&sections](const Vec3& p) { return SampleSections(sections, p).Colour; };
}

double SectionEdgeLength(const std::vector<KnifeSection>& sections)
{
  double pixel = std::numeric_limits<double>::infinity();
  for (const KnifeSection& s : sections)
  {
    pixel = std::min(pixel, s.Grid->PixelWorld() * s.Grid->Width() /
                       std::max(s.Section.Width, 1));
  }
  return 2.0 * pixel;
}
}
