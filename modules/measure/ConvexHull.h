#pragma once
// Planar convex hull (Andrew's monotone chain) and its perimeter: the length a
// tape measure laid round a horizontal section would show.
#include "core/Types.h"
#include <vector>

namespace sf {

// Hull vertices in counter-clockwise order, without collinear points. Fewer than
// three distinct points give the distinct points themselves.
std::vector<Vec2> convexHull(const std::vector<Vec2>& points);

// Perimeter of the convex hull; 0 for fewer than two distinct points, twice the
// distance for two (a degenerate, flat hull).
double convexHullPerimeter(const std::vector<Vec2>& points);

}  // namespace sf
