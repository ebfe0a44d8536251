// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Textured cross-sections (section 7.2): the caps' refinement keeps the pieces closed with
// their volumes; cap colours are the transfer function of the trilinearly sampled volume
// (a linear ramp, for which trilinear sampling is exact, through the grey ramp preset, whose
// colour is the value's fraction of the range); the surface keeps its own colour.
#include "pvgCuttingTestMeshes.h"
#include "pvgError.h"
#include "pvgKnifeCapTexture.h"
#include "pvgKnifePieces.h"
#include "pvgKnifeSession.h"
#include "pvgKnifeTestSupport.h"
#include "pvgKnifeVolumeColours.h"
#include "pvgMeshCut.h"

#include "vtkCellData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
using namespace pvg;

double Ramp(const Vec3& p)
{
  return 100.0 + 40.0 * p[0] + 10.0 * p[1] - 5.0 * p[2];
}

/// The ramp sampled on a grid over [-1.25, 1.25]^3 (spacing 0.05).
vtkSmartPointer<vtkImageData> RampVolume()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(51, 51, 51);
  image->SetOrigin(-1.25, -1.25, -1.25);
  image->SetSpacing(0.05, 0.05, 0.05);
  vtkNew<vtkFloatArray> values;
  values->SetNumberOfTuples(image->GetNumberOfPoints());
  for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
  {
    double p[3];
    image->GetPoint(i, p);
    values->SetValue(i, static_cast<float>(Ramp({ p[0], p[1], p[2] })));
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

double LongestCapEdge(const IndexedMesh& mesh)
{
  double longest = 0.0;
  for (std::size_t t = 0; t < mesh.Triangles.size(); ++t)
  {
    if (mesh.Patches[t] != CapPatch)
    {
      continue;
    }
    for (int e = 0; e < 3; ++e)
    {
      const Vec3& a = mesh.Points[mesh.Triangles[t][e]];
      const Vec3& b = mesh.Points[mesh.Triangles[t][(e + 1) % 3]];
      longest = std::max(longest, std::sqrt((a[0] - b[0]) * (a[0] - b[0]) +
                                            (a[1] - b[1]) * (a[1] - b[1]) +
                                            (a[2] - b[2]) * (a[2] - b[2])));
    }
  }
  return longest;
}

KnifeOutcome SlicedSphere()
{
  const SolidMesh sphere = SolidMesh::FromIndexedMesh(test::ScenarioSphere(), "sphere");
  return ReplayKnifeScript(sphere, test::SphereSliceScript(), "slice");
}

TEST(KnifeCapTexture, RefinementKeepsPiecesClosedWithTheirVolumes)
{
  const KnifeOutcome outcome = SlicedSphere();
  ASSERT_EQ(outcome.Pieces.size(), 2u);
  for (const KnifePiece& piece : outcome.Pieces)
  {
    IndexedMesh refined = piece.Mesh;
    const double before = LongestCapEdge(refined);
    ASSERT_GT(before, 0.2); // the exact cut's cap: long chords without inner vertices
    std::vector<int> origin;
    const int passes = RefineCaps(refined, 0.05, 4000000, &origin);
    EXPECT_GE(passes, 4);
    EXPECT_LE(LongestCapEdge(refined), 0.05);
    EXPECT_GT(refined.Triangles.size(), piece.Mesh.Triangles.size() + 500);
    ASSERT_EQ(origin.size(), refined.Triangles.size());
    for (std::size_t t = 0; t < origin.size(); ++t)
    {
      ASSERT_EQ(refined.Patches[t], piece.Mesh.Patches[origin[t]]);
    }
    // Still a closed, manifold solid (FromIndexedMesh checks) of the same volume.
    const SolidMesh solid = SolidMesh::FromIndexedMesh(refined, "refined");
    EXPECT_NEAR(solid.Volume(), piece.Volume, 1e-9 * piece.Volume);
  }
}

TEST(KnifeCapTexture, CapColoursAreTheTransferFunctionOfTheSampledVolume)
{
  KnifeOutcome outcome = SlicedSphere();
  const vtkSmartPointer<vtkImageData> image = RampVolume();
  const ScalarVolume volume = ScalarVolumeFromImage(image, "ramp");
  const VolumeColourMap map("grey-ramp", volume.Range);
  EXPECT_EQ(map.PresetName(), "grey-ramp");
  KnifeCapTextureOptions options;
  options.EdgeLength = volume.SmallestSpacing();
  const std::size_t coloured =
    TextureKnifeCaps(outcome, VolumeCapColours(volume, map, IdentityMatrix4()), options);
  EXPECT_GT(coloured, 1000u);
  const double lo = volume.Range[0], hi = volume.Range[1];
  EXPECT_NEAR(lo, Ramp({ -1.25, -1.25, 1.25 }), 1e-4);
  EXPECT_NEAR(hi, Ramp({ 1.25, 1.25, -1.25 }), 1e-4);
  std::size_t capVertices = 0, surfaceVertices = 0;
  double darkest = 1.0, brightest = 0.0;
  for (const KnifePiece& piece : outcome.Pieces)
  {
    ASSERT_EQ(piece.PointColours.size(), piece.Mesh.Points.size());
    ASSERT_EQ(piece.CellColours.size(), piece.Mesh.Triangles.size());
    std::vector<char> onCap(piece.Mesh.Points.size(), 0);
    for (std::size_t t = 0; t < piece.Mesh.Triangles.size(); ++t)
    {
      if (piece.Mesh.Patches[t] == CapPatch)
      {
        for (int v : piece.Mesh.Triangles[t])
        {
          onCap[v] = 1;
        }
      }
      else
      {
        EXPECT_FLOAT_EQ(piece.CellColours[t][1], 0.75f); // the surface keeps its colour
      }
    }
    for (std::size_t v = 0; v < piece.Mesh.Points.size(); ++v)
    {
      const auto& c = piece.PointColours[v];
      if (onCap[v])
      {
        // Trilinear sampling of a linear field is exact; the grey ramp maps the range to
        // black..white.
        const double grey = (Ramp(piece.Mesh.Points[v]) - lo) / (hi - lo);
        ASSERT_NEAR(c[0], grey, 1e-5) << "cap vertex " << v;
        ASSERT_NEAR(c[1], grey, 1e-5);
        ASSERT_NEAR(c[2], grey, 1e-5);
        darkest = std::min(darkest, grey);
        brightest = std::max(brightest, grey);
        ++capVertices;
      }
      else
      {
        EXPECT_FLOAT_EQ(c[0], 0.55f);
        ++surfaceVertices;
      }
    }
  }
  EXPECT_EQ(capVertices, coloured);
  EXPECT_GT(surfaceVertices, 1000u);
  EXPECT_GT(brightest - darkest, 0.1); // the cap crosses the ramp (its y and z)
  // The pieces as polydata carry the colours as RGB point and cell scalars.
  vtkNew<vtkPolyData> kept;
  KnifePiecesToPolyData(outcome, true, kept);
  auto* points = vtkUnsignedCharArray::SafeDownCast(kept->GetPointData()->GetScalars());
  auto* cells = vtkUnsignedCharArray::SafeDownCast(kept->GetCellData()->GetScalars());
  ASSERT_NE(points, nullptr);
  ASSERT_NE(cells, nullptr);
  EXPECT_STREQ(points->GetName(), arrays::Colour);
  EXPECT_EQ(points->GetNumberOfTuples(), kept->GetNumberOfPoints());
  EXPECT_EQ(cells->GetNumberOfTuples(), kept->GetNumberOfCells());
}

TEST(KnifeCapTexture, SamplingIsTrilinearAndClamped)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(3, 2, 2);
  image->SetSpacing(2.0, 1.0, 0.5);
  image->SetOrigin(1.0, 0.0, 0.0);
  vtkNew<vtkFloatArray> values;
  values->SetNumberOfTuples(12);
  for (int i = 0; i < 12; ++i)
  {
    values->SetValue(i, static_cast<float>(i * i)); // not linear: corners matter
  }
  image->GetPointData()->SetScalars(values);
  const ScalarVolume volume = ScalarVolumeFromImage(image, "small");
  EXPECT_EQ(volume.Sample({ 3.0, 1.0, 0.5 }), 10.0 * 10.0);  // voxel (1, 1, 1) = index 10
  EXPECT_EQ(volume.Sample({ -5.0, -1.0, -1.0 }), 0.0);       // clamped to voxel (0, 0, 0)
  EXPECT_EQ(volume.Sample({ 99.0, 9.0, 9.0 }), 11.0 * 11.0); // clamped to the last voxel
  // The middle of the first cell: the mean of its 8 corners 0, 1, 3, 4, 6, 7, 9, 10 squared.
  const double mean = (0 + 1 + 9 + 16 + 36 + 49 + 81 + 100) / 8.0;
  EXPECT_NEAR(volume.Sample({ 2.0, 0.5, 0.25 }), mean, 1e-12);
  EXPECT_EQ(volume.SmallestSpacing(), 0.5);
}

TEST(KnifeCapTexture, BadInputIsRefused)
{
  IndexedMesh mesh = test::Cube(1.0);
  mesh.Patches.assign(mesh.Triangles.size(), CapPatch);
  EXPECT_THROW(RefineCaps(mesh, 0.0), InputError);
  EXPECT_THROW(RefineCaps(mesh, -1.0), InputError);
  EXPECT_THROW(RefineCaps(mesh, 1e-3, 10000), InputError);
  EXPECT_THROW(VolumeColourMap("no-such-preset", { 0.0, 1.0 }), InputError);
  vtkNew<vtkImageData> empty;
  EXPECT_THROW(ScalarVolumeFromImage(empty, "empty"), InputError);
}
}
