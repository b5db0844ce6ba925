#include "SyntheticBodies.h"
#include <cmath>

namespace sf::test {

void addEllipticTube(PartMesh& mesh, Vec3 centre, double a, double b, double z0, double z1,
                     int rings, int rays, Part part) {
  const int32_t base = int32_t(mesh.vertices.size());
  for (int r = 0; r < rings; ++r) {
    const double z = z0 + (z1 - z0) * r / (rings - 1);
    for (int k = 0; k < rays; ++k) {
      const double t = 2 * M_PI * k / rays;
      mesh.vertices.emplace_back(float(centre.x() + a * std::cos(t)),
                                 float(centre.y() + b * std::sin(t)), float(z));
      mesh.part.push_back(uint8_t(part));
    }
  }
  for (int r = 0; r + 1 < rings; ++r)
    for (int k = 0; k < rays; ++k) {
      const int32_t v00 = base + r * rays + k, v01 = base + r * rays + (k + 1) % rays;
      const int32_t v10 = v00 + rays, v11 = v01 + rays;
      mesh.faces.push_back({v00, v01, v11});
      mesh.faces.push_back({v00, v11, v10});
    }
}

double ellipsePerimeter(double a, double b) {
  const double h = (a - b) * (a - b) / ((a + b) * (a + b));
  return M_PI * (a + b) * (1 + 3 * h / (10 + std::sqrt(4 - 3 * h)));
}

}  // namespace sf::test
