// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgSketchStrokes.h
 * @brief Strokes and scripts for the sketch modeler's tests, benchmarks and example scripts.
 *
 * Strokes are made in world coordinates and projected through their cameras, as a person
 * would draw them over the views the scenarios of the dissertation's chapter 3 show.
 */
#ifndef pvgSketchStrokes_h
#define pvgSketchStrokes_h

#include "pvgCamera.h"
#include "pvgSketchScript.h"
#include "pvgStrokeGeometry.h"

#include <vector>

namespace pvg
{
namespace sketchtest
{
/// A parallel camera 5 units from the origin along `eye`, showing [-1.2, 1.2] vertically in a
/// 600 x 600 window (250 pixels per world unit).
Camera ViewFrom(const Vec3& eye, const Vec3& up = { 0.0, 1.0, 0.0 }, bool perspective = false);
/// The same camera looking along -z (from +z).
Camera Front();
/// Looking along -x (from +x).
Camera Side();

/// A stroke through world points projected by a camera.
Stroke Project(const Camera& camera, const std::vector<Vec3>& points, bool closed);
/// A circle of `radius` about `centre` in the plane facing the camera (counter-clockwise).
Stroke Circle(const Camera& camera, const Vec3& centre, double radius, int points = 96);
/// An ellipse with semi-axes along the camera's right and up.
Stroke Ellipse(const Camera& camera, const Vec3& centre, double right, double up, int points = 96);

/// Scenarios (the acceptance cases of the sketch modeling issue).
SketchScript TorusScript(int size = 256, bool perspective = false);
/// A ball of `radius` from a circle, its +x half deactivated by a stroke down the middle that
/// ends in a 64 px tail turning by `cornerDegrees`, a loop extrusion on the cut face, reactivate.
SketchScript HollowSphereScript(int size = 256, double radius = 0.6, double cornerDegrees = 90.0);
SketchScript TubeScript(int size = 256);
SketchScript ExtrudeScript(int size = 256, bool dig = false, double depth = 0.35,
                           bool pierce = false);
SketchScript CutScript(int size = 256);
}
}

#endif
