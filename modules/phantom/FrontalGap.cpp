#include "phantom/FrontalGap.h"
#include <algorithm>
#include <cmath>

namespace sf {
namespace {
struct Gap {
  bool open = false;
  double from = 0, to = 0;  // x range of the uncovered interval
};

Gap gapAt(const MeshSlicer& slicer, Part lower, Part upper, double z) {
  const std::vector<SectionPoint> pts = slicer.section(z);
  double lowerMax = -1e300, upperMin = 1e300;
  for (const SectionPoint& p : pts) {
    if (p.part == uint8_t(lower)) lowerMax = std::max(lowerMax, p.x);
    if (p.part == uint8_t(upper)) upperMin = std::min(upperMin, p.x);
  }
  Gap g;
  if (lowerMax < -1e299 || upperMin > 1e299 || lowerMax >= upperMin) return g;
  for (const SectionPoint& p : pts) {
    if (p.part == uint8_t(Part::Head) || p.part == uint8_t(lower) || p.part == uint8_t(upper))
      continue;
    if (p.x > lowerMax && p.x < upperMin) return g;  // something else fills the gap
  }
  g.open = true;
  g.from = lowerMax;
  g.to = upperMin;
  return g;
}

double middleY(const MeshSlicer& slicer, Part lower, Part upper, double x, double z) {
  for (double halfWidth = 3; halfWidth < 40; halfWidth *= 2) {
    double lo = 1e300, hi = -1e300;
    for (const SectionPoint& p : slicer.section(z)) {
      if ((p.part != uint8_t(lower) && p.part != uint8_t(upper)) || std::fabs(p.x - x) > halfWidth)
        continue;
      lo = std::min(lo, p.y);
      hi = std::max(hi, p.y);
    }
    if (lo <= hi) return 0.5 * (lo + hi);
  }
  return 0.0;
}
}  // namespace

std::optional<GapApex> findFrontalGapApex(const MeshSlicer& slicer, Part lower, Part upper,
                                          double zTop, double zBottom) {
  double closed = zTop;
  if (gapAt(slicer, lower, upper, closed).open) return std::nullopt;  // no apex in the window
  double open = closed;
  while (true) {
    open -= 1.0;
    if (open < zBottom) return std::nullopt;
    if (gapAt(slicer, lower, upper, open).open) break;
    closed = open;
  }
  for (int i = 0; i < 14; ++i) {  // bisection to ~0.06 mm
    const double mid = 0.5 * (open + closed);
    (gapAt(slicer, lower, upper, mid).open ? open : closed) = mid;
  }
  const Gap g = gapAt(slicer, lower, upper, open);
  GapApex apex;
  const double x = 0.5 * (g.from + g.to);
  apex.point = Vec3d(x, middleY(slicer, lower, upper, x, closed + 0.5), 0.5 * (open + closed));
  apex.zBelowOpen = open;
  return apex;
}

}  // namespace sf
