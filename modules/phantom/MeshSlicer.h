#pragma once
// Exact horizontal sections of a triangle mesh: the points where the plane
// z = level cuts the mesh edges, tagged with the part of the triangle. General
// (works on any vertices/faces/part-per-vertex mesh, e.g. BodyMesh), kept here
// until the measure module takes it over. Triangles are bucketed by height so
// many sections of one mesh are cheap.
#include "core/Types.h"
#include <vector>

namespace sf {

struct SectionPoint {
  double x = 0, y = 0;
  uint8_t part = 0;
};

class MeshSlicer {
public:
  // Copies nothing but indices; the arrays must outlive the slicer.
  MeshSlicer(const std::vector<Vec3>& vertices, const std::vector<Triangle>& faces,
             const std::vector<uint8_t>& partPerVertex);

  std::vector<SectionPoint> section(double z) const;
  double minZ() const { return zMin_; }
  double maxZ() const { return zMax_; }

private:
  void addCrossings(const Triangle& f, double z, std::vector<SectionPoint>& out) const;

  const std::vector<Vec3>& vertices_;
  const std::vector<Triangle>& faces_;
  const std::vector<uint8_t>& part_;
  double zMin_ = 0, zMax_ = 0, bucketSize_ = 10.0;
  std::vector<std::vector<int32_t>> buckets_;  // face indices per height bucket
};

}  // namespace sf
