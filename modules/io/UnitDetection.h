#pragma once
// Units of a scan from the size of the body: a standing adult is 1.0-2.3 m tall.
#include "core/PointCloud.h"
#include "io/ReadOptions.h"
#include <vector>

namespace sf::io {

// Largest extent of the bounding box in [0.5, 3.0] -> Metres, [50, 300] ->
// Centimetres, [500, 3000] -> Millimetres (the ranges cannot overlap). Anything
// else throws BadInput (without a file name; readScan adds it) with a hint to
// pass --units.
Units detectUnits(const std::vector<Vec3>& points);

// Largest bounding-box extent (0 for fewer than two points).
float largestExtent(const std::vector<Vec3>& points);

// Explicit choice wins; Auto calls detectUnits().
Units resolveUnits(const std::vector<Vec3>& points, UnitsChoice choice);

}  // namespace sf::io
