#pragma once
// Horizontal sections of a triangle mesh with a part per vertex, arms left
// out (AxisSections along Z over the kept triangles).
#include "measure/AxisSections.h"
#include "measure/BodySections.h"

namespace sf {

// Which triangles count as arm (and are left out of girths).
enum class ArmTriangleRule {
  AnyArmVertex,  // a triangle with at least one arm vertex is arm
  MajorityArm,   // a triangle is arm when at least two of its vertices are
};

// Throws sf::Error(BadInput) on a part count that does not match the vertex
// count or a face index out of range.
void validateMeshInput(const std::vector<Vec3>& vertices, const std::vector<Triangle>& faces,
                       const std::vector<uint8_t>& vertexPart);

// The triangles with between minVertices and maxVertices vertices in the given parts.
std::vector<Triangle> trianglesOfParts(const std::vector<Triangle>& faces,
                                       const std::vector<uint8_t>& vertexPart, PartMask parts,
                                       int minVertices, int maxVertices = 3);

class MeshSections : public BodySections {
public:
  // Throws sf::Error(BadInput) on a face index out of range or a part count
  // that does not match the vertex count.
  MeshSections(const std::vector<Vec3>& vertices, const std::vector<Triangle>& faces,
               const std::vector<uint8_t>& vertexPart, ArmTriangleRule rule);
  // The same for input that validateMeshInput has accepted already.
  struct InputChecked {};
  MeshSections(const std::vector<Vec3>& vertices, const std::vector<Triangle>& faces,
               const std::vector<uint8_t>& vertexPart, ArmTriangleRule rule, InputChecked);

  std::vector<Vec2> section(double h) const override;
  double girth(double h) const override { return horizontal_.girth(h); }
  std::optional<double> frontY(double h, double xPlane) const override;
  std::optional<double> backY(double h, double xPlane) const override;

private:
  void build(const std::vector<Triangle>& faces, const std::vector<uint8_t>& vertexPart, ArmTriangleRule rule);
  std::optional<double> extremeYOnPlane(double h, double xPlane, int direction) const;

  AxisSections horizontal_;  // the non-arm triangles
};

}  // namespace sf
