// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgSketchGrid.h
 * @brief The voxel grid of the sketch modeler, its bricks, dirty flags and undo history.
 *
 * Owada's sketch modeler keeps a binary volume (dissertation, section 3.4); PVG keeps one byte
 * per voxel so that a voxel can also be deactivated (section 3.3.3): Empty, Active or
 * Deactivated. The grid has N^3 points (16 <= N <= 512, default 256) and always spans the cube
 * [-1, 1]^3 in world coordinates: point (i, j, k) lies at -1 + (i, j, k) * 2 / (N - 1).
 *
 * The grid is cut into bricks of 16^3 voxels. Every change goes through Modify(), which runs
 * a rule over the bricks of a box in parallel and records, per touched brick, the changed
 * voxels as 16-bit words (12 bits of offset in the brick, 2 bits old state, 2 bits new state).
 * One operation (Begin/EndOperation) is one history entry; Undo and Redo replay those diffs,
 * so history memory is 2 bytes per changed voxel plus a small per-brick overhead, and undo
 * restores the grid bit for bit. Changed bricks, and the neighbours whose surface they touch,
 * are flagged dirty for the incremental surface (pvgSketchSurface.h).
 */
#ifndef pvgSketchGrid_h
#define pvgSketchGrid_h

#include "PVGSketchModule.h"
#include "pvgCamera.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace pvg
{
/// The state of one voxel.
enum VoxelState : std::uint8_t
{
  VoxelEmpty = 0,
  VoxelActive = 1,
  VoxelDeactivated = 2
};

/// Edge length of a brick in voxels.
constexpr int SketchBrickSize = 16;

/**
 * How far, in voxels, a voxel's state reaches into the surface pieces (pvgSketchSurface.cxx):
 * a brick's piece depends on the voxels within SketchSurfaceReach below its first owned cell
 * and SketchSurfaceReach + 1 above its last. The first [1 2 1] pass reaches one voxel, each of
 * the two smoothing passes one more, and a vertex samples that field up to two voxels beyond
 * its cell (half a voxel of Newton step, the trilinear cell and the central difference). A
 * change this close to a brick face makes the neighbour dirty, so that re-extracting only the
 * dirty bricks gives exactly the pieces a whole-grid extraction gives.
 */
constexpr int SketchSurfaceReach = 5;

/// An inclusive box of voxel indices.
struct VoxelBox
{
  std::array<int, 3> Min{ 0, 0, 0 };
  std::array<int, 3> Max{ -1, -1, -1 };
  bool Empty() const { return Min[0] > Max[0] || Min[1] > Max[1] || Min[2] > Max[2]; }
};

/// The changed voxels of one brick in one pass: 16-bit words, offset << 4 | old << 2 | new.
/// A brick that held one state throughout and took another throughout (the inside of a large
/// create, deactivate or reactivate) is recorded by that pair alone: Uniform voxels changed,
/// no words (a few bytes for 4096 voxels, and undo is a fill).
struct BrickDiff
{
  int Brick = 0;
  std::vector<std::uint16_t> Words;
  int Uniform = 0; ///< voxels of a uniform change (then Words is empty)
  std::uint8_t UniformFrom = 0, UniformTo = 0;
  std::size_t Changed() const { return this->Words.size() + std::size_t(this->Uniform); }
};

/// What an operation does to one brick (SketchGrid::ModifyBricks).
enum class BrickCover : std::uint8_t
{
  Outside, ///< the rule changes no voxel of the brick
  Partial, ///< the rule must run voxel by voxel
  Inside   ///< every voxel's new state follows from its old state alone
};

/// One operation of the history: its passes in order, each a list of brick diffs.
struct HistoryEntry
{
  std::string Name;
  std::vector<std::vector<BrickDiff>> Passes;
  std::size_t ChangedVoxels() const;
  std::size_t Bytes() const;
};

class PVGSKETCH_EXPORT SketchGrid
{
public:
  /// Throws pvg::InputError unless 16 <= size <= 512.
  explicit SketchGrid(int size = 256);

  int Size() const { return this->N; }
  /// World distance between neighbouring points: 2 / (N - 1).
  double Spacing() const { return this->H; }
  Vec3 World(int i, int j, int k) const
  {
    return { -1.0 + i * this->H, -1.0 + j * this->H, -1.0 + k * this->H };
  }
  /// Continuous index of a world coordinate along one axis.
  double IndexOf(double world) const { return (world + 1.0) / this->H; }
  /// The state of a voxel; Empty outside the grid.
  std::uint8_t At(int i, int j, int k) const
  {
    if (i < 0 || j < 0 || k < 0 || i >= this->N || j >= this->N || k >= this->N)
    {
      return VoxelEmpty;
    }
    return this->Voxels[this->Offset(i, j, k)];
  }
  /// The state at the voxel nearest to a world point; Empty outside the grid.
  std::uint8_t AtWorld(const Vec3& p) const;
  std::size_t Offset(int i, int j, int k) const
  {
    return (std::size_t(k) * this->N + j) * this->N + i;
  }
  const std::vector<std::uint8_t>& Data() const { return this->Voxels; }
  std::size_t Count(std::uint8_t state) const;

  /// The voxel box of a world-space axis-aligned box, clipped to the grid (may be empty).
  VoxelBox BoxOfWorld(const Vec3& lo, const Vec3& hi, int margin = 1) const;
  /// The whole grid.
  VoxelBox All() const;

  int BricksPerAxis() const { return this->B; }
  int BrickCount() const { return this->B * this->B * this->B; }
  /// Voxel range [lo, hi] of brick b along each axis.
  void BrickRange(int brick, std::array<int, 3>& lo, std::array<int, 3>& hi) const;

  ///@{
  /// An operation groups passes of Modify() into one history entry. EndOperation() returns
  /// the number of voxels changed (0: nothing is recorded); CancelOperation() rolls back.
  void BeginOperation(const std::string& name);
  std::size_t EndOperation();
  void CancelOperation();
  bool InOperation() const { return this->Recording; }
  ///@}

  /**
   * Applies `rule(i, j, k, old) -> new` to every voxel of `box`, bricks in parallel, and
   * records the changes as one pass of the current operation (one is opened when none is).
   * The rule must be safe to call from several threads. Returns the number of changed voxels.
   */
  template<class Rule>
  std::size_t Modify(const VoxelBox& box, Rule rule, bool occupiedOnly = false);
  /**
   * Modify() with a brick-level test first: `classify(lo, hi)` (the brick's voxels within the
   * box, inclusive index ranges) returns a BrickCover. Outside bricks are not read; Inside
   * bricks take `inside(old)` per voxel without the rule, and when such a brick lies whole in
   * the box and holds one state throughout (per-brick counts), it changes by one uniform diff
   * (a fill, no per-voxel work or history). A Partial brick is classified again in cells of
   * 4^3 voxels. `classify` must be conservative: Outside or Inside only where the rule would
   * give exactly that for every voxel of the box it is given.
   */
  template<class Classify, class Rule, class InsideRule>
  std::size_t ModifyBricks(const VoxelBox& box, Classify classify, Rule rule, InsideRule inside,
                           bool occupiedOnly = false);
  /// Whether a brick holds any non-empty voxel.
  bool BrickOccupied(int brick) const { return this->Occupancy[brick] > 0; }
  /// Voxels of `state` in a brick (kept up to date by every change, undo and redo).
  int BrickStateCount(int brick, std::uint8_t state) const
  {
    return state == VoxelActive     ? this->ActiveCount[brick]
      : state == VoxelDeactivated ? this->Occupancy[brick] - this->ActiveCount[brick]
                                  : this->BrickVoxels(brick) - this->Occupancy[brick];
  }
  /// Voxels in a brick (fewer than 16^3 in the last brick along an axis when 16 does not divide N).
  int BrickVoxels(int brick) const;

  ///@{
  /// Undo/redo whole operations. Return false when there is nothing to undo/redo.
  bool Undo();
  bool Redo();
  bool CanUndo() const { return !this->UndoStack.empty(); }
  bool CanRedo() const { return !this->RedoStack.empty(); }
  const std::vector<HistoryEntry>& UndoHistory() const { return this->UndoStack; }
  /// Memory of undo and redo diffs in bytes.
  std::size_t HistoryBytes() const;
  /// Empties the grid and the history (the "New" button); all bricks become dirty.
  void Clear();
  ///@}

  /// Bricks changed since the last call (with the neighbours their surface touches); clears them.
  std::vector<int> TakeDirtyBricks();
  /// Flags every brick dirty.
  void MarkAllDirty();

private:
  void RecordPass(std::vector<BrickDiff>&& pass);
  void ApplyPass(const std::vector<BrickDiff>& pass, bool forward);
  void MarkDirty(const BrickDiff& diff);
  /// Sets every voxel of a brick to `state` and its counts to match (a uniform diff).
  void FillBrick(int brick, std::uint8_t state);

  int N;
  int B;
  double H;
  std::vector<std::uint8_t> Voxels;
  std::vector<std::uint8_t> Dirty;
  std::vector<int> Occupancy;   ///< non-empty voxels per brick
  std::vector<int> ActiveCount; ///< Active voxels per brick
  std::vector<HistoryEntry> UndoStack;
  std::vector<HistoryEntry> RedoStack;
  HistoryEntry Current;
  bool Recording = false;
  bool ImplicitOperation = false;
};

template<class Rule>
std::size_t SketchGrid::Modify(const VoxelBox& box, Rule rule, bool occupiedOnly)
{
  return this->ModifyBricks(
    box, [](const int*, const int*) { return BrickCover::Partial; }, rule,
    [](std::uint8_t old) { return old; }, occupiedOnly);
}

template<class Classify, class Rule, class InsideRule>
std::size_t SketchGrid::ModifyBricks(const VoxelBox& box, Classify classify, Rule rule,
                                     InsideRule inside, bool occupiedOnly)
{
  if (box.Empty())
  {
    return 0;
  }
  std::array<int, 3> b0, b1;
  for (int a = 0; a < 3; ++a)
  {
    b0[a] = std::max(0, box.Min[a]) / SketchBrickSize;
    b1[a] = std::min(this->N - 1, box.Max[a]) / SketchBrickSize;
  }
  const int nx = b1[0] - b0[0] + 1, ny = b1[1] - b0[1] + 1, nz = b1[2] - b0[2] + 1;
  std::vector<BrickDiff> diffs(std::size_t(nx) * ny * nz);
  vtkSMPTools::For(0, vtkIdType(diffs.size()), [&](vtkIdType first, vtkIdType last) {
    for (vtkIdType t = first; t < last; ++t)
    {
      const int bx = b0[0] + int(t % nx), by = b0[1] + int((t / nx) % ny),
                bz = b0[2] + int(t / (vtkIdType(nx) * ny));
      BrickDiff& diff = diffs[t];
      diff.Brick = (bz * this->B + by) * this->B + bx;
      if (occupiedOnly && this->Occupancy[diff.Brick] == 0)
      {
        continue;
      }
      int occupancy = 0, active = 0;
      const int lo[3] = { std::max(box.Min[0], bx * SketchBrickSize),
                          std::max(box.Min[1], by * SketchBrickSize),
                          std::max(box.Min[2], bz * SketchBrickSize) };
      const int hi[3] = {
        std::min({ box.Max[0], bx * SketchBrickSize + SketchBrickSize - 1, this->N - 1 }),
        std::min({ box.Max[1], by * SketchBrickSize + SketchBrickSize - 1, this->N - 1 }),
        std::min({ box.Max[2], bz * SketchBrickSize + SketchBrickSize - 1, this->N - 1 })
      };
      const BrickCover cover = classify(lo, hi);
      if (cover == BrickCover::Outside)
      {
        continue;
      }
      if (cover == BrickCover::Inside)
      {
        // The whole brick in one state (from the counts, without reading a voxel)?
        const int voxels = this->BrickVoxels(diff.Brick);
        const bool whole = lo[0] == bx * SketchBrickSize && lo[1] == by * SketchBrickSize &&
          lo[2] == bz * SketchBrickSize &&
          (hi[0] - lo[0] + 1) * (hi[1] - lo[1] + 1) * (hi[2] - lo[2] + 1) == voxels;
        const int occupied = this->Occupancy[diff.Brick], act = this->ActiveCount[diff.Brick];
        const int state = occupied == 0 ? VoxelEmpty
          : act == voxels               ? VoxelActive
          : occupied == voxels && act == 0 ? VoxelDeactivated
                                           : -1;
        if (whole && state >= 0)
        {
          const std::uint8_t from = std::uint8_t(state);
          const std::uint8_t to = static_cast<std::uint8_t>(inside(from));
          if (to != from)
          {
            diff.Uniform = voxels;
            diff.UniformFrom = from;
            diff.UniformTo = to;
            this->FillBrick(diff.Brick, to);
          }
          continue;
        }
      }
      // Two passes over the brick: the rule once per voxel into a local buffer, then the
      // words, allocated once at their exact size (no growth, no shrink_to_fit copy).
      // A Partial brick is classified again in cells of 4^3 voxels, so that only the cells
      // on the region's boundary run the rule voxel by voxel.
      std::uint8_t now[SketchBrickSize * SketchBrickSize * SketchBrickSize];
      std::size_t changes = 0;
      constexpr int Cell = 4;
      for (int ck = lo[2]; ck <= hi[2]; ck += Cell)
      {
        for (int cj = lo[1]; cj <= hi[1]; cj += Cell)
        {
          for (int ci = lo[0]; ci <= hi[0]; ci += Cell)
          {
            const int clo[3] = { ci, cj, ck };
            const int chi[3] = { std::min(ci + Cell - 1, hi[0]), std::min(cj + Cell - 1, hi[1]),
                                 std::min(ck + Cell - 1, hi[2]) };
            const BrickCover cell = cover == BrickCover::Inside ? cover : classify(clo, chi);
            for (int k = clo[2]; k <= chi[2]; ++k)
            {
              for (int j = clo[1]; j <= chi[1]; ++j)
              {
                const std::uint8_t* row = &this->Voxels[this->Offset(0, j, k)];
                std::uint8_t* local = now +
                  ((k % SketchBrickSize) * SketchBrickSize + (j % SketchBrickSize)) *
                    SketchBrickSize;
                for (int i = clo[0]; i <= chi[0]; ++i)
                {
                  const std::uint8_t value = cell == BrickCover::Outside ? row[i]
                    : cell == BrickCover::Inside ? static_cast<std::uint8_t>(inside(row[i]))
                                                 : static_cast<std::uint8_t>(rule(i, j, k, row[i]));
                  local[i % SketchBrickSize] = value;
                  changes += value != row[i];
                }
              }
            }
          }
        }
      }
      if (changes == 0)
      {
        continue;
      }
      diff.Words.reserve(changes);
      for (int k = lo[2]; k <= hi[2]; ++k)
      {
        for (int j = lo[1]; j <= hi[1]; ++j)
        {
          std::uint8_t* row = &this->Voxels[this->Offset(0, j, k)];
          const int base =
            ((k % SketchBrickSize) * SketchBrickSize + (j % SketchBrickSize)) * SketchBrickSize;
          for (int i = lo[0]; i <= hi[0]; ++i)
          {
            const std::uint8_t old = row[i];
            const int local = base + (i % SketchBrickSize);
            const std::uint8_t value = now[local];
            if (value != old)
            {
              row[i] = value;
              diff.Words.push_back(static_cast<std::uint16_t>((local << 4) | (old << 2) | value));
              occupancy += (value != VoxelEmpty) - (old != VoxelEmpty);
              active += (value == VoxelActive) - (old == VoxelActive);
            }
          }
        }
      }
      this->Occupancy[diff.Brick] += occupancy;
      this->ActiveCount[diff.Brick] += active;
    }
  });
  std::vector<BrickDiff> pass;
  std::size_t changed = 0;
  for (BrickDiff& diff : diffs)
  {
    if (diff.Changed() > 0)
    {
      changed += diff.Changed();
      pass.push_back(std::move(diff));
    }
  }
  this->RecordPass(std::move(pass));
  return changed;
}
}

#endif
