// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Gestures for knife scripts (clicks, drags, waits, as a hand makes them), the scenarios the
// tests and Data/Knife share (a sphere peeled, sliced and flapped; the pepper peeled), and
// measurements of knife cuts (the removed layer's thickness seen along the knife's x).
#ifndef pvgKnifeTestSupport_h
#define pvgKnifeTestSupport_h

#include "pvgKnifeFrame.h"
#include "pvgKnifeScript.h"
#include "pvgSolidMesh.h"
#include "pvgStrokeGeometry.h"

#include <string>

namespace pvg
{
namespace test
{
/// Appends gestures to a script, with time running on by Step seconds per event.
class Gestures
{
public:
  explicit Gestures(const Camera& camera) { this->Script.Camera = camera; }
  double Step = 0.02;
  void Click(double x, double y);
  /// Press, moves every `pixels` along the line, release; `hold` seconds still before moving.
  void Drag(KnifeButton button, double x0, double y0, double x1, double y1, double pixels = 4.0,
            double hold = 0.0);
  /// Press, moves to (x1, y1), a pause of `pause` seconds, moves on to (x2, y2), release.
  void DragPauseDrag(double x0, double y0, double x1, double y1, double x2, double y2, double pause,
                     double pixels = 4.0);
  void Wait(double seconds) { this->Time += seconds; }
  KnifeScript Script;
  double Time = 0.0;

private:
  void Add(KnifeEventType type, KnifeButton button, double x, double y);
};

/// The sphere of the scenarios: radius 1 at the origin, 48 rings, 96 segments.
IndexedMesh ScenarioSphere();
/// A parallel camera looking down -z at the origin, 1.5 world units half height, 600 x 600.
Camera ScenarioCamera();
/// Display position of a world point seen by a camera.
Point2 Display(const Camera& camera, const Vec3& world);

/**
 * Skin peel of the sphere: a click on its front at (px, py) with px = 0.75 - r and
 * px^2 + py^2 = 0.75^2, so that the blade lies r under the sphere's outline seen along the
 * knife's x (the view's up); a right drag turns the view by 90 degrees so that the blade's
 * motion runs to the right; a left drag moves it `length` world units.
 */
KnifeScript SpherePeelScript(double r, double length);
/// Normal mode: a click at (0.4, 0.6) on the front, the view turned, a drag through.
KnifeScript SphereSliceScript();
/// As the slice, but the drag stops after 0.8, pauses `pause` seconds, and moves `motion`
/// world units more along +y (negative: against it) before the release.
KnifeScript SphereFlapScript(double pause, double motion);

/**
 * Normal mode on any model seen by a parallel `camera` looking down -z with view up +y (as
 * pvg::test::TopCamera): a click on the model at the display position of `front`, the view
 * turned by 90 degrees about its up, a drag of `length` world units; with `pause` > 0 the drag
 * stops after `stopAt`, pauses and moves `motion` more (the snick and the flap).
 */
KnifeScript ViewSliceScript(const Camera& camera, const Vec3& front, double length,
                            double pause = 0.0, double motion = 0.0, double stopAt = -1.0);

/// An ellipsoid of semi-axes (ax, ay, az) at the origin (the unit sphere of 48 rings and 96
/// segments scaled): the kiwi's skin, flesh and core in Data/Knife.
IndexedMesh KiwiEllipsoid(double ax, double ay, double az);

/// The shared pepper (../shared/data/pepper.ply), holes closed if it has any; empty if absent.
IndexedMesh LoadPepper();
/**
 * A skin peel of the pepper: a front camera over its bounds, a click found by scanning its
 * image for the pixel whose knife lies nearest `fraction` of the foreground's height under the
 * outline in skin-peel mode, the view turned, a drag of `length` (fraction of the size).
 */
KnifeScript PepperPeelScript(const IndexedMesh& pepper, double fraction = 0.05,
                             double length = 0.5);

/// Whether the line along the frame's x through knife coordinates (y, z) meets the mesh.
bool LineMeetsMesh(const IndexedMesh& mesh, const KnifeFrame& frame, double y, double z);
/**
 * Thickness of `piece` seen along the frame's x, from the path point p outwards along the
 * unit n (knife y-z): the largest offset up to `reach` at which the line still meets it,
 * to reach / 200.
 */
double LayerThickness(const IndexedMesh& piece, const KnifeFrame& frame, const Point2& p,
                      const Point2& n, double reach);
/// Volume over surface area: a mean thickness (a slab of thickness t gives about t / 2).
double VolumeOverArea(const IndexedMesh& mesh);
}
}

#endif
