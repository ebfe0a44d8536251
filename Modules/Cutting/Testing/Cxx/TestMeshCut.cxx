// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Cuts: every piece closed and manifold, volumes adding up, caps right on sections with
// several loops (torus, U), nested and chained cuts, open cutting surfaces, bad input, and the
// shared bunny and pepper.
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
const double Pi = std::acos(-1.0);

/// The invariants of every cut: pieces closed, manifold, free of self-intersections once
/// rounded (checked when `selfIntersection`, slow for big meshes) and volumes adding up per
/// source to 1e-6.
void ExpectValidCut(const CutResult& cut, bool selfIntersection = true)
{
  std::vector<double> sums(cut.SourceVolumes.size(), 0.0);
  for (const CutPiece& piece : cut.Pieces)
  {
    EXPECT_TRUE(piece.Solid.IsClosedManifold());
    if (selfIntersection)
    {
      // Rounded to doubles (as a VTK pipeline passes it on), the piece is still a valid solid:
      // closed, manifold and free of self-intersections (CGAL's exact test on the doubles).
      EXPECT_NO_THROW(SolidMesh::FromIndexedMesh(piece.Solid.ToIndexedMesh(), "piece"));
    }
    EXPECT_GT(piece.Volume, 0.0);
    EXPECT_NEAR(piece.Volume, MeshVolume(piece.Solid.ToIndexedMesh()),
                1e-9 * std::abs(piece.Volume));
    sums[piece.Source] += piece.Volume;
  }
  for (std::size_t s = 0; s < sums.size(); ++s)
  {
    EXPECT_NEAR(sums[s], cut.SourceVolumes[s], 1e-6 * cut.SourceVolumes[s]) << "source " << s;
  }
}

CutResult CutByWorldLine(const std::vector<const SolidMesh*>& solids, const Camera& camera,
                         double x0, double y0, double x1, double y1)
{
  double bounds[6] = { 1, -1, 1, -1, 1, -1 };
  for (std::size_t i = 0; i < solids.size(); ++i)
  {
    const auto b = solids[i]->Bounds();
    for (int k = 0; k < 3; ++k)
    {
      bounds[2 * k] = i ? std::min(bounds[2 * k], b[2 * k]) : b[2 * k];
      bounds[2 * k + 1] = i ? std::max(bounds[2 * k + 1], b[2 * k + 1]) : b[2 * k + 1];
    }
  }
  return CutSolids(
    solids, SweptStrokeSurface(test::WorldLineStroke(camera, x0, y0, x1, y1), bounds), "stroke");
}

std::string CutError(const std::vector<const SolidMesh*>& solids, const IndexedMesh& surface)
{
  try
  {
    CutSolids(solids, surface, "stroke.json");
  }
  catch (const InputError& e)
  {
    return e.what();
  }
  return "";
}

TEST(MeshCut, CubeByAStrokeLeftAndRight)
{
  const SolidMesh cube = SolidMesh::FromIndexedMesh(test::Cube(1.0), "cube");
  const CutResult cut =
    CutByWorldLine({ &cube }, test::TopCamera({ 0, 0, 0 }, 2), -0.5, 0.3, 0.5, 0.3);
  ASSERT_EQ(cut.Pieces.size(), 2u);
  ExpectValidCut(cut);
  // Drawn left to right, the part above (+y) is on the stroke's left.
  EXPECT_EQ(cut.Pieces[0].Side, NegativeSide);
  EXPECT_NEAR(cut.Pieces[0].Volume, 2 * 2 * 0.7, 1e-12);
  EXPECT_GT(cut.Pieces[0].Solid.Bounds()[2], 0.29);
  EXPECT_EQ(cut.Pieces[1].Side, PositiveSide);
  EXPECT_NEAR(cut.Pieces[1].Volume, 2 * 2 * 1.3, 1e-12);
  for (const CutPiece& piece : cut.Pieces)
  {
    const IndexedMesh mesh = piece.Solid.ToIndexedMesh();
    EXPECT_EQ(test::CapComponents(mesh), 1);
    EXPECT_NEAR(test::CapArea(mesh), 4.0, 1e-12);
  }
}

