#include "resample/RingFilling.h"

#include <algorithm>
#include <cmath>

namespace sf {
namespace {

constexpr float kPi = 3.14159265358979f;

int wrap(int k, int n) { return ((k % n) + n) % n; }

// Linear interpolation across angle from the nearest measured rays either side.
// Returns NaN when the ring has no measured ray; `gapMm` is the arc length to
// the nearer measured ray.
float acrossAngle(const std::vector<float>& ring, int k, float& gapMm) {
  const int n = int(ring.size());
  int left = -1, right = -1;
  for (int d = 1; d < n && left < 0; ++d) if (!std::isnan(ring[wrap(k - d, n)])) left = d;
  for (int d = 1; d < n && right < 0; ++d) if (!std::isnan(ring[wrap(k + d, n)])) right = d;
  if (left < 0 || right < 0) return NAN;
  const float rl = ring[wrap(k - left, n)], rr = ring[wrap(k + right, n)];
  const float value = rl + (rr - rl) * float(left) / float(left + right);
  gapMm = float(std::min(left, right)) * (2.f * kPi / float(n)) * value;
  return value;
}

// Linear interpolation in level from the nearest measured rings below and above
// (or the single one found). `gapMm` is the level distance to the nearer one.
float acrossRings(const RadiusGrid& g, int ring, int k, int search, float& gapMm) {
  int below = -1, above = -1;
  for (int d = 1; d <= search && below < 0; ++d)
    if (ring - d >= 0 && !std::isnan(g.r[ring - d][k])) below = ring - d;
  for (int d = 1; d <= search && above < 0; ++d)
    if (ring + d < g.rings() && !std::isnan(g.r[ring + d][k])) above = ring + d;
  if (below < 0 && above < 0) return NAN;
  const float z = g.levels[ring];
  if (below < 0 || above < 0) {
    const int only = below < 0 ? above : below;
    gapMm = std::fabs(g.levels[only] - z);
    return g.r[only][k];
  }
  const float zb = g.levels[below], za = g.levels[above];
  gapMm = std::min(z - zb, za - z);
  const float t = za > zb ? (z - zb) / (za - zb) : 0.5f;
  return g.r[below][k] + (g.r[above][k] - g.r[below][k]) * t;
}

// The median of m in {3, 4} values: the middle one, or the mean of the middle
// two (the same values a sort gives, by min and max only).
float medianOfFew(float* v, int m) {
  auto order = [&](int a, int b) {
    const float lo = std::min(v[a], v[b]), hi = std::max(v[a], v[b]);
    v[a] = lo;
    v[b] = hi;
  };
  if (m == 3) {
    order(0, 1), order(1, 2), order(0, 1);
    return v[1];
  }
  order(0, 1), order(2, 3), order(0, 2), order(1, 3), order(1, 2);
  return 0.5f * (v[1] + v[2]);
}

}  // namespace

std::vector<int> rejectOutliers(RadiusGrid& grid, float thresholdMm) {
  std::vector<int> count(grid.rings(), 0);
  std::vector<float> ring;  // the ring before this pass: reused, not copied anew per ring
  for (int i = 0; i < grid.rings(); ++i) {
    ring.assign(grid.r[i].begin(), grid.r[i].end());
    const int n = int(ring.size());
    for (int k = 0; k < n; ++k) {
      if (std::isnan(ring[k])) continue;
      float nb[4];
      int m = 0;
      for (int d : {-2, -1, 1, 2}) {
        // k + d within one turn of the ring when n >= 2: a compare, not a division.
        const int j = n >= 2 ? k + d + (k + d < 0 ? n : 0) - (k + d >= n ? n : 0) : wrap(k + d, n);
        const float v = ring[size_t(j)];
        if (!std::isnan(v)) nb[m++] = v;
      }
      if (m < 3) continue;  // too little context to call it an outlier
      const float median = medianOfFew(nb, m);
      if (std::fabs(ring[k] - median) > std::max(thresholdMm, 0.15f * median)) {
        grid.r[i][k] = NAN;
        ++count[i];
      }
    }
  }
  return count;
}

void fillMissing(RadiusGrid& grid, int searchRings, std::vector<std::vector<uint8_t>>& filled) {
  filled.assign(grid.rings(), std::vector<uint8_t>(grid.rays, 0));
  RadiusGrid result = grid;  // fill from measured values only, never from fills
  for (int i = 0; i < grid.rings(); ++i) {
    for (int k = 0; k < grid.rays; ++k) {
      if (!std::isnan(grid.r[i][k])) continue;
      float gapA = 0.f, gapR = 0.f;
      const float a = acrossAngle(grid.r[i], k, gapA);
      const float b = acrossRings(grid, i, k, searchRings, gapR);
      float value;
      if (std::isnan(a)) value = b;
      else if (std::isnan(b)) value = a;
      else {
        const float wa = 1.f / std::max(gapA, 0.5f), wb = 1.f / std::max(gapR, 0.5f);
        value = (wa * a + wb * b) / (wa + wb);
      }
      result.r[i][k] = std::isnan(value) ? 0.f : std::max(value, 0.f);
      filled[i][k] = 1;
    }
  }
  grid = std::move(result);
}

void smoothRadii(RadiusGrid& grid, int iterations, bool acrossAngle) {
  const int n = grid.rays;
  for (int it = 0; it < iterations; ++it) {
    RadiusGrid src = grid;
    // Ring neighbours, and angle neighbours when asked; end rings are smoothed
    // in angle only (or not at all).
    for (int i = 0; i < grid.rings(); ++i) {
      for (int k = 0; k < n; ++k) {
        float sum = 0.f, weight = 0.f;
        if (acrossAngle) {
          sum += 2.f * src.r[i][k] + src.r[i][wrap(k - 1, n)] + src.r[i][wrap(k + 1, n)];
          weight += 4.f;
        }
        if (i > 0 && i + 1 < grid.rings()) {
          sum += 2.f * src.r[i][k] + src.r[i - 1][k] + src.r[i + 1][k];
          weight += 4.f;
        }
        if (weight > 0.f) grid.r[i][k] = sum / weight;
      }
    }
  }
}

}  // namespace sf
