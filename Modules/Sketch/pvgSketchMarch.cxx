// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgSketchMarch.h"

#include <vtkMarchingCubesTriangleCases.h>

#include <array>

namespace pvg
{
namespace
{
// The cube's corners (bit 0: +x, bit 1 with bit 0 as below, bit 2: +z) in the order of VTK's
// case table: 0 (0,0,0), 1 (1,0,0), 2 (1,1,0), 3 (0,1,0), then the same at z + 1.
constexpr int Corner[8][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 },
                               { 0, 0, 1 }, { 1, 0, 1 }, { 1, 1, 1 }, { 0, 1, 1 } };
// The table's twelve edges as corner pairs.
constexpr int EdgeCorners[12][2] = { { 0, 1 }, { 1, 2 }, { 3, 2 }, { 0, 3 }, { 4, 5 }, { 5, 6 },
                                     { 7, 6 }, { 4, 7 }, { 0, 4 }, { 1, 5 }, { 3, 7 }, { 2, 6 } };
}

void MarchBox(const float* values, const int d[3], float level, MarchedBox& out)
{
  out.Points.clear();
  out.Triangles.clear();
  if (d[0] < 2 || d[1] < 2 || d[2] < 2)
  {
    return;
  }
  const std::size_t plane = std::size_t(d[0]) * d[1];
  const std::size_t count = plane * d[2];
  // The vertex on the lattice edge from point p along axis a: ids[3 p + a], -1 until made.
  thread_local std::vector<std::int32_t> ids;
  ids.assign(3 * count, -1);
  const vtkMarchingCubesTriangleCases* cases = vtkMarchingCubesTriangleCases::GetCases();
  std::size_t offset[8];
  for (int c = 0; c < 8; ++c)
  {
    offset[c] = Corner[c][0] + Corner[c][1] * std::size_t(d[0]) + Corner[c][2] * plane;
  }
  for (int k = 0; k + 1 < d[2]; ++k)
  {
    for (int j = 0; j + 1 < d[1]; ++j)
    {
      const std::size_t row = k * plane + std::size_t(j) * d[0];
      for (int i = 0; i + 1 < d[0]; ++i)
      {
        const std::size_t base = row + i;
        int index = 0;
        for (int c = 0; c < 8; ++c)
        {
          index |= values[base + offset[c]] >= level ? (1 << c) : 0;
        }
        if (index == 0 || index == 255)
        {
          continue;
        }
        const int* edges = cases[index].edges;
        for (int e = 0; edges[e] > -1; e += 3)
        {
          std::array<std::int32_t, 3> tri;
          for (int v = 0; v < 3; ++v)
          {
            const int* ends = EdgeCorners[edges[e + v]];
            int c0 = ends[0], c1 = ends[1];
            // The edge's lower end and its axis.
            int axis = 0;
            while (Corner[c0][axis] == Corner[c1][axis])
            {
              ++axis;
            }
            if (Corner[c0][axis] > Corner[c1][axis])
            {
              std::swap(c0, c1);
            }
            const std::size_t p = base + offset[c0];
            std::int32_t& id = ids[3 * p + axis];
            if (id < 0)
            {
              const float s0 = values[p], s1 = values[base + offset[c1]];
              const double t = double(level - s0) / double(s1 - s0);
              id = std::int32_t(out.Points.size() / 3);
              const double x[3] = { double(i + Corner[c0][0]), double(j + Corner[c0][1]),
                                    double(k + Corner[c0][2]) };
              for (int a = 0; a < 3; ++a)
              {
                out.Points.push_back(a == axis ? x[a] + t : x[a]);
              }
            }
            tri[v] = id;
          }
          out.Triangles.insert(out.Triangles.end(), tri.begin(), tri.end());
        }
      }
    }
  }
}
}
