#pragma once
// A uniform grid over a point cloud (cells of one size, hashed): neighbours
// within a radius no larger than a cell, and the cells' 26-neighbourhoods,
// without a tree. Cleaning asks for the neighbours of every point, which a
// grid answers cell by cell (27 look-ups per cell instead of per point).
#include "core/Types.h"
#include <algorithm>
#include <cstdint>
#include <vector>

namespace sf {

// Up to 27 cell indices (a cell and its occupied neighbours), without allocating.
struct CellList {
  uint32_t cell[27];
  int count = 0;
  const uint32_t* begin() const { return cell; }
  const uint32_t* end() const { return cell + count; }
};

// The cells round the last query's cell, kept for the next query: a plane fit
// asks at a point and then at its foot on the surface, most often in the same
// cell (each fit its own, on its own thread).
struct NearCells {
  int64_t x = -1, y = -1, z = -1;  // the cell's coordinates; -1: none yet
  CellList cells;
};

class PointGrid {
public:
  // Only the finite points with use[i] != 0 are inserted (all finite ones
  // when use is empty). Cells are numbered in (x, y, z) order of their
  // position, and each cell lists its points in ascending index.
  PointGrid(const std::vector<Vec3>& points, float cellMm, const std::vector<uint8_t>& use = {});
  // Only the finite points of the list (ascending indices): the same grid as
  // with the mask of those points, at the cost of the list, not of all points.
  PointGrid(const std::vector<Vec3>& points, float cellMm, const std::vector<uint32_t>& indices);

  size_t cellCount() const { return cellStart_.size() - 1; }
  // The points of cell c (indices into the constructor's points).
  const uint32_t* cellBegin(size_t c) const { return order_.data() + cellStart_[c]; }
  const uint32_t* cellEnd(size_t c) const { return order_.data() + cellStart_[c + 1]; }
  // Their positions, side by side in the same order (cellPositions(c)[k] ==
  // points[cellBegin(c)[k]]): scanning a cell reads one run of memory.
  const Vec3* cellPositions(size_t c) const { return position_.data() + cellStart_[c]; }
  // Calls f(c, cells) for every cell c in order, cells being the occupied
  // ones among c and its 26 neighbours in (dx, dy, dz) order (c included);
  // with forwardOnly only the neighbours after c (13 of the 26 directions),
  // so that each touching pair of cells is seen once. Walks the sorted cells
  // with one cursor per neighbouring column instead of a hash look-up per
  // neighbour: the way to visit every cell's neighbourhood.
  template <class F>
  void forEachCell(bool forwardOnly, F&& f) const { forEachCell(0, cellCount(), forwardOnly, f); }
  // The same for the cells first .. last - 1 (ranges can run on threads of their own).
  template <class F>
  void forEachCell(size_t first, size_t last, bool forwardOnly, F&& f) const {
    if (first >= last || last > cellCount()) return;
    walkCells(last - first, [first](size_t k) { return first + k; }, forwardOnly,
              [&](size_t, size_t c, const CellList& cells) { f(c, cells); });
  }
  // f(k, cells) for k in [0, count), cells the occupied ones among cellAt(k)
  // and its 26 neighbours as forEachCell lists them (the same as the
  // look-ups of within() find, in the same order); cellAt ascending (repeats
  // allowed). Samples sorted by cell: their neighbourhoods without hash look-ups.
  template <class CellAt, class F>
  void walkCells(size_t count, CellAt&& cellAt, bool forwardOnly, F&& f) const;
  // The same, f(k, c, around) asking around(c) for the list only when it
  // needs it (most cells' points find their neighbours in their own cell).
  template <class CellAt, class F>
  void walkCellsLazy(size_t count, CellAt&& cellAt, bool forwardOnly, F&& f) const;
  template <class F>
  void forEachCellLazy(size_t first, size_t last, bool forwardOnly, F&& f) const {
    if (first >= last || last > cellCount()) return;
    walkCellsLazy(last - first, [first](size_t k) { return first + k; }, forwardOnly,
                  [&](size_t, size_t c, auto&& around) { f(c, around); });
  }
  // The cells round point i (inserted) as a query's cache, around being
  // its cell's list from walkCells.
  NearCells nearCellsOf(uint32_t i, const CellList& around) const;
  // The cell that holds point i, or -1 when it was not inserted.
  int64_t cellOf(size_t i) const { return pointCell_[i]; }
  // Every inserted point within radiusMm (<= the cell size) of q, in the
  // (dx, dy, dz) order of their cells; with a mask, only those with mask[i] != 0.
  std::vector<uint32_t> within(const Vec3& q, float radiusMm,
                               const std::vector<uint8_t>& mask = {}) const;
  // The same, the cells looked up only when q lies in another cell than the last query's.
  std::vector<uint32_t> within(const Vec3& q, float radiusMm, const std::vector<uint8_t>& mask,
                               NearCells& last) const;
  // The cells round q as within() finds them (last: as there), for a caller
  // that scans their points itself.
  const CellList& cellsNear(const Vec3& q, NearCells& last) const { return nearCells(q, last).cells; }
  // The number of points in the cells.
  size_t pointsIn(const CellList& cells) const {
    size_t n = 0;
    for (uint32_t c : cells) n += cellStart_[c + 1] - cellStart_[c];
    return n;
  }
  // The squared distance from inserted point i to the nearest other point in
  // its cell and the 26 around it; infinity when there is none.
  float nearestOtherSquared(uint32_t i) const;
  // The same, around being the cells round i's (from walkCells).
  float nearestOtherSquared(uint32_t i, const CellList& around) const;
  // Whether any inserted point lies within radiusMm (<= the cell size) of q.
  bool anyWithin(const Vec3& q, float radiusMm) const;
  float cellSize() const { return cell_; }

private:
  struct Coord {
    int64_t x, y, z;
  };
  template <class ForEachIndex>
  void build(size_t candidates, ForEachIndex&& forEachInserted);
  template <class KeyAt, class IndexAt>
  void fillCells(size_t count, KeyAt&& keyAt, IndexAt&& indexAt);
  Coord coordOf(const Vec3& p) const;
  uint64_t keyOf(const Coord& c) const;
  CellList cellsAround(const Coord& c) const;
  // last, holding the cells round q (looked up when q lies in another cell).
  const NearCells& nearCells(const Vec3& q, NearCells& last) const;
  int64_t findCell(uint64_t key) const;