TEST(MeshCut, TorusCutsGetEveryCap)
{
  const double R = 1.0, r = 0.35;
  const SolidMesh torus = SolidMesh::FromIndexedMesh(test::Torus(R, r, 96, 48), "torus");
  const double bounds[6] = { -1.4, 1.4, -1.4, 1.4, -0.4, 0.4 };
  // Through the hole: a top view, a stroke along the y axis (the plane x = 0.01).
  const Camera top = test::TopCamera({ 0, 0, 0 }, 2);
  const CutResult through = CutSolids(
    { &torus }, SweptStrokeSurface(test::WorldLineStroke(top, 0.01, -1, 0.01, 1), bounds));
  ASSERT_EQ(through.Pieces.size(), 2u);
  ExpectValidCut(through);
  for (const CutPiece& piece : through.Pieces)
  {
    const IndexedMesh mesh = piece.Solid.ToIndexedMesh();
    EXPECT_EQ(test::CapComponents(mesh), 2); // two discs
    EXPECT_NEAR(test::CapArea(mesh), 2 * Pi * r * r, 0.01 * 2 * Pi * r * r);
  }
  // Along the equator, seen from the side: each half's cap is one annulus (two loops).
  Camera side = top;
  side.Position = { 0, -20, 0 };
  side.ViewUp = { 0, 0, 1 };
  const CutResult equator =
    CutSolids({ &torus }, SweptStrokeSurface(test::WorldLineStroke(side, -1, 0, 1, 0), bounds));
  ASSERT_EQ(equator.Pieces.size(), 2u);
  ExpectValidCut(equator);
  for (const CutPiece& piece : equator.Pieces)
  {
    const IndexedMesh mesh = piece.Solid.ToIndexedMesh();
    EXPECT_EQ(test::CapComponents(mesh), 1);
    EXPECT_NEAR(test::CapArea(mesh), 4 * Pi * R * r, 0.01 * 4 * Pi * R * r);
  }
}

TEST(MeshCut, UShapeAcrossBothArms)
{
  const SolidMesh u = SolidMesh::FromIndexedMesh(test::UPrism(), "u");
  const CutResult cut =
    CutByWorldLine({ &u }, test::TopCamera({ 1.5, 1.5, 0 }, 3), 0.5, 2.0, 2.5, 2.0);
  ASSERT_EQ(cut.Pieces.size(), 3u);
  ExpectValidCut(cut);
  int tips = 0;
  for (const CutPiece& piece : cut.Pieces)
  {
    const IndexedMesh mesh = piece.Solid.ToIndexedMesh();
    if (piece.Side == NegativeSide) // the arms' tips, above the stroke
    {
      ++tips;
      EXPECT_NEAR(piece.Volume, 1.0, 1e-12);
      EXPECT_EQ(test::CapComponents(mesh), 1);
    }
    else
    {
      EXPECT_NEAR(piece.Volume, 5.0, 1e-12);
      EXPECT_EQ(test::CapComponents(mesh), 2);
      EXPECT_NEAR(test::CapArea(mesh), 2.0, 1e-12);
    }
  }
  EXPECT_EQ(tips, 2);
}

TEST(MeshCut, NestedModelsAreCutTogether)
{
  const SolidMesh white = SolidMesh::FromIndexedMesh(test::Sphere(1.0, 24, 32), "white");
  const SolidMesh yolk =
    SolidMesh::FromIndexedMesh(test::Sphere(0.45, 16, 24, { 0.1, 0.0, 0.0 }), "yolk");
  const SolidMesh apart =
    SolidMesh::FromIndexedMesh(test::Sphere(0.2, 8, 12, { 0.0, -0.7, 0.0 }), "seed");
  const CutResult cut = CutByWorldLine({ &white, &yolk, &apart }, test::TopCamera({ 0, 0, 0 }, 2),
                                       -0.3, -0.6, 0.6, 0.5);
  ExpectValidCut(cut);
  std::vector<int> perSource(3, 0);
  for (const CutPiece& piece : cut.Pieces)
  {
    ++perSource[piece.Source];
  }
  EXPECT_EQ(perSource[0], 2);
  EXPECT_EQ(perSource[1], 2);
  ASSERT_EQ(perSource[2], 1); // the stroke does not reach the seed
  EXPECT_EQ(cut.Pieces.back().Side, Uncut);
}

TEST(MeshCut, ChainedCutsKeepEarlierCaps)
{
  const SolidMesh sphere = SolidMesh::FromIndexedMesh(test::Sphere(1.0, 24, 32), "sphere");
  const Camera top = test::TopCamera({ 0, 0, 0 }, 2);
  const CutResult first = CutByWorldLine({ &sphere }, top, -0.8, 0.1, 0.8, 0.35);
  ASSERT_EQ(first.Pieces.size(), 2u);
  const CutPiece& piece = first.Pieces[1];
  const std::size_t caps = piece.Solid.NumberOfCapTriangles();
  ASSERT_GT(caps, 0u);
  // The piece, exact as it came out, cut again across the first cap.
  const CutResult second = CutByWorldLine({ &piece.Solid }, top, 0.2, -1.0, 0.3, 1.0);
  ASSERT_EQ(second.Pieces.size(), 2u);
  ExpectValidCut(second);
  EXPECT_NEAR(second.SourceVolumes[0], piece.Volume, 1e-12);
  for (const CutPiece& part : second.Pieces)
  {
    const IndexedMesh mesh = part.Solid.ToIndexedMesh();
    EXPECT_EQ(test::CapComponents(mesh), 1); // the old cap and the new one share an edge
  }
  // And once more, after a round trip through doubles (as a VTK pipeline passes it).
  const SolidMesh rounded =
    SolidMesh::FromIndexedMesh(second.Pieces[0].Solid.ToIndexedMesh(), "rounded");
  const CutResult third = CutByWorldLine({ &rounded }, top, -1.0, -0.2, 1.0, -0.1);
  ExpectValidCut(third);
  EXPECT_EQ(third.Pieces.size(), 2u);
}

