// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgSketchSurface.h"

#include "pvgSketchMarch.h"

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkMultiBlockDataSet.h>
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
// The most a vertex moves towards the smoother level set, in voxels: the surface stays within
// one voxel of the model (the 0.49 level of one [1 2 1] pass lies within half a voxel of it).
constexpr double MaxShift = 0.5;
// [1 2 1] passes beyond the first for the field the vertices relax onto and the normals come
// from: 2 (total variance 1.5 voxel^2). Measured on a ball of radius 0.6 at 256^3, the RMS
// angle between vertex normals and the sphere's: 6.3 degrees from the once-blurred field, 3.7
// with one more pass, 2.6 with two, 2.0 with three, 1.4 with five; each pass widens the apron
// and costs extraction time (three passes: about 1.5 times one, measured on the loaded machine).
constexpr int SmoothPasses = 2;
}

SketchSurface::SketchSurface(std::uint8_t state)
  : State(state)
{
}

namespace
{
// A box of values over voxels or points, indexed (i, j, k) from its low corner.
template<class T>
struct Box3
{
  int D[3] = { 0, 0, 0 };
  std::vector<T> V;
  void Resize(const int d[3])
  {
    std::copy(d, d + 3, this->D);
    this->V.resize(std::size_t(d[0]) * d[1] * d[2]);
  }
  T& operator()(int i, int j, int k)
  {
    return this->V[(std::size_t(k) * this->D[1] + j) * this->D[0] + i];
  }
  T operator()(int i, int j, int k) const
  {
    return this->V[(std::size_t(k) * this->D[1] + j) * this->D[0] + i];
  }
  const T* Row(int i, int j, int k) const
  {
    return &this->V[(std::size_t(k) * this->D[1] + j) * this->D[0] + i];
  }
};

// One pass of a separable integer kernel (2 R + 1 taps, known at compile time so that the
// loop over a row unrolls and vectorises) along `axis`: the box shrinks by `crop` >= R on both
// sides of that axis, out(i) = sum_t taps[t] in(i + crop - R + t). Integer sums of the binary
// indicator are exact, so every brick computes bit for bit the same field values where their
// boxes overlap (seams coincide).
template<int R>
void Pass(const Box3<std::int32_t>& in, int axis, const int (&taps)[2 * R + 1], int crop,
          Box3<std::int32_t>& out)
{
  int d[3] = { in.D[0], in.D[1], in.D[2] };
  d[axis] -= 2 * crop;
  out.Resize(d);
  const std::size_t stride =
    axis == 0 ? 1 : axis == 1 ? std::size_t(in.D[0]) : std::size_t(in.D[0]) * in.D[1];
  const int shift[3] = { axis == 0 ? crop - R : 0, axis == 1 ? crop - R : 0,
                         axis == 2 ? crop - R : 0 };
  for (int k = 0; k < d[2]; ++k)
  {
    for (int j = 0; j < d[1]; ++j)
    {
      std::int32_t* __restrict o = &out(0, j, k);
      const std::int32_t* __restrict src = in.Row(shift[0], j + shift[1], k + shift[2]);
      for (int i = 0; i < d[0]; ++i)
      {
        std::int32_t sum = 0;
        for (int t = 0; t <= 2 * R; ++t)
        {
          sum += taps[t] * src[i + t * stride];
        }
        o[i] = sum;
      }
    }
  }
}

// The indicator filtered by a separable kernel along x, y and z, cropped by `crop` on every
// side, scaled by `scale` into floats.
template<int R>
void Filter(const Box3<std::int32_t>& indicator, const int (&taps)[2 * R + 1], int crop,
            float scale, Box3<float>& out)
{
  // Scratch boxes kept per thread: a brick's extraction allocates no field memory.
  thread_local Box3<std::int32_t> x, y, z;
  Pass<R>(indicator, 0, taps, crop, x);
  Pass<R>(x, 1, taps, crop, y);
  Pass<R>(y, 2, taps, crop, z);
  out.Resize(z.D);
  for (std::size_t v = 0; v < z.V.size(); ++v)
  {
    out.V[v] = float(z.V[v]) * scale;
  }
}

// [1 2 1] (the surface's field) and [1 2 1] three times over, [1 6 15 20 15 6 1] (the field the
// vertices relax onto): exactly the binomial kernels of one and of 1 + SmoothPasses passes.
constexpr int Taps121[3] = { 1, 2, 1 };
constexpr int Taps121Cubed[7] = { 1, 6, 15, 20, 15, 6, 1 };
static_assert(SmoothPasses == 2, "Taps121Cubed is [1 2 1] applied 1 + SmoothPasses times");

// Trilinear value and central-difference gradient (per voxel step) of `f` at box coordinates
// x, which must lie at least one voxel inside the box's valid part.
float Sample(const Box3<float>& f, const double x[3], double gradient[3])
{
  int c[3];
  double t[3];
  for (int a = 0; a < 3; ++a)
  {
    c[a] = int(std::floor(x[a]));
    t[a] = x[a] - c[a];
  }
  double value = 0.0;
  gradient[0] = gradient[1] = gradient[2] = 0.0;
  for (int corner = 0; corner < 8; ++corner)
  {
    const int o[3] = { corner & 1, (corner >> 1) & 1, (corner >> 2) & 1 };
    const int i = c[0] + o[0], j = c[1] + o[1], k = c[2] + o[2];
    const double w =
      (o[0] ? t[0] : 1.0 - t[0]) * (o[1] ? t[1] : 1.0 - t[1]) * (o[2] ? t[2] : 1.0 - t[2]);
    value += w * f(i, j, k);
    gradient[0] += w * 0.5 * (f(i + 1, j, k) - f(i - 1, j, k));
    gradient[1] += w * 0.5 * (f(i, j + 1, k) - f(i, j - 1, k));
    gradient[2] += w * 0.5 * (f(i, j, k + 1) - f(i, j, k - 1));
  }
  return float(value);
}
}

