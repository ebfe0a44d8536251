// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// SolidMesh validation (closed, manifold, oriented, no self-intersection), hole closing, and
// the swept stroke surface.
#include "pvgCuttingTestMeshes.h"
#include "pvgDataLocator.h"
#include "pvgError.h"
#include "pvgMeshCut.h"
#include "pvgSolidMesh.h"
#include "pvgStrokeCutSurface.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
using namespace pvg;

std::string ErrorOf(const IndexedMesh& mesh)
{
  try
  {
    SolidMesh::FromIndexedMesh(mesh, "m.ply");
  }
  catch (const InputError& e)
  {
    return e.what();
  }
  return "";
}

TEST(SolidMesh, CubeIsValidAndKeepsItsVolume)
{
  const SolidMesh cube = SolidMesh::FromIndexedMesh(test::Cube(1.0), "cube");
  EXPECT_TRUE(cube.IsClosedManifold());
  EXPECT_FALSE(cube.SelfIntersects());
  EXPECT_EQ(cube.NumberOfTriangles(), 12u);
  EXPECT_NEAR(cube.Volume(), 8.0, 1e-12);
  EXPECT_EQ(cube.NumberOfCapTriangles(), 0u);
}

TEST(SolidMesh, InwardMeshIsTurnedOutward)
{
  IndexedMesh inward = test::Cube(1.0);
  for (auto& t : inward.Triangles)
  {
    std::swap(t[1], t[2]);
  }
  EXPECT_LT(MeshVolume(inward), 0.0);
  EXPECT_NEAR(SolidMesh::FromIndexedMesh(inward, "cube").Volume(), 8.0, 1e-12);
}

TEST(SolidMesh, DuplicatedPointsAreMerged)
{
  // Every triangle with its own three points, as STL files store them.
  const IndexedMesh shared = test::Sphere(1.0, 8, 12);
  IndexedMesh soup;
  for (const auto& t : shared.Triangles)
  {
    const int base = static_cast<int>(soup.Points.size());
    for (int k = 0; k < 3; ++k)
    {
      soup.Points.push_back(shared.Points[t[k]]);
    }
    soup.Triangles.push_back({ base, base + 1, base + 2 });
  }
  const SolidMesh solid = SolidMesh::FromIndexedMesh(soup, "soup");
  EXPECT_EQ(solid.NumberOfVertices(), shared.Points.size());
  EXPECT_NEAR(solid.Volume(), MeshVolume(shared), 1e-12);
}

TEST(SolidMesh, BadMeshesGetOneLine)
{
  IndexedMesh open = test::Cube(1.0);
  open.Triangles.pop_back();
  EXPECT_NE(ErrorOf(open).find("m.ply: the mesh is not closed: 3 boundary edge"), std::string::npos)
    << ErrorOf(open);

  IndexedMesh flipped = test::Cube(1.0);
  std::swap(flipped.Triangles[0][1], flipped.Triangles[0][2]);
  EXPECT_NE(ErrorOf(flipped).find("not consistently oriented"), std::string::npos);

  // A fin: a third triangle on an edge of the cube.
  IndexedMesh fin = test::Cube(1.0);
  fin.Points.push_back({ 0.0, -3.0, -1.0 });
  fin.Triangles.push_back({ 0, 1, 8 });
  EXPECT_NE(ErrorOf(fin).find("not manifold"), std::string::npos) << ErrorOf(fin);

  // Two cubes sharing one corner: each edge is fine, the vertex is not.
  IndexedMesh bowtie = test::Cube(1.0);
  IndexedMesh other = test::Cube(1.0, { 2.0, 2.0, 2.0 });
  for (auto& t : other.Triangles)
  {
    bowtie.Triangles.push_back({ t[0] + 8, t[1] + 8, t[2] + 8 });
  }
  bowtie.Points.insert(bowtie.Points.end(), other.Points.begin(), other.Points.end());
  EXPECT_NE(ErrorOf(bowtie).find("not manifold: two fans"), std::string::npos) << ErrorOf(bowtie);

  // Two overlapping cubes in one mesh.
  IndexedMesh overlap = test::Cube(1.0);
  IndexedMesh shifted = test::Cube(1.0, { 0.5, 0.5, 0.5 });
  for (auto& t : shifted.Triangles)
  {
    overlap.Triangles.push_back({ t[0] + 8, t[1] + 8, t[2] + 8 });
  }
  overlap.Points.insert(overlap.Points.end(), shifted.Points.begin(), shifted.Points.end());
  EXPECT_EQ(ErrorOf(overlap), "m.ply: the mesh intersects itself");

  IndexedMesh degenerate = test::Cube(1.0);
  degenerate.Triangles[0] = { 0, 0, 2 };
  EXPECT_NE(ErrorOf(degenerate).find("degenerate"), std::string::npos);

  IndexedMesh outOfRange = test::Cube(1.0);
  outOfRange.Triangles[3][1] = 42;
  EXPECT_EQ(ErrorOf(outOfRange), "m.ply: triangle 3 refers to point 42 of 8");

  EXPECT_EQ(ErrorOf(IndexedMesh()), "m.ply: the mesh has no triangles");
  for (const std::string& message : { ErrorOf(open), ErrorOf(fin), ErrorOf(overlap) })
  {
    EXPECT_EQ(message.find('\n'), std::string::npos);
  }
}

