#pragma once
// Plausibility of a morphed body: its enclosed volume (divergence theorem over
// the closed part surfaces) and the triangles whose normal turned against the
// same triangle's on the reference body (the morph folded the surface there).
// "Turned against" is more than 120 degrees: thin triangles at the hands turn
// by about 90 degrees on ordinary in-range morphs without any fold, while a
// fold reverses the normal.
#include "core/BodyMesh.h"
#include <vector>

namespace sf::grading {

constexpr double kFlippedCosine = -0.5;  // cos 120 degrees

struct SurfaceReport {
  double volumeLitres = 0;
  int flippedTriangles = 0;
  bool plausible() const { return flippedTriangles == 0 && volumeLitres > 0; }
};

class SurfaceCheck {
public:
  explicit SurfaceCheck(const BodyMesh& reference);
  // `vertices` in the reference's layout.
  SurfaceReport check(const std::vector<Vec3>& vertices) const;

private:
  std::vector<Triangle> faces_;
  std::vector<Vec3> referenceNormals_;   // unit face normals (zero for a degenerate face)
};

// Litres enclosed by the triangles (sum of v0 . (v1 x v2) / 6), positive when
// wound outwards.
double enclosedLitres(const std::vector<Vec3>& vertices, const std::vector<Triangle>& faces);

}  // namespace sf::grading
