// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgKnifeFrame.h
 * @brief The knife's local frame, how gestures put and orient it, and the view's rotation.
 *
 * Owada, "Practical Volume Graphics", section 7.2, figure 7.4: the knife's x axis runs along
 * the handgrip and its y axis along the blade's motion; the blade is the line through the
 * knife's origin along x. A click on the model puts the knife there with x up the screen and y
 * along the view direction (figure 7.5); a press, a wait and a drag orient it (figure 7.6):
 * here the drag turns that frame like a trackball, about the screen axis perpendicular to the
 * drag, by KnifeFrameOptions::RadiansPerPixel per pixel of drag, so that a drag to the right
 * turns y from into the screen towards the screen's right. z = x × y completes the frame.
 */
#ifndef pvgKnifeFrame_h
#define pvgKnifeFrame_h

#include "PVGKnifeModule.h"
#include "pvgCamera.h"
#include "pvgSolidMesh.h" // pvg::IndexedMesh

#include <optional>

namespace pvg
{
struct PVGKNIFE_EXPORT KnifeFrame
{
  Vec3 Origin{ 0, 0, 0 }; ///< a point of the blade (where the knife was put)
  Vec3 X{ 1, 0, 0 };      ///< along the handgrip (and the blade's edge)
  Vec3 Y{ 0, 1, 0 };      ///< the direction the blade moves in
  Vec3 Z{ 0, 0, 1 };      ///< X × Y

  /// Knife coordinates (along X, Y, Z from Origin) of a world point, and back.
  Vec3 ToLocal(const Vec3& world) const;
  Vec3 ToWorld(double x, double y, double z) const;
};

struct KnifeFrameOptions
{
  /// Orientation drag: radians of turn per display pixel (a 150-pixel drag turns by 90 degrees).
  double RadiansPerPixel = 3.14159265358979323846 / 300.0;
};

/// Put by a click at `point`: X up the screen, Y along the view direction (figure 7.5).
PVGKNIFE_EXPORT KnifeFrame ClickFrame(const Camera& camera, const Vec3& point);

/// Put by a press at `point`, a wait and a drag of (dx, dy) display pixels: the click frame
/// turned about the screen axis perpendicular to the drag by |drag| * RadiansPerPixel.
PVGKNIFE_EXPORT KnifeFrame OrientedFrame(const Camera& camera, const Vec3& point, double dx,
                                         double dy,
                                         const KnifeFrameOptions& options = KnifeFrameOptions());

/// Rodrigues' rotation of `v` about the unit `axis` by `angle` radians.
PVGKNIFE_EXPORT Vec3 Rotate(const Vec3& v, const Vec3& axis, double angle);

/**
 * The view turned by a right drag of (dx, dy) pixels the way VTK's trackball camera style
 * turns it (vtkInteractorStyleTrackballCamera::Rotate with its motion factor 10): azimuth
 * -200 dx / width degrees about the view up through the focal point, then elevation
 * -200 dy / height degrees, then view up made orthogonal to the view direction.
 */
PVGKNIFE_EXPORT Camera RotateView(const Camera& camera, double dx, double dy);

/// Where the ray through a display point first meets the mesh (nearest to the camera).
PVGKNIFE_EXPORT std::optional<Vec3> PickMesh(const IndexedMesh& mesh, const Camera& camera,
                                             double displayX, double displayY);

/// Display pixels per world unit of motion along `direction` (unit) at `point`, as a 2D
/// vector on screen; zero when the direction runs along the viewing ray.
PVGKNIFE_EXPORT std::array<double, 2> ScreenVector(const Camera& camera, const Vec3& point,
                                                   const Vec3& direction);

/// World units the knife moves along `direction` for a mouse motion of (dx, dy) pixels: the
/// motion's component along the direction's screen image, divided by that image's length;
/// zero when that image is foreshortened below a thousandth of a direction across the screen
/// (the direction runs along the viewing ray: the knife must be turned into view first).
PVGKNIFE_EXPORT double MotionAlong(const Camera& camera, const Vec3& point, const Vec3& direction,
                                   double dx, double dy);
}

#endif
