#pragma once
// Horizontal sections of a triangle mesh with a part per vertex. Triangles are
// binned by height once, so each section only visits the few hundred triangles
// that can cross its plane.
#include "measure/BodySections.h"

namespace sf {

// Which triangles count as arm (and are left out of girths).
enum class ArmTriangleRule {
  AnyArmVertex,  // a triangle with at least one arm vertex is arm
  MajorityArm,   // a triangle is arm when at least two of its vertices are
};

class MeshSections : public BodySections {
public:
  // Throws sf::Error(BadInput) on a face index out of range or a part count
  // that does not match the vertex count.
  MeshSections(const std::vector<Vec3>& vertices, const std::vector<Triangle>& faces,
               const std::vector<uint8_t>& vertexPart, ArmTriangleRule rule);

  std::vector<Vec2> section(double h) const override;
  std::optional<double> frontY(double h, double xPlane) const override;

private:
  struct Segment { Vec2 a, b; };
  // Calls visit(segment) for every kept triangle crossing z = h.
  template <class Visit> void forEachSegment(double h, Visit&& visit) const;
  void buildBins();

  std::vector<Triangle> kept_;     // non-arm triangles
  double binZ0_ = 0, binWidth_ = 1;
  std::vector<uint32_t> binStart_; // CSR: triangles of bin b are binTri_[binStart_[b]..[b+1])
  std::vector<uint32_t> binTri_;
};

}  // namespace sf
