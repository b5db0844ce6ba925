#pragma once
// Turns a solid's rings into triangles: strips between neighbouring rings and
// fans closing both ends, all facing outward.
#include "phantom/PhantomMesh.h"
#include "phantom/Solid.h"

namespace sf {

// Appends the surface with the given part; returns the index of its first face.
size_t appendSurface(const SolidSurface& surface, uint8_t part, PhantomMesh& mesh);

}  // namespace sf
