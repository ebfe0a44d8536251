// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgOutlineStroke.h"

#include "pvgError.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFlyingEdges2D.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStripper.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace pvg
{
namespace testing
{
Stroke OutlineStroke(vtkImageData* mask, const Camera& camera, double jitter, unsigned seed,
                     bool clockwise, double spacing)
{
  const CameraFrame frame(camera);
  const int w = camera.WindowSize[0], h = camera.WindowSize[1];
  vtkNew<vtkImageData> screen;
  screen->SetDimensions(w, h, 1);
  screen->AllocateScalars(VTK_FLOAT, 1);
  auto* pixels = static_cast<float*>(screen->GetScalarPointer());
  std::fill(pixels, pixels + std::size_t(w) * h, 0.0f);

  // Splat each voxel as a square about its projected size, so that the projection is solid.
  int dims[3];
  double spacingV[3], origin[3];
  mask->GetDimensions(dims);
  mask->GetSpacing(spacingV);
  mask->GetOrigin(origin);
  vtkDataArray* values = mask->GetPointData()->GetScalars();
  double centre[3];
  for (int a = 0; a < 3; ++a)
  {
    centre[a] = origin[a] + 0.5 * spacingV[a] * (dims[a] - 1);
  }
  const double voxel = *std::max_element(spacingV, spacingV + 3);
  const int half = std::max(
    1,
    static_cast<int>(std::ceil(
      0.5 * voxel / frame.WorldPerPixel(frame.Depth({ centre[0], centre[1], centre[2] })))));
  bool any = false;
  for (vtkIdType id = 0, n = values->GetNumberOfTuples(); id < n; ++id)
  {
    if (values->GetComponent(id, 0) == 0.0)
    {
      continue;
    }
    const int i = static_cast<int>(id % dims[0]);
    const int j = static_cast<int>((id / dims[0]) % dims[1]);
    const int k = static_cast<int>(id / (vtkIdType(dims[0]) * dims[1]));
    const auto d = frame.Project(
      { origin[0] + spacingV[0] * i, origin[1] + spacingV[1] * j, origin[2] + spacingV[2] * k });
    const int px = static_cast<int>(std::floor(d[0])), py = static_cast<int>(std::floor(d[1]));
    for (int y = std::max(0, py - half); y <= std::min(h - 1, py + half); ++y)
    {
      for (int x = std::max(0, px - half); x <= std::min(w - 1, px + half); ++x)
      {
        pixels[std::size_t(y) * w + x] = 1.0f;
        any = true;
      }
    }
  }
  if (!any)
  {
    throw Error("the mask projects to nothing in the window");
  }

  // Trace the outline at 0.5 and keep the longest loop.
  vtkNew<vtkFlyingEdges2D> contour;
  contour->SetInputData(screen);
  contour->SetValue(0, 0.5);
  vtkNew<vtkStripper> strip;
  strip->SetInputConnection(contour->GetOutputPort());
  strip->JoinContiguousSegmentsOn();
  strip->Update();
  vtkPolyData* lines = strip->GetOutput();
  Polyline2 outline;
  vtkNew<vtkIdList> cell;
  for (vtkIdType c = 0; c < lines->GetNumberOfLines(); ++c)
  {
    lines->GetLines()->GetCellAtId(c, cell);
    if (cell->GetNumberOfIds() <= static_cast<vtkIdType>(outline.size()))
    {
      continue;
    }
    outline.clear();
    for (vtkIdType k = 0; k < cell->GetNumberOfIds(); ++k)
    {
      double p[3];
      lines->GetPoint(cell->GetId(k), p);
      outline.push_back({ p[0] + 0.5, p[1] + 0.5 }); // pixel centres to display coordinates
    }
  }
  if (outline.size() > 2 && outline.front() == outline.back())
  {
    outline.pop_back();
  }
  // A hand is smoother than pixel stairs: average neighbours, then resample evenly.
  Polyline2 smooth = ResampleEvenly(outline, 1.0, true);
  for (int pass = 0; pass < 3; ++pass)
  {
    Polyline2 next = smooth;
    const std::size_t n = smooth.size();
    for (std::size_t i = 0; i < n; ++i)
    {
      for (int a = 0; a < 2; ++a)
      {
        double sum = 0.0;
        for (int t = -2; t <= 2; ++t)
        {
          sum += smooth[(i + n + t) % n][a];
        }
        next[i][a] = sum / 5.0;
      }
    }
    smooth = next;
  }
  Polyline2 points = ResampleEvenly(smooth, spacing, true);
  if ((SignedArea(points) < 0.0) != clockwise)
  {
    std::reverse(points.begin(), points.end());
  }

  // Smooth wobble of at most `jitter` pixels along the outline's normal.
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> phase(0.0, 6.283185307179586), unit(-1.0, 1.0);
  std::uniform_int_distribution<int> low(3, 7), high(11, 23);
  const double f1 = low(random), f2 = high(random), p1 = phase(random), p2 = phase(random);
  const std::size_t n = points.size();
  Polyline2 jittered(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    const Point2& a = points[(i + n - 1) % n];
    const Point2& b = points[(i + 1) % n];
    const double tx = b[0] - a[0], ty = b[1] - a[1], tl = std::hypot(tx, ty);
    const double s = double(i) / n * 6.283185307179586;
    const double offset =
      jitter * (0.55 * std::sin(f1 * s + p1) + 0.3 * std::sin(f2 * s + p2) + 0.15 * unit(random));
    jittered[i] = { points[i][0] + offset * ty / tl, points[i][1] - offset * tx / tl };
  }
  Stroke stroke;
  stroke.Camera = camera;
  stroke.Points = jittered;
  stroke.Closed = true;
  return stroke;
}

double Dice(vtkImageData* a, vtkImageData* b)
{
  vtkDataArray* x = a ? a->GetPointData()->GetScalars() : nullptr;
  vtkDataArray* y = b ? b->GetPointData()->GetScalars() : nullptr;
  if (!x || !y)
  {
    return 0.0;
  }
  double both = 0, nx = 0, ny = 0;
  for (vtkIdType i = 0, n = std::min(x->GetNumberOfTuples(), y->GetNumberOfTuples()); i < n; ++i)
  {
    const bool p = x->GetComponent(i, 0) != 0, q = y->GetComponent(i, 0) != 0;
    nx += p;
    ny += q;
    both += p && q;
  }
  return nx + ny > 0 ? 2 * both / (nx + ny) : 1.0;
}
}
}
