#pragma once
// Sections of a chosen set of a mesh's triangles by the planes perpendicular
// to one axis (dot(p, axis) = t). Triangles are binned along the axis once, so
// each section only visits the few hundred triangles that can cross its plane.
// Horizontal trunk sections (axis Z), leg sections (Z, one leg's triangles),
// arm sections (the arm's axis) and the shoulder's frontal outline (axis X)
// all use it.
#include "core/Types.h"
#include <algorithm>
#include <vector>

namespace sf {

class AxisSections {
public:
  struct Segment { Vec3 a, b; };

  AxisSections() = default;
  // vertices and triangles are borrowed and must outlive this object; axis
  // need not be unit.
  AxisSections(const std::vector<Vec3>& vertices, const std::vector<Triangle>& triangles, Vec3d axis);
  AxisSections(const std::vector<Vec3>& vertices, std::vector<Triangle>&& triangles, Vec3d axis) = delete;
  // The triangles k with keep[k] != 0 only (keep.size() == triangles.size()):
  // a byte per face instead of a copy of the kept faces (the trunk's are a few
  // MB, and a large short-lived buffer costs its page faults on every call).
  AxisSections(const std::vector<Vec3>& vertices, const std::vector<Triangle>& triangles,
               const std::vector<uint8_t>& keep, Vec3d axis);
  AxisSections(const std::vector<Vec3>& vertices, std::vector<Triangle>&& triangles,
               const std::vector<uint8_t>& keep, Vec3d axis) = delete;

  // Calls visit(Segment) for every triangle crossing the plane at t (points in 3D).
  template <class Visit> void forEachSegment(double t, Visit&& visit) const;

  // The crossing points in the plane's own (u, v) coordinates (u, v, axis is a
  // right-handed frame; for axis Z, u = X and v = Y).
  std::vector<Vec2> section(double t) const;
  void sectionInto(double t, std::vector<Vec2>& out) const;  // the same into a reused buffer
  // Convex-hull perimeter of section(t): a tape round the section, mm.
  double girth(double t) const;
  // Centre of the section's convex hull vertices in 3D (mean of the crossing
  // points when there are fewer than three); NaN-free: zero when empty.
  Vec3d centre(double t) const;
  // The same for a set of triangles without building the bins (one or two
  // sections of a large set: cheaper than binning it).
  static Vec3d centreOf(const std::vector<Vec3>& vertices, const std::vector<Triangle>& triangles,
                        const Vec3d& axis, double t);

  // Along Z (the horizontal sections, most of the measure step's work) the
  // coordinate is z itself and the plane's (u, v) are (x, y): the same
  // numbers as the dot products, bit for bit, without them.
  double coordinate(const Vec3& p) const { return alongZ_ ? double(p.z()) : axis_.dot(p.cast<double>()); }
  double low() const { return tLow_; }
  double high() const { return tHigh_; }
  bool empty() const { return triangleCount_ == 0; }
  const Vec3d& axis() const { return axis_; }
  const Vec3d& u() const { return u_; }
  const Vec3d& v() const { return v_; }

private:
  void setFrame(Vec3d axis);
  void buildBins(const std::vector<Triangle>& triangles, const std::vector<uint8_t>* keep);
  Vec2 toPlane(const Vec3& p) const {
    if (alongZ_) return Vec2(p.x(), p.y());
    const Vec3d q = p.cast<double>();
    return Vec2(float(q.dot(u_)), float(q.dot(v_)));
  }
  Vec3d centreOfPoints(const std::vector<Vec2>& points, double t) const;

  const std::vector<Vec3>* vertices_ = nullptr;
  size_t triangleCount_ = 0;
  bool alongZ_ = false;
  Vec3d axis_ = Vec3d::UnitZ(), u_ = Vec3d::UnitX(), v_ = Vec3d::UnitY();
  double tLow_ = 0, tHigh_ = 0, binWidth_ = 1, perBin_ = 1;  // perBin_ = 1 / binWidth_
  // CSR: the triangles of bin b are (*triangles_)[binFaces_[k]] for k in
  // [binStart_[b], binStart_[b+1]), in their input order; a triangle spanning
  // several bins is in each. Indices, not copies: a third of the memory (the
  // trunk's bins are the measure step's largest buffer). The
  // vertices' coordinates along the axis are computed where they are needed:
  // a per-vertex array would be cleared and filled for every one of the
  // measure step's eight sections sets (docs/measurements.md "Speed").
  std::vector<uint32_t> binStart_;
  const std::vector<Triangle>* triangles_ = nullptr;
  std::vector<uint32_t> binFaces_;
};

// The segment where the plane at t crosses triangle tri, whose vertices lie at
// tv[0..2] along the axis; false when the plane does not cross it. Half-open
// rule (coordinate >= t is "above"): a vertex on the plane is counted once, so
// every crossing triangle gives exactly two points.
inline bool crossTriangle(const std::vector<Vec3>& p, const Triangle& tri, const double tv[3], double t,
                          AxisSections::Segment& out) {
  if ((tv[0] >= t) == (tv[1] >= t) && (tv[1] >= t) == (tv[2] >= t)) return false;
  Vec3* crossing[2] = {&out.a, &out.b};
  int found = 0;
  for (int e = 0; e < 3 && found < 2; ++e) {
    const int32_t i = tri[e], j = tri[(e + 1) % 3];
    const double ti = tv[e], tj = tv[(e + 1) % 3];
    if ((ti >= t) == (tj >= t)) continue;
    const float s = float((t - ti) / (tj - ti));
    *crossing[found++] = p[size_t(i)] + s * (p[size_t(j)] - p[size_t(i)]);
  }
  return found == 2;
}

template <class Visit>
void AxisSections::forEachSegment(double t, Visit&& visit) const {
  if (triangleCount_ == 0 || t < tLow_ || t > tHigh_) return;
  const size_t bins = binStart_.size() - 1;
  const size_t b = std::min(bins - 1, size_t(std::max(0.0, (t - tLow_) * perBin_)));
  const std::vector<Vec3>& p = *vertices_;
  Segment segment;
  for (uint32_t k = binStart_[b]; k < binStart_[b + 1]; ++k) {
    const Triangle& tri = (*triangles_)[binFaces_[k]];
    const double tv[3] = {coordinate(p[size_t(tri[0])]), coordinate(p[size_t(tri[1])]),
                          coordinate(p[size_t(tri[2])])};
    if (crossTriangle(p, tri, tv, t, segment)) visit(segment);
  }
}

}  // namespace sf
