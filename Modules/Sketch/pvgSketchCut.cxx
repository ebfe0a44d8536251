// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgSketchCut.h"

#include "pvgError.h"
#include "pvgSketchProjection.h"

#include <cmath>

namespace pvg
{
std::size_t ApplyCut(SketchGrid& grid, const Stroke& stroke)
{
  if (stroke.Closed.value_or(false))
  {
    throw InputError("cut: the stroke must be open (a stroke across the model)");
  }
  if (SelfIntersects(stroke.Points, false))
  {
    throw InputError("cut: the stroke crosses itself");
  }
  const Mask2 region = LeftOfStroke(grid, stroke);
  return ApplyScreenRegion(grid, stroke.Camera, region, 0, VoxelEmpty);
}

DeactivateGesture ReadDeactivateGesture(const Stroke& stroke)
{
  const EndCorner corner = DetectEndCorner(stroke.Points);
  if (!corner.Found || corner.Index < 1)
  {
    throw InputError(
      "deactivate: the stroke has no sharp corner at its end (its tail picks the side)");
  }
  DeactivateGesture gesture;
  gesture.Body.Camera = stroke.Camera;
  gesture.Body.Closed = false;
  gesture.Body.Points.assign(stroke.Points.begin(), stroke.Points.begin() + corner.Index + 1);
  // The body's direction arriving at the corner, over about 15 pixels.
  const Polyline2& body = gesture.Body.Points;
  const Point2& tip = body.back();
  Point2 back = body.front();
  for (std::size_t s = body.size() - 1; s-- > 0;)
  {
    back = body[s];
    if (std::hypot(tip[0] - back[0], tip[1] - back[1]) >= 15.0)
    {
      break;
    }
  }
  const double dx = tip[0] - back[0], dy = tip[1] - back[1];
  // Left of the direction (dx, dy) is (-dy, dx).
  gesture.LeftSide = -dy * corner.TailDirection[0] + dx * corner.TailDirection[1] > 0.0;
  return gesture;
}

std::size_t ApplyDeactivate(SketchGrid& grid, const Stroke& stroke)
{
  const DeactivateGesture gesture = ReadDeactivateGesture(stroke);
  if (SelfIntersects(gesture.Body.Points, false))
  {
    throw InputError("deactivate: the stroke crosses itself");
  }
  const Mask2 region = LeftOfStroke(grid, gesture.Body);
  return ApplyScreenRegion(grid, stroke.Camera, region, VoxelActive, VoxelDeactivated,
                           gesture.LeftSide);
}

std::size_t ApplyReactivate(SketchGrid& grid)
{
  // The new state follows from the old alone: every brick is Inside, and a wholly deactivated
  // brick comes back by one uniform diff.
  const auto back = [](std::uint8_t old) -> std::uint8_t {
    return old == VoxelDeactivated ? VoxelActive : old;
  };
  const int b = grid.BricksPerAxis();
  const auto classify = [&](const int* lo, const int*) {
    const int brick =
      ((lo[2] / SketchBrickSize) * b + lo[1] / SketchBrickSize) * b + lo[0] / SketchBrickSize;
    return grid.BrickStateCount(brick, VoxelDeactivated) > 0 ? BrickCover::Inside
                                                             : BrickCover::Outside;
  };
  return grid.ModifyBricks(
    grid.All(), classify,
    [&](int, int, int, std::uint8_t old) { return back(old); }, back, true);
}

Camera CameraFacingCut(const Stroke& stroke)
{
  const CameraFrame frame(stroke.Camera);
  Camera camera = stroke.Camera;
  if (stroke.Points.size() < 2)
  {
    return camera;
  }
  const Point2& a = stroke.Points.front();
  const Point2& b = stroke.Points.back();
  const double focal = frame.Depth(camera.FocalPoint);
  const Vec3 pa = frame.PointAtDepth(a[0], a[1], focal), pb = frame.PointAtDepth(b[0], b[1], focal);
  const Vec3 along = Normalized(Sub(pb, pa));
  // The cut plane holds `along` and the view direction. Left of the stroke (the removed side)
  // is along x view direction; the kept part's cut face faces it, so the eye goes there.
  const Vec3 removedSide = Normalized(Cross(along, frame.ViewDirection()));
  const double distance = Norm(Sub(camera.Position, camera.FocalPoint));
  camera.Position = Add(camera.FocalPoint, Scale(removedSide, distance));
  camera.ViewUp = std::abs(Dot(frame.Up(), removedSide)) < 0.99 ? frame.Up() : along;
  return camera;
}
}