  const std::vector<Vec3>& points_;
  float cell_;
  Vec3 origin_;
  int64_t ny_ = 1, nz_ = 1;            // cells along y and z (with a free border): keys
                                       // (x * ny + y) * nz + z keep (x, y, z) order
  std::vector<uint32_t> order_;        // point indices, grouped by cell
  std::vector<Vec3> position_;         // points[order_[k]]
  std::vector<uint32_t> cellStart_;    // cell c holds order_[cellStart_[c] .. cellStart_[c+1])
  std::vector<uint64_t> cellKey_;      // ascending, then kKeyPadding keys above all
  static constexpr size_t kKeyPadding = 3;
  std::vector<int32_t> pointCell_;
  // Open addressing (linear probing, power-of-two size, key and cell side by
  // side): a node-based map made the neighbour look-ups the cleaning's largest cost.
  struct Slot {
    uint64_t key;
    uint32_t cell;
  };
  std::vector<Slot> slots_;
  int slotBits_ = 0;                   // slots_.size() == 1 << slotBits_
};

template <class CellAt, class F>
void PointGrid::walkCells(size_t count, CellAt&& cellAt, bool forwardOnly, F&& f) const {
  walkCellsLazy(count, cellAt, forwardOnly, [&](size_t at, size_t c, auto&& around) { f(at, c, around(c)); });
}

template <class CellAt, class F>
void PointGrid::walkCellsLazy(size_t count, CellAt&& cellAt, bool forwardOnly, F&& f) const {
  // Column (dx, dy) of cell c holds the keys key(c) + dx ny nz + dy nz + (-1, 0, 1);
  // the free border keeps z - 1 and z + 1 in the column.
  int64_t offset[9];
  int columns = 0;
  for (int64_t dx = -1; dx <= 1; ++dx)
    for (int64_t dy = -1; dy <= 1; ++dy)
      if (!forwardOnly || dx > 0 || (dx == 0 && dy >= 0)) offset[columns++] = (dx * ny_ + dy) * nz_;
  const size_t n = cellCount();
  if (count == 0 || n == 0) return;
  // Locals: the cursors stay in registers. The keys end in kKeyPadding keys
  // above every cell's, so the walk needs no bounds checks.
  const uint64_t* keys = cellKey_.data();
  size_t cursor[9];
  for (int k = 0; k < columns; ++k)
    cursor[k] = size_t(std::lower_bound(keys, keys + n, uint64_t(int64_t(keys[cellAt(0)]) + offset[k]) - 1) - keys);
  // The list of cell c (c ascending from call to call; the cursors catch up
  // over the cells passed without a list).
  auto around = [&](size_t c) {
    CellList list;
    const int64_t key = int64_t(keys[c]);
    for (int k = 0; k < columns; ++k) {
      const uint64_t centre = uint64_t(key + offset[k]);
      // own column, forward: only the cell above
      const uint64_t lo = forwardOnly && offset[k] == 0 ? centre + 1 : centre - 1, hi = centre + 1;
      // The cursor mostly moves by 0 to 2 cells (the next cell of a column):
      // counted without branches, whose misses were most of the walk's time.
      size_t j = cursor[k];
      j += keys[j] < lo;
      j += keys[j] < lo;
      while (keys[j] < lo) ++j;  // a gap in the column: each cursor passes every key once in all
      cursor[k] = j;
      // The (up to 3) cells from j with keys up to hi: each written, and counted when in.
      for (size_t i = j; i < j + 3; ++i) {
        list.cell[list.count] = uint32_t(i);
        list.count += keys[i] <= hi;
      }
    }
    return list;
  };
  for (size_t at = 0; at < count; ++at) f(at, cellAt(at), around);
}

}  // namespace sf
