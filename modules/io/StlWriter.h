#pragma once
// Writes the faces of a PointCloud as binary STL (facet normals computed from
// the triangles), atomically. Throws BadUsage for a cloud without faces.
#include "core/PointCloud.h"
#include <string>

namespace sf::io {

void writeStl(const std::string& path, const PointCloud& cloud);

}  // namespace sf::io
