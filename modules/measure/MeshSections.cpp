#include "measure/MeshSections.h"
#include "core/Error.h"
#include <algorithm>
#include <cmath>

namespace sf {
namespace {

bool inParts(uint8_t part, PartMask parts) {
  return part < kPartCount && (parts & partBit(Part(part))) != 0;
}

}  // namespace

void validateMeshInput(const std::vector<Vec3>& vertices, const std::vector<Triangle>& faces,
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

std::vector<Triangle> trianglesOfParts(const std::vector<Triangle>& faces,
                                       const std::vector<uint8_t>& vertexPart, PartMask parts,
                                       int minVertices, int maxVertices) {
  std::vector<Triangle> out;
  out.reserve(faces.size());
  for (const Triangle& t : faces) {
    const int in = int(inParts(vertexPart[size_t(t[0])], parts)) +
                   int(inParts(vertexPart[size_t(t[1])], parts)) +
                   int(inParts(vertexPart[size_t(t[2])], parts));
    if (in >= minVertices && in <= maxVertices) out.push_back(t);
  }
  return out;
}

MeshSections::MeshSections(const std::vector<Vec3>& vertices, const std::vector<Triangle>& faces,
                           const std::vector<uint8_t>& vertexPart, ArmTriangleRule rule)
    : BodySections(vertices, vertexPart) {
  validateMeshInput(vertices, faces, vertexPart);
  build(faces, vertexPart, rule);
}

MeshSections::MeshSections(const std::vector<Vec3>& vertices, const std::vector<Triangle>& faces,
                           const std::vector<uint8_t>& vertexPart, ArmTriangleRule rule, InputChecked)
    : BodySections(vertices, vertexPart) {
  build(faces, vertexPart, rule);
}

void MeshSections::build(const std::vector<Triangle>& faces, const std::vector<uint8_t>& vertexPart,
                         ArmTriangleRule rule) {
  const int maxArmVertices = rule == ArmTriangleRule::AnyArmVertex ? 0 : 1;
  // The non-arm triangles, marked rather than copied (AxisSections' keep).
  std::vector<uint8_t> keep(faces.size());
  for (size_t k = 0; k < faces.size(); ++k) {
    const Triangle& t = faces[k];
    const int arm = int(inParts(vertexPart[size_t(t[0])], kArmsMask)) +
                    int(inParts(vertexPart[size_t(t[1])], kArmsMask)) +
                    int(inParts(vertexPart[size_t(t[2])], kArmsMask));
    keep[k] = arm <= maxArmVertices;
  }
  horizontal_ = AxisSections(points_, faces, keep, Vec3d::UnitZ());
}

std::vector<Vec2> MeshSections::section(double h) const { return horizontal_.section(h); }

std::optional<double> MeshSections::extremeYOnPlane(double h, double xPlane, int direction) const {
  std::optional<double> best;
  horizontal_.forEachSegment(h, [&](const AxisSections::Segment& s) {
    const double xa = s.a.x() - xPlane, xb = s.b.x() - xPlane;
    if ((xa >= 0) == (xb >= 0)) return;
    const double y = s.a.y() + xa / (xa - xb) * (double(s.b.y()) - s.a.y());
    if (!best || (direction < 0 ? y < *best : y > *best)) best = y;
  });
  return best;
}

std::optional<double> MeshSections::frontY(double h, double xPlane) const {
  return extremeYOnPlane(h, xPlane, -1);
}

std::optional<double> MeshSections::backY(double h, double xPlane) const {
  return extremeYOnPlane(h, xPlane, +1);
}

}  // namespace sf
