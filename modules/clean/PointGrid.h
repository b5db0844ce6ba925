#pragma once
// A uniform grid over a point cloud (cells of one size, hashed): neighbours
// within a radius no larger than a cell, and the cells' 26-neighbourhoods,
// without a tree. Cleaning asks for the neighbours of every point, which a
// grid answers cell by cell (27 look-ups per cell instead of per point).
#include "core/Types.h"
#include <cstdint>
#include <vector>

namespace sf {

class PointGrid {
public:
  // Only the points with use[i] != 0 are inserted (all when use is empty).
  PointGrid(const std::vector<Vec3>& points, float cellMm, const std::vector<uint8_t>& use = {});

  size_t cellCount() const { return cellStart_.size() - 1; }
  // The points of cell c (indices into the constructor's points).
  const uint32_t* cellBegin(size_t c) const { return order_.data() + cellStart_[c]; }
  const uint32_t* cellEnd(size_t c) const { return order_.data() + cellStart_[c + 1]; }
  // The occupied cells among c and its 26 neighbours (c included).
  std::vector<uint32_t> neighbourCells(size_t c) const;
  // The cell that holds point i, or -1 when it was not inserted.
  int64_t cellOf(size_t i) const { return pointCell_[i]; }
  // Every inserted point within radiusMm (<= the cell size) of q; with a
  // mask, only those with mask[i] != 0.
  std::vector<uint32_t> within(const Vec3& q, float radiusMm,
                               const std::vector<uint8_t>& mask = {}) const;
  float cellSize() const { return cell_; }

private:
  uint64_t keyOf(const Vec3& p) const;
  static uint64_t pack(int64_t x, int64_t y, int64_t z);
  std::vector<uint32_t> cellsAround(int64_t x, int64_t y, int64_t z) const;

  const std::vector<Vec3>& points_;
  float cell_;
  Vec3 origin_;
  std::vector<uint32_t> order_;        // point indices, grouped by cell
  std::vector<uint32_t> cellStart_;    // cell c holds order_[cellStart_[c] .. cellStart_[c+1])
  std::vector<uint64_t> cellKey_;
  std::vector<int64_t> pointCell_;
  // Open addressing (linear probing, power-of-two size): a node-based map
  // made the neighbour look-ups the cleaning's largest cost.
  std::vector<uint64_t> slotKey_;
  std::vector<uint32_t> slotCell_;
  int64_t findCell(uint64_t key) const;
};

}  // namespace sf
