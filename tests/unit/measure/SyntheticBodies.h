#pragma once
// Test helper: analytic shapes as meshes (stacked rings) with a part per vertex.
#include "core/Types.h"
#include <utility>
#include <vector>

namespace sf::test {

struct PartMesh {
  std::vector<Vec3> vertices;
  std::vector<Triangle> faces;
  std::vector<uint8_t> part;
};

// Elliptic cylinder x = a cos t, y = b sin t (+ centre) for z in [z0, z1],
// `rings` rings of `rays` vertices, open ends; appended to mesh with `part`.
void addEllipticTube(PartMesh& mesh, Vec3 centre, double a, double b, double z0, double z1,
                     int rings, int rays, Part part);

// A vertical circular tube round (x, y) whose radius runs linearly between the
// (z, r) knots (z increasing), one ring every `step` mm: a limb with a known
// girth at every height. Appended to mesh with `part`.
void addProfiledTube(PartMesh& mesh, double x, double y, const std::vector<std::pair<double, double>>& knots,
                     double step, int rays, Part part);

// Perimeter of the regular `rays`-gon of circumradius r: a ring's tape girth.
double polygonPerimeter(double r, int rays);

// Ramanujan's approximation of the perimeter of an ellipse (exact enough, < 1e-6 rel.).
double ellipsePerimeter(double a, double b);

}  // namespace sf::test
