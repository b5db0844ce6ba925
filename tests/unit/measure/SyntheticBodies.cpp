#include "SyntheticBodies.h"
#include <cmath>

namespace sf::test {
namespace {

// Two triangles between each pair of neighbouring rays of consecutive rings
// (the rings' vertices from `base`, ring after ring).
void addRingFaces(PartMesh& mesh, int32_t base, int rings, int rays) {
  for (int r = 0; r + 1 < rings; ++r)
    for (int k = 0; k < rays; ++k) {
      const int32_t v00 = base + r * rays + k, v01 = base + r * rays + (k + 1) % rays;
      mesh.faces.push_back({v00, v01, v01 + rays});
      mesh.faces.push_back({v00, v01 + rays, v00 + rays});
    }
}

}  // namespace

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
  addRingFaces(mesh, base, rings, rays);
}

void addProfiledTube(PartMesh& mesh, double x, double y, const std::vector<std::pair<double, double>>& knots,
                     double step, int rays, Part part) {
  const double z0 = knots.front().first, z1 = knots.back().first;
  const int rings = int(std::lround((z1 - z0) / step)) + 1;
  const int32_t base = int32_t(mesh.vertices.size());
  size_t knot = 0;
  for (int r = 0; r < rings; ++r) {
    const double z = z0 + (z1 - z0) * r / (rings - 1);
    while (knot + 2 < knots.size() && z > knots[knot + 1].first) ++knot;
    const auto [za, ra] = knots[knot];
    const auto [zb, rb] = knots[knot + 1];
    const double radius = ra + (rb - ra) * (z - za) / (zb - za);
    for (int k = 0; k < rays; ++k) {
      const double t = 2 * M_PI * k / rays;
      mesh.vertices.emplace_back(float(x + radius * std::cos(t)), float(y + radius * std::sin(t)), float(z));
      mesh.part.push_back(uint8_t(part));
    }
  }
  addRingFaces(mesh, base, rings, rays);
}

double polygonPerimeter(double r, int rays) { return 2.0 * rays * r * std::sin(M_PI / rays); }

double ellipsePerimeter(double a, double b) {
  const double h = (a - b) * (a - b) / ((a + b) * (a + b));
  return M_PI * (a + b) * (1 + 3 * h / (10 + std::sqrt(4 - 3 * h)));
}

}  // namespace sf::test
