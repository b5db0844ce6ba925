#include "phantom/MeshSlicer.h"
#include "core/Error.h"
#include <algorithm>
#include <cmath>

namespace sf {

MeshSlicer::MeshSlicer(const std::vector<Vec3>& vertices, const std::vector<Triangle>& faces,
                       const std::vector<uint8_t>& partPerVertex)
    : vertices_(vertices), faces_(faces), part_(partPerVertex) {
  if (vertices.empty() || faces.empty()) throwBadUsage("cannot slice an empty mesh");
  if (partPerVertex.size() != vertices.size())
    throwBadUsage("mesh has " + std::to_string(partPerVertex.size()) + " part labels for " +
                  std::to_string(vertices.size()) + " vertices");
  zMin_ = zMax_ = vertices[0].z();
  for (const Vec3& v : vertices) {
    zMin_ = std::min<double>(zMin_, v.z());
    zMax_ = std::max<double>(zMax_, v.z());
  }
  const int count = int(std::floor((zMax_ - zMin_) / bucketSize_)) + 1;
  buckets_.resize(size_t(count));
  for (size_t f = 0; f < faces.size(); ++f) {
    double lo = 1e300, hi = -1e300;
    for (int32_t i : faces[f]) {
      if (i < 0 || size_t(i) >= vertices.size())
        throwBadUsage("mesh face " + std::to_string(f) + " refers to a missing vertex");
      lo = std::min<double>(lo, vertices[size_t(i)].z());
      hi = std::max<double>(hi, vertices[size_t(i)].z());
    }
    const int b0 = int((lo - zMin_) / bucketSize_), b1 = int((hi - zMin_) / bucketSize_);
    for (int b = b0; b <= b1 && b < count; ++b) buckets_[size_t(b)].push_back(int32_t(f));
  }
}

void MeshSlicer::addCrossings(const Triangle& f, double z, std::vector<SectionPoint>& out) const {
  const uint8_t part = part_[size_t(f[0])];
  for (int e = 0; e < 3; ++e) {
    const Vec3& a = vertices_[size_t(f[e])];
    const Vec3& b = vertices_[size_t(f[(e + 1) % 3])];
    const double da = a.z() - z, db = b.z() - z;
    if (da == 0) out.push_back({a.x(), a.y(), part});  // vertex on the plane
    if (da * db < 0) {
      const double t = da / (da - db);
      out.push_back({a.x() + t * (b.x() - a.x()), a.y() + t * (b.y() - a.y()), part});
    }
  }
}

std::vector<SectionPoint> MeshSlicer::section(double z) const {
  std::vector<SectionPoint> out;
  if (z < zMin_ || z > zMax_) return out;  // above or below the mesh: no section
  const size_t b = std::min(buckets_.size() - 1, size_t((z - zMin_) / bucketSize_));
  for (int32_t f : buckets_[b]) addCrossings(faces_[size_t(f)], z, out);
  return out;
}

}  // namespace sf
