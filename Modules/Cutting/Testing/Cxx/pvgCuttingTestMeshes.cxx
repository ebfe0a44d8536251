// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgCuttingTestMeshes.h"

#include "vtkCellArray.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPolyData.h"

#include <cmath>
#include <functional>
#include <map>
#include <numeric>

namespace pvg
{
namespace test
{
IndexedMesh Cube(double h, const Vec3& c)
{
  IndexedMesh mesh;
  for (int i = 0; i < 8; ++i)
  {
    mesh.Points.push_back(
      { c[0] + ((i & 1) ? h : -h), c[1] + ((i & 2) ? h : -h), c[2] + ((i & 4) ? h : -h) });
  }
  const int quads[6][4] = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 },
                            { 2, 6, 7, 3 }, { 0, 4, 6, 2 }, { 1, 3, 7, 5 } };
  for (const auto& q : quads)
  {
    mesh.Triangles.push_back({ q[0], q[1], q[2] });
    mesh.Triangles.push_back({ q[0], q[2], q[3] });
  }
  return mesh;
}

IndexedMesh Sphere(double radius, int rings, int segments, const Vec3& c)
{
  IndexedMesh mesh;
  const double pi = std::acos(-1.0);
  mesh.Points.push_back({ c[0], c[1], c[2] + radius });
  for (int i = 1; i < rings; ++i)
  {
    const double theta = pi * i / rings;
    for (int j = 0; j < segments; ++j)
    {
      const double phi = 2 * pi * j / segments;
      mesh.Points.push_back({ c[0] + radius * std::sin(theta) * std::cos(phi),
                              c[1] + radius * std::sin(theta) * std::sin(phi),
                              c[2] + radius * std::cos(theta) });
    }
  }
  mesh.Points.push_back({ c[0], c[1], c[2] - radius });
  const int south = static_cast<int>(mesh.Points.size()) - 1;
  auto at = [&](int ring, int j) { return 1 + (ring - 1) * segments + (j % segments); };
  for (int j = 0; j < segments; ++j)
  {
    mesh.Triangles.push_back({ 0, at(1, j), at(1, j + 1) });
    mesh.Triangles.push_back({ south, at(rings - 1, j + 1), at(rings - 1, j) });
  }
  for (int i = 1; i < rings - 1; ++i)
  {
    for (int j = 0; j < segments; ++j)
    {
      mesh.Triangles.push_back({ at(i, j), at(i + 1, j), at(i + 1, j + 1) });
      mesh.Triangles.push_back({ at(i, j), at(i + 1, j + 1), at(i, j + 1) });
    }
  }
  return mesh;
}

IndexedMesh Torus(double R, double r, int around, int tube)
{
  IndexedMesh mesh;
  const double pi = std::acos(-1.0);
  for (int i = 0; i < around; ++i)
  {
    const double u = 2 * pi * (i + 0.5) / around; // half a step: no vertex on the axes' planes
    for (int j = 0; j < tube; ++j)
    {
      const double v = 2 * pi * (j + 0.25) / tube;
      mesh.Points.push_back({ (R + r * std::cos(v)) * std::cos(u),
                              (R + r * std::cos(v)) * std::sin(u), r * std::sin(v) });
    }
  }
  auto at = [&](int i, int j) { return (i % around) * tube + (j % tube); };
  for (int i = 0; i < around; ++i)
  {
    for (int j = 0; j < tube; ++j)
    {
      mesh.Triangles.push_back({ at(i, j), at(i + 1, j), at(i + 1, j + 1) });
      mesh.Triangles.push_back({ at(i, j), at(i + 1, j + 1), at(i, j + 1) });
    }
  }
  return mesh;
}

