// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Smooth shading of the sketch model's surface (issue 15): no voxel terraces in the normals
// or the vertices of a created sphere, while staying within one voxel of the model.
#include "pvgSketchModel.h"
#include "pvgSketchStrokes.h"
#include "pvgSketchSurface.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

using namespace pvg::sketchtest;

namespace
{
struct SphereErrors
{
  double RadialMax = 0.0; ///< largest |r - R| of a vertex, in voxels
  double NormalRms = 0.0; ///< degrees between the vertex normals and the radial direction
  double NormalMax = 0.0;
  double FacetRms = 0.0;     ///< degrees between the triangles' own normals and the radial one
  double RadialRipple = 0.0; ///< RMS of r - mean r, in voxels: the terraces in the geometry
};

SphereErrors Measure(vtkPolyData* mesh, double radius, double voxel)
{
  SphereErrors e;
  vtkDataArray* normals = mesh->GetPointData()->GetNormals();
  EXPECT_NE(normals, nullptr);
  if (!normals)
  {
    return e;
  }
  const vtkIdType n = mesh->GetNumberOfPoints();
  double sum2 = 0.0, mean = 0.0, ripple = 0.0;
  std::vector<double> r(static_cast<std::size_t>(n), 0.0);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3], q[3];
    mesh->GetPoint(i, p);
    normals->GetTuple(i, q);
    r[i] = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    e.RadialMax = std::max(e.RadialMax, std::abs(r[i] - radius) / voxel);
    const double c = (p[0] * q[0] + p[1] * q[1] + p[2] * q[2]) / r[i];
    const double a = std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / M_PI;
    sum2 += a * a;
    e.NormalMax = std::max(e.NormalMax, a);
    mean += r[i];
  }
  e.NormalRms = std::sqrt(sum2 / double(n));
  mean /= double(n);
  for (double ri : r)
  {
    ripple += (ri - mean) * (ri - mean);
  }
  e.RadialRipple = std::sqrt(ripple / double(n)) / voxel;
  double facet2 = 0.0;
  vtkIdType count = 0, size;
  const vtkIdType* ids;
  vtkCellArray* polys = mesh->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(size, ids);)
  {
    double a[3], b[3], c[3];
    mesh->GetPoint(ids[0], a);
    mesh->GetPoint(ids[1], b);
    mesh->GetPoint(ids[2], c);
    const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] },
                 v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    double f[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                    u[0] * v[1] - u[1] * v[0] };
    const double fn = std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
    const double m[3] = { (a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3,
                          (a[2] + b[2] + c[2]) / 3 };
    const double mn = std::sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
    if (fn <= 0.0)
    {
      continue;
    }
    const double cosine = std::abs(f[0] * m[0] + f[1] * m[1] + f[2] * m[2]) / (fn * mn);
    const double angle = std::acos(std::clamp(cosine, -1.0, 1.0)) * 180.0 / M_PI;
    facet2 += angle * angle;
    ++count;
  }
  e.FacetRms = std::sqrt(facet2 / double(std::max<vtkIdType>(count, 1)));
  return e;
}
}

TEST(SketchShading, CreatedSphereIsSmoothWithinOneVoxel)
{
  // A ball from a circle of radius 0.6 at the default 256^3.
  pvg::SketchModel model(256);
  model.Create({ Circle(Front(), { 0, 0, 0 }, 0.6) });
  const double voxel = model.Grid().Spacing();
  const SphereErrors smooth = Measure(model.Surface(), 0.6, voxel);

  pvg::SketchGrid& grid = model.Grid();
  pvg::SketchSurface plain;
  plain.SetSmooth(false);
  plain.Update(grid, {});
  const SphereErrors terraced = Measure(plain.Mesh(), 0.6, voxel);

  std::cout << "smooth: normals " << smooth.NormalRms << " deg RMS (max " << smooth.NormalMax
            << "), facets " << smooth.FacetRms << " deg, ripple " << smooth.RadialRipple
            << " voxels, |r - R| <= " << smooth.RadialMax << "\nplain: normals "
            << terraced.NormalRms << " deg RMS (max " << terraced.NormalMax << "), facets "
            << terraced.FacetRms << " deg, ripple " << terraced.RadialRipple
            << " voxels, |r - R| <= " << terraced.RadialMax << "\n";
  // Within one voxel of the model (the ball's voxels lie within half a voxel of the sphere).
  EXPECT_LT(smooth.RadialMax, 1.0);
  // The normals follow the sphere, not the voxel steps.
  EXPECT_LT(smooth.NormalRms, 3.0);
  EXPECT_LT(smooth.NormalMax, 15.0);
  EXPECT_LT(smooth.NormalRms, 0.5 * terraced.NormalRms);
  // And the geometry itself: fewer terraces than the once-blurred level set.
  EXPECT_LT(smooth.FacetRms, terraced.FacetRms);
  EXPECT_LT(smooth.RadialRipple, terraced.RadialRipple);
}

TEST(SketchShading, DisplayPiecesFollowTheChangedBricks)
{
  // The display gets the bricks' pieces as they are: the same triangles as the merged mesh,
  // and after a small edit only the blocks of the bricks it changed are rebuilt.
  pvg::SketchModel model(128);
  model.Create({ Circle(Front(), { 0, 0, 0 }, 0.8) });
  vtkMultiBlockDataSet* pieces = model.SurfacePieces();
  const unsigned blocks = pieces->GetNumberOfBlocks();
  EXPECT_EQ(blocks, unsigned(model.Grid().BrickCount()));
  vtkIdType triangles = 0, withSurface = 0;
  for (unsigned b = 0; b < blocks; ++b)
  {
    if (auto* piece = vtkPolyData::SafeDownCast(pieces->GetBlock(b)))
    {
      triangles += piece->GetNumberOfPolys();
      ++withSurface;
      EXPECT_NE(piece->GetPointData()->GetNormals(), nullptr);
    }
  }
  EXPECT_EQ(triangles, model.Surface()->GetNumberOfPolys());
  EXPECT_GT(withSurface, 100);

  // A cut trimming the +x cap: the blocks of the bricks it changed are rebuilt, no others.
  model.Cut(Project(Front(), { { 0.7, 1.1, 0 }, { 0.7, -1.1, 0 } }, false));
  const std::size_t dirty = model.UpdateSurfaces();
  pieces = model.SurfacePieces();
  EXPECT_GT(model.LastPiecesRebuilt(), 0u);
  EXPECT_LE(model.LastPiecesRebuilt(), dirty);
  EXPECT_LT(model.LastPiecesRebuilt() * 5, std::size_t(withSurface))
    << "a small edit rebuilds few blocks";
  vtkIdType after = 0;
  for (unsigned b = 0; b < pieces->GetNumberOfBlocks(); ++b)
  {
    if (auto* piece = vtkPolyData::SafeDownCast(pieces->GetBlock(b)))
    {
      after += piece->GetNumberOfPolys();
    }
  }
  EXPECT_EQ(after, model.Surface()->GetNumberOfPolys());
  EXPECT_LT(after, triangles);
}
