#pragma once
// Volume enclosed by a closed triangle mesh (or by several closed parts, each
// closed on its own, as the consistent-topology body mesh's capped tubes), by
// the divergence theorem: the sum of the signed tetrahedra (origin, face).
#include "core/Types.h"
#include <vector>

namespace sf {

// mm^3; the absolute value, so the faces' common orientation does not matter.
double enclosedVolume(const std::vector<Vec3>& vertices, const std::vector<Triangle>& faces);

}  // namespace sf
