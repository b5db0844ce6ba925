#include "phantom/ConvexHullGirth.h"
#include <algorithm>

namespace sf {
namespace {
double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}
bool isArm(uint8_t part) {
  return part == uint8_t(Part::LeftArm) || part == uint8_t(Part::RightArm);
}
}  // namespace

double convexHullPerimeter(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 2) return 0.0;
  // Andrew's monotone chain: lower then upper hull.
  std::vector<Eigen::Vector2d> hull(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  for (size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  double perimeter = 0;
  for (size_t i = 0; i + 1 < k; ++i) perimeter += (hull[i + 1] - hull[i]).norm();
  return perimeter;
}

double convexHullGirth(const MeshSlicer& slicer, double z, bool excludeArms) {
  std::vector<Eigen::Vector2d> points;
  for (const SectionPoint& s : slicer.section(z))
    if (!excludeArms || !isArm(s.part)) points.emplace_back(s.x, s.y);
  return convexHullPerimeter(std::move(points));
}

double convexHullGirth(const std::vector<Vec3>& vertices, const std::vector<Triangle>& faces,
                       const std::vector<uint8_t>& partPerVertex, double z, bool excludeArms) {
  return convexHullGirth(MeshSlicer(vertices, faces, partPerVertex), z, excludeArms);
}

double convexHullGirth(const PhantomMesh& mesh, double z, bool excludeArms) {
  return convexHullGirth(mesh.vertices, mesh.faces, mesh.part, z, excludeArms);
}

}  // namespace sf
