// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgTopologyEvaluation.h"

#include "pvgLabelContours.h"
#include "pvgStackSurface.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <cmath>
#include <limits>

namespace pvg
{
namespace evaluation
{
namespace
{
/// 1D squared distance transform of f (Felzenszwalb and Huttenlocher 2012), in place.
void DistanceTransform1D(std::vector<double>& f, double spacing)
{
  const int n = int(f.size());
  std::vector<int> v(static_cast<std::size_t>(n));
  std::vector<double> z(static_cast<std::size_t>(n) + 1), d(static_cast<std::size_t>(n));
  const double s2 = spacing * spacing;
  auto meet = [&](int q, int p) {
    return ((f[q] + s2 * q * q) - (f[p] + s2 * p * p)) / (2.0 * s2 * (q - p));
  };
  int k = 0;
  v[0] = 0;
  z[0] = -std::numeric_limits<double>::infinity();
  z[1] = std::numeric_limits<double>::infinity();
  for (int q = 1; q < n; ++q)
  {
    double s = meet(q, v[std::size_t(k)]);
    while (s <= z[std::size_t(k)])
    {
      --k;
      s = meet(q, v[std::size_t(k)]);
    }
    ++k;
    v[std::size_t(k)] = q;
    z[std::size_t(k)] = s;
    z[std::size_t(k) + 1] = std::numeric_limits<double>::infinity();
  }
  k = 0;
  for (int q = 0; q < n; ++q)
  {
    while (z[std::size_t(k) + 1] < q)
    {
      ++k;
    }
    const int p = v[std::size_t(k)];
    d[std::size_t(q)] = s2 * (q - p) * (q - p) + f[std::size_t(p)];
  }
  f = d;
}

/// Euclidean distance from every pixel to the nearest pixel where `target` holds.
std::vector<double> Distance2D(const std::vector<char>& target, int nx, int ny, double sx,
                               double sy)
{
  const double far = 1e12; // finite, so that the parabolas' meeting points stay exact enough
  std::vector<double> g(target.size());
  for (std::size_t i = 0; i < target.size(); ++i)
  {
    g[i] = target[i] ? 0.0 : far;
  }
  std::vector<double> line;
  for (int y = 0; y < ny; ++y)
  {
    line.assign(g.begin() + long(y) * nx, g.begin() + long(y + 1) * nx);
    DistanceTransform1D(line, sx);
    std::copy(line.begin(), line.end(), g.begin() + long(y) * nx);
  }
  line.resize(std::size_t(ny));
  for (int x = 0; x < nx; ++x)
  {
    for (int y = 0; y < ny; ++y)
    {
      line[std::size_t(y)] = g[std::size_t(y) * nx + x];
    }
    DistanceTransform1D(line, sy);
    for (int y = 0; y < ny; ++y)
    {
      g[std::size_t(y) * nx + x] = line[std::size_t(y)];
    }
  }
  for (double& v : g)
  {
    v = std::sqrt(v);
  }
  return g;
}
}

vtkSmartPointer<vtkImageData> BinaryAlongZ(vtkImageData* labels, int axis)
{
  int dims[3];
  double spacing[3], origin[3];
  labels->GetDimensions(dims);
  labels->GetSpacing(spacing);
  labels->GetOrigin(origin);
  const int perm[3][3] = { { 1, 2, 0 },
                           { 0, 2, 1 },
                           { 0, 1, 2 } }; // new axis i is old axis perm[i]
  const int* p = perm[axis];
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->SetDimensions(dims[p[0]], dims[p[1]], dims[p[2]]);
  out->SetSpacing(spacing[p[0]], spacing[p[1]], spacing[p[2]]);
  out->SetOrigin(origin[p[0]], origin[p[1]], origin[p[2]]);
  out->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* dst = static_cast<unsigned char*>(out->GetScalarPointer());
  vtkDataArray* src = labels->GetPointData()->GetScalars();
  int o[3];
  for (o[2] = 0; o[2] < dims[2]; ++o[2])
    for (o[1] = 0; o[1] < dims[1]; ++o[1])
      for (o[0] = 0; o[0] < dims[0]; ++o[0])
      {
        const vtkIdType from = o[0] + vtkIdType(dims[0]) * (o[1] + vtkIdType(dims[1]) * o[2]);
        const vtkIdType to =
          o[p[0]] + vtkIdType(dims[p[0]]) * (o[p[1]] + vtkIdType(dims[p[1]]) * o[p[2]]);
        dst[to] = src->GetComponent(from, 0) != 0.0 ? 1 : 0;
      }
  return out;
}

Overlap Compare(vtkImageData* truth, vtkImageData* result, int z0, int z1)
{
  int dims[3];
  truth->GetDimensions(dims);
  const auto* a = static_cast<const unsigned char*>(truth->GetScalarPointer());
  const auto* b = static_cast<const unsigned char*>(result->GetScalarPointer());
  double both = 0, ta = 0, tb = 0;
  const vtkIdType plane = vtkIdType(dims[0]) * dims[1];
  for (vtkIdType i = plane * z0; i < plane * (z1 + 1); ++i)
  {
    both += (a[i] && b[i]) ? 1 : 0;
    ta += a[i] ? 1 : 0;
    tb += b[i] ? 1 : 0;
  }
  Overlap o;
  o.Dice = ta + tb > 0 ? 2.0 * both / (ta + tb) : 1.0;
  o.Precision = tb > 0 ? both / tb : 0.0;
  o.Recall = ta > 0 ? both / ta : 0.0;
  return o;
}

vtkSmartPointer<vtkImageData> ShapeBasedInterpolation(vtkImageData* truth,
                                                      const std::vector<int>& slices)
{
  int dims[3];
  double spacing[3];
  truth->GetDimensions(dims);
  truth->GetSpacing(spacing);
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->CopyStructure(truth);
  out->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* dst = static_cast<unsigned char*>(out->GetScalarPointer());
  std::fill(dst, dst + out->GetNumberOfPoints(), 0);
  const auto* src = static_cast<const unsigned char*>(truth->GetScalarPointer());
  const std::size_t plane = std::size_t(dims[0]) * dims[1];
  // Signed distance per cut slice: distance to the outside minus distance to the inside
  // (negative inside; the outline lies half a pixel between).
  std::vector<std::vector<double>> signedDistance;
  for (int z : slices)
  {
    std::vector<char> inside(plane), outside(plane);
    for (std::size_t i = 0; i < plane; ++i)
    {
      inside[i] = src[z * plane + i] != 0;
      outside[i] = !inside[i];
    }
    const auto toInside = Distance2D(inside, dims[0], dims[1], spacing[0], spacing[1]);
    const auto toOutside = Distance2D(outside, dims[0], dims[1], spacing[0], spacing[1]);
    std::vector<double> d(plane);
    for (std::size_t i = 0; i < plane; ++i)
    {
      d[i] = inside[i] ? -toOutside[i] : toInside[i];
    }
    signedDistance.push_back(std::move(d));
  }
  for (std::size_t s = 0; s + 1 < slices.size(); ++s)
  {
    const int z0 = slices[s], z1 = slices[s + 1];
    for (int z = z0; z <= z1; ++z)
    {
      const double t = double(z - z0) / double(z1 - z0);
      for (std::size_t i = 0; i < plane; ++i)
      {
        const double d = (1.0 - t) * signedDistance[s][i] + t * signedDistance[s + 1][i];
        dst[z * plane + i] = d < 0.0 ? 1 : 0;
      }
    }
  }
  return out;
}

vtkSmartPointer<vtkImageData> Voxelise(vtkPolyData* surface, vtkImageData* reference)
{
  // Parity along z through every voxel column: the crossings of the column's line with the
  // triangles, sorted; voxels between the 1st and 2nd, 3rd and 4th... are inside.
  int dims[3];
  double spacing[3], origin[3];
  reference->GetDimensions(dims);
  reference->GetSpacing(spacing);
  reference->GetOrigin(origin);
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->CopyStructure(reference);
  out->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* dst = static_cast<unsigned char*>(out->GetScalarPointer());
  std::fill(dst, dst + out->GetNumberOfPoints(), 0);
  const TriangleMesh mesh = PolyDataToTriangleMesh(surface);
  std::vector<std::vector<double>> crossings(std::size_t(dims[0]) * dims[1]);
  // A tiny offset of the columns keeps them off vertices and edges on the lattice.
  const double ex = 1e-7 * spacing[0], ey = 1.3e-7 * spacing[1];
  for (const auto& t : mesh.Triangles)
  {
    const auto& a = mesh.Points[t[0]];
    const auto& b = mesh.Points[t[1]];
    const auto& c = mesh.Points[t[2]];
    const double area = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
    if (area == 0.0)
    {
      continue;
    }
    const double xlo = std::min({ a[0], b[0], c[0] }), xhi = std::max({ a[0], b[0], c[0] });
    const double ylo = std::min({ a[1], b[1], c[1] }), yhi = std::max({ a[1], b[1], c[1] });
    const int i0 = std::max(0, int(std::ceil((xlo - origin[0] - ex) / spacing[0])));
    const int i1 = std::min(dims[0] - 1, int(std::floor((xhi - origin[0] - ex) / spacing[0])));
    const int j0 = std::max(0, int(std::ceil((ylo - origin[1] - ey) / spacing[1])));
    const int j1 = std::min(dims[1] - 1, int(std::floor((yhi - origin[1] - ey) / spacing[1])));
    for (int j = j0; j <= j1; ++j)
    {
      const double y = origin[1] + j * spacing[1] + ey;
      for (int i = i0; i <= i1; ++i)
      {
        const double x = origin[0] + i * spacing[0] + ex;
        // Barycentric coordinates of (x, y) in the projected triangle.
        const double wa = ((b[0] - x) * (c[1] - y) - (c[0] - x) * (b[1] - y)) / area;
        const double wb = ((c[0] - x) * (a[1] - y) - (a[0] - x) * (c[1] - y)) / area;
        const double wc = 1.0 - wa - wb;
        if (wa < 0.0 || wb < 0.0 || wc < 0.0)
        {
          continue;
        }
        crossings[std::size_t(j) * dims[0] + i].push_back(wa * a[2] + wb * b[2] + wc * c[2]);
      }
    }
  }
  const std::size_t plane = std::size_t(dims[0]) * dims[1];
  for (std::size_t column = 0; column < crossings.size(); ++column)
  {
    auto& zs = crossings[column];
    std::sort(zs.begin(), zs.end());
    for (std::size_t k = 0; k + 1 < zs.size(); k += 2)
    {
      const int z0 = std::max(0, int(std::ceil((zs[k] - origin[2]) / spacing[2])));
      const int z1 = std::min(dims[2] - 1, int(std::floor((zs[k + 1] - origin[2]) / spacing[2])));
      for (int z = z0; z <= z1; ++z)
      {
        dst[std::size_t(z) * plane + column] = 1;
      }
    }
  }
  return out;
}

Row Evaluate(const std::string& name, vtkImageData* binary, double everyMillimetres,
             TopologyRanking ranking, StackSmoothing smoothing)
{
  const auto start = std::chrono::steady_clock::now();
  Row row;
  row.Case = name;
  row.Ranking = TopologyRankingName(ranking);
  const int step = std::max(1, int(std::lround(everyMillimetres / binary->GetSpacing()[2])));
  const std::vector<int> slices = EveryNthSlice(binary, step);
  const ContourStack stack = ContoursFromLabels(binary, slices);
  row.Slices = int(stack.Slices.size());
  StackRankingOptions options;
  options.Ranking = ranking;
  const StackTopology topology = RankStack(stack, options);
  const std::vector<TopologyCandidate> chosen = ChosenCandidates(topology, 0);
  StackSurfaceOptions surface;
  surface.Smoothing = smoothing;
  const StackMeshResult mesh = BuildStackSurface(stack, chosen, surface);
  row.Components = mesh.Check.Components;
  row.SelfIntersecting = mesh.SelfIntersecting;
  row.IntersectingPairs = mesh.Intersections.IntersectingPairs;
  const SelfIntersectionCheck initial = CheckSelfIntersection(mesh.Initial);
  row.InitialIntersectingPairs = initial.IntersectingPairs;
  if (std::getenv("PVG_DEBUG_PAIRS"))
  {
    for (const auto& pair : initial.Pairs)
    {
      for (int t : pair)
      {
        std::cerr << "tri " << t << ":";
        for (int v : mesh.Initial.Triangles[std::size_t(t)])
        {
          const auto& p = mesh.Initial.Points[std::size_t(v)];
          std::cerr << " [" << v << "](" << p[0] << "," << p[1] << "," << p[2] << ")";
        }
        std::cerr << "\n";
      }
    }
    for (std::size_t s = 0; s < chosen.size(); ++s)
    {
      std::cerr << "interspace " << s << " z " << stack.Slices[s].Z << "-" << stack.Slices[s + 1].Z
                << " contours " << stack.Slices[s].Contours.size() << "/"
                << stack.Slices[s + 1].Contours.size() << " ops lower "
                << chosen[s].Lower.Operators.size() << " upper " << chosen[s].Upper.Operators.size();
      for (const auto* t : { &chosen[s].Lower, &chosen[s].Upper })
      {
        for (const auto& op : t->Operators)
        {
          std::cerr << " " << int(op.Type) << ":" << op.First << "," << op.Second;
        }
        std::cerr << " |";
      }
      std::cerr << "\n";
    }
  }
  for (const auto& pair : initial.Pairs)
  {
    double z = 0.0;
    for (int v : mesh.Initial.Triangles[std::size_t(pair[0])])
    {
      z += mesh.Initial.Points[std::size_t(v)][2] / 3.0;
    }
    row.InitialPairHeights += std::to_string(int(std::lround(z))) + " ";
  }
  const auto voxels = Voxelise(mesh.Smoothed, binary);
  row.Topology = Compare(binary, voxels, slices.front(), slices.back());
  const auto baseline = ShapeBasedInterpolation(binary, slices);
  row.Baseline = Compare(binary, baseline, slices.front(), slices.back());
  row.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return row;
}
}
}
