#include "measure/AxisSections.h"
#include "measure/ConvexHull.h"
#include <algorithm>
#include <cmath>
#include <limits>

namespace sf {

AxisSections::AxisSections(const std::vector<Vec3>& vertices, const std::vector<Triangle>& triangles,
                           Vec3d axis)
    : vertices_(&vertices) {
  setFrame(axis);
  buildBins(triangles, nullptr);
}

AxisSections::AxisSections(const std::vector<Vec3>& vertices, const std::vector<Triangle>& triangles,
                           const std::vector<uint8_t>& keep, Vec3d axis)
    : vertices_(&vertices) {
  setFrame(axis);
  buildBins(triangles, &keep);
}

void AxisSections::setFrame(Vec3d axis) {
  axis_ = axis.normalized();
  // u: the axis' frame; X projected off the axis (Y when the axis is along X).
  const Vec3d seed = std::abs(axis_.x()) < 0.9 ? Vec3d::UnitX() : Vec3d::UnitY();
  u_ = (seed - seed.dot(axis_) * axis_).normalized();
  v_ = axis_.cross(u_);
  alongZ_ = axis_ == Vec3d::UnitZ() && u_ == Vec3d::UnitX() && v_ == Vec3d::UnitY();
}

void AxisSections::buildBins(const std::vector<Triangle>& triangles, const std::vector<uint8_t>* keep) {
  // The triangles' extents along the axis are computed in each of the three
  // passes rather than stored: cheaper than a buffer of them (see keep).
  const std::vector<Vec3>& p = *vertices_;
  auto kept = [&](size_t k) { return !keep || (*keep)[k] != 0; };
  auto range = [&](const Triangle& tri) {
    const double a = coordinate(p[size_t(tri[0])]), b = coordinate(p[size_t(tri[1])]),
                 c = coordinate(p[size_t(tri[2])]);
    return std::pair<double, double>(std::min({a, b, c}), std::max({a, b, c}));
  };
  // Bin width ~ the mean triangle extent along the axis: each triangle lands
  // in one or two bins and each bin holds about one ring of triangles.
  double extentSum = 0, low = std::numeric_limits<double>::infinity(), high = -low;
  size_t count = 0;
  for (size_t k = 0; k < triangles.size(); ++k) {
    if (!kept(k)) continue;
    const auto [lo, hi] = range(triangles[k]);
    extentSum += hi - lo;
    low = std::min(low, lo);
    high = std::max(high, hi);
    ++count;
  }
  triangleCount_ = count;
  if (count == 0) return;
  tLow_ = low;
  tHigh_ = high;
  const double span = std::max(tHigh_ - tLow_, 1e-3);
  binWidth_ = std::clamp(extentSum / double(triangleCount_), span / 100000.0, span / 16.0);
  perBin_ = 1.0 / binWidth_;
  const size_t bins = size_t(span / binWidth_) + 2;
  // The same bin function as forEachSegment's (a multiplication, not a
  // division): a triangle is in every bin from its low end's to its high
  // end's, so the bin of any t in its range holds it.
  const double origin = low, perBin = perBin_;
  auto binOf = [bins, origin, perBin](double t) {
    return std::min(bins - 1, size_t(std::max(0.0, (t - origin) * perBin)));
  };
  binStart_.assign(bins + 1, 0);
  for (size_t k = 0; k < triangles.size(); ++k) {
    if (!kept(k)) continue;
    const auto [lo, hi] = range(triangles[k]);
    for (size_t b = binOf(lo); b <= binOf(hi); ++b) ++binStart_[b + 1];
  }
  for (size_t b = 0; b < bins; ++b) binStart_[b + 1] += binStart_[b];
  triangles_ = &triangles;
  binFaces_.resize(binStart_.back());
  std::vector<uint32_t> fill(binStart_.begin(), binStart_.end() - 1);
  for (size_t k = 0; k < triangles.size(); ++k) {
    if (!kept(k)) continue;
    const auto [lo, hi] = range(triangles[k]);
    for (size_t b = binOf(lo); b <= binOf(hi); ++b) binFaces_[fill[b]++] = uint32_t(k);
  }
}

std::vector<Vec2> AxisSections::section(double t) const {
  std::vector<Vec2> out;
  sectionInto(t, out);
  return out;
}

void AxisSections::sectionInto(double t, std::vector<Vec2>& out) const {
  out.clear();
  forEachSegment(t, [&](const Segment& s) {
    out.push_back(toPlane(s.a));
    out.push_back(toPlane(s.b));
  });
}

double AxisSections::girth(double t) const {
  thread_local std::vector<Vec2> points;  // reused: no allocation per section
  sectionInto(t, points);
  return convexHullPerimeter(points);
}

namespace {

// The centroid of a convex polygon's area. The mean of its corners would
// jump as a nearly straight corner joins or leaves the hull (an arm's axis
// swung 1.5 mrad between a mesh and its copy 1e-4 mm off).
Eigen::Vector2d areaCentroid(const std::vector<Vec2>& hull) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero(), mean = Eigen::Vector2d::Zero();
  double twiceArea = 0;
  const Eigen::Vector2d origin = hull[0].cast<double>();
  for (size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d a = hull[i].cast<double>() - origin;
    const Eigen::Vector2d b = hull[(i + 1) % hull.size()].cast<double>() - origin;
    const double cross = a.x() * b.y() - a.y() * b.x();
    twiceArea += cross;
    sum += cross * (a + b);
    mean += hull[i].cast<double>();
  }
  if (!(std::abs(twiceArea) > 1e-9)) return mean / double(hull.size());  // a segment or a point
  return origin + sum / (3.0 * twiceArea);
}

}  // namespace

Vec3d AxisSections::centreOfPoints(const std::vector<Vec2>& points, double t) const {
  const std::vector<Vec2> hull = convexHull(points);
  if (hull.empty()) return Vec3d::Zero();
  const Eigen::Vector2d c = areaCentroid(hull);
  return c.x() * u_ + c.y() * v_ + t * axis_;
}

Vec3d AxisSections::centre(double t) const { return centreOfPoints(section(t), t); }

Vec3d AxisSections::centreOf(const std::vector<Vec3>& vertices, const std::vector<Triangle>& triangles,
                             const Vec3d& axis, double t) {
  AxisSections frame;  // no bins: the axis' frame only
  frame.vertices_ = &vertices;
  frame.setFrame(axis);
  std::vector<Vec2> points;
  Segment segment;
  for (const Triangle& tri : triangles) {
    const double tv[3] = {frame.coordinate(vertices[size_t(tri[0])]), frame.coordinate(vertices[size_t(tri[1])]),
                          frame.coordinate(vertices[size_t(tri[2])])};
    if (!crossTriangle(vertices, tri, tv, t, segment)) continue;
    points.push_back(frame.toPlane(segment.a));
    points.push_back(frame.toPlane(segment.b));
  }
  return frame.centreOfPoints(points, t);
}

}  // namespace sf
