// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgSketchGrid.h"

#include "pvgError.h"

#include <cmath>

namespace pvg
{
std::size_t HistoryEntry::ChangedVoxels() const
{
  std::size_t n = 0;
  for (const auto& pass : this->Passes)
  {
    for (const BrickDiff& diff : pass)
    {
      n += diff.Changed();
    }
  }
  return n;
}

std::size_t HistoryEntry::Bytes() const
{
  std::size_t bytes = sizeof(HistoryEntry) + this->Name.capacity();
  for (const auto& pass : this->Passes)
  {
    bytes += sizeof(pass);
    for (const BrickDiff& diff : pass)
    {
      bytes += sizeof(BrickDiff) + diff.Words.capacity() * sizeof(std::uint16_t);
    }
  }
  return bytes;
}

SketchGrid::SketchGrid(int size)
{
  if (size < 16 || size > 512)
  {
    throw InputError("sketch model size " + std::to_string(size) + " is outside [16, 512]");
  }
  this->N = size;
  this->B = (size + SketchBrickSize - 1) / SketchBrickSize;
  this->H = 2.0 / (size - 1);
  this->Voxels.assign(std::size_t(size) * size * size, VoxelEmpty);
  this->Dirty.assign(std::size_t(this->BrickCount()), 1);
  this->Occupancy.assign(std::size_t(this->BrickCount()), 0);
  this->ActiveCount.assign(std::size_t(this->BrickCount()), 0);
}

int SketchGrid::BrickVoxels(int brick) const
{
  std::array<int, 3> lo, hi;
  this->BrickRange(brick, lo, hi);
  return (hi[0] - lo[0] + 1) * (hi[1] - lo[1] + 1) * (hi[2] - lo[2] + 1);
}

std::uint8_t SketchGrid::AtWorld(const Vec3& p) const
{
  return this->At(int(std::lround(this->IndexOf(p[0]))), int(std::lround(this->IndexOf(p[1]))),
                  int(std::lround(this->IndexOf(p[2]))));
}

std::size_t SketchGrid::Count(std::uint8_t state) const
{
  std::size_t n = 0;
  for (std::uint8_t v : this->Voxels)
  {
    n += v == state;
  }
  return n;
}

VoxelBox SketchGrid::BoxOfWorld(const Vec3& lo, const Vec3& hi, int margin) const
{
  VoxelBox box;
  for (int a = 0; a < 3; ++a)
  {
    const double l = std::floor(this->IndexOf(lo[a])) - margin,
                 h = std::ceil(this->IndexOf(hi[a])) + margin;
    box.Min[a] = int(std::max(0.0, std::min(double(this->N), l)));
    box.Max[a] = int(std::max(-1.0, std::min(double(this->N - 1), h)));
  }
  return box;
}

VoxelBox SketchGrid::All() const
{
  VoxelBox box;
  box.Max = { this->N - 1, this->N - 1, this->N - 1 };
  return box;
}

void SketchGrid::BrickRange(int brick, std::array<int, 3>& lo, std::array<int, 3>& hi) const
{
  const int b[3] = { brick % this->B, (brick / this->B) % this->B, brick / (this->B * this->B) };
  for (int a = 0; a < 3; ++a)
  {
    lo[a] = b[a] * SketchBrickSize;
    hi[a] = std::min(lo[a] + SketchBrickSize - 1, this->N - 1);
  }
}

void SketchGrid::BeginOperation(const std::string& name)
{
  if (this->Recording)
  {
    this->CancelOperation();
  }
  this->Current = HistoryEntry();
  this->Current.Name = name;
  this->Recording = true;
  this->ImplicitOperation = false;
}

std::size_t SketchGrid::EndOperation()
{
  if (!this->Recording)
  {
    return 0;
  }
  this->Recording = false;
  const std::size_t changed = this->Current.ChangedVoxels();
  if (changed > 0)
  {
    this->UndoStack.push_back(std::move(this->Current));
    this->RedoStack.clear();
  }
  this->Current = HistoryEntry();
  return changed;
}

void SketchGrid::CancelOperation()
{
  if (!this->Recording)
  {
    return;
  }
  for (auto pass = this->Current.Passes.rbegin(); pass != this->Current.Passes.rend(); ++pass)
  {
    this->ApplyPass(*pass, false);
  }
  this->Current = HistoryEntry();
  this->Recording = false;
}

void SketchGrid::RecordPass(std::vector<BrickDiff>&& pass)
{
  for (const BrickDiff& diff : pass)
  {
    this->MarkDirty(diff);
  }
  if (pass.empty())
  {
    return;
  }
  if (!this->Recording)
  {
    // A Modify() outside an operation is an operation of its own.
    this->BeginOperation("edit");
    this->Current.Passes.push_back(std::move(pass));
    this->EndOperation();
    return;
  }
  this->Current.Passes.push_back(std::move(pass));
}

void SketchGrid::ApplyPass(const std::vector<BrickDiff>& pass, bool forward)
{
  vtkSMPTools::For(0, vtkIdType(pass.size()), [&](vtkIdType first, vtkIdType last) {
    for (vtkIdType t = first; t < last; ++t)
    {
      const BrickDiff& diff = pass[t];
      if (diff.Uniform > 0)
      {
        this->FillBrick(diff.Brick, forward ? diff.UniformTo : diff.UniformFrom);
        continue;
      }
      std::array<int, 3> lo, hi;
      this->BrickRange(diff.Brick, lo, hi);
      for (std::uint16_t word : diff.Words)
      {
        const int local = word >> 4;
        const int i = lo[0] + local % SketchBrickSize,
                  j = lo[1] + (local / SketchBrickSize) % SketchBrickSize,
                  k = lo[2] + local / (SketchBrickSize * SketchBrickSize);
        const std::uint8_t from =
          static_cast<std::uint8_t>(forward ? ((word >> 2) & 3) : (word & 3));
        const std::uint8_t to = static_cast<std::uint8_t>(forward ? (word & 3) : ((word >> 2) & 3));
        this->Voxels[this->Offset(i, j, k)] = to;
        this->Occupancy[diff.Brick] += (to != VoxelEmpty) - (from != VoxelEmpty);
        this->ActiveCount[diff.Brick] += (to == VoxelActive) - (from == VoxelActive);
      }
    }
  });
  for (const BrickDiff& diff : pass)
  {
    this->MarkDirty(diff);
  }
}

void SketchGrid::MarkDirty(const BrickDiff& diff)
{
  // A voxel feeds the pieces of the neighbouring brick when it lies within the surface's reach
  // of a brick face (SketchSurfaceReach: up to Reach voxels into the brick above a lower
  // neighbour's cells, Reach + 1 below an upper neighbour's).
  int lo[3] = { SketchBrickSize, SketchBrickSize, SketchBrickSize }, hi[3] = { -1, -1, -1 };
  if (diff.Uniform > 0)
  {
    lo[0] = lo[1] = lo[2] = 0;
    hi[0] = hi[1] = hi[2] = SketchBrickSize - 1;
  }
  for (std::uint16_t word : diff.Words)
  {
    const int local = word >> 4;
    const int l[3] = { local % SketchBrickSize, (local / SketchBrickSize) % SketchBrickSize,
                       local / (SketchBrickSize * SketchBrickSize) };
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::min(lo[a], l[a]);
      hi[a] = std::max(hi[a], l[a]);
    }
  }
  const int b[3] = { diff.Brick % this->B, (diff.Brick / this->B) % this->B,
                     diff.Brick / (this->B * this->B) };
  int from[3], to[3];
  for (int a = 0; a < 3; ++a)
  {
    from[a] = std::max(0, lo[a] <= SketchSurfaceReach ? b[a] - 1 : b[a]);
    to[a] = std::min(this->B - 1, hi[a] >= SketchBrickSize - SketchSurfaceReach ? b[a] + 1 : b[a]);
  }
  for (int z = from[2]; z <= to[2]; ++z)
  {
    for (int y = from[1]; y <= to[1]; ++y)
    {
      for (int x = from[0]; x <= to[0]; ++x)
      {
        this->Dirty[(std::size_t(z) * this->B + y) * this->B + x] = 1;
      }
    }
  }
}

