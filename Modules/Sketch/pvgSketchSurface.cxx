#include "pvgSketchSurface.h"

#include <vtkCellArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>

#include <cmath>
#include <unordered_map>

namespace pvg
{
namespace
{
constexpr double IsoValue = 0.49; // not a multiple of 1/64: never exactly on a lattice point
}

SketchSurface::SketchSurface(std::uint8_t state)
  : State(state)
{
}

void SketchSurface::Extract(const SketchGrid& grid, int brick, Piece& piece) const
{
  piece = Piece();
  const int n = grid.Size(), bricks = grid.BricksPerAxis();
  const int b[3] = { brick % bricks, (brick / bricks) % bricks, brick / (bricks * bricks) };
  // Skip bricks whose neighbourhood holds no voxel at all.
  bool occupied = false;
  for (int z = std::max(0, b[2] - 1); z <= std::min(bricks - 1, b[2] + 1) && !occupied; ++z)
  {
    for (int y = std::max(0, b[1] - 1); y <= std::min(bricks - 1, b[1] + 1) && !occupied; ++y)
    {
      for (int x = std::max(0, b[0] - 1); x <= std::min(bricks - 1, b[0] + 1) && !occupied; ++x)
      {
        occupied = grid.BrickOccupied((z * bricks + y) * bricks + x);
      }
    }
  }
  if (!occupied)
  {
    return;
  }
  int lo[3], hi[3]; // owned cells (lower corners), inclusive
  for (int a = 0; a < 3; ++a)
  {
    lo[a] = b[a] * SketchBrickSize - (b[a] == 0 ? 1 : 0);
    hi[a] = std::min(b[a] * SketchBrickSize + SketchBrickSize - 1, n - 1);
  }
  // Indicator over voxels [lo - 1, hi + 2], blurred onto points [lo, hi + 1].
  int vd[3], pd[3];
  for (int a = 0; a < 3; ++a)
  {
    vd[a] = hi[a] - lo[a] + 4;
    pd[a] = hi[a] - lo[a] + 2;
  }
  std::vector<float> field(std::size_t(vd[0]) * vd[1] * vd[2]);
  std::size_t inside = 0;
  for (int k = 0; k < vd[2]; ++k)
  {
    for (int j = 0; j < vd[1]; ++j)
    {
      for (int i = 0; i < vd[0]; ++i)
      {
        const bool in = grid.At(lo[0] - 1 + i, lo[1] - 1 + j, lo[2] - 1 + k) == this->State;
        field[(std::size_t(k) * vd[1] + j) * vd[0] + i] = in ? 1.0f : 0.0f;
        inside += in;
      }
    }
  }
  if (inside == 0 || inside == field.size())
  {
    return;
  }
  // Separable [1 2 1] / 4 along x, y, z (interior of the voxel box = the points).
  auto at = [&](std::vector<float>& f, int i, int j, int k) -> float& {
    return f[(std::size_t(k) * vd[1] + j) * vd[0] + i];
  };
  std::vector<float> tmp(field.size(), 0.0f);
  for (int k = 0; k < vd[2]; ++k)
    for (int j = 0; j < vd[1]; ++j)
      for (int i = 1; i + 1 < vd[0]; ++i)
        at(tmp, i, j, k) = 0.25f * (at(field, i - 1, j, k) + 2.0f * at(field, i, j, k) + at(field, i + 1, j, k));
  for (int k = 0; k < vd[2]; ++k)
    for (int j = 1; j + 1 < vd[1]; ++j)
      for (int i = 1; i + 1 < vd[0]; ++i)
        at(field, i, j, k) = 0.25f * (at(tmp, i, j - 1, k) + 2.0f * at(tmp, i, j, k) + at(tmp, i, j + 1, k));
  vtkNew<vtkFloatArray> scalars;
  scalars->SetNumberOfTuples(vtkIdType(pd[0]) * pd[1] * pd[2]);
  float* out = scalars->GetPointer(0);
  for (int k = 1; k + 1 < vd[2]; ++k)
    for (int j = 1; j + 1 < vd[1]; ++j)
      for (int i = 1; i + 1 < vd[0]; ++i)
        out[(std::size_t(k - 1) * pd[1] + (j - 1)) * pd[0] + (i - 1)] =
          0.25f * (at(field, i, j, k - 1) + 2.0f * at(field, i, j, k) + at(field, i, j, k + 1));

  vtkNew<vtkImageData> image;
  image->SetExtent(lo[0], hi[0] + 1, lo[1], hi[1] + 1, lo[2], hi[2] + 1);
  image->SetOrigin(-1.0, -1.0, -1.0);
  image->SetSpacing(grid.Spacing(), grid.Spacing(), grid.Spacing());
  image->GetPointData()->SetScalars(scalars);
  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputData(image);
  contour->SetValue(0, IsoValue);
  contour->ComputeNormalsOff();
  contour->ComputeGradientsOff();
  contour->ComputeScalarsOff();
  contour->InterpolateAttributesOff();
  contour->Update();
  vtkPolyData* mesh = contour->GetOutput();
  const vtkIdType points = mesh->GetNumberOfPoints();
  if (points == 0)
  {
    return;
  }
  piece.Points.resize(std::size_t(points) * 3);
  piece.Keys.assign(std::size_t(points), -1);
  const double h = grid.Spacing();
  const std::int64_t side = n + 2;
  for (vtkIdType p = 0; p < points; ++p)
  {
    double x[3];
    mesh->GetPoint(p, x);
    double f[3];
    bool seam = false;
    for (int a = 0; a < 3; ++a)
    {
      piece.Points[3 * p + a] = float(x[a]);
      f[a] = (x[a] + 1.0) / h;
      seam = seam || std::abs(f[a] - lo[a]) < 1e-3 || std::abs(f[a] - (hi[a] + 1)) < 1e-3;
    }
    if (seam)
    {
      int edge = 0;
      double frac = -1.0;
      for (int a = 0; a < 3; ++a)
      {
        const double d = std::abs(f[a] - std::round(f[a]));
        if (d > frac)
        {
          frac = d;
          edge = a;
        }
      }
      std::int64_t l[3];
      for (int a = 0; a < 3; ++a)
      {
        l[a] = (a == edge ? std::int64_t(std::floor(f[a])) : std::int64_t(std::llround(f[a]))) + 1;
      }
      piece.Keys[p] = ((l[2] * side + l[1]) * side + l[0]) * 3 + edge;
    }
  }
  vtkCellArray* polys = mesh->GetPolys();
  piece.Triangles.reserve(std::size_t(polys->GetNumberOfCells()) * 3);
  vtkIdType count;
  const vtkIdType* ids;
  for (polys->InitTraversal(); polys->GetNextCell(count, ids);)
  {
    if (count == 3)
    {
      piece.Triangles.insert(piece.Triangles.end(), ids, ids + 3);
    }
  }
}

std::size_t SketchSurface::Update(const SketchGrid& grid, const std::vector<int>& bricks)
{
  if (this->GridSize != grid.Size() || this->Pieces.size() != std::size_t(grid.BrickCount()))
  {
    this->GridSize = grid.Size();
    this->Pieces.assign(std::size_t(grid.BrickCount()), Piece());
    std::vector<int> all(std::size_t(grid.BrickCount()));
    for (std::size_t b = 0; b < all.size(); ++b)
    {
      all[b] = int(b);
    }
    return this->Update(grid, all);
  }
  std::vector<std::uint8_t> had(bricks.size());
  vtkSMPTools::For(0, vtkIdType(bricks.size()), [&](vtkIdType first, vtkIdType last) {
    for (vtkIdType t = first; t < last; ++t)
    {
      Piece& piece = this->Pieces[bricks[t]];
      const bool before = !piece.Triangles.empty();
      this->Extract(grid, bricks[t], piece);
      had[t] = std::uint8_t((before ? 2 : 0) | (piece.Triangles.empty() ? 0 : 1));
    }
  });
  this->Extracted = 0;
  for (std::uint8_t h : had)
  {
    this->Extracted += h & 1;
    this->Modified = this->Modified || h != 0;
  }
  return this->Extracted;
}

std::size_t SketchSurface::TriangleCount() const
{
  std::size_t n = 0;
  for (const Piece& piece : this->Pieces)
  {
    n += piece.Triangles.size() / 3;
  }
  return n;
}

vtkSmartPointer<vtkPolyData> SketchSurface::Mesh()
{
  if (this->Merged && !this->Modified)
  {
    return this->Merged;
  }
  std::size_t points = 0, triangles = 0, seams = 0;
  for (const Piece& piece : this->Pieces)
  {
    points += piece.Keys.size();
    triangles += piece.Triangles.size() / 3;
    for (std::int64_t key : piece.Keys)
    {
      seams += key >= 0;
    }
  }
  std::unordered_map<std::int64_t, vtkIdType> welded;
  welded.reserve(seams);
  vtkNew<vtkFloatArray> coordinates;
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(vtkIdType(points));
  float* xyz = coordinates->GetPointer(0);
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfTuples(vtkIdType(triangles) + 1);
  connectivity->SetNumberOfTuples(vtkIdType(triangles) * 3);
  vtkIdType* off = offsets->GetPointer(0);
  vtkIdType* conn = connectivity->GetPointer(0);
  vtkIdType next = 0, cell = 0;
  std::vector<vtkIdType> map;
  for (const Piece& piece : this->Pieces)
  {
    map.resize(piece.Keys.size());
    for (std::size_t p = 0; p < piece.Keys.size(); ++p)
    {
      if (piece.Keys[p] >= 0)
      {
        const auto found = welded.emplace(piece.Keys[p], next);
        if (!found.second)
        {
          map[p] = found.first->second;
          continue;
        }
      }
      map[p] = next;
      std::copy(&piece.Points[3 * p], &piece.Points[3 * p] + 3, xyz + 3 * next);
      ++next;
    }
    for (std::size_t t = 0; t < piece.Triangles.size(); t += 3)
    {
      off[cell] = 3 * cell;
      conn[3 * cell] = map[piece.Triangles[t]];
      conn[3 * cell + 1] = map[piece.Triangles[t + 1]];
      conn[3 * cell + 2] = map[piece.Triangles[t + 2]];
      ++cell;
    }
  }
  off[cell] = 3 * cell;
  coordinates->SetNumberOfTuples(next);
  vtkNew<vtkPoints> pts;
  pts->SetData(coordinates);
  vtkNew<vtkCellArray> polys;
  polys->SetData(offsets, connectivity);
  this->Merged = vtkSmartPointer<vtkPolyData>::New();
  this->Merged->SetPoints(pts);
  this->Merged->SetPolys(polys);
  this->Modified = false;
  return this->Merged;
}
}
