#include "clean/PointGrid.h"
#include "core/ParallelFor.h"
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <utility>

namespace sf {
namespace {

// Cell coordinates are clamped to this many cells per axis (a point a few
// kilometres off shares the border cell instead of overflowing the keys).
constexpr int64_t kMaxCells = int64_t(1) << 20;

uint64_t hashSlot(uint64_t key, int bits) {
  return (key * 0x9E3779B97F4A7C15ull) >> (64 - bits);  // Fibonacci hashing
}

// Values and positions are cut into this many ranges, shared by the cores;
// fixed, so that nothing depends on the number of threads.
constexpr size_t kRanges = 8;

size_t rangeStart(size_t n, size_t r) { return n * r / kRanges; }

// Stable LSD radix sort of values on their bits [lo, hi): O(n), and values
// equal in those bits keep their order. Each pass on both cores: every range
// counts its digits, then moves its values to where the ranges before it (for
// the same digit) end, which is where the one-core pass put them.
// Digits of up to 12 bits, as few passes as that allows (a 5 mm grid of a
// body has 24-bit keys: two passes, not three of 11 bits).
// The buffers are left unset (each pass writes every slot): zeroing them
// was a serial memset of 5 MB per grid of a dense scan.
using Values = std::unique_ptr<uint64_t[]>;

void radixSort(Values& values, size_t n, int lo, int hi) {
  constexpr int kMaxDigit = 12;
  const int passes = std::max(0, (hi - lo + kMaxDigit - 1) / kMaxDigit);
  if (passes == 0) return;
  const int digit = (hi - lo + passes - 1) / passes;
  const size_t buckets = size_t(1) << digit;
  std::vector<size_t> start(kRanges * buckets);  // range r's next slot for digit b: [r * buckets + b]
  Values tmp(new uint64_t[n]);
  for (int p = 0; p < passes; ++p) {
    const int shift = lo + p * digit;
    const uint64_t* in = values.get();
    std::fill(start.begin(), start.end(), 0);
    parallelFor(kRanges, [&](size_t r) {
      size_t* count = start.data() + r * buckets;
      for (size_t k = rangeStart(n, r); k < rangeStart(n, r + 1); ++k) ++count[(in[k] >> shift) & (buckets - 1)];
    });
    size_t sum = 0;
    for (size_t b = 0; b < buckets; ++b)
      for (size_t r = 0; r < kRanges; ++r) sum += std::exchange(start[r * buckets + b], sum);
    uint64_t* out = tmp.get();
    parallelFor(kRanges, [&](size_t r) {
      size_t* next = start.data() + r * buckets;
      for (size_t k = rangeStart(n, r); k < rangeStart(n, r + 1); ++k) out[next[(in[k] >> shift) & (buckets - 1)]++] = in[k];
    });
    values.swap(tmp);
  }
}

int bitsFor(uint64_t value) {
  int bits = 0;
  while (bits < 64 && (value >> bits) != 0) ++bits;
  return bits;
}

constexpr uint64_t kEmpty = ~uint64_t(0);

}  // namespace

inline PointGrid::Coord PointGrid::coordOf(const Vec3& p) const {
  const Vec3 g = (p - origin_) / cell_;
  // Clamped, then floored (the same as floored, then clamped: the bounds are
  // whole), without a call to floorf; a NaN (a query from a degenerate fit)
  // takes the lowest border. +1: a free border round the occupied cells, so
  // that neighbours never wrap.
  auto axis = [](float v) {
    const float c = v > -2.f ? std::min(v, float(kMaxCells)) : -2.f;
    const int64_t t = int64_t(c);
    return t - (float(t) > c) + 1;
  };
  return {axis(g.x()), axis(g.y()), axis(g.z())};
}

inline uint64_t PointGrid::keyOf(const Coord& c) const { return uint64_t((c.x * ny_ + c.y) * nz_ + c.z); }

PointGrid::PointGrid(const std::vector<Vec3>& points, float cellMm, const std::vector<uint8_t>& use)
    : points_(points), cell_(cellMm), origin_(Vec3::Zero()), pointCell_(points.size(), -1) {
  build(points.size(), [&](size_t begin, size_t end, auto&& f) {
    for (size_t i = begin; i < end; ++i)
      if ((use.empty() || use[i]) && points[i].allFinite()) f(i);
  });
}

PointGrid::PointGrid(const std::vector<Vec3>& points, float cellMm, const std::vector<uint32_t>& indices)
    : points_(points), cell_(cellMm), origin_(Vec3::Zero()), pointCell_(points.size(), -1) {
  build(indices.size(), [&](size_t begin, size_t end, auto&& f) {
    for (size_t k = begin; k < end; ++k)
      if (points[indices[k]].allFinite()) f(size_t(indices[k]));
  });
}

// The cells from the points sorted by cell key (keyAt(k), indexAt(k) for the
// k-th), in kRanges ranges on both cores: each range counts the cells that
// start in it, then writes their keys and starts and its points' indices,
// positions and cells, where the one-core pass put them.
template <class KeyAt, class IndexAt>
void PointGrid::fillCells(size_t count, KeyAt&& keyAt, IndexAt&& indexAt) {
  auto startsCell = [&](size_t k) { return k == 0 || keyAt(k) != keyAt(k - 1); };
  std::vector<size_t> cellsBefore(kRanges + 1, 0);
  parallelFor(kRanges, [&](size_t r) {
    size_t starts = 0;
    for (size_t k = rangeStart(count, r); k < rangeStart(count, r + 1); ++k) starts += startsCell(k);
    cellsBefore[r + 1] = starts;
  });
  for (size_t r = 0; r < kRanges; ++r) cellsBefore[r + 1] += cellsBefore[r];
  const size_t cells = cellsBefore[kRanges];
  cellKey_.resize(cells);
  cellStart_.resize(cells + 1);
  cellStart_[cells] = uint32_t(count);
  order_.resize(count);
  position_.resize(count);
  const std::vector<Vec3>& points = points_;
  parallelFor(kRanges, [&](size_t r) {
    size_t cell = cellsBefore[r];  // the next cell to start
    for (size_t k = rangeStart(count, r); k < rangeStart(count, r + 1); ++k) {
      if (startsCell(k)) {
        cellKey_[cell] = keyAt(k);
        cellStart_[cell++] = uint32_t(k);
      }
      const uint32_t i = indexAt(k);
      order_[k] = i;
      position_[k] = points[i];
      pointCell_[i] = int32_t(cell - 1);
    }
  });
}

// forEachInserted(begin, end, f) calls f(i) for the points to insert among
// candidates begin .. end - 1, ascending (candidate k is point k, or the k-th
// of an index list). The box and the packed keys are made range by range on
// both cores: the box is a min and max, the same in any order, and each range
// writes its own stretch of the keys.
template <class ForEachIndex>
void PointGrid::build(size_t candidates, ForEachIndex&& forEachInserted) {
  const std::vector<Vec3>& points = points_;
  struct RangeBox {
    Vec3 lo = Vec3::Constant(INFINITY), top = Vec3::Constant(-INFINITY);
    size_t count = 0;
  };
  std::vector<RangeBox> boxes(kRanges);
  parallelFor(kRanges, [&](size_t r) {
    RangeBox& b = boxes[r];
    forEachInserted(rangeStart(candidates, r), rangeStart(candidates, r + 1), [&](size_t i) {
      b.lo = b.lo.cwiseMin(points[i]);
      b.top = b.top.cwiseMax(points[i]);
      ++b.count;
    });
  });
  size_t count = 0;
  Vec3 lo = Vec3::Constant(INFINITY), top = Vec3::Constant(-INFINITY);
  std::vector<size_t> firstOfRange(kRanges);
  for (size_t r = 0; r < kRanges; ++r) {
    lo = lo.cwiseMin(boxes[r].lo);
    top = top.cwiseMax(boxes[r].top);
    firstOfRange[r] = count;
    count += boxes[r].count;
  }
  if (count == 0) lo = top = Vec3::Zero();
  origin_ = lo;
  // floor is monotonic: the box's top corner has the largest coordinates.
  const Coord hi = coordOf(top);
  ny_ = hi.y + 2;
  nz_ = hi.z + 2;
  // Each point as one value, its cell's key above its index: sorting by the
  // key keeps the points of a cell in ascending index.
  const int indexBits = bitsFor(points.size());
  const int keyBits = bitsFor(keyOf({hi.x, hi.y, hi.z}));
  if (indexBits + keyBits <= 64) {
    Values packed(new uint64_t[count]);
    parallelFor(kRanges, [&](size_t r) {
      uint64_t* out = packed.get() + firstOfRange[r];
      forEachInserted(rangeStart(candidates, r), rangeStart(candidates, r + 1),
                      [&](size_t i) { *out++ = keyOf(coordOf(points[i])) << indexBits | i; });
    });
    radixSort(packed, count, indexBits, indexBits + keyBits);
    const uint64_t indexMask = (uint64_t(1) << indexBits) - 1;
    fillCells(count, [&](size_t k) { return packed[k] >> indexBits; },
              [&](size_t k) { return uint32_t(packed[k] & indexMask); });
  } else {  // a cloud spread over billions of cells
    std::vector<std::pair<uint64_t, uint32_t>> keyed;
    keyed.reserve(count);
    forEachInserted(0, candidates, [&](size_t i) { keyed.emplace_back(keyOf(coordOf(points[i])), uint32_t(i)); });
    std::sort(keyed.begin(), keyed.end());
    fillCells(count, [&](size_t k) { return keyed[k].first; }, [&](size_t k) { return keyed[k].second; });
  }
  slotBits_ = 4;
  while ((size_t(1) << slotBits_) < 2 * cellKey_.size()) ++slotBits_;
  slots_.assign(size_t(1) << slotBits_, Slot{kEmpty, 0});
  const size_t mask = slots_.size() - 1;
  for (size_t c = 0; c < cellKey_.size(); ++c) {
    size_t s = hashSlot(cellKey_[c], slotBits_);
    while (slots_[s].key != kEmpty) s = (s + 1) & mask;
    slots_[s] = {cellKey_[c], uint32_t(c)};
  }
  cellKey_.insert(cellKey_.end(), kKeyPadding, kEmpty);  // for forEachCell's walk
}

int64_t PointGrid::findCell(uint64_t key) const {
  const size_t mask = slots_.size() - 1;
  for (size_t s = hashSlot(key, slotBits_);; s = (s + 1) & mask) {
    if (slots_[s].key == key) return slots_[s].cell;
    if (slots_[s].key == kEmpty) return -1;
  }
}

// The cells of the 3 x 3 columns round c, each column (z - 1, z, z + 1) found
// with one look-up where it has its middle cell: neighbours along z are
// neighbours in the key order too.
CellList PointGrid::cellsAround(const Coord& c) const {
  CellList out;
  if (cellCount() == 0) return out;
  const int64_t last = int64_t(cellCount()) - 1;
  for (int64_t dx = -1; dx <= 1; ++dx)
    for (int64_t dy = -1; dy <= 1; ++dy) {
      const Coord m{c.x + dx, c.y + dy, c.z};
      if (m.x < 0 || m.y < 0 || m.y >= ny_ || m.z < 0 || m.z >= nz_) continue;
      const uint64_t key = keyOf(m);
      const int64_t middle = findCell(key);
      for (int64_t dz = -1; dz <= 1; ++dz) {
        if (m.z + dz < 0 || m.z + dz >= nz_) continue;
        int64_t cell = -1;
        if (middle >= 0) {
          if (middle + dz >= 0 && middle + dz <= last && cellKey_[size_t(middle + dz)] == key + uint64_t(dz))
            cell = middle + dz;
        } else if (dz != 0) {
          cell = findCell(key + uint64_t(dz));
        }
        if (cell >= 0) out.cell[out.count++] = uint32_t(cell);
      }
    }
  return out;
}

float PointGrid::nearestOtherSquared(uint32_t i) const { return nearestOtherSquared(i, cellsAround(coordOf(points_[i]))); }

float PointGrid::nearestOtherSquared(uint32_t i, const CellList& around) const {
  float best = std::numeric_limits<float>::infinity();
  const Vec3 q = points_[i];
  for (uint32_t c : around) {
    const Vec3* at = cellPositions(c);
    for (const uint32_t *p = cellBegin(c), *end = cellEnd(c); p != end; ++p, ++at)
      if (*p != i) best = std::min(best, (*at - q).squaredNorm());
  }
  return best;
}

std::vector<uint32_t> PointGrid::within(const Vec3& q, float radiusMm,
                                        const std::vector<uint8_t>& mask) const {
  NearCells none;
  return within(q, radiusMm, mask, none);
}

NearCells PointGrid::nearCellsOf(uint32_t i, const CellList& around) const {
  const Coord at = coordOf(points_[i]);
  return {at.x, at.y, at.z, around};
}

const NearCells& PointGrid::nearCells(const Vec3& q, NearCells& last) const {
  const Coord at = coordOf(q);
  if (at.x != last.x || at.y != last.y || at.z != last.z) last = {at.x, at.y, at.z, cellsAround(at)};
  return last;
}

std::vector<uint32_t> PointGrid::within(const Vec3& q, float radiusMm, const std::vector<uint8_t>& mask,
                                        NearCells& last) const {
  nearCells(q, last);
  const float r2 = radiusMm * radiusMm;
  std::vector<uint32_t> out;
  const uint8_t* use = mask.empty() ? nullptr : mask.data();
  for (uint32_t c : last.cells) {
    const Vec3* p3 = cellPositions(c);
    for (const uint32_t *p = cellBegin(c), *end = cellEnd(c); p != end; ++p, ++p3)
      if ((*p3 - q).squaredNorm() <= r2 && (!use || use[*p])) out.push_back(*p);
  }
  return out;
}

bool PointGrid::anyWithin(const Vec3& q, float radiusMm) const {
  const float r2 = radiusMm * radiusMm;
  for (uint32_t c : cellsAround(coordOf(q)))
    for (const Vec3* at = cellPositions(c); at != cellPositions(c + 1); ++at)
      if ((*at - q).squaredNorm() <= r2) return true;
  return false;
}

}  // namespace sf
