// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgIllustrationExampleMeshes.h"

#include "pvgCuttingTestMeshes.h"
#include "pvgError.h"
#include "pvgPolyDataMesh.h"
#include "pvgVolumeIO.h"

#include <vtkDataArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkImageGaussianSmooth.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataConnectivityFilter.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace pvg
{
namespace test
{
namespace
{
struct Grid
{
  int Dims[3] = { 0, 0, 0 };
  double Spacing[3] = { 1, 1, 1 }, Origin[3] = { 0, 0, 0 };
  std::vector<float> Values;
  std::size_t Index(int x, int y, int z) const
  {
    return (static_cast<std::size_t>(z) * this->Dims[1] + y) * this->Dims[0] + x;
  }
};

Grid FromImage(vtkImageData* image)
{
  Grid g;
  image->GetDimensions(g.Dims);
  image->GetSpacing(g.Spacing);
  image->GetOrigin(g.Origin);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  g.Values.resize(static_cast<std::size_t>(scalars->GetNumberOfTuples()));
  for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); ++i)
  {
    g.Values[i] = static_cast<float>(scalars->GetComponent(i, 0));
  }
  return g;
}

vtkSmartPointer<vtkImageData> ToImage(const Grid& g)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(g.Dims[0], g.Dims[1], g.Dims[2]);
  image->SetSpacing(g.Spacing[0], g.Spacing[1], g.Spacing[2]);
  image->SetOrigin(g.Origin[0], g.Origin[1], g.Origin[2]);
  vtkNew<vtkFloatArray> values;
  values->SetNumberOfTuples(static_cast<vtkIdType>(g.Values.size()));
  std::copy(g.Values.begin(), g.Values.end(), values->GetPointer(0));
  image->GetPointData()->SetScalars(values);
  return image;
}

Grid Smoothed(const Grid& g, double sigma)
{
  vtkNew<vtkImageGaussianSmooth> smooth;
  smooth->SetInputData(ToImage(g));
  smooth->SetDimensionality(3);
  smooth->SetStandardDeviations(sigma, sigma, sigma);
  smooth->SetRadiusFactors(3, 3, 3);
  smooth->Update();
  return FromImage(smooth->GetOutput());
}

// Otsu's threshold (256 bins between the extremes): the largest between-class variance.
double Otsu(const std::vector<float>& values)
{
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  const double a = *lo, span = std::max(1e-12, static_cast<double>(*hi - *lo));
  std::vector<double> histogram(256, 0.0);
  for (float v : values)
  {
    histogram[std::min(255, static_cast<int>((v - a) / span * 256))] += 1;
  }
  double total = 0, sum = 0;
  for (int b = 0; b < 256; ++b)
  {
    total += histogram[b];
    sum += b * histogram[b];
  }
  double w0 = 0, sum0 = 0, best = -1;
  int threshold = 0;
  for (int b = 0; b < 255; ++b)
  {
    w0 += histogram[b];
    sum0 += b * histogram[b];
    const double w1 = total - w0;
    if (w0 == 0 || w1 == 0)
    {
      continue;
    }
    const double m0 = sum0 / w0, m1 = (sum - sum0) / w1;
    const double between = w0 * w1 * (m0 - m1) * (m0 - m1);
    if (between > best)
    {
      best = between;
      threshold = b;
    }
  }
  return a + (threshold + 1) * span / 256;
}

// The mask made solid: everything the border's flood fill (through unset voxels) does not
// reach, as 0/1 values. In 3D (6-connected) or slice by slice (4-connected in each z slice,
// seeded on its x and y borders: a head cut off by the volume's bottom slice cannot leak in).
Grid Solid(const Grid& g, const std::vector<unsigned char>& mask, bool perSlice = false)
{
  const int nx = g.Dims[0], ny = g.Dims[1], nz = g.Dims[2];
  std::vector<unsigned char> outside(mask.size(), 0);
  std::vector<std::size_t> stack;
  for (int z = 0; z < nz; ++z)
  {
    for (int y = 0; y < ny; ++y)
    {
      for (int x = 0; x < nx; ++x)
      {
        const bool border = x == 0 || y == 0 || x == nx - 1 || y == ny - 1 ||
          (!perSlice && (z == 0 || z == nz - 1));
        const std::size_t i = g.Index(x, y, z);
        if (border && !mask[i])
        {
          outside[i] = 1;
          stack.push_back(i);
        }
      }
    }
  }
  const std::size_t sx = 1, sy = static_cast<std::size_t>(nx), sz = sy * ny;
  while (!stack.empty())
  {
    const std::size_t i = stack.back();
    stack.pop_back();
    const int x = static_cast<int>(i % sy), y = static_cast<int>((i / sy) % ny),
              z = static_cast<int>(i / sz);
    const std::size_t next[6] = { x > 0 ? i - sx : i, x < nx - 1 ? i + sx : i,
                                  y > 0 ? i - sy : i, y < ny - 1 ? i + sy : i,
                                  z > 0 && !perSlice ? i - sz : i,
                                  z < nz - 1 && !perSlice ? i + sz : i };
    for (std::size_t j : next)
    {
      if (!outside[j] && !mask[j])
      {
        outside[j] = 1;
        stack.push_back(j);
      }
    }
  }
  Grid solid = g;
  for (std::size_t i = 0; i < mask.size(); ++i)
  {
    solid.Values[i] = outside[i] ? 0.0f : 1.0f;
  }
  return solid;
}

