// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Meshes in patient space. A mask with a non-identity, mirroring direction is written as NIfTI;
// its surface, taken in PVG's data coordinates and written in LPS, read back, coincides with the
// mask's voxels mapped by ITK's own TransformIndexToPhysicalPoint (ITK reads the NIfTI here,
// independently of PVG). The same holds for the real brain mask of the ITK example head. Each
// format's header names the space; reading back for display inverts the mapping.
#include "pvgDataLocator.h"
#include "pvgError.h"
#include "pvgMeshIO.h"
#include "pvgPatientSpace.h"
#include "pvgVolumeIO.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkDiscreteFlyingEdges3D.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStaticPointLocator.h>

#include <itkImage.h>
#include <itkImageFileReader.h>
#include <itkImageRegionConstIteratorWithIndex.h>
#include <itkNiftiImageIO.h>

#include "pvgCoreTestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>

namespace
{
using MaskImage = itk::Image<unsigned char, 3>;

// A mirroring rotation: 30 degrees about z, then x negated (det -1), as a NIfTI with qfac -1 has.
const std::array<double, 9> Mirrored = { -std::cos(0.5235987755982988),
                                         std::sin(0.5235987755982988),
                                         0.0,
                                         std::sin(0.5235987755982988),
                                         std::cos(0.5235987755982988),
                                         0.0,
                                         0.0,
                                         0.0,
                                         1.0 };

// An L-shaped block, asymmetric in every axis, so that a mirror or a swap shows.
vtkSmartPointer<vtkImageData> LMask()
{
  auto mask = vtkSmartPointer<vtkImageData>::New();
  mask->SetDimensions(20, 16, 12);
  mask->SetSpacing(1.5, 0.8, 2.0);
  mask->SetOrigin(-30.0, 12.0, 40.0);
  mask->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* v = static_cast<unsigned char*>(mask->GetScalarPointer());
  for (int k = 0; k < 12; ++k)
    for (int j = 0; j < 16; ++j)
      for (int i = 0; i < 20; ++i)
      {
        const bool foot = i >= 3 && i <= 15 && j >= 2 && j <= 5 && k >= 2 && k <= 8;
        const bool leg = i >= 3 && i <= 6 && j >= 2 && j <= 13 && k >= 2 && k <= 5;
        v[i + 20 * (j + 16 * k)] = (foot || leg) ? 1 : 0;
      }
  pvg::SetPatientDirection(mask, Mirrored);
  return mask;
}

// The surface in data coordinates, unsmoothed: every vertex halfway between a voxel inside
// and one outside.
vtkSmartPointer<vtkPolyData> Surface(vtkImageData* mask, double label)
{
  vtkNew<vtkDiscreteFlyingEdges3D> contour;
  contour->SetInputData(mask);
  contour->SetValue(0, label);
  contour->ComputeNormalsOff();
  contour->ComputeGradientsOff();
  contour->Update();
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->ShallowCopy(contour->GetOutput());
  return surface;
}

// Physical (LPS) centres, by ITK, of the voxels with `label` that touch another label: the
// voxels a surface passes by.
vtkSmartPointer<vtkPoints> BoundaryVoxelsByITK(const std::string& path, unsigned char label)
{
  auto reader = itk::ImageFileReader<MaskImage>::New();
  reader->SetFileName(path);
  reader->SetImageIO(itk::NiftiImageIO::New());
  reader->Update();
  MaskImage::Pointer image = reader->GetOutput();
  const auto region = image->GetLargestPossibleRegion();
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  for (itk::ImageRegionConstIteratorWithIndex<MaskImage> it(image, region); !it.IsAtEnd(); ++it)
  {
    if (it.Get() != label)
    {
      continue;
    }
    bool boundary = false;
    for (int a = 0; a < 3 && !boundary; ++a)
      for (int step : { -1, 1 })
      {
        MaskImage::IndexType n = it.GetIndex();
        n[a] += step;
        boundary = boundary || !region.IsInside(n) || image->GetPixel(n) != label;
      }
    if (boundary)
    {
      MaskImage::PointType p;
      image->TransformIndexToPhysicalPoint(it.GetIndex(), p);
      points->InsertNextPoint(p[0], p[1], p[2]);
    }
  }
  return points;
}

// The largest distance from a point of `from` to the nearest point of `to`.
double FarthestNearest(vtkPoints* from, vtkPoints* to)
{
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(to);
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(cloud);
  locator->BuildLocator();
  double worst = 0.0;
  for (vtkIdType i = 0; i < from->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    from->GetPoint(i, p);
    to->GetPoint(locator->FindClosestPoint(p), q);
    worst = std::max(worst, std::sqrt(vtkMath::Distance2BetweenPoints(p, q)));
  }
  return worst;
}

// Six times the signed volume enclosed by the triangles: positive when they wind outward.
double SignedVolume6(vtkPolyData* mesh)
{
  double sum = 0.0;
  vtkIdType n;
  const vtkIdType* ids;
  for (mesh->GetPolys()->InitTraversal(); mesh->GetPolys()->GetNextCell(n, ids);)
  {
    double a[3], b[3], c[3], bxc[3];
    mesh->GetPoint(ids[0], a);
    mesh->GetPoint(ids[1], b);
    mesh->GetPoint(ids[2], c);
    vtkMath::Cross(b, c, bxc);
    sum += vtkMath::Dot(a, bxc);
  }
  return sum;
}

std::string Head(const std::string& path, std::size_t bytes)
{
  std::ifstream in(path, std::ios::binary);
  std::string text(bytes, '\0');
  in.read(&text[0], static_cast<std::streamsize>(bytes));
  text.resize(static_cast<std::size_t>(in.gcount()));
  return text;
}

// Writes the surface of `maskPath`'s label in LPS as STL, reads it back, and checks both ways
// that its vertices lie within half a voxel of ITK's boundary voxels.
void ExpectSurfaceOverlaysMask(const std::string& maskPath, unsigned char label,
                               const std::string& out)
{
  vtkSmartPointer<vtkImageData> mask = pvg::ReadVolume(maskPath);
  vtkSmartPointer<vtkPolyData> data = Surface(mask, label);
  ASSERT_GT(data->GetNumberOfPoints(), 100);
  pvg::WriteMesh(out, pvg::MeshToSpace(data, mask, pvg::MeshSpace::LPS));
  vtkSmartPointer<vtkPolyData> back = pvg::ReadMesh(out);
  ASSERT_EQ(pvg::MeshFileSpace(out), pvg::MeshSpace::LPS);

  vtkSmartPointer<vtkPoints> voxels = BoundaryVoxelsByITK(maskPath, label);
  ASSERT_GT(voxels->GetNumberOfPoints(), 50);
  double spacing[3];
  mask->GetSpacing(spacing);
  const double half = 0.5 * std::max({ spacing[0], spacing[1], spacing[2] }) + 1e-3;
  // Every vertex sits half a voxel step from a boundary voxel, and every boundary voxel has a
  // vertex half a step away: a mirrored, swapped or shifted mesh fails both.
  EXPECT_LE(FarthestNearest(back->GetPoints(), voxels), half) << maskPath;
  EXPECT_LE(FarthestNearest(voxels, back->GetPoints()), half) << maskPath;
}
}

