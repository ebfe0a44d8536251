// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgSketchCreate.h"

#include "pvgError.h"
#include "pvgSketchProjection.h"

#include <cmath>
#include <limits>

namespace pvg
{
InflatedRegion InflateContours(const std::vector<Stroke>& contours)
{
  if (contours.empty())
  {
    throw InputError("create: no contour");
  }
  std::vector<Polyline2> polygons;
  for (std::size_t c = 0; c < contours.size(); ++c)
  {
    const Stroke& stroke = contours[c];
    const std::string name = "create: contour " + std::to_string(c + 1);
    if (stroke.Points.size() < 3 || !stroke.IsClosed())
    {
      throw InputError(name + " is not closed (its ends must be within 20 pixels)");
    }
    if (SelfIntersects(stroke.Points, true))
    {
      throw InputError(name + " crosses itself");
    }
    polygons.push_back(stroke.Points);
  }
  const auto& window = contours[0].Camera.WindowSize;
  InflatedRegion result;
  Mask2& region = result.Region;
  region.Resize(window[0], window[1], 0);
  FillEvenOdd(region, polygons);
  const Field2 distance = InsideDistance(region);
  result.Axis = DistanceRidges(distance, 0.5);

  // Balls on the medial axis: f = -r^2 at the centres, then D = min |p - c|^2 - r^2.
  Field2& height = result.Height;
  height.Resize(region.Width, region.Height, std::numeric_limits<float>::infinity());
  std::size_t centres = 0;
  for (std::size_t i = 0; i < height.Values.size(); ++i)
  {
    if (result.Axis.Values[i])
    {
      height.Values[i] = -distance.Values[i] * distance.Values[i];
      ++centres;
    }
  }
  if (centres == 0)
  {
    throw InputError("create: the contours enclose no area on the screen");
  }
  DistanceTransform2D(height);
  for (float& h : height.Values)
  {
    h = h < 0.0f ? std::sqrt(-h) : 0.0f;
    result.MaxHeight = std::max(result.MaxHeight, double(h));
  }
  return result;
}

std::size_t ApplyCreate(SketchGrid& grid, const std::vector<Stroke>& contours)
{
  const InflatedRegion shape = InflateContours(contours);
  const Camera& camera = contours[0].Camera;
  const CameraFrame frame(camera);
  const double focalDepth = frame.Depth(camera.FocalPoint);
  const double scale = frame.WorldPerPixel(focalDepth);
  const double maxHalf = shape.MaxHeight * scale;

  // Bounding box: the drawn region's pixels at the depths the shape can reach.
  int x0 = shape.Height.Width, x1 = -1, y0 = shape.Height.Height, y1 = -1;
  for (int y = 0; y < shape.Height.Height; ++y)
  {
    for (int x = 0; x < shape.Height.Width; ++x)
    {
      if (shape.Height(x, y) > 0.0f)
      {
        x0 = std::min(x0, x);
        x1 = std::max(x1, x);
        y0 = std::min(y0, y);
        y1 = std::max(y1, y);
      }
    }
  }
  const VoxelBox box =
    ScreenBoxToVoxels(grid, frame, x0 - 1.0, y0 - 1.0, x1 + 2.0, y1 + 2.0,
                      focalDepth - maxHalf - grid.Spacing(), focalDepth + maxHalf + grid.Spacing());
  const Field2& height = shape.Height;
  // Camera coordinates (right, up, depth from the eye) are linear in the voxel indices, so
  // each voxel costs nine multiply-adds instead of a world point and three dot products.
  const Vec3 origin = Sub(grid.World(0, 0, 0), frame.Eye());
  const double h0 = grid.Spacing();
  const Vec3 base = { Dot(origin, frame.Right()), Dot(origin, frame.Up()),
                      Dot(origin, frame.ViewDirection()) };
  Vec3 step[3];
  for (int a = 0; a < 3; ++a)
  {
    Vec3 axis = { 0.0, 0.0, 0.0 };
    axis[a] = h0;
    step[a] = { Dot(axis, frame.Right()), Dot(axis, frame.Up()), Dot(axis, frame.ViewDirection()) };
  }
  const std::size_t added =
    grid.Modify(box, [&](int i, int j, int k, std::uint8_t old) -> std::uint8_t {
      if (old != VoxelEmpty)
      {
        return old;
      }
      const double depth = base[2] + i * step[0][2] + j * step[1][2] + k * step[2][2];
      if (depth <= 0.0)
      {
        return old;
      }
      const double dz = std::abs(depth - focalDepth);
      if (dz >= maxHalf)
      {
        return old;
      }
      const auto screen = frame.ProjectCameraCoordinates(
        base[0] + i * step[0][0] + j * step[1][0] + k * step[2][0],
        base[1] + i * step[0][1] + j * step[1][1] + k * step[2][1], depth);
      const double h = height.Interpolate(screen[0], screen[1], 0.0) * scale;
      return dz < h ? VoxelActive : old;
    });
  return added;
}
}
