// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgCamera.h
 * @brief The camera a view was rendered with, and the rays through its pixels.
 *
 * A pvg::Camera holds what vtkCamera holds plus the window size in pixels, so that a stroke
 * drawn in display pixels of a rendered image can be turned back into rays in world
 * coordinates anywhere (see the camera JSON in Documentation/formats.md).
 */
#ifndef pvgCamera_h
#define pvgCamera_h

#include "PVGCoreModule.h"

#include <array>
#include <string>

class vtkCamera;

namespace pvg
{
using Vec3 = std::array<double, 3>;

/// The largest window side a camera may name, in pixels. An 8K display (7680 x 4320) fits;
/// one frame of 8192 x 8192 RGBA is 256 MB, so rendering stays well within memory, while
/// larger windows exceed what an X server and Mesa's llvmpipe reliably create.
constexpr int MaximumWindowSize = 8192;

struct PVGCORE_EXPORT Camera
{
  Vec3 Position{ 0.0, 0.0, 1.0 };
  Vec3 FocalPoint{ 0.0, 0.0, 0.0 };
  Vec3 ViewUp{ 0.0, 1.0, 0.0 };
  double ViewAngle = 30.0; ///< vertical, in degrees (VTK's default)
  bool ParallelProjection = false;
  double ParallelScale = 1.0; ///< half the view's height in world units
  std::array<double, 2> ClippingRange{ 0.01, 1000.01 };
  std::array<int, 2> WindowSize{ 800, 600 };

  /// Throws pvg::InputError naming the first invalid field (zero view direction, view up
  /// parallel to it, non-positive window size, angle outside (0, 180), ...).
  void Validate() const;
};

/// Finds the first invalid field of a camera: returns false and sets `field` (its JSON name,
/// e.g. "view_up") and `problem` (e.g. "is parallel to the view direction"); true if valid.
PVGCORE_EXPORT bool CheckCamera(const Camera& camera, std::string& field, std::string& problem);

/// Sets a vtkCamera from a pvg::Camera (window size is the caller's business).
PVGCORE_EXPORT void ApplyCamera(const Camera& camera, vtkCamera* target);

/// Reads a vtkCamera and the size of the window it renders into.
PVGCORE_EXPORT Camera CameraFromVTK(vtkCamera* source, int width, int height);

/// A ray in world coordinates: Origin + t * Direction.
struct Ray
{
  Vec3 Origin;
  Vec3 Direction; ///< unit length
};

/**
 * The orthonormal frame of a camera, and the mapping from display pixels (VTK display
 * coordinates, origin bottom-left) to rays, for perspective and parallel projection.
 */
class PVGCORE_EXPORT CameraFrame
{
public:
  /// Throws pvg::InputError if the camera is invalid.
  explicit CameraFrame(const Camera& camera);

  const Vec3& Eye() const { return this->EyePosition; }
  const Vec3& ViewDirection() const { return this->Forward; }
  const Vec3& Right() const { return this->RightAxis; }
  const Vec3& Up() const { return this->UpAxis; }
  bool IsParallel() const { return this->Parallel; }

  /// The ray through a display point. For a perspective camera it starts at the eye; for a
  /// parallel camera it starts on the plane through the eye perpendicular to the view.
  Ray RayThrough(double displayX, double displayY) const;

  /// Depth of a world point along the view direction, measured from the eye.
  double Depth(const Vec3& world) const;

  /// The point of a display position at a given depth along the view direction.
  Vec3 PointAtDepth(double displayX, double displayY, double depth) const;

  /// World units per display pixel at a given depth (constant for parallel projection).
  double WorldPerPixel(double depth) const;

  /// Projects a world point to display coordinates.
  std::array<double, 2> Project(const Vec3& world) const;
  /// Projects a point given in camera coordinates: along Right(), Up(), and depth along the
  /// view from the eye. Lets callers walk a grid row incrementally (coordinates are linear).
  std::array<double, 2> ProjectCameraCoordinates(double right, double up, double depth) const;

private:
  Vec3 EyePosition;
  Vec3 Forward;
  Vec3 RightAxis;
  Vec3 UpAxis;
  bool Parallel;
  double HalfHeightPerDepth; ///< tan(view angle / 2), perspective
  double HalfHeight;         ///< parallel scale, parallel
  double Width;
  double Height;
};

// Small vector helpers used across the cores.
inline Vec3 Add(const Vec3& a, const Vec3& b)
{
  return { a[0] + b[0], a[1] + b[1], a[2] + b[2] };
}
inline Vec3 Sub(const Vec3& a, const Vec3& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}
inline Vec3 Scale(const Vec3& a, double s)
{
  return { a[0] * s, a[1] * s, a[2] * s };
}
inline double Dot(const Vec3& a, const Vec3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
inline Vec3 Cross(const Vec3& a, const Vec3& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}
PVGCORE_EXPORT double Norm(const Vec3& a);
/// Unit vector along a; returns a unchanged when its length is zero.
PVGCORE_EXPORT Vec3 Normalized(const Vec3& a);
}

#endif
