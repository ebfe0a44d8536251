// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Closed test meshes made here (cube, UV sphere, torus, U-shaped prism), cameras and strokes,
// and measurements of cut pieces, for the PVG::Cutting tests and benchmark.
#ifndef pvgCuttingTestMeshes_h
#define pvgCuttingTestMeshes_h

#include "pvgSolidMesh.h"
#include "pvgStrokeGeometry.h"

#include <string>

namespace pvg
{
namespace test
{
IndexedMesh Cube(double half, const Vec3& centre = { 0, 0, 0 });
/// Latitude-longitude sphere: `rings` bands, `segments` around.
IndexedMesh Sphere(double radius, int rings, int segments, const Vec3& centre = { 0, 0, 0 });
/// Torus about the z axis: tube radius r around a circle of radius R.
IndexedMesh Torus(double R, double r, int around, int tube);
/// The U of the tests: the polygon (0,0) (3,0) (3,3) (2,3) (2,1) (1,1) (1,3) (0,3) from z=0 to 1.
IndexedMesh UPrism();
/// A parallel camera looking down -z at `centre`, `scale` world units half height, 600x600.
Camera TopCamera(const Vec3& centre, double scale);
/// The stroke from world (x0, y0) to (x1, y1) on the plane z = 0, seen by `camera`, n points.
Stroke WorldLineStroke(const Camera& camera, double x0, double y0, double x1, double y1,
                       int n = 20);
/// Reads a PLY file's triangles; empty mesh when the file cannot be read.
IndexedMesh ReadPLY(const std::string& path);

/// Connected groups of cap triangles (by shared edges) of a mesh.
int CapComponents(const IndexedMesh& mesh);
/// Total area of the cap triangles.
double CapArea(const IndexedMesh& mesh);
}
}

#endif
