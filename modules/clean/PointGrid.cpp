#include "clean/PointGrid.h"
#include <algorithm>
#include <cmath>

namespace sf {
namespace {
constexpr int64_t kBias = 1 << 20;  // 21 bits per axis: +-1e6 cells
}

uint64_t PointGrid::pack(int64_t x, int64_t y, int64_t z) {
  return (uint64_t(x + kBias) << 42) | (uint64_t(y + kBias) << 21) | uint64_t(z + kBias);
}

uint64_t PointGrid::keyOf(const Vec3& p) const {
  const Vec3 g = (p - origin_) / cell_;
  return pack(int64_t(std::floor(g.x())), int64_t(std::floor(g.y())), int64_t(std::floor(g.z())));
}

namespace {
constexpr uint64_t kEmpty = ~uint64_t(0);
uint64_t mix(uint64_t k) {
  k ^= k >> 33;
  k *= 0xff51afd7ed558ccdull;
  return k ^ (k >> 33);
}
}  // namespace

PointGrid::PointGrid(const std::vector<Vec3>& points, float cellMm, const std::vector<uint8_t>& use)
    : points_(points), cell_(cellMm), origin_(Vec3::Zero()), pointCell_(points.size(), -1) {
  std::vector<std::pair<uint64_t, uint32_t>> keyed;
  keyed.reserve(points.size());
  bool first = true;
  for (size_t i = 0; i < points.size(); ++i)
    if (use.empty() || use[i]) {
      origin_ = first ? points[i] : origin_.cwiseMin(points[i]);
      first = false;
    }
  for (size_t i = 0; i < points.size(); ++i)
    if (use.empty() || use[i]) keyed.emplace_back(keyOf(points[i]), uint32_t(i));
  std::sort(keyed.begin(), keyed.end());
  order_.reserve(keyed.size());
  for (const auto& [key, i] : keyed) {
    if (cellKey_.empty() || cellKey_.back() != key) {
      cellKey_.push_back(key);
      cellStart_.push_back(uint32_t(order_.size()));
    }
    pointCell_[i] = int64_t(cellKey_.size() - 1);
    order_.push_back(i);
  }
  cellStart_.push_back(uint32_t(order_.size()));
  size_t slots = 16;
  while (slots < 2 * cellKey_.size()) slots *= 2;
  slotKey_.assign(slots, kEmpty);
  slotCell_.assign(slots, 0);
  for (size_t c = 0; c < cellKey_.size(); ++c) {
    size_t s = mix(cellKey_[c]) & (slots - 1);
    while (slotKey_[s] != kEmpty) s = (s + 1) & (slots - 1);
    slotKey_[s] = cellKey_[c];
    slotCell_[s] = uint32_t(c);
  }
}

int64_t PointGrid::findCell(uint64_t key) const {
  const size_t mask = slotKey_.size() - 1;
  for (size_t s = mix(key) & mask;; s = (s + 1) & mask) {
    if (slotKey_[s] == key) return slotCell_[s];
    if (slotKey_[s] == kEmpty) return -1;
  }
}

std::vector<uint32_t> PointGrid::cellsAround(int64_t x, int64_t y, int64_t z) const {
  std::vector<uint32_t> out;
  out.reserve(27);
  for (int64_t dx = -1; dx <= 1; ++dx)
    for (int64_t dy = -1; dy <= 1; ++dy)
      for (int64_t dz = -1; dz <= 1; ++dz)
        if (const int64_t c = findCell(pack(x + dx, y + dy, z + dz)); c >= 0)
          out.push_back(uint32_t(c));
  return out;
}

std::vector<uint32_t> PointGrid::neighbourCells(size_t c) const {
  const uint64_t key = cellKey_[c], mask = (uint64_t(1) << 21) - 1;
  return cellsAround(int64_t(key >> 42) - kBias, int64_t((key >> 21) & mask) - kBias,
                     int64_t(key & mask) - kBias);
}

std::vector<uint32_t> PointGrid::within(const Vec3& q, float radiusMm,
                                        const std::vector<uint8_t>& mask) const {
  const Vec3 g = (q - origin_) / cell_;
  const float r2 = radiusMm * radiusMm;
  std::vector<uint32_t> out;
  for (uint32_t c : cellsAround(int64_t(std::floor(g.x())), int64_t(std::floor(g.y())),
                                int64_t(std::floor(g.z()))))
    for (const uint32_t* p = cellBegin(c); p != cellEnd(c); ++p)
      if ((mask.empty() || mask[*p]) && (points_[*p] - q).squaredNorm() <= r2) out.push_back(*p);
  return out;
}

}  // namespace sf
