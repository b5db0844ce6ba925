#include "measure/ConvexHull.h"
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace sf {
namespace {

// > 0 when o->a->b turns left (counter-clockwise). Double: float cross products
// of mm coordinates lose the sign for nearly collinear points.
double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (double(a.x()) - o.x()) * (double(b.y()) - o.y()) -
         (double(a.y()) - o.y()) * (double(b.x()) - o.x());
}

// A float's bits mapped so that unsigned order is the float order.
uint32_t orderedBits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  return (u & 0x80000000u) ? ~u : (u | 0x80000000u);
}
float fromOrderedBits(uint32_t u) {
  u = (u & 0x80000000u) ? (u & 0x7fffffffu) : ~u;
  float f;
  std::memcpy(&f, &u, sizeof f);
  return f;
}

// Each distinct key of `in` once, in their first order, into `out`: an open
// addressing table (0 = free; the key 0, a NaN pair, is kept apart).
void distinctKeys(const std::vector<uint64_t>& in, std::vector<uint64_t>& out, std::vector<uint64_t>& table) {
  size_t capacity = 16;
  while (capacity < 2 * in.size()) capacity <<= 1;
  table.assign(capacity, 0);
  out.clear();
  bool zero = false;
  for (const uint64_t key : in) {
    if (key == 0) {
      if (!zero) out.push_back(0);
      zero = true;
      continue;
    }
    size_t slot = size_t((key * 0x9E3779B97F4A7C15ull) >> 32) & (capacity - 1);
    while (table[slot] != 0 && table[slot] != key) slot = (slot + 1) & (capacity - 1);
    if (table[slot] == 0) {
      table[slot] = key;
      out.push_back(key);
    }
  }
}

// The points sorted by x then y, without repeats. Through 64-bit keys: the
// sort of every section's points is most of the measure step's time, and
// integer keys sort about three times faster than float pairs
// (docs/measurements.md "Speed"). A mesh section holds every point twice
// (the two faces of each cut edge), apart: the repeats are dropped before
// the sort, which then sorts half as many (3.5 instead of 6.6 us for the
// ~290 points of the dense scan's sections; docs/performance.md "resample
// and measure, session 8").
void sortDistinct(const std::vector<Vec2>& points, std::vector<Vec2>& out) {
  thread_local std::vector<uint64_t> all, keys, table;  // reused: no allocation per section
  all.resize(points.size());
  for (size_t i = 0; i < points.size(); ++i)
    all[i] = uint64_t(orderedBits(points[i].x())) << 32 | orderedBits(points[i].y());
  distinctKeys(all, keys, table);
  std::sort(keys.begin(), keys.end());
  out.resize(keys.size());
  for (size_t i = 0; i < keys.size(); ++i)
    out[i] = Vec2(fromOrderedBits(uint32_t(keys[i] >> 32)), fromOrderedBits(uint32_t(keys[i])));
}

// Andrew's monotone chain into `hull`; `sorted` is scratch.
void hullInto(const std::vector<Vec2>& input, std::vector<Vec2>& sorted, std::vector<Vec2>& hull) {
  sortDistinct(input, sorted);
  const std::vector<Vec2>& points = sorted;
  const size_t n = points.size();
  if (n < 3) {
    hull = points;
    return;
  }
  hull.resize(2 * n);
  size_t k = 0;
  for (size_t i = 0; i < n; ++i) {  // lower chain
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  for (size_t i = n - 1, lowerSize = k + 1; i-- > 0;) {  // upper chain
    while (k >= lowerSize && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);  // the last point repeats the first
}

}  // namespace

std::vector<Vec2> convexHull(const std::vector<Vec2>& points) {
  std::vector<Vec2> sorted, hull;
  hullInto(points, sorted, hull);
  return hull;
}

double convexHullPerimeter(const std::vector<Vec2>& points) {
  thread_local std::vector<Vec2> sorted, hull;
  hullInto(points, sorted, hull);
  if (hull.size() < 2) return 0.0;
  double length = 0.0;
  for (size_t i = 0; i < hull.size(); ++i) {
    const Vec2& a = hull[i];
    const Vec2& b = hull[(i + 1) % hull.size()];
    const double dx = double(b.x()) - a.x(), dy = double(b.y()) - a.y();
    length += std::sqrt(dx * dx + dy * dy);  // not hypot: a libm call per edge
  }
  return length;
}

}  // namespace sf