TEST(SolidMesh, CloseHolesFillsAnOpenSphere)
{
  IndexedMesh sphere = test::Sphere(1.0, 16, 24);
  const double volume = MeshVolume(sphere);
  // Two holes: the north cap's fan and a band triangle pair.
  sphere.Triangles.erase(sphere.Triangles.begin(), sphere.Triangles.begin() + 1);
  sphere.Triangles.erase(sphere.Triangles.begin() + 200, sphere.Triangles.begin() + 202);
  EXPECT_FALSE(ErrorOf(sphere).empty());
  std::size_t holes = 0;
  const IndexedMesh closed = CloseHoles(sphere, "sphere", &holes);
  EXPECT_EQ(holes, 2u);
  const SolidMesh solid = SolidMesh::FromIndexedMesh(closed, "sphere");
  EXPECT_TRUE(solid.IsClosedManifold());
  EXPECT_NEAR(solid.Volume(), volume, 1e-3 * volume);
}

TEST(SweptStrokeSurface, FacesTheRightOfTheStrokeAndCoversTheBox)
{
  const Camera camera = test::TopCamera({ 0, 0, 0 }, 2.0);
  const Stroke stroke = test::WorldLineStroke(camera, -0.5, 0.2, 0.5, 0.2);
  const double bounds[6] = { -1, 1, -1, 1, -1, 1 };
  const IndexedMesh surface = SweptStrokeSurface(stroke, bounds);
  ASSERT_GE(surface.Triangles.size(), 2u);
  double xmin = 1e9, xmax = -1e9, zmin = 1e9, zmax = -1e9;
  for (const Vec3& p : surface.Points)
  {
    EXPECT_NEAR(p[1], 0.2, 1e-9); // a horizontal stroke on a top view: the plane y = 0.2
    xmin = std::min(xmin, p[0]);
    xmax = std::max(xmax, p[0]);
    zmin = std::min(zmin, p[2]);
    zmax = std::max(zmax, p[2]);
  }
  EXPECT_LT(xmin, -1.0); // extended past the box
  EXPECT_GT(xmax, 1.0);
  EXPECT_LT(zmin, -1.0);
  EXPECT_GT(zmax, 1.0);
  for (const auto& t : surface.Triangles)
  {
    const Vec3 n = Cross(Sub(surface.Points[t[1]], surface.Points[t[0]]),
                         Sub(surface.Points[t[2]], surface.Points[t[0]]));
    EXPECT_LT(n[1], 0.0); // moving right (+x), the right-hand side is -y
  }
}

TEST(SweptStrokeSurface, BadStrokesGetOneLine)
{
  const Camera camera = test::TopCamera({ 0, 0, 0 }, 2.0);
  const double bounds[6] = { -1, 1, -1, 1, -1, 1 };
  Stroke single;
  single.Camera = camera;
  single.Points = { { 300, 300 }, { 300, 300 } };
  EXPECT_THROW(SweptStrokeSurface(single, bounds), InputError);
  Stroke crossing;
  crossing.Camera = camera;
  crossing.Closed = false;
  crossing.Points = { { 100, 100 }, { 500, 500 }, { 500, 100 }, { 100, 500 } };
  try
  {
    SweptStrokeSurface(crossing, bounds);
    ADD_FAILURE() << "a crossing stroke was accepted";
  }
  catch (const InputError& e)
  {
    EXPECT_STREQ(e.what(), "stroke: it crosses itself; a cutting stroke must not");
  }
}
}
