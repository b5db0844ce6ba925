#include "measure/ConvexHull.h"
#include <gtest/gtest.h>
#include <cmath>
#include <random>

namespace {

std::vector<sf::Vec2> regularPolygon(int n, double radius) {
  std::vector<sf::Vec2> points;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    points.emplace_back(float(radius * std::cos(a)), float(radius * std::sin(a)));
  }
  return points;
}

}  // namespace

TEST(ConvexHull, SquarePerimeterIsFourSides) {
  EXPECT_NEAR(sf::convexHullPerimeter({{0, 0}, {10, 0}, {10, 10}, {0, 10}}), 40.0, 1e-9);
}

TEST(ConvexHull, CirclePolygonPerimeterIsAnalytic) {
  const int n = 720;
  const double r = 150.0;
  const double expected = 2 * n * r * std::sin(M_PI / n);
  EXPECT_NEAR(sf::convexHullPerimeter(regularPolygon(n, r)), expected, 1e-3);
  EXPECT_NEAR(sf::convexHullPerimeter(regularPolygon(n, r)), 2 * M_PI * r, 0.01);
}

TEST(ConvexHull, InteriorClutterAndDuplicatesDoNotChangeTheHull) {
  std::vector<sf::Vec2> points = {{0, 0}, {100, 0}, {100, 50}, {0, 50}};
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> x(1, 99), y(1, 49);
  for (int i = 0; i < 500; ++i) points.emplace_back(x(rng), y(rng));
  points.emplace_back(50, 0);   // collinear on an edge
  points.emplace_back(0, 0);    // duplicate corner
  const std::vector<sf::Vec2> hull = sf::convexHull(points);
  EXPECT_EQ(hull.size(), 4u);
  EXPECT_NEAR(sf::convexHullPerimeter(points), 300.0, 1e-6);
}

TEST(ConvexHull, ConcaveShapeIsBridgedLikeATape) {
  // An L shape: the tape spans the notch.
  const std::vector<sf::Vec2> l = {{0, 0}, {20, 0}, {20, 10}, {10, 10}, {10, 20}, {0, 20}};
  EXPECT_NEAR(sf::convexHullPerimeter(l), 20 + 10 + std::hypot(10.0, 10.0) + 10 + 20, 1e-6);
}

TEST(ConvexHull, DegenerateInputs) {
  EXPECT_EQ(sf::convexHullPerimeter({}), 0.0);
  EXPECT_EQ(sf::convexHullPerimeter({{3, 4}}), 0.0);
  EXPECT_NEAR(sf::convexHullPerimeter({{0, 0}, {3, 4}}), 10.0, 1e-9);
  EXPECT_NEAR(sf::convexHullPerimeter({{0, 0}, {1, 1}, {2, 2}, {3, 3}}), 2 * std::hypot(3.0, 3.0),
              1e-6);
}