TEST(PatientSpace, SurfaceOfAMirroredMaskCoincidesWithITKsPhysicalVoxels)
{
  const auto folder = pvg::testing::TestFolder("PatientSpace");
  const std::string maskPath = (folder / "l-mask.nii.gz").string();
  pvg::WriteVolume(maskPath, LMask());
  ExpectSurfaceOverlaysMask(maskPath, 1, (folder / "l-mask.stl").string());

  // Without the mapping (data coordinates), the same check fails: the test can tell.
  vtkSmartPointer<vtkImageData> mask = pvg::ReadVolume(maskPath);
  vtkSmartPointer<vtkPoints> voxels = BoundaryVoxelsByITK(maskPath, 1);
  EXPECT_GT(FarthestNearest(Surface(mask, 1)->GetPoints(), voxels), 5.0);
}

TEST(PatientSpace, BrainSurfaceOfTheDefaultHeadOverlaysItsMask)
{
  const std::string brain = pvg::FindDataFile("KmeansTest_T1RawSkullStrip.nii.gz");
  if (brain.empty())
  {
    GTEST_SKIP()
      << "KmeansTest_T1RawSkullStrip.nii.gz not found (install insighttoolkit5-examples)";
  }
  // Label 5 of the brain's tissue labels, as it lies in the file's own header.
  ExpectSurfaceOverlaysMask(brain, 5,
                            (pvg::testing::TestFolder("PatientSpaceHead") / "brain.vtp").string());
}

TEST(PatientSpace, MatrixIsITKsIndexToPhysicalMapping)
{
  vtkSmartPointer<vtkImageData> mask = LMask();
  const std::array<double, 16> m = pvg::DataToSpaceMatrix(mask, pvg::MeshSpace::LPS);
  const std::array<double, 16> r = pvg::DataToSpaceMatrix(mask, pvg::MeshSpace::RAS);
  double origin[3], spacing[3];
  mask->GetOrigin(origin);
  mask->GetSpacing(spacing);
  const int index[3] = { 7, 3, 5 };
  double x[4] = { 0, 0, 0, 1 }, expected[3];
  for (int a = 0; a < 3; ++a)
  {
    x[a] = origin[a] + index[a] * spacing[a];
  }
  for (int row = 0; row < 3; ++row)
  {
    expected[row] = origin[row];
    for (int c = 0; c < 3; ++c)
    {
      expected[row] += Mirrored[3 * row + c] * index[c] * spacing[c];
    }
    const double lps =
      m[4 * row] * x[0] + m[4 * row + 1] * x[1] + m[4 * row + 2] * x[2] + m[4 * row + 3];
    const double ras =
      r[4 * row] * x[0] + r[4 * row + 1] * x[1] + r[4 * row + 2] * x[2] + r[4 * row + 3];
    EXPECT_NEAR(lps, expected[row], 1e-9) << "row " << row;
    EXPECT_NEAR(ras, row < 2 ? -expected[row] : expected[row], 1e-9) << "row " << row;
  }
  const std::array<double, 16> data = pvg::DataToSpaceMatrix(mask, pvg::MeshSpace::Data);
  EXPECT_EQ(data[0] + data[5] + data[10] + data[15], 4.0);
  EXPECT_EQ(data[3] + data[7] + data[11], 0.0);
}