// 2x2x1 averages, then padded with two empty voxels each way.
Grid CoarsePadded(const Grid& g)
{
  Grid c;
  const int pad = 2;
  c.Dims[0] = g.Dims[0] / 2 + 2 * pad;
  c.Dims[1] = g.Dims[1] / 2 + 2 * pad;
  c.Dims[2] = g.Dims[2] + 2 * pad;
  for (int k = 0; k < 3; ++k)
  {
    c.Spacing[k] = g.Spacing[k] * (k < 2 ? 2 : 1);
    c.Origin[k] = g.Origin[k] + (k < 2 ? 0.5 * g.Spacing[k] : 0.0) - pad * c.Spacing[k];
  }
  c.Values.assign(static_cast<std::size_t>(c.Dims[0]) * c.Dims[1] * c.Dims[2], 0.0f);
  for (int z = 0; z < g.Dims[2]; ++z)
  {
    for (int y = 0; y + 1 < g.Dims[1]; y += 2)
    {
      for (int x = 0; x + 1 < g.Dims[0]; x += 2)
      {
        const float v = 0.25f *
          (g.Values[g.Index(x, y, z)] + g.Values[g.Index(x + 1, y, z)] +
           g.Values[g.Index(x, y + 1, z)] + g.Values[g.Index(x + 1, y + 1, z)]);
        c.Values[c.Index(x / 2 + pad, y / 2 + pad, z + pad)] = v;
      }
    }
  }
  return c;
}

IndexedMesh Surface(const Grid& solid, const std::string& name)
{
  const Grid smooth = Smoothed(CoarsePadded(solid), 1.0);
  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputData(ToImage(smooth));
  // 0.49, not 0.5: a half-filled 2x2 average smooths to exactly 0.5 over flat stretches, and a
  // contour through grid points makes zero-area triangles.
  contour->SetValue(0, 0.49);
  contour->ComputeNormalsOff();
  contour->ComputeGradientsOff();
  contour->ComputeScalarsOff();
  vtkNew<vtkPolyDataConnectivityFilter> largest;
  largest->SetInputConnection(contour->GetOutputPort());
  largest->SetExtractionModeToLargestRegion();
  largest->Update();
  return IndexedMeshFromPolyData(largest->GetOutput(), name);
}

Grid ReadGrid(const std::string& path)
{
  vtkSmartPointer<vtkImageData> image = ReadVolume(path);
  return FromImage(image);
}
}

HeadMeshes MakeHeadMeshes(const std::string& t1Path, const std::string& brainPath)
{
  HeadMeshes head;
  const Grid t1 = ReadGrid(t1Path);
  const Grid labels = ReadGrid(brainPath);
  if (t1.Values.size() != labels.Values.size())
  {
    throw InputError("the head MRI and its brain labels differ in size");
  }
  const Grid smooth = Smoothed(t1, 1.0);
  head.Threshold = Otsu(smooth.Values);
  std::vector<unsigned char> mask(t1.Values.size());
  for (std::size_t i = 0; i < mask.size(); ++i)
  {
    mask[i] = smooth.Values[i] > head.Threshold;
  }
  Grid scalp = Solid(t1, mask, true);
  for (std::size_t i = 0; i < mask.size(); ++i)
  {
    mask[i] = labels.Values[i] != 0;
  }
  const Grid brain = Solid(labels, mask);
  // The scalp holds the brain with a margin: its solid joined with the brain dilated by two
  // voxels (6-neighbour steps), so the two surfaces never touch where the skull is thin or the
  // T1 dark.
  std::vector<float> grown = brain.Values;
  const int nx = brain.Dims[0], ny = brain.Dims[1], nz = brain.Dims[2];
  for (int step = 0; step < 2; ++step)
  {
    std::vector<float> next = grown;
    for (int z = 0; z < nz; ++z)
    {
      for (int y = 0; y < ny; ++y)
      {
        for (int x = 0; x < nx; ++x)
        {
          const std::size_t i = brain.Index(x, y, z);
          const bool near = (x > 0 && grown[i - 1] > 0) || (x < nx - 1 && grown[i + 1] > 0) ||
            (y > 0 && grown[i - nx] > 0) || (y < ny - 1 && grown[i + nx] > 0) ||
            (z > 0 && grown[brain.Index(x, y, z - 1)] > 0) ||
            (z < nz - 1 && grown[brain.Index(x, y, z + 1)] > 0);
          next[i] = near ? 1.0f : grown[i];
        }
      }
    }
    grown.swap(next);
  }
  for (std::size_t i = 0; i < grown.size(); ++i)
  {
    scalp.Values[i] = std::max(scalp.Values[i], grown[i]);
  }
  head.Scalp = Surface(scalp, "scalp");
  head.Brain = Surface(brain, "brain");
  return head;
}

IndexedMesh RoundedSlab(double a, double b, double c, int rings, int segments)
{
  IndexedMesh mesh = Sphere(1.0, rings, segments);
  for (Vec3& p : mesh.Points)
  {
    const double s = std::pow(std::pow(p[0] / a, 4) + std::pow(p[1] / b, 4) + std::pow(p[2] / c, 4),
                              -0.25);
    p = { p[0] * s, p[1] * s, p[2] * s };
  }
  return mesh;
}
}
}
