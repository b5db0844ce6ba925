#include "measure/BodyVolume.h"
#include <cmath>

namespace sf {

double enclosedVolume(const std::vector<Vec3>& vertices, const std::vector<Triangle>& faces) {
  // Relative to a point near the body, not the origin: the tetrahedra stay
  // small and the double sum exact to far below a millilitre.
  const Vec3d ref = vertices.empty() ? Vec3d(Vec3d::Zero()) : Vec3d(vertices.front().cast<double>());
  double sixTimes = 0;
  for (const Triangle& t : faces) {
    const Vec3d a = vertices[size_t(t[0])].cast<double>() - ref;
    const Vec3d b = vertices[size_t(t[1])].cast<double>() - ref;
    const Vec3d c = vertices[size_t(t[2])].cast<double>() - ref;
    sixTimes += a.dot(b.cross(c));
  }
  return std::abs(sixTimes) / 6.0;
}

}  // namespace sf