TEST(MeshCut, ClosedStrokeCutsOutWhatItSurrounds)
{
  const SolidMesh cube = SolidMesh::FromIndexedMesh(test::Cube(1.0), "cube");
  const Camera top = test::TopCamera({ 0, 0, 0 }, 2);
  const CameraFrame frame(top);
  Stroke circle;
  circle.Camera = top;
  for (int k = 0; k < 64; ++k) // counter-clockwise: the inside is on the left
  {
    const double a = 2 * Pi * k / 64;
    const auto d = frame.Project({ 0.5 * std::cos(a), 0.5 * std::sin(a), 0 });
    circle.Points.push_back({ d[0], d[1] });
  }
  const double bounds[6] = { -1, 1, -1, 1, -1, 1 };
  const CutResult cut = CutSolids({ &cube }, SweptStrokeSurface(circle, bounds, { 0.0, 0.1 }));
  ASSERT_EQ(cut.Pieces.size(), 2u);
  ExpectValidCut(cut);
  EXPECT_EQ(cut.Pieces[0].Side, NegativeSide);
  const double prism = 2.0 * 64 / 2 * 0.25 * std::sin(2 * Pi / 64); // the 64-gon's area * 2
  EXPECT_NEAR(cut.Pieces[0].Volume, prism, 1e-9);
}

TEST(MeshCut, PerspectiveStrokeCutsAlongTheRays)
{
  const SolidMesh sphere = SolidMesh::FromIndexedMesh(test::Sphere(1.0, 24, 32), "sphere");
  Camera camera;
  camera.Position = { 0.5, 0.3, 6 };
  camera.FocalPoint = { 0, 0, 0 };
  camera.ViewAngle = 30;
  camera.WindowSize = { 640, 480 };
  Stroke stroke;
  stroke.Camera = camera;
  stroke.Points = { { 200, 100 }, { 300, 250 }, { 330, 400 } };
  const double bounds[6] = { -1, 1, -1, 1, -1, 1 };
  const CutResult cut = CutSolids({ &sphere }, SweptStrokeSurface(stroke, bounds));
  ASSERT_EQ(cut.Pieces.size(), 2u);
  ExpectValidCut(cut);
  // Every cap vertex projects onto the stroke's polyline on screen.
  const CameraFrame frame(camera);
  for (const CutPiece& piece : cut.Pieces)
  {
    const IndexedMesh mesh = piece.Solid.ToIndexedMesh();
    for (std::size_t t = 0; t < mesh.Triangles.size(); ++t)
    {
      if (mesh.Patches[t] != CapPatch)
      {
        continue;
      }
      const auto d = frame.Project(mesh.Points[mesh.Triangles[t][0]]);
      double best = 1e9;
      for (std::size_t k = 0; k + 1 < stroke.Points.size(); ++k)
      {
        const Point2 a = stroke.Points[k], b = stroke.Points[k + 1];
        const double abx = b[0] - a[0], aby = b[1] - a[1];
        const double s = std::max(
          0.0,
          std::min(1.0, ((d[0] - a[0]) * abx + (d[1] - a[1]) * aby) / (abx * abx + aby * aby)));
        best = std::min(best, std::hypot(d[0] - a[0] - s * abx, d[1] - a[1] - s * aby));
      }
      EXPECT_LT(best, 0.5); // resampling at 4 px moves the polyline by well under a pixel here
    }
  }
}

