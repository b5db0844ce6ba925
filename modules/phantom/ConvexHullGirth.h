#pragma once
// Tape-measure girths: the perimeter of the 2D convex hull of a horizontal
// section (a tape bridges hollows such as the one between the breasts).
// General: takes any vertices/faces/part-per-vertex mesh.
#include "phantom/MeshSlicer.h"
#include "phantom/PhantomMesh.h"
#include <Eigen/Core>
#include <vector>

namespace sf {

// Perimeter of the convex hull of the points (0 for fewer than 2 distinct points).
double convexHullPerimeter(std::vector<Eigen::Vector2d> points);

// Girth at height z; with excludeArms the left/right arm triangles are ignored.
double convexHullGirth(const MeshSlicer& slicer, double z, bool excludeArms);
double convexHullGirth(const std::vector<Vec3>& vertices, const std::vector<Triangle>& faces,
                       const std::vector<uint8_t>& partPerVertex, double z, bool excludeArms);
double convexHullGirth(const PhantomMesh& mesh, double z, bool excludeArms);

}  // namespace sf
