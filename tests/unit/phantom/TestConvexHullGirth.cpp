#include "phantom/ConvexHullGirth.h"
#include <gtest/gtest.h>
#include <cmath>

namespace {
// A closed axis-aligned box [x0,x1]x[y0,y1]x[0,h] as 12 triangles.
void addBox(sf::PhantomMesh& m, double x0, double x1, double y0, double y1, double h, sf::Part part) {
  const int32_t base = int32_t(m.vertices.size());
  for (int i = 0; i < 8; ++i) {
    m.vertices.emplace_back(float(i & 1 ? x1 : x0), float(i & 2 ? y1 : y0), float(i & 4 ? h : 0));
    m.part.push_back(uint8_t(part));
  }
  const int quads[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
  for (const auto& q : quads) {
    m.faces.push_back({base + q[0], base + q[1], base + q[2]});
    m.faces.push_back({base + q[0], base + q[2], base + q[3]});
  }
}
}  // namespace

TEST(ConvexHullGirth, PerimeterOfSquareIgnoresInteriorAndDuplicatePoints) {
  std::vector<Eigen::Vector2d> pts = {{0, 0}, {10, 0}, {10, 10}, {0, 10}, {5, 5}, {10, 10}, {5, 0}};
  EXPECT_NEAR(sf::convexHullPerimeter(pts), 40.0, 1e-9);
  EXPECT_EQ(sf::convexHullPerimeter({{1, 1}}), 0.0);
}

TEST(ConvexHullGirth, BoxSectionIsItsRectanglePerimeter) {
  sf::PhantomMesh m;
  addBox(m, -50, 50, -30, 30, 100, sf::Part::Torso);
  EXPECT_NEAR(sf::convexHullGirth(m, 40.0, true), 320.0, 1e-3);
  EXPECT_EQ(sf::convexHullGirth(m, 150.0, true), 0.0);  // above the mesh
}

TEST(ConvexHullGirth, TapeBridgesTwoBodiesButExcludesArmsOnRequest) {
  sf::PhantomMesh m;
  addBox(m, -50, 50, -30, 30, 100, sf::Part::Torso);
  addBox(m, 100, 120, -10, 10, 100, sf::Part::LeftArm);
  EXPECT_NEAR(sf::convexHullGirth(m, 40.0, true), 320.0, 1e-3);
  const double bridged = sf::convexHullGirth(m, 40.0, false);
  // Hull of both rectangles: 2 x 100 + 60 + 20 + 2 x |(50,30)-(120,10)|.
  EXPECT_NEAR(bridged, 280.0 + 2 * std::hypot(70.0, 20.0), 1e-3);
}
