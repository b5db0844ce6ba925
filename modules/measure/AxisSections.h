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
  // vertices are borrowed and must outlive this object; axis need not be unit.
  AxisSections(const std::vector<Vec3>& vertices, std::vector<Triangle> triangles, Vec3d axis);

  // Calls visit(Segment) for every triangle crossing the plane at t (points in 3D).
  template <class Visit> void forEachSegment(double t, Visit&& visit) const;

  // The crossing points in the plane's own (u, v) coordinates (u, v, axis is a
  // right-handed frame; for axis Z, u = X and v = Y).
  std::vector<Vec2> section(double t) const;
  // Convex-hull perimeter of section(t): a tape round the section, mm.
  double girth(double t) const;
  // Centre of the section's convex hull vertices in 3D (mean of the crossing
  // points when there are fewer than three); NaN-free: zero when empty.
  Vec3d centre(double t) const;

  double coordinate(const Vec3& p) const { return axis_.dot(p.cast<double>()); }
  double low() const { return tLow_; }
  double high() const { return tHigh_; }
  bool empty() const { return triangles_.empty(); }
  const Vec3d& axis() const { return axis_; }
  const Vec3d& u() const { return u_; }
  const Vec3d& v() const { return v_; }

private:
  void buildBins();

  const std::vector<Vec3>* vertices_ = nullptr;
  std::vector<Triangle> triangles_;
  Vec3d axis_ = Vec3d::UnitZ(), u_ = Vec3d::UnitX(), v_ = Vec3d::UnitY();
  std::vector<double> t_;  // per vertex used: coordinate along the axis (indexed like vertices)
  double tLow_ = 0, tHigh_ = 0, binWidth_ = 1;
  std::vector<uint32_t> binStart_;  // CSR: triangles of bin b are binTri_[binStart_[b]..[b+1])
  std::vector<uint32_t> binTri_;
};

template <class Visit>
void AxisSections::forEachSegment(double t, Visit&& visit) const {
  if (triangles_.empty() || t < tLow_ || t > tHigh_) return;
  const size_t bins = binStart_.size() - 1;
  const size_t b = std::min(bins - 1, size_t((t - tLow_) / binWidth_));
  const std::vector<Vec3>& p = *vertices_;
  for (uint32_t k = binStart_[b]; k < binStart_[b + 1]; ++k) {
    const Triangle& tri = triangles_[binTri_[k]];
    Vec3 crossing[2];
    int found = 0;
    for (int e = 0; e < 3 && found < 2; ++e) {
      const int32_t i = tri[e], j = tri[(e + 1) % 3];
      const double ti = t_[size_t(i)], tj = t_[size_t(j)];
      // Half-open rule (coordinate >= t is "above"): a vertex on the plane is
      // counted once, so every crossing triangle gives exactly two points.
      if ((ti >= t) == (tj >= t)) continue;
      const float s = float((t - ti) / (tj - ti));
      crossing[found++] = p[size_t(i)] + s * (p[size_t(j)] - p[size_t(i)]);
    }
    if (found == 2) visit(Segment{crossing[0], crossing[1]});
  }
}

}  // namespace sf
