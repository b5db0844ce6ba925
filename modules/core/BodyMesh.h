#pragma once
// The consistent-topology body: per part a fixed number of rings of a fixed
// number of rays; vertex (part, ring, ray) is the same anatomical place on every
// body. Vertices of part p start at partOffset[p]; ring r, ray k of that part is
// partOffset[p] + r * rays + k; cap-centre vertices follow each part's rings.
#include "core/Types.h"
#include <vector>

namespace sf {

struct BodyMesh {
  std::vector<Vec3> vertices;       // body frame unless stated, mm
  std::vector<Triangle> faces;
  std::vector<uint8_t> part;        // Part per vertex
  int rays = 72;
  std::array<int, kPartCount> ringsPerPart{};
  std::array<int, kPartCount> partOffset{};

  int vertexIndex(Part p, int ring, int ray) const {
    return partOffset[static_cast<int>(p)] + ring * rays + ray;
  }
  bool sameTopology(const BodyMesh& other) const {
    return rays == other.rays && ringsPerPart == other.ringsPerPart &&
           vertices.size() == other.vertices.size() && faces == other.faces;
  }
};

}  // namespace sf
