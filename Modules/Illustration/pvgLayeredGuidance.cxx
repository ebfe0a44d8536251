// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgLayeredGuidance.h"

#include "pvgError.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <cmath>

namespace pvg
{
Polyline2 CarvedPolygon(const RegionTexture& texture)
{
  Polyline2 polygon = texture.ImageUpper;
  polygon.insert(polygon.end(), texture.ImageLower.rbegin(), texture.ImageLower.rend());
  return polygon;
}

bool InsidePolygon(const Polyline2& polygon, double x, double y)
{
  bool inside = false;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++)
  {
    const Point2& a = polygon[i];
    const Point2& b = polygon[j];
    if ((a[1] > y) != (b[1] > y) && x < (b[0] - a[0]) * (y - a[1]) / (b[1] - a[1]) + a[0])
    {
      inside = !inside;
    }
  }
  return inside;
}

LayeredReference MakeLayeredReference(const RegionTexture& texture, const std::string& what,
                                      const LayeredGuidanceOptions& options)
{
  const SynthesisImage& image = texture.Reference;
  const Polyline2 polygon = CarvedPolygon(texture);
  double lo[2] = { polygon[0][0], polygon[0][1] }, hi[2] = { lo[0], lo[1] };
  for (const Point2& p : polygon)
  {
    for (int k = 0; k < 2; ++k)
    {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  }
  LayeredReference out;
  out.OffsetX = std::clamp(static_cast<int>(std::floor(lo[0])), 0, image.Width - 1);
  out.OffsetY = std::clamp(static_cast<int>(std::floor(lo[1])), 0, image.Height - 1);
  const int x1 = std::clamp(static_cast<int>(std::ceil(hi[0])), out.OffsetX + 1, image.Width);
  const int y1 = std::clamp(static_cast<int>(std::ceil(hi[1])), out.OffsetY + 1, image.Height);
  const int w = x1 - out.OffsetX, h = y1 - out.OffsetY;
  out.Colour = SynthesisImage(w, h, image.Channels);
  for (int y = 0; y < h; ++y)
  {
    std::copy_n(image.Pixel(out.OffsetX, out.OffsetY + y),
                static_cast<std::size_t>(w) * image.Channels, out.Colour.Pixel(0, y));
  }
  // 0 along the upper stroke, 1 along the lower one, every ImageSpacing pixels.
  std::vector<ThinPlate2::Point> centres;
  std::vector<double> values;
  const double length =
    PolylineLength(texture.ImageUpper, false) + PolylineLength(texture.ImageLower, false);
  const double spacing = std::max(options.ImageSpacing, length / 1500.0);
  for (int bound = 0; bound < 2; ++bound)
  {
    const Polyline2& stroke = bound == 0 ? texture.ImageUpper : texture.ImageLower;
    for (const Point2& p : ResampleEvenly(stroke, spacing, false))
    {
      centres.push_back({ p[0] - out.OffsetX, p[1] - out.OffsetY });
      values.push_back(bound);
    }
  }
  ThinPlate2 field;
  try
  {
    field = ThinPlate2(centres, values);
  }
  catch (const InputError& e)
  {
    throw InputError(what + ": the image strokes of the layered texture: " + e.what());
  }
  out.Control = SynthesisImage(w, h, 1);
  out.Admissible.assign(static_cast<std::size_t>(w) * h, 0);
  std::size_t inside = 0;
  vtkSMPTools::For(0, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y)
    {
      for (int x = 0; x < w; ++x)
      {
        // Pixel (x, y) covers [x, x+1) x [y, y+1): its centre is at +0.5.
        const double cx = x + 0.5, cy = y + 0.5;
        out.Control.Pixel(x, y)[0] = static_cast<float>(field.Evaluate({ cx, cy }));
        out.Admissible[static_cast<std::size_t>(y) * w + x] =
          InsidePolygon(polygon, cx + out.OffsetX, cy + out.OffsetY) ? 1 : 0;
      }
    }
  });
  for (unsigned char a : out.Admissible)
  {
    inside += a;
  }
  if (inside < 64)
  {
    throw InputError(what + ": the part of the image between the layered strokes covers " +
                     std::to_string(inside) + " pixels (at least 64 are needed)");
  }
  return out;
}

std::vector<Vec3> BoundPoints(const IllustrationModel& model, const ModelBound& bound,
                              std::size_t count, int polylineSamples)
{
  std::vector<Vec3> points;
  if (bound.SurfaceRegion >= 0)
  {
    points = model.Regions[bound.SurfaceRegion].Surface.Points;
  }
  else
  {
    // Evenly along the polyline, in model units.
    double length = 0.0;
    for (std::size_t i = 1; i < bound.Points.size(); ++i)
    {
      length += Norm(Sub(bound.Points[i], bound.Points[i - 1]));
    }
    const int samples = std::max(2, polylineSamples);
    std::size_t segment = 1;
    double before = 0.0; // length up to the start of `segment`
    for (int s = 0; s < samples; ++s)
    {
      const double at = length * s / (samples - 1);
      while (segment + 1 < bound.Points.size() &&
             before + Norm(Sub(bound.Points[segment], bound.Points[segment - 1])) < at)
      {
        before += Norm(Sub(bound.Points[segment], bound.Points[segment - 1]));
        ++segment;
      }
      const Vec3& a = bound.Points[segment - 1];
      const Vec3& b = bound.Points[segment];
      const double piece = Norm(Sub(b, a));
      const double t = piece > 0.0 ? std::clamp((at - before) / piece, 0.0, 1.0) : 0.0;
      points.push_back(Add(a, Scale(Sub(b, a), t)));
    }
  }
  std::vector<Vec3> kept;
  for (std::size_t i : FarthestPointSubset(points, count))
  {
    kept.push_back(points[i]);
  }
  return kept;
}

ThinPlate3 MakeDepthField(const IllustrationModel& model, int region,
                          const LayeredGuidanceOptions& options)
{
  const IllustrationRegion& r = model.Regions[region];
  const std::size_t half = std::max<std::size_t>(2, options.MaximumConstraints / 2);
  std::vector<ThinPlate3::Point> centres;
  std::vector<double> values;
  for (int bound = 0; bound < 2; ++bound)
  {
    const ModelBound& b = bound == 0 ? r.Texture.Upper : r.Texture.Lower;
    for (const Vec3& p : BoundPoints(model, b, half, options.PolylineSamples))
    {
      centres.push_back(p);
      values.push_back(bound);
    }
  }
  try
  {
    return ThinPlate3(centres, values);
  }
  catch (const InputError& e)
  {
    throw InputError("region '" + r.Name + "': the bounds of the layered texture: " + e.what());
  }
}
}
