// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgCatcherCoverage.h"

#include "vtkPVGStroke.h"

#include <vtkCamera.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace pvg
{
namespace
{
// Even-odd rule: whether (x, y) lies inside the polygon.
bool Inside(const std::vector<double>& xs, const std::vector<double>& ys, double x, double y)
{
  bool in = false;
  for (std::size_t i = 0, j = xs.size() - 1; i < xs.size(); j = i++)
  {
    if ((ys[i] > y) != (ys[j] > y) && x < (xs[j] - xs[i]) * (y - ys[i]) / (ys[j] - ys[i]) + xs[i])
    {
      in = !in;
    }
  }
  return in;
}
}

double StrokeCoverage(vtkImageData* mask, vtkPVGStroke* stroke, double cell)
{
  if (!mask || !stroke || !stroke->IsClosed() || stroke->GetNumberOfPoints() < 3 ||
      !mask->GetPointData()->GetScalars())
  {
    return -1.0;
  }
  int window[2];
  stroke->GetWindowSize(window);
  if (window[0] <= 0 || window[1] <= 0)
  {
    return -1.0;
  }
  const int nx = static_cast<int>(std::ceil(window[0] / cell));
  const int ny = static_cast<int>(std::ceil(window[1] / cell));
  std::vector<double> xs, ys;
  for (int i = 0; i < stroke->GetNumberOfPoints(); ++i)
  {
    double p[2];
    stroke->GetPoint(i, p);
    xs.push_back(p[0]);
    ys.push_back(p[1]);
  }

  // World to display pixels through the stroke's camera (VTK's composite projection: world to
  // normalised device coordinates for the window's aspect).
  vtkNew<vtkCamera> camera;
  stroke->GetCamera(camera);
  vtkMatrix4x4* m = camera->GetCompositeProjectionTransformMatrix(
    static_cast<double>(window[0]) / window[1], -1.0, 1.0);
  std::vector<char> covered(static_cast<std::size_t>(nx) * ny, 0);
  int dims[3];
  mask->GetDimensions(dims);
  double origin[3], spacing[3];
  mask->GetOrigin(origin);
  mask->GetSpacing(spacing);
  // A voxel covers about its largest spacing on screen: half of that, in pixels, around it.
  vtkDataArray* labels = mask->GetPointData()->GetScalars();
  auto project = [m, window](const double w[3], double d[2]) {
    double h[4] = { w[0], w[1], w[2], 1.0 }, n[4];
    m->MultiplyPoint(h, n);
    if (n[3] <= 0.0)
    {
      return false;
    }
    d[0] = (n[0] / n[3] + 1.0) * 0.5 * window[0];
    d[1] = (n[1] / n[3] + 1.0) * 0.5 * window[1];
    return true;
  };
  const double c[3] = { origin[0] + spacing[0] * dims[0] / 2, origin[1] + spacing[1] * dims[1] / 2,
                        origin[2] + spacing[2] * dims[2] / 2 };
  const double step = std::max({ spacing[0], spacing[1], spacing[2] });
  const double c2[3] = { c[0] + step, c[1], c[2] };
  double a[2], b[2];
  double radius = cell / 2;
  if (project(c, a) && project(c2, b))
  {
    radius = std::max(radius, 0.5 * std::hypot(a[0] - b[0], a[1] - b[1]));
  }
  const vtkIdType n = labels->GetNumberOfTuples();
  for (vtkIdType id = 0; id < n; ++id)
  {
    if (labels->GetComponent(id, 0) == 0.0)
    {
      continue;
    }
    const int i = static_cast<int>(id % dims[0]);
    const int j = static_cast<int>((id / dims[0]) % dims[1]);
    const int k = static_cast<int>(id / (static_cast<vtkIdType>(dims[0]) * dims[1]));
    const double w[3] = { origin[0] + i * spacing[0], origin[1] + j * spacing[1],
                          origin[2] + k * spacing[2] };
    double d[2];
    if (!project(w, d))
    {
      continue;
    }
    const int x0 = std::max(0, static_cast<int>((d[0] - radius) / cell));
    const int x1 = std::min(nx - 1, static_cast<int>((d[0] + radius) / cell));
    const int y0 = std::max(0, static_cast<int>((d[1] - radius) / cell));
    const int y1 = std::min(ny - 1, static_cast<int>((d[1] + radius) / cell));
    for (int y = y0; y <= y1; ++y)
    {
      for (int x = x0; x <= x1; ++x)
      {
        covered[static_cast<std::size_t>(y) * nx + x] = 1;
      }
    }
  }
  long inside = 0, hit = 0;
  for (int y = 0; y < ny; ++y)
  {
    for (int x = 0; x < nx; ++x)
    {
      if (Inside(xs, ys, (x + 0.5) * cell, (y + 0.5) * cell))
      {
        ++inside;
        hit += covered[static_cast<std::size_t>(y) * nx + x];
      }
    }
  }
  return inside > 0 ? static_cast<double>(hit) / inside : -1.0;
}
}
