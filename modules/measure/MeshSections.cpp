#include "measure/MeshSections.h"
#include "core/Error.h"
#include <algorithm>
#include <cmath>

namespace sf {
namespace {

bool isArmPart(uint8_t p) {
  return p == uint8_t(Part::LeftArm) || p == uint8_t(Part::RightArm);
}

bool triangleIsArm(const Triangle& t, const std::vector<uint8_t>& part, ArmTriangleRule rule) {
  const int arms = int(isArmPart(part[t[0]])) + int(isArmPart(part[t[1]])) +
                   int(isArmPart(part[t[2]]));
  return rule == ArmTriangleRule::AnyArmVertex ? arms >= 1 : arms >= 2;
}

void validate(const std::vector<Vec3>& vertices, const std::vector<Triangle>& faces,
              const std::vector<uint8_t>& vertexPart) {
  if (vertexPart.size() != vertices.size())
    throwBadInput({}, "measure: " + std::to_string(vertexPart.size()) + " part labels for " +
                          std::to_string(vertices.size()) + " vertices");
  const int32_t n = int32_t(vertices.size());
  for (const Triangle& t : faces)
    for (int32_t v : t)
      if (v < 0 || v >= n)
        throwBadInput({}, "measure: face index " + std::to_string(v) + " out of range (" +
                              std::to_string(n) + " vertices)");
}

}  // namespace

MeshSections::MeshSections(const std::vector<Vec3>& vertices, const std::vector<Triangle>& faces,
                           const std::vector<uint8_t>& vertexPart, ArmTriangleRule rule)
    : BodySections(vertices, vertexPart) {
  validate(vertices, faces, vertexPart);
  kept_.reserve(faces.size());
  for (const Triangle& t : faces)
    if (!triangleIsArm(t, vertexPart, rule)) kept_.push_back(t);
  buildBins();
}

void MeshSections::buildBins() {
  if (kept_.empty()) return;
  // Bin width ~ the mean triangle height: each triangle lands in one or two
  // bins and each bin holds about one ring of triangles.
  double extentSum = 0;
  std::vector<float> lo(kept_.size()), hi(kept_.size());
  for (size_t i = 0; i < kept_.size(); ++i) {
    const Triangle& t = kept_[i];
    const float z0 = points_[t[0]].z(), z1 = points_[t[1]].z(), z2 = points_[t[2]].z();
    lo[i] = std::min({z0, z1, z2});
    hi[i] = std::max({z0, z1, z2});
    extentSum += hi[i] - lo[i];
  }
  binZ0_ = lowestZ();
  const double span = std::max(highestZ() - lowestZ(), 1e-3);
  binWidth_ = std::clamp(extentSum / kept_.size(), span / 100000.0, span / 16.0);
  const size_t bins = size_t(span / binWidth_) + 2;
  auto binOf = [&](float z) {
    return std::min(bins - 1, size_t(std::max(0.0, (z - binZ0_) / binWidth_)));
  };
  binStart_.assign(bins + 1, 0);
  for (size_t i = 0; i < kept_.size(); ++i)
    for (size_t b = binOf(lo[i]); b <= binOf(hi[i]); ++b) ++binStart_[b + 1];
  for (size_t b = 0; b < bins; ++b) binStart_[b + 1] += binStart_[b];
  binTri_.resize(binStart_.back());
  std::vector<uint32_t> fill(binStart_.begin(), binStart_.end() - 1);
  for (size_t i = 0; i < kept_.size(); ++i)
    for (size_t b = binOf(lo[i]); b <= binOf(hi[i]); ++b) binTri_[fill[b]++] = uint32_t(i);
}

template <class Visit>
void MeshSections::forEachSegment(double h, Visit&& visit) const {
  if (kept_.empty() || h < lowestZ() || h > highestZ()) return;
  const size_t bins = binStart_.size() - 1;
  const size_t b = std::min(bins - 1, size_t((h - binZ0_) / binWidth_));
  for (uint32_t k = binStart_[b]; k < binStart_[b + 1]; ++k) {
    const Triangle& t = kept_[binTri_[k]];
    Vec2 crossing[2];
    int found = 0;
    for (int e = 0; e < 3 && found < 2; ++e) {
      const Vec3& p = points_[t[e]];
      const Vec3& q = points_[t[(e + 1) % 3]];
      // Half-open rule (z >= h is "above"): a vertex on the plane is counted
      // once, so every crossing triangle gives exactly two points.
      if ((p.z() >= h) == (q.z() >= h)) continue;
      const double s = (h - p.z()) / (double(q.z()) - p.z());
      crossing[found++] = Vec2(float(p.x() + s * (q.x() - p.x())), float(p.y() + s * (q.y() - p.y())));
    }
    if (found == 2) visit(Segment{crossing[0], crossing[1]});
  }
}

std::vector<Vec2> MeshSections::section(double h) const {
  std::vector<Vec2> out;
  out.reserve(256);
  forEachSegment(h, [&](const Segment& s) {
    out.push_back(s.a);
    out.push_back(s.b);
  });
  return out;
}

std::optional<double> MeshSections::frontY(double h, double xPlane) const {
  std::optional<double> best;
  forEachSegment(h, [&](const Segment& s) {
    const double xa = s.a.x() - xPlane, xb = s.b.x() - xPlane;
    if ((xa >= 0) == (xb >= 0)) return;
    const double y = s.a.y() + xa / (xa - xb) * (double(s.b.y()) - s.a.y());
    if (!best || y < *best) best = y;
  });
  return best;
}

}  // namespace sf