void SketchGrid::FillBrick(int brick, std::uint8_t state)
{
  std::array<int, 3> lo, hi;
  this->BrickRange(brick, lo, hi);
  for (int k = lo[2]; k <= hi[2]; ++k)
  {
    for (int j = lo[1]; j <= hi[1]; ++j)
    {
      std::uint8_t* row = &this->Voxels[this->Offset(lo[0], j, k)];
      std::fill(row, row + (hi[0] - lo[0] + 1), state);
    }
  }
  const int voxels = this->BrickVoxels(brick);
  this->Occupancy[brick] = state == VoxelEmpty ? 0 : voxels;
  this->ActiveCount[brick] = state == VoxelActive ? voxels : 0;
}

bool SketchGrid::Undo()
{
  if (this->Recording)
  {
    this->CancelOperation();
  }
  if (this->UndoStack.empty())
  {
    return false;
  }
  HistoryEntry entry = std::move(this->UndoStack.back());
  this->UndoStack.pop_back();
  for (auto pass = entry.Passes.rbegin(); pass != entry.Passes.rend(); ++pass)
  {
    this->ApplyPass(*pass, false);
  }
  this->RedoStack.push_back(std::move(entry));
  return true;
}

bool SketchGrid::Redo()
{
  if (this->Recording)
  {
    this->CancelOperation();
  }
  if (this->RedoStack.empty())
  {
    return false;
  }
  HistoryEntry entry = std::move(this->RedoStack.back());
  this->RedoStack.pop_back();
  for (const auto& pass : entry.Passes)
  {
    this->ApplyPass(pass, true);
  }
  this->UndoStack.push_back(std::move(entry));
  return true;
}

std::size_t SketchGrid::HistoryBytes() const
{
  std::size_t bytes = 0;
  for (const HistoryEntry& entry : this->UndoStack)
  {
    bytes += entry.Bytes();
  }
  for (const HistoryEntry& entry : this->RedoStack)
  {
    bytes += entry.Bytes();
  }
  return bytes;
}

void SketchGrid::Clear()
{
  this->CancelOperation();
  std::fill(this->Voxels.begin(), this->Voxels.end(), VoxelEmpty);
  std::fill(this->Occupancy.begin(), this->Occupancy.end(), 0);
  std::fill(this->ActiveCount.begin(), this->ActiveCount.end(), 0);
  this->UndoStack.clear();
  this->RedoStack.clear();
  this->MarkAllDirty();
}

std::vector<int> SketchGrid::TakeDirtyBricks()
{
  std::vector<int> bricks;
  for (std::size_t b = 0; b < this->Dirty.size(); ++b)
  {
    if (this->Dirty[b])
    {
      bricks.push_back(int(b));
      this->Dirty[b] = 0;
    }
  }
  return bricks;
}

void SketchGrid::MarkAllDirty()
{
  std::fill(this->Dirty.begin(), this->Dirty.end(), 1);
}
}
