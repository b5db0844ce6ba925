#include "measure/ConvexHull.h"
#include <algorithm>
#include <cmath>

namespace sf {
namespace {

// > 0 when o->a->b turns left (counter-clockwise). Double: float cross products
// of mm coordinates lose the sign for nearly collinear points.
double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (double(a.x()) - o.x()) * (double(b.y()) - o.y()) -
         (double(a.y()) - o.y()) * (double(b.x()) - o.x());
}

bool lexicographicLess(const Vec2& a, const Vec2& b) {
  return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
}

}  // namespace

std::vector<Vec2> convexHull(std::vector<Vec2> points) {
  std::sort(points.begin(), points.end(), lexicographicLess);
  points.erase(std::unique(points.begin(), points.end()), points.end());
  const size_t n = points.size();
  if (n < 3) return points;

  std::vector<Vec2> hull(2 * n);
  size_t k = 0;
  for (size_t i = 0; i < n; ++i) {  // lower chain
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  for (size_t i = n - 1, lowerSize = k + 1; i-- > 0;) {  // upper chain
    while (k >= lowerSize && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);  // the last point repeats the first
  return hull;
}

double convexHullPerimeter(std::vector<Vec2> points) {
  const std::vector<Vec2> hull = convexHull(std::move(points));
  if (hull.size() < 2) return 0.0;
  double length = 0.0;
  for (size_t i = 0; i < hull.size(); ++i) {
    const Vec2& a = hull[i];
    const Vec2& b = hull[(i + 1) % hull.size()];
    length += std::hypot(double(b.x()) - a.x(), double(b.y()) - a.y());
  }
  return length;
}

}  // namespace sf
