#pragma once
// The phantom's ground-truth surface: a triangle mesh in the body frame (mm),
// one Part value per vertex (every triangle lies within one part). It is a
// union of overlapping smooth pieces; triangles wholly inside another piece
// are removed, so every kept triangle is (at least partly) on the skin.
#include "core/Types.h"
#include <vector>

namespace sf {

struct PhantomMesh {
  std::vector<Vec3> vertices;
  std::vector<Triangle> faces;
  std::vector<uint8_t> part;  // Part per vertex
};

}  // namespace sf