IndexedMesh UPrism()
{
  const double polygon[8][2] = { { 0, 0 }, { 3, 0 }, { 3, 3 }, { 2, 3 },
                                 { 2, 1 }, { 1, 1 }, { 1, 3 }, { 0, 3 } };
  // The U as six counter-clockwise triangles of its own corners.
  const int triangles[6][3] = { { 0, 1, 4 }, { 0, 4, 5 }, { 1, 2, 3 },
                                { 1, 3, 4 }, { 0, 5, 6 }, { 0, 6, 7 } };
  IndexedMesh mesh;
  for (int z = 0; z < 2; ++z)
  {
    for (const auto& p : polygon)
    {
      mesh.Points.push_back({ p[0], p[1], static_cast<double>(z) });
    }
  }
  for (const auto& t : triangles)
  {
    mesh.Triangles.push_back({ t[0], t[2], t[1] });             // bottom, facing -z
    mesh.Triangles.push_back({ 8 + t[0], 8 + t[1], 8 + t[2] }); // top, facing +z
  }
  for (int i = 0; i < 8; ++i)
  {
    const int k = (i + 1) % 8;
    mesh.Triangles.push_back({ i, k, 8 + k });
    mesh.Triangles.push_back({ i, 8 + k, 8 + i });
  }
  return mesh;
}

Camera TopCamera(const Vec3& centre, double scale)
{
  Camera camera;
  camera.Position = { centre[0], centre[1], centre[2] + 10 * scale };
  camera.FocalPoint = centre;
  camera.ViewUp = { 0, 1, 0 };
  camera.ParallelProjection = true;
  camera.ParallelScale = scale;
  camera.ClippingRange = { 0.1, 100 * scale };
  camera.WindowSize = { 600, 600 };
  return camera;
}

Stroke WorldLineStroke(const Camera& camera, double x0, double y0, double x1, double y1, int n)
{
  const CameraFrame frame(camera);
  Stroke stroke;
  stroke.Camera = camera;
  stroke.Closed = false;
  for (int k = 0; k < n; ++k)
  {
    const double t = static_cast<double>(k) / (n - 1);
    const auto d = frame.Project({ x0 + t * (x1 - x0), y0 + t * (y1 - y0), 0.0 });
    stroke.Points.push_back({ d[0], d[1] });
  }
  return stroke;
}

IndexedMesh ReadPLY(const std::string& path)
{
  IndexedMesh mesh;
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* data = reader->GetOutput();
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
  {
    Vec3 p;
    data->GetPoint(i, p.data());
    mesh.Points.push_back(p);
  }
  vtkNew<vtkIdList> ids;
  vtkCellArray* polys = data->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(ids);)
  {
    for (vtkIdType k = 1; k + 1 < ids->GetNumberOfIds(); ++k)
    {
      mesh.Triangles.push_back({ static_cast<int>(ids->GetId(0)), static_cast<int>(ids->GetId(k)),
                                 static_cast<int>(ids->GetId(k + 1)) });
    }
  }
  return mesh;
}

int CapComponents(const IndexedMesh& mesh)
{
  std::vector<int> parent(mesh.Triangles.size());
  std::iota(parent.begin(), parent.end(), 0);
  std::function<int(int)> find = [&](int x) {
    return parent[x] == x ? x : parent[x] = find(parent[x]);
  };
  std::map<std::pair<int, int>, int> edgeOwner;
  for (std::size_t t = 0; t < mesh.Triangles.size(); ++t)
  {
    if (mesh.Patches[t] != CapPatch)
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      int a = mesh.Triangles[t][k], b = mesh.Triangles[t][(k + 1) % 3];
      if (a > b)
      {
        std::swap(a, b);
      }
      auto found = edgeOwner.emplace(std::make_pair(a, b), static_cast<int>(t));
      if (!found.second)
      {
        parent[find(static_cast<int>(t))] = find(found.first->second);
      }
    }
  }
  int components = 0;
  for (std::size_t t = 0; t < mesh.Triangles.size(); ++t)
  {
    components +=
      (mesh.Patches[t] == CapPatch && find(static_cast<int>(t)) == static_cast<int>(t)) ? 1 : 0;
  }
  return components;
}

double CapArea(const IndexedMesh& mesh)
{
  double area = 0;
  for (std::size_t t = 0; t < mesh.Triangles.size(); ++t)
  {
    if (mesh.Patches[t] == CapPatch)
    {
      const auto& tri = mesh.Triangles[t];
      area += 0.5 *
        Norm(Cross(Sub(mesh.Points[tri[1]], mesh.Points[tri[0]]),
                   Sub(mesh.Points[tri[2]], mesh.Points[tri[0]])));
    }
  }
  return area;
}
}
}
