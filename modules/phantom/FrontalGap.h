#pragma once
// Gap apexes in the frontal (XZ) projection of a mesh: the highest point of the
// gap between two parts (an arm and the torso, or the two legs), searched
// downward. This is the ground-truth definition of the armpit and crotch points.
#include "phantom/MeshSlicer.h"
#include <optional>

namespace sf {

struct GapApex {
  Vec3d point = Vec3d::Zero();  // x, z: apex; y: middle of the body just above it
  double zBelowOpen = 0;        // a height just below the apex where the gap is open
};

// `lower` is the part on the -X side of the gap, `upper` the one on the +X side.
// No other part (the head aside) may cover the gap. Searches z in [zBottom, zTop].
std::optional<GapApex> findFrontalGapApex(const MeshSlicer& slicer, Part lower, Part upper,
                                          double zTop, double zBottom);

}  // namespace sf
