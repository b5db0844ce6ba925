#pragma once
// Volume enclosed by a closed triangle mesh by the divergence theorem (the sum
// of the signed tetrahedra (reference point, face)), and the volume of a body
// made of several closed parts that overlap (the consistent-topology body
// mesh's six capped tubes, which interpenetrate at the shoulders, the crotch
// and the neck): the volume of their union (docs/measurements.md
// "body_volume_l").
#include "core/Types.h"
#include <vector>

namespace sf {

// mm^3; the absolute value, so the faces' common orientation does not matter.
// Several closed parts: the sum of their volumes (overlaps counted twice).
double enclosedVolume(const std::vector<Vec3>& vertices, const std::vector<Triangle>& faces);

// The volume of the space inside at least one of the body's parts (the faces
// grouped by their first vertex's part label), mm^3, when every part is a
// closed, consistently oriented surface: the sum of the parts' enclosed
// volumes minus the volume each pair shares, integrated along vertical rays
// rayStep apart over the box where the pair's bounding boxes meet (the
// overlap is small, so the rays' quadrature error is: 0.3 mL at 4 mm on the
// public bodies). When a part is not closed (the truth meshes' and the
// phantom's parts are pieces of one skin that close only together):
// enclosedVolume. A point inside three parts would be taken off twice (none
// is, on the 30 public bodies).
double unionVolume(const std::vector<Vec3>& vertices, const std::vector<Triangle>& faces,
                   const std::vector<uint8_t>& vertexPart, double rayStep = 3.0);

}  // namespace sf
