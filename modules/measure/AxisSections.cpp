#include "measure/AxisSections.h"
#include "measure/ConvexHull.h"
#include <algorithm>
#include <cmath>
#include <limits>

namespace sf {

AxisSections::AxisSections(const std::vector<Vec3>& vertices, std::vector<Triangle> triangles,
                           Vec3d axis)
    : vertices_(&vertices), triangles_(std::move(triangles)), axis_(axis.normalized()) {
  // u: the axis' frame; X projected off the axis (Y when the axis is along X).
  const Vec3d seed = std::abs(axis_.x()) < 0.9 ? Vec3d::UnitX() : Vec3d::UnitY();
  u_ = (seed - seed.dot(axis_) * axis_).normalized();
  v_ = axis_.cross(u_);
  t_.assign(vertices.size(), 0.0);
  for (const Triangle& tri : triangles_)
    for (int32_t i : tri) t_[size_t(i)] = coordinate(vertices[size_t(i)]);
  buildBins();
}

void AxisSections::buildBins() {
  if (triangles_.empty()) return;
  // Bin width ~ the mean triangle extent along the axis: each triangle lands
  // in one or two bins and each bin holds about one ring of triangles.
  std::vector<double> lo(triangles_.size()), hi(triangles_.size());
  double extentSum = 0;
  tLow_ = std::numeric_limits<double>::infinity();
  tHigh_ = -tLow_;
  for (size_t k = 0; k < triangles_.size(); ++k) {
    const Triangle& tri = triangles_[k];
    const double a = t_[size_t(tri[0])], b = t_[size_t(tri[1])], c = t_[size_t(tri[2])];
    lo[k] = std::min({a, b, c});
    hi[k] = std::max({a, b, c});
    extentSum += hi[k] - lo[k];
    tLow_ = std::min(tLow_, lo[k]);
    tHigh_ = std::max(tHigh_, hi[k]);
  }
  const double span = std::max(tHigh_ - tLow_, 1e-3);
  binWidth_ = std::clamp(extentSum / double(triangles_.size()), span / 100000.0, span / 16.0);
  const size_t bins = size_t(span / binWidth_) + 2;
  auto binOf = [&](double t) {
    return std::min(bins - 1, size_t(std::max(0.0, (t - tLow_) / binWidth_)));
  };
  binStart_.assign(bins + 1, 0);
  for (size_t k = 0; k < triangles_.size(); ++k)
    for (size_t b = binOf(lo[k]); b <= binOf(hi[k]); ++b) ++binStart_[b + 1];
  for (size_t b = 0; b < bins; ++b) binStart_[b + 1] += binStart_[b];
  binTri_.resize(binStart_.back());
  std::vector<uint32_t> fill(binStart_.begin(), binStart_.end() - 1);
  for (size_t k = 0; k < triangles_.size(); ++k)
    for (size_t b = binOf(lo[k]); b <= binOf(hi[k]); ++b) binTri_[fill[b]++] = uint32_t(k);
}

std::vector<Vec2> AxisSections::section(double t) const {
  std::vector<Vec2> out;
  out.reserve(256);
  auto toPlane = [&](const Vec3& p) {
    const Vec3d q = p.cast<double>();
    return Vec2(float(q.dot(u_)), float(q.dot(v_)));
  };
  forEachSegment(t, [&](const Segment& s) {
    out.push_back(toPlane(s.a));
    out.push_back(toPlane(s.b));
  });
  return out;
}

double AxisSections::girth(double t) const { return convexHullPerimeter(section(t)); }

Vec3d AxisSections::centre(double t) const {
  const std::vector<Vec2> hull = convexHull(section(t));
  if (hull.empty()) return Vec3d::Zero();
  Vec2 mean = Vec2::Zero();
  for (const Vec2& p : hull) mean += p;
  mean /= float(hull.size());
  return double(mean.x()) * u_ + double(mean.y()) * v_ + t * axis_;
}

}  // namespace sf
