#pragma once
// Checks every reader's result the same way: finite coordinates, enough
// points, face indices in range, per-point arrays of the right length.
#include "core/PointCloud.h"
#include "io/ReadOptions.h"
#include <string>

namespace sf::io {

// Throws BadInput naming `path` on the first problem found.
void validateCloud(const PointCloud& cloud, const std::string& path, const ReadOptions& opts);

}  // namespace sf::io