TEST(MeshCut, OpenSurfaceGivenAsAMesh)
{
  // A wavy sheet z = 0.3 sin(2x) over [-2, 2]^2, its normals up: a knife's path surface.
  IndexedMesh sheet;
  const int n = 40;
  for (int i = 0; i <= n; ++i)
  {
    for (int j = 0; j <= n; ++j)
    {
      const double x = -2 + 4.0 * i / n, y = -2 + 4.0 * j / n;
      sheet.Points.push_back({ x, y, 0.3 * std::sin(2 * x) });
    }
  }
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < n; ++j)
    {
      const int a = i * (n + 1) + j, b = a + n + 1;
      sheet.Triangles.push_back({ a, b, b + 1 });
      sheet.Triangles.push_back({ a, b + 1, a + 1 });
    }
  }
  const SolidMesh cube = SolidMesh::FromIndexedMesh(test::Cube(1.0), "cube");
  const CutResult cut = CutSolids({ &cube }, sheet, "knife path");
  ASSERT_EQ(cut.Pieces.size(), 2u);
  ExpectValidCut(cut);
  EXPECT_EQ(cut.Pieces[1].Side, PositiveSide);
  EXPECT_GT(cut.Pieces[1].Solid.Bounds()[5], 0.99); // above the sheet
  // Symmetric waves: both halves hold half the cube.
  EXPECT_NEAR(cut.Pieces[0].Volume, 4.0, 1e-3);

  // A sheet that ends inside the cube is refused.
  IndexedMesh shortSheet = sheet;
  for (Vec3& p : shortSheet.Points)
  {
    p[0] *= 0.3;
  }
  EXPECT_NE(CutError({ &cube }, shortSheet).find("ends"), std::string::npos)
    << CutError({ &cube }, shortSheet);
}

TEST(MeshCut, BadCutsGetOneLine)
{
  const SolidMesh cube = SolidMesh::FromIndexedMesh(test::Cube(1.0), "cube");
  const Camera top = test::TopCamera({ 0, 0, 0 }, 4);
  const double bounds[6] = { -1, 1, -1, 1, -1, 1 };
  const IndexedMesh missing = SweptStrokeSurface(test::WorldLineStroke(top, -3, 2, 3, 2.5), bounds);
  EXPECT_EQ(CutError({ &cube }, missing),
            "stroke.json misses the model: it crosses none of its surfaces");
  IndexedMesh folded = SweptStrokeSurface(test::WorldLineStroke(top, -3, 0, 3, 0.5), bounds);
  std::swap(folded.Triangles[0][1], folded.Triangles[0][2]);
  EXPECT_NE(
    CutError({ &cube }, folded).find("stroke.json: triangles are not consistently oriented"),
    std::string::npos);
  EXPECT_THROW(CutSolids({}, missing), InputError);
}

/// A shared mesh, closed (holes filled) when it has holes; skips when the data is absent.
bool LoadShared(const std::string& name, SolidMesh& solid, std::size_t& holes)
{
  const std::string path = FindDataFile(name);
  if (path.empty())
  {
    return false;
  }
  const IndexedMesh mesh = test::ReadPLY(path);
  holes = 0;
  IndexedMesh closed = mesh;
  try
  {
    solid = SolidMesh::FromIndexedMesh(mesh, name);
  }
  catch (const InputError&)
  {
    closed = CloseHoles(mesh, name, &holes);
    solid = SolidMesh::FromIndexedMesh(closed, name);
  }
  return true;
}

TEST(MeshCut, SharedBunnyAndPepper)
{
  struct Case
  {
    const char* Name;
    std::size_t Holes;
  };
  for (const Case& c : { Case{ "bunny.ply", 5 }, Case{ "pepper.ply", 0 } })
  {
    SolidMesh solid;
    std::size_t holes = 0;
    if (!LoadShared(c.Name, solid, holes))
    {
      GTEST_SKIP() << c.Name << " not found (../shared/data is absent)";
    }
    EXPECT_EQ(holes, c.Holes) << c.Name;
    const auto b = solid.Bounds();
    const Vec3 centre{ (b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2 };
    const double size = std::max(b[1] - b[0], b[3] - b[2]);
    const Camera top = test::TopCamera(centre, size);
    // A wavy stroke across the model: concave caps, several loops on the bunny's ears.
    const CameraFrame frame(top);
    Stroke stroke;
    stroke.Camera = top;
    for (int k = 0; k <= 40; ++k)
    {
      const double t = k / 40.0;
      const auto d =
        frame.Project({ b[0] + t * (b[1] - b[0]),
                        centre[1] + 0.15 * size * std::sin(6 * t) + 0.1 * size, centre[2] });
      stroke.Points.push_back({ d[0], d[1] });
    }
    const double bounds[6] = { b[0], b[1], b[2], b[3], b[4], b[5] };
    const CutResult cut = CutSolids({ &solid }, SweptStrokeSurface(stroke, bounds));
    EXPECT_GE(cut.Pieces.size(), 2u) << c.Name;
    ExpectValidCut(cut, /*selfIntersection=*/false);
    for (const CutPiece& piece : cut.Pieces)
    {
      EXPECT_GT(piece.Solid.NumberOfCapTriangles(), 0u) << c.Name;
    }
  }
}
}