TEST(PatientSpace, MirroringKeepsTrianglesWindingOutward)
{
  vtkSmartPointer<vtkImageData> mask = LMask();
  vtkSmartPointer<vtkPolyData> data = Surface(mask, 1);
  const double before = SignedVolume6(data);
  ASSERT_NE(before, 0.0);
  for (pvg::MeshSpace space : { pvg::MeshSpace::LPS, pvg::MeshSpace::RAS })
  {
    vtkSmartPointer<vtkPolyData> patient = pvg::MeshToSpace(data, mask, space);
    EXPECT_NEAR(SignedVolume6(patient), before, 1e-3 * std::abs(before))
      << pvg::MeshSpaceName(space);
    EXPECT_EQ(pvg::MeshSpaceOf(patient), space);
    EXPECT_FALSE(pvg::MeshSpaceOf(data).has_value()) << "the input must not be tagged";
    // And back: the data mesh again, untagged.
    vtkSmartPointer<vtkPolyData> again = pvg::MeshFromSpace(patient, mask, space);
    EXPECT_LE(FarthestNearest(again->GetPoints(), data->GetPoints()), 1e-4);
    EXPECT_NEAR(SignedVolume6(again), before, 1e-3 * std::abs(before));
    EXPECT_FALSE(pvg::MeshSpaceOf(again).has_value());
  }
}

TEST(PatientSpace, EveryFormatCarriesTheSpaceAndReadsBackForDisplay)
{
  const auto folder = pvg::testing::TestFolder("PatientSpaceFormats");
  vtkSmartPointer<vtkImageData> mask = LMask();
  vtkSmartPointer<vtkPolyData> data = Surface(mask, 1);
  for (const std::string& ext : pvg::WritableMeshExtensions())
  {
    for (pvg::MeshSpace space : { pvg::MeshSpace::LPS, pvg::MeshSpace::RAS, pvg::MeshSpace::Data })
    {
      const std::string path =
        (folder / (std::string("l-") + pvg::MeshSpaceName(space) + ext)).string();
      pvg::WriteMesh(path, pvg::MeshToSpace(data, mask, space));
      const std::optional<pvg::MeshSpace> read = pvg::MeshFileSpace(path);
      if (space == pvg::MeshSpace::Data)
      {
        EXPECT_FALSE(read.has_value()) << path;
      }
      else
      {
        EXPECT_EQ(read, space) << path;
      }
      vtkSmartPointer<vtkPolyData> shown = pvg::ReadMeshForVolume(path, mask);
      EXPECT_LE(FarthestNearest(shown->GetPoints(), data->GetPoints()), 1e-4) << path;
    }
  }
  // The tags as 3D Slicer looks for them.
  EXPECT_NE(Head((folder / "l-LPS.stl").string(), 80).find("SPACE=LPS"), std::string::npos);
  EXPECT_EQ(Head((folder / "l-RAS.obj").string(), 24), "# PVG output. SPACE=RAS\n");
  EXPECT_NE(Head((folder / "l-LPS.ply").string(), 200).find("comment SPACE=LPS\n"),
            std::string::npos);
  EXPECT_NE(Head((folder / "l-LPS.off").string(), 60).find("# PVG output. SPACE=LPS\n"),
            std::string::npos);
  EXPECT_EQ(Head((folder / "l-data.obj").string(), 200).find("SPACE="), std::string::npos);
}

TEST(PatientSpace, BadInputsSayWhatIsWrong)
{
  const std::string unknown =
    pvg::testing::InputErrorOf([] { pvg::ParseMeshSpace("world"); }, "space 'world'");
  EXPECT_EQ(unknown, "unknown space 'world' (expected lps, ras or data)");
  EXPECT_EQ(pvg::ParseMeshSpace("LPS"), pvg::MeshSpace::LPS);
  EXPECT_EQ(pvg::ParseMeshSpace("ras"), pvg::MeshSpace::RAS);
  EXPECT_EQ(pvg::ParseMeshSpace("Data"), pvg::MeshSpace::Data);
  vtkNew<vtkPolyData> mesh;
  EXPECT_NE(pvg::testing::InputErrorOf(
              [&] { pvg::MeshToSpace(mesh, nullptr, pvg::MeshSpace::LPS); }, "no volume")
              .find("no volume"),
            std::string::npos);
  vtkSmartPointer<vtkImageData> flat = LMask();
  pvg::SetPatientDirection(flat, { 1, 0, 0, 0, 1, 0, 0, 0, 0 });
  EXPECT_NE(pvg::testing::InputErrorOf([&] { pvg::MeshToSpace(mesh, flat, pvg::MeshSpace::LPS); },
                                       "singular")
              .find("singular"),
            std::string::npos);
}
