#include "measure/BodySections.h"
#include "measure/ConvexHull.h"
#include "core/Error.h"
#include <string>
#include <cmath>
#include <limits>

namespace sf {

void checkPartCount(const std::vector<Vec3>& points, const std::vector<uint8_t>& parts) {
  if (parts.size() != points.size())
    throwBadInput({}, "measure: " + std::to_string(parts.size()) + " part labels for " +
                          std::to_string(points.size()) + " points");
}

BodySections::BodySections(const std::vector<Vec3>& points, const std::vector<uint8_t>& parts)
    : points_(points), parts_(parts) {
  checkPartCount(points, parts);  // before the loop below reads parts[i]
  zMin_ = std::numeric_limits<double>::infinity();
  zMax_ = -zMin_;
  for (size_t i = 0; i < points.size(); ++i) {
    zMin_ = std::min(zMin_, double(points[i].z()));
    zMax_ = std::max(zMax_, double(points[i].z()));
    if (parts[i] < kPartCount) presentParts_ |= PartMask(1) << parts[i];
  }
}

double BodySections::girth(double h) const { return convexHullPerimeter(section(h)); }

std::optional<Vec3> BodySections::extremeY(PartMask parts, double zLow, double zHigh,
                                           int direction, double minAbsX) const {
  std::optional<Vec3> best;
  for (size_t i = 0; i < points_.size(); ++i) {
    const Vec3& p = points_[i];
    if (parts_[i] >= kPartCount || !(parts & (PartMask(1) << parts_[i]))) continue;
    if (p.z() < zLow || p.z() > zHigh || std::abs(p.x()) < minAbsX) continue;
    if (!best || (direction < 0 ? p.y() < best->y() : p.y() > best->y())) best = p;
  }
  return best;
}

std::optional<Vec3> BodySections::lowestPoint(PartMask parts) const {
  std::optional<Vec3> best;
  for (size_t i = 0; i < points_.size(); ++i) {
    if (parts_[i] >= kPartCount || !(parts & (PartMask(1) << parts_[i]))) continue;
    if (!best || points_[i].z() < best->z()) best = points_[i];
  }
  return best;
}

}  // namespace sf