void SketchSurface::Extract(const SketchGrid& grid, int brick, Piece& piece) const
{
  // Cleared, not reallocated: a brick's arrays keep their memory from one edit to the next.
  piece.Points.clear();
  piece.Normals.clear();
  piece.Keys.clear();
  piece.Triangles.clear();
  const int n = grid.Size(), bricks = grid.BricksPerAxis();
  const int b[3] = { brick % bricks, (brick / bricks) % bricks, brick / (bricks * bricks) };
  int lo[3], hi[3]; // owned cells (lower corners), inclusive
  for (int a = 0; a < 3; ++a)
  {
    lo[a] = b[a] * SketchBrickSize - (b[a] == 0 ? 1 : 0);
    hi[a] = std::min(b[a] * SketchBrickSize + SketchBrickSize - 1, n - 1);
  }
  // The triangles come from the once-blurred field on points [lo, hi + 1], which depends on the
  // voxels [lo - 1, hi + 2]: none of them of this state, or all of them (inside the grid, which
  // is empty beyond), and the brick has no surface. The per-brick counts decide that without
  // reading a voxel, so the bricks inside a large model cost next to nothing.
  bool any = false, all = true;
  for (int a = 0; a < 3; ++a)
  {
    all = all && lo[a] - 1 >= 0 && hi[a] + 2 <= n - 1;
  }
  for (int z = std::max(0, b[2] - 1); z <= std::min(bricks - 1, b[2] + 1); ++z)
  {
    for (int y = std::max(0, b[1] - 1); y <= std::min(bricks - 1, b[1] + 1); ++y)
    {
      for (int x = std::max(0, b[0] - 1); x <= std::min(bricks - 1, b[0] + 1); ++x)
      {
        const int neighbour = (z * bricks + y) * bricks + x;
        const int count = grid.BrickStateCount(neighbour, this->State);
        any = any || count > 0;
        all = all && count == grid.BrickVoxels(neighbour);
      }
    }
  }
  if (!any || all)
  {
    return;
  }
  // Indicator over voxels [lo - A, hi + 1 + A]. One [1 2 1] pass gives the field whose 0.49
  // level is the surface, on points [lo, hi + 1]; a second pass and its gradient, on points
  // [lo - 1, hi + 2], give the smooth normals and the vertex relaxation.
  constexpr int A = 3 + SmoothPasses;
  static_assert(A == SketchSurfaceReach, "the dirty margin (pvgSketchGrid.h) must match the apron");
  // The indicator over voxels [lo - A, hi + 1 + A]; the fields on points [lo - F, hi + 1 + F]
  // with F = A - 3: the surface's on [lo, hi + 1] and, for the vertices' Newton step and
  // normals, on the margin that a step and its samples reach (Sample, below).
  constexpr int F = 2;
  thread_local Box3<std::int32_t> indicator;
  int d[3];
  for (int a = 0; a < 3; ++a)
  {
    d[a] = hi[a] - lo[a] + 2 + 2 * A;
  }
  indicator.Resize(d);
  std::size_t inside = 0;
  const std::uint8_t* voxels = grid.Data().data();
  for (int k = 0; k < d[2]; ++k)
  {
    const int z = lo[2] - A + k;
    for (int j = 0; j < d[1]; ++j)
    {
      const int y = lo[1] - A + j;
      std::int32_t* row = &indicator(0, j, k);
      if (z < 0 || y < 0 || z >= n || y >= n)
      {
        std::fill(row, row + d[0], 0);
        continue;
      }
      const std::uint8_t* source = voxels + grid.Offset(0, y, z);
      for (int i = 0; i < d[0]; ++i)
      {
        const int x = lo[0] - A + i;
        const bool in = x >= 0 && x < n && source[x] == this->State;
        row[i] = in ? 1 : 0;
        inside += in;
      }
    }
  }
  if (inside == 0 || inside == indicator.V.size())
  {
    return;
  }
  thread_local Box3<float> surfaceField, smoothField;
  Filter<1>(indicator, Taps121, A - F, 1.0f / 64.0f, surfaceField);
  // The surface's field on the brick's points [lo, hi + 1], marched (pvgSketchMarch.h).
  thread_local std::vector<float> values;
  thread_local MarchedBox marched;
  int pd[3];
  for (int a = 0; a < 3; ++a)
  {
    pd[a] = hi[a] - lo[a] + 2;
  }
  values.resize(std::size_t(pd[0]) * pd[1] * pd[2]);
  for (int k = 0; k < pd[2]; ++k)
    for (int j = 0; j < pd[1]; ++j)
      for (int i = 0; i < pd[0]; ++i)
        values[(std::size_t(k) * pd[1] + j) * pd[0] + i] = surfaceField(i + F, j + F, k + F);
  MarchBox(values.data(), pd, float(IsoValue), marched);
  const std::size_t points = marched.Points.size() / 3;
  if (points == 0)
  {
    return;
  }
  const Box3<float>& field = this->Smooth ? smoothField : surfaceField;
  if (this->Smooth)
  {
    Filter<3>(indicator, Taps121Cubed, A - F, 1.0f / 262144.0f, smoothField);
  }
  piece.Points.resize(std::size_t(points) * 3);
  piece.Normals.resize(std::size_t(points) * 3);
  piece.Keys.assign(std::size_t(points), -1);
  const double h = grid.Spacing();
  const std::int64_t side = n + 2;
  for (std::size_t p = 0; p < points; ++p)
  {
    double f[3];
    bool seam = false;
    for (int a = 0; a < 3; ++a)
    {
      f[a] = marched.Points[3 * p + a] + lo[a];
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
    // Box coordinates of the vertex; one Newton step onto the 0.49 level of the twice-blurred
    // field, at most MaxShift voxels, then the normal from that field's gradient there. A
    // vertex on a brick face is computed alike by both bricks (same field values).
    double q[3] = { f[0] - lo[0] + F, f[1] - lo[1] + F, f[2] - lo[2] + F };
    double g[3];
    if (this->Smooth)
    {
      const double value = Sample(field, q, g);
      const double g2 = g[0] * g[0] + g[1] * g[1] + g[2] * g[2];
      if (g2 > 1e-12)
      {
        double step = (IsoValue - value) / g2;
        const double length = std::abs(step) * std::sqrt(g2);
        if (length > MaxShift)
        {
          step *= MaxShift / length;
        }
        for (int a = 0; a < 3; ++a)
        {
          q[a] += step * g[a];
        }
        Sample(field, q, g);
      }
    }
    else
    {
      Sample(field, q, g);
    }
    const double gn = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
    for (int a = 0; a < 3; ++a)
    {
      piece.Points[3 * p + a] = float(-1.0 + (q[a] - F + lo[a]) * h);
      piece.Normals[3 * p + a] = gn > 0.0 ? float(-g[a] / gn) : 0.0f; // the field rises inwards
    }
  }
  piece.Triangles.assign(marched.Triangles.begin(), marched.Triangles.end());
}

std::size_t SketchSurface::Update(const SketchGrid& grid, const std::vector<int>& bricks)
{
  if (this->GridSize != grid.Size() || this->Bricks.size() != std::size_t(grid.BrickCount()))
  {
    this->GridSize = grid.Size();
    this->Bricks.assign(std::size_t(grid.BrickCount()), Piece());
    this->Stale.assign(std::size_t(grid.BrickCount()), 1);
    this->Blocks = nullptr;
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
      Piece& piece = this->Bricks[bricks[t]];
      const bool before = !piece.Triangles.empty();
      this->Extract(grid, bricks[t], piece);
      had[t] = std::uint8_t((before ? 2 : 0) | (piece.Triangles.empty() ? 0 : 1));
      if (had[t] != 0)
      {
        this->Stale[bricks[t]] = 1;
      }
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

void SketchSurface::SetSmooth(bool smooth)
{
  if (smooth != this->Smooth)
  {
    this->Smooth = smooth;
    this->GridSize = 0; // every brick again at the next Update
  }
}

vtkMultiBlockDataSet* SketchSurface::Pieces()
{
  const std::size_t count = this->Bricks.size();
  if (!this->Blocks || this->Blocks->GetNumberOfBlocks() != count)
  {
    this->Blocks = vtkSmartPointer<vtkMultiBlockDataSet>::New();
    this->Blocks->SetNumberOfBlocks(unsigned(count));
    this->Stale.assign(count, 1);
  }
  std::vector<unsigned> stale;
  for (std::size_t b = 0; b < count; ++b)
  {
    if (this->Stale[b])
    {
      stale.push_back(unsigned(b));
    }
  }
  // Build the changed blocks' arrays in parallel, then set them (vtkMultiBlockDataSet is not
  // thread safe).
  std::vector<vtkSmartPointer<vtkPolyData>> built(stale.size());
  vtkSMPTools::For(0, vtkIdType(stale.size()), [&](vtkIdType first, vtkIdType last) {
    for (vtkIdType t = first; t < last; ++t)
    {
      const Piece& piece = this->Bricks[stale[t]];
      if (piece.Triangles.empty())
      {
        continue;
      }
      const vtkIdType points = vtkIdType(piece.Keys.size()),
                      triangles = vtkIdType(piece.Triangles.size() / 3);
      vtkNew<vtkFloatArray> coordinates, normals;
      coordinates->SetNumberOfComponents(3);
      coordinates->SetNumberOfTuples(points);
      std::copy(piece.Points.begin(), piece.Points.end(), coordinates->GetPointer(0));
      normals->SetName("Normals");
      normals->SetNumberOfComponents(3);
      normals->SetNumberOfTuples(points);
      std::copy(piece.Normals.begin(), piece.Normals.end(), normals->GetPointer(0));
      vtkNew<vtkIdTypeArray> offsets, connectivity;
      offsets->SetNumberOfTuples(triangles + 1);
      connectivity->SetNumberOfTuples(triangles * 3);
      vtkIdType* off = offsets->GetPointer(0);
      for (vtkIdType c = 0; c <= triangles; ++c)
      {
        off[c] = 3 * c;
      }
      std::copy(piece.Triangles.begin(), piece.Triangles.end(), connectivity->GetPointer(0));
      vtkNew<vtkPoints> pts;
      pts->SetData(coordinates);
      vtkNew<vtkCellArray> polys;
      polys->SetData(offsets, connectivity);
      built[t] = vtkSmartPointer<vtkPolyData>::New();
      built[t]->SetPoints(pts);
      built[t]->SetPolys(polys);
      built[t]->GetPointData()->SetNormals(normals);
    }
  });
  for (std::size_t t = 0; t < stale.size(); ++t)
  {
    this->Blocks->SetBlock(stale[t], built[t]);
    this->Stale[stale[t]] = 0;
  }
  this->Rebuilt = stale.size();
  if (!stale.empty())
  {
    this->Blocks->Modified();
  }
  return this->Blocks;
}

std::size_t SketchSurface::TriangleCount() const
{
  std::size_t n = 0;
  for (const Piece& piece : this->Bricks)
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
  for (const Piece& piece : this->Bricks)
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
  vtkNew<vtkFloatArray> coordinates, normals;
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(vtkIdType(points));
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(vtkIdType(points));
  float* xyz = coordinates->GetPointer(0);
  float* nxyz = normals->GetPointer(0);
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfTuples(vtkIdType(triangles) + 1);
  connectivity->SetNumberOfTuples(vtkIdType(triangles) * 3);
  vtkIdType* off = offsets->GetPointer(0);
  vtkIdType* conn = connectivity->GetPointer(0);
  vtkIdType next = 0, cell = 0;
  std::vector<vtkIdType> map;
  for (const Piece& piece : this->Bricks)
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
      std::copy(&piece.Normals[3 * p], &piece.Normals[3 * p] + 3, nxyz + 3 * next);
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
  normals->SetNumberOfTuples(next);
  vtkNew<vtkPoints> pts;
  pts->SetData(coordinates);
  vtkNew<vtkCellArray> polys;
  polys->SetData(offsets, connectivity);
  this->Merged = vtkSmartPointer<vtkPolyData>::New();
  this->Merged->SetPoints(pts);
  this->Merged->SetPolys(polys);
  this->Merged->GetPointData()->SetNormals(normals);
  this->Modified = false;
  return this->Merged;
}
}
