// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgReferenceCube.h"

#include "pvgError.h"
#include "pvgLayeredGuidance.h"
#include "pvgTextureSynthesis.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace pvg
{
namespace
{
SynthesisImage Face(const PreparedIllustration& prepared, std::size_t region, int size,
                    std::uint64_t seed, const SynthesisImage* control)
{
  SynthesisOptions options;
  options.Width = size;
  options.Height = size;
  options.Seed = seed;
  options.TargetControl = control;
  const SynthesisResult result = SynthesizeTexture(*prepared.At(region).Exemplar, options);
  const SynthesisImage& image = result.Output.Image;
  SynthesisImage rgb(size, size, 3);
  for (std::size_t i = 0; i < rgb.PixelCount(); ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      rgb.Values[i * 3 + k] = image.Values[i * image.Channels + (image.Channels >= 3 ? k : 0)];
    }
  }
  return rgb;
}

std::uint64_t FaceSeed(std::uint64_t digest, std::size_t region, int face)
{
  std::uint64_t x =
    digest ^ (0x9e3779b97f4a7c15ULL * (region + 1)) ^ (0xbf58476d1ce4e5b9ULL * (face + 1));
  x = (x ^ (x >> 31)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 29);
}
}

ReferenceCube MakeReferenceCube(const PreparedIllustration& prepared, std::size_t region, int size)
{
  const auto start = std::chrono::steady_clock::now();
  const IllustrationModel& model = prepared.Model();
  if (region >= model.Regions.size())
  {
    throw InputError("no such region");
  }
  if (size < 12 || size > 1024)
  {
    throw InputError("the reference cube's faces must be 12 to 1024 pixels");
  }
  const RegionTexture& t = model.Regions[region].Texture;
  ReferenceCube cube;
  const std::uint64_t digest = model.Digest;
  if (t.Type == TextureType::Layered)
  {
    SynthesisImage ramp(size, size, 1), top(size, size, 1, 0.0f);
    for (int y = 0; y < size; ++y)
    {
      for (int x = 0; x < size; ++x)
      {
        ramp.Pixel(x, y)[0] = static_cast<float>((y + 0.5) / size);
      }
    }
    cube.Top = Face(prepared, region, size, FaceSeed(digest, region, 0), &top);
    cube.Front = Face(prepared, region, size, FaceSeed(digest, region, 1), &ramp);
    cube.Side = Face(prepared, region, size, FaceSeed(digest, region, 2), &ramp);
  }
  else if (t.Type == TextureType::Oriented)
  {
    // The reference volume: the top face swept vertically. The front face shows the top
    // face's near edge (its last row), the side face its right edge (last column, front to back).
    cube.Top = Face(prepared, region, size, FaceSeed(digest, region, 0), nullptr);
    cube.Front = SynthesisImage(size, size, 3);
    cube.Side = SynthesisImage(size, size, 3);
    for (int y = 0; y < size; ++y)
    {
      for (int x = 0; x < size; ++x)
      {
        std::copy_n(cube.Top.Pixel(x, size - 1), 3, cube.Front.Pixel(x, y));
        std::copy_n(cube.Top.Pixel(size - 1, size - 1 - x), 3, cube.Side.Pixel(x, y));
      }
    }
  }
  else
  {
    cube.Top = Face(prepared, region, size, FaceSeed(digest, region, 0), nullptr);
    cube.Front = Face(prepared, region, size, FaceSeed(digest, region, 1), nullptr);
    cube.Side = Face(prepared, region, size, FaceSeed(digest, region, 2), nullptr);
  }
  cube.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return cube;
}

SynthesisImage DrawReferenceCube(const ReferenceCube& cube, const RegionTexture& texture)
{
  const int s = cube.Front.Width;
  const int d = s / 2; // receding edges at half length, 45 degrees (cabinet projection)
  const SynthesisImage& ref = texture.Reference;
  // The reference scaled to the cube's height (nearest), then the cube.
  const int cubeW = s + d, cubeH = s + d;
  const double refScale = static_cast<double>(cubeH) / ref.Height;
  const int refW = std::max(1, static_cast<int>(std::lround(ref.Width * refScale)));
  const int gap = 16, margin = 8;
  SynthesisImage out(margin + refW + gap + cubeW + margin, margin + cubeH + margin, 3, 255.0f);
  for (int y = 0; y < cubeH; ++y)
  {
    for (int x = 0; x < refW; ++x)
    {
      const int sx = std::min(static_cast<int>(x / refScale), ref.Width - 1);
      const int sy = std::min(static_cast<int>(y / refScale), ref.Height - 1);
      float rgb[3];
      for (int k = 0; k < 3; ++k)
      {
        rgb[k] = ref.Pixel(sx, sy)[ref.Channels >= 3 ? k : 0];
      }
      bool outline = false;
      const double ix = (x + 0.5) / refScale, iy = (y + 0.5) / refScale;
      const double px = 1.0 / refScale; // one picture pixel in image pixels
      if (texture.Type == TextureType::Layered)
      {
        const Polyline2 polygon = CarvedPolygon(texture);
        const bool in = InsidePolygon(polygon, ix, iy);
        outline =
          in != InsidePolygon(polygon, ix + px, iy) || in != InsidePolygon(polygon, ix, iy + px);
      }
      else
      {
        const auto& r = texture.Rect;
        const bool in = ix >= r[0] && ix < r[2] && iy >= r[1] && iy < r[3];
        const bool right = ix + px >= r[0] && ix + px < r[2] && iy >= r[1] && iy < r[3];
        const bool below = ix >= r[0] && ix < r[2] && iy + px >= r[1] && iy + px < r[3];
        outline = in != right || in != below;
      }
      if (outline)
      {
        rgb[0] = 255;
        rgb[1] = 0;
        rgb[2] = 0;
      }
      std::copy_n(rgb, 3, out.Pixel(margin + x, margin + y));
    }
  }
  // Cube: the front face's top-left corner at (ox, oy + d).
  const int ox = margin + refW + gap, oy = margin;
  for (int y = 0; y < cubeH; ++y)
  {
    for (int x = 0; x < cubeW; ++x)
    {
      const int u = x, v = y - d; // front face coordinates
      const float* colour = nullptr;
      if (u >= 0 && u < s && v >= 0 && v < s)
      {
        colour = cube.Front.Pixel(u, v);
      }
      else if (v < 0)
      {
        // Top face: a point (a, b) of it (b = depth, 0 at the front) is drawn at
        // (a + b/2, -b/2) from the front face's top-left corner.
        const int depth = -2 * v;
        const int a = u - depth / 2;
        if (a >= 0 && a < s && depth >= 0 && depth < s)
        {
          colour = cube.Top.Pixel(a, s - 1 - depth);
        }
      }
      else if (u >= s)
      {
        // Side face: (c, v') with c the depth, drawn at (s + c/2, v' - c/2).
        const int depth = 2 * (u - s);
        const int vv = v + depth / 2;
        if (depth >= 0 && depth < s && vv >= 0 && vv < s)
        {
          colour = cube.Side.Pixel(depth, vv);
        }
      }
      if (colour)
      {
        // The top face lit, the side face shaded, as a drawing of a cube is.
        const float shade = v < 0 ? 1.0f : (u >= s ? 0.75f : 0.9f);
        for (int k = 0; k < 3; ++k)
        {
          out.Pixel(ox + x, oy + y)[k] = std::min(255.0f, colour[k] * shade);
        }
      }
    }
  }
  return out;
}
}
