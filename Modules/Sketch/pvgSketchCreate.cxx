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
  const VoxelCameraMap map(grid, frame);
  // A voxel is inside when its distance from the focal plane is below the union of balls'
  // half height over its screen point: dz < h(screen) * scale.
  const auto rule = [&](int i, int j, int k, std::uint8_t old) -> std::uint8_t {
    if (old != VoxelEmpty)
    {
      return old;
    }
    const Vec3 c = map.At(i, j, k);
    if (c[2] <= 0.0)
    {
      return old;
    }
    const double dz = std::abs(c[2] - focalDepth);
    if (dz >= maxHalf)
    {
      return old;
    }
    const auto screen = frame.ProjectCameraCoordinates(c[0], c[1], c[2]);
    const double h = height.Interpolate(screen[0], screen[1], 0.0) * scale;
    return dz < h ? VoxelActive : old;
  };
  // Per brick first: the bilinear height over the brick's screen rectangle lies between the
  // least and the greatest height of the cells around it (0 beyond the raster), and dz between
  // its values at the brick's depth range. A brick wholly within the shape is filled, one
  // wholly outside is not read (only the bricks on the shape's boundary run the rule).
  const auto classify = [&](const int* lo, const int* hi) -> BrickCover {
    double screen[4], depth[2];
    if (!ScreenBoundsOfBox(frame, map, lo, hi, screen, depth))
    {
      return BrickCover::Partial;
    }
    const double c = height.Cell;
    const int x0 = int(std::floor((screen[0] - height.X0) / c - 0.5)) - 1,
              x1 = int(std::floor((screen[2] - height.X0) / c - 0.5)) + 2,
              y0 = int(std::floor((screen[1] - height.Y0) / c - 0.5)) - 1,
              y1 = int(std::floor((screen[3] - height.Y0) / c - 0.5)) + 2;
    double least = 1e300, most = 0.0;
    if (x0 < 0 || y0 < 0 || x1 >= height.Width || y1 >= height.Height)
    {
      least = 0.0;
    }
    for (int y = std::max(0, y0); y <= std::min(height.Height - 1, y1); ++y)
    {
      const float* row = &height.Values[std::size_t(y) * height.Width];
      for (int x = std::max(0, x0); x <= std::min(height.Width - 1, x1); ++x)
      {
        least = std::min(least, double(row[x]));
        most = std::max(most, double(row[x]));
      }
    }
    const double dzFar = std::max(std::abs(depth[0] - focalDepth), std::abs(depth[1] - focalDepth));
    const double dzNear = depth[0] <= focalDepth && focalDepth <= depth[1]
      ? 0.0
      : std::min(std::abs(depth[0] - focalDepth), std::abs(depth[1] - focalDepth));
    // Margins of a millionth of a voxel keep rounding in the per-voxel sums on the safe side.
    const double eps = 1e-6 * grid.Spacing();
    if (dzNear >= std::min(most * scale, maxHalf) + eps)
    {
      return BrickCover::Outside;
    }
    if (dzFar + eps < std::min(least * scale, maxHalf))
    {
      return BrickCover::Inside;
    }
    return BrickCover::Partial;
  };
  const std::size_t added = grid.ModifyBricks(box, classify, rule, [](std::uint8_t old) {
    return old == VoxelEmpty ? std::uint8_t(VoxelActive) : old;
  });
  return added;
}
}
