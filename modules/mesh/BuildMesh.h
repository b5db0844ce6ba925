#pragma once
// Step 6 (METHOD.md): the consistent-topology body mesh. Per part a fixed number
// of rings at the same normalised positions between the part's ends, each ring
// interpolated (linear in level, per ray) from the resampled rings; rings are
// joined into triangle strips and each part's ends are capped with a fan.
#include "core/BodyMesh.h"
#include "core/Landmarks.h"
#include "core/RingStack.h"
#include <array>
#include <vector>

namespace sf {

// Where a part's first and last mesh rings go.
enum class PartEnds {
  DataExtent,  // first and last resampled ring of the part
  Landmarks,   // legs: floor..crotch, torso: crotch..neck, head: neck..top, arms:
               // armpit plane..hand tip (a zero neck position means "no neck": extent)
};

struct MeshOptions {
  // head, torso, left arm, right arm, left leg, right leg: about 2 mm apart on a
  // 1650 mm body (head ~250, torso ~650, arms ~700, legs ~750 mm long).
  std::array<int, kPartCount> ringsPerPart = {125, 325, 350, 350, 375, 375};
  PartEnds ends = PartEnds::Landmarks;
};

// Vertex layout: BodyMesh.h. Every body gets the same vertex count and faces for
// the same options and ray count. Throws BadInput when a part has no rings,
// BadUsage for fewer than 2 rings per part.
BodyMesh buildMesh(const RingStack& rings, const Landmarks& landmarks,
                   const MeshOptions& options = {});

// Area-weighted vertex normals (unit; outward for meshes made by buildMesh).
std::vector<Vec3> ringVertexNormals(const BodyMesh& mesh);

// The faces of a BodyMesh layout alone (the same for every body).
std::vector<Triangle> ringMeshFaces(const std::array<int, kPartCount>& ringsPerPart, int rays);

}  // namespace sf
