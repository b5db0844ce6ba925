#include "measure/CloudSections.h"
#include "measure/ConvexHull.h"
#include <algorithm>
#include <numeric>

namespace sf {
namespace {

// Sections exclude the arms and unlabelled points.
bool inSection(uint8_t label) { return label < kPartCount && !(kArmsMask & partBit(Part(label))); }

}  // namespace

CloudSections::CloudSections(const std::vector<Vec3>& points, const std::vector<uint8_t>& labels,
                             double slabHalfWidth, double profileHalfWidth)
    : BodySections(points, labels), slabHalfWidth_(slabHalfWidth),
      profileHalfWidth_(profileHalfWidth) {
  std::vector<uint32_t> order;
  order.reserve(points.size());
  for (size_t i = 0; i < points.size(); ++i)
    if (inSection(labels[i])) order.push_back(uint32_t(i));
  std::sort(order.begin(), order.end(),
            [&](uint32_t a, uint32_t b) { return points[a].z() < points[b].z(); });
  sortedZ_.reserve(order.size());
  sortedXY_.reserve(order.size());
  for (uint32_t i : order) {
    sortedZ_.push_back(points[i].z());
    sortedXY_.emplace_back(points[i].x(), points[i].y());
  }
}

std::pair<size_t, size_t> CloudSections::slab(double h) const {
  const auto lo = std::lower_bound(sortedZ_.begin(), sortedZ_.end(), float(h - slabHalfWidth_));
  const auto hi = std::upper_bound(lo, sortedZ_.end(), float(h + slabHalfWidth_));
  return {size_t(lo - sortedZ_.begin()), size_t(hi - sortedZ_.begin())};
}

std::vector<Vec2> CloudSections::section(double h) const {
  const auto [lo, hi] = slab(h);
  return std::vector<Vec2>(sortedXY_.begin() + lo, sortedXY_.begin() + hi);
}

std::optional<double> CloudSections::extremeYInStrip(double h, double xPlane, int direction) const {
  const auto [lo, hi] = slab(h);
  std::optional<double> best;
  for (size_t i = lo; i < hi; ++i) {
    const Vec2& p = sortedXY_[i];
    if (std::abs(p.x() - xPlane) > profileHalfWidth_) continue;
    if (!best || (direction < 0 ? p.y() < *best : p.y() > *best)) best = p.y();
  }
  return best;
}

std::optional<double> CloudSections::frontY(double h, double xPlane) const {
  return extremeYInStrip(h, xPlane, -1);
}

std::optional<double> CloudSections::backY(double h, double xPlane) const {
  return extremeYInStrip(h, xPlane, +1);
}

double cloudGirthAt(const std::vector<Vec3>& points, const std::vector<uint8_t>& labels, double h,
                    double slabHalfWidth) {
  checkPartCount(points, labels);
  // The same float bounds as CloudSections::slab, so both take the same points.
  const float lo = float(h - slabHalfWidth), hi = float(h + slabHalfWidth);
  std::vector<Vec2> section;
  for (size_t i = 0; i < points.size(); ++i)
    if (points[i].z() >= lo && points[i].z() <= hi && inSection(labels[i]))
      section.emplace_back(points[i].x(), points[i].y());
  return convexHullPerimeter(section);
}

}  // namespace sf
