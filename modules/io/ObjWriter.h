#pragma once
// Writes a PointCloud as Wavefront OBJ ("v", "vn" if normals, "f" 1-based),
// atomically. Extra properties are not representable in OBJ and are dropped.
#include "core/PointCloud.h"
#include <string>

namespace sf::io {

void writeObj(const std::string& path, const PointCloud& cloud);

}  // namespace sf::io
