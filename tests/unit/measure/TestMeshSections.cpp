#include "SyntheticBodies.h"
#include "core/Error.h"
#include "measure/MeshSections.h"
#include <gtest/gtest.h>
#include <cmath>

using sf::test::PartMesh;

namespace {

// Perimeter of the regular polygon a mesh ring of `rays` vertices inscribes.
double inscribedEllipsePerimeter(double a, double b, int rays) {
  double length = 0;
  for (int k = 0; k < rays; ++k) {
    const double t0 = 2 * M_PI * k / rays, t1 = 2 * M_PI * (k + 1) / rays;
    length += std::hypot(a * (std::cos(t1) - std::cos(t0)), b * (std::sin(t1) - std::sin(t0)));
  }
  return length;
}

}  // namespace

TEST(MeshSections, CylinderGirthIsTheRingPerimeter) {
  PartMesh m;
  sf::test::addEllipticTube(m, {0, 0, 0}, 150, 150, 0, 1000, 101, 360, sf::Part::Torso);
  const sf::MeshSections s(m.vertices, m.faces, m.part, sf::ArmTriangleRule::MajorityArm);
  for (double h : {0.1, 3.3, 500.0, 777.7, 999.9})
    EXPECT_NEAR(s.girth(h), inscribedEllipsePerimeter(150, 150, 360), 1e-2) << h;
  EXPECT_NEAR(s.girth(500), 2 * M_PI * 150, 0.05);
  EXPECT_EQ(s.girth(1000.5), 0.0);  // above the body: no section
}

TEST(MeshSections, EllipticTubeGirthMatchesEllipsePerimeter) {
  PartMesh m;
  sf::test::addEllipticTube(m, {20, -10, 0}, 160, 110, 0, 600, 61, 720, sf::Part::Torso);
  const sf::MeshSections s(m.vertices, m.faces, m.part, sf::ArmTriangleRule::MajorityArm);
  EXPECT_NEAR(s.girth(312.5), sf::test::ellipsePerimeter(160, 110), 0.05);
}

TEST(MeshSections, ArmsAreExcludedFromGirths) {
  PartMesh m;
  sf::test::addEllipticTube(m, {0, 0, 0}, 150, 100, 0, 1000, 51, 144, sf::Part::Torso);
  sf::test::addEllipticTube(m, {220, 0, 0}, 40, 40, 600, 1000, 21, 72, sf::Part::LeftArm);
  sf::test::addEllipticTube(m, {-220, 0, 0}, 40, 40, 600, 1000, 21, 72, sf::Part::RightArm);
  const sf::MeshSections s(m.vertices, m.faces, m.part, sf::ArmTriangleRule::MajorityArm);
  EXPECT_NEAR(s.girth(800), inscribedEllipsePerimeter(150, 100, 144), 1e-2);

  // With the same tubes labelled as legs the hull must span them.
  for (uint8_t& p : m.part) if (p != uint8_t(sf::Part::Torso)) p = uint8_t(sf::Part::LeftLeg);
  const sf::MeshSections legs(m.vertices, m.faces, m.part, sf::ArmTriangleRule::MajorityArm);
  EXPECT_GT(legs.girth(800), s.girth(800) + 300);
}

TEST(MeshSections, FrontYIsTheMostAnteriorCrossingOfTheSagittalPlane) {
  PartMesh m;
  sf::test::addEllipticTube(m, {0, 0, 0}, 150, 100, 0, 1000, 51, 720, sf::Part::Torso);
  const sf::MeshSections s(m.vertices, m.faces, m.part, sf::ArmTriangleRule::MajorityArm);
  const double x = 90;
  const double expected = -100 * std::sqrt(1 - (x / 150) * (x / 150));
  ASSERT_TRUE(s.frontY(400, x).has_value());
  EXPECT_NEAR(*s.frontY(400, x), expected, 0.05);
  EXPECT_FALSE(s.frontY(400, 151).has_value());
}

TEST(MeshSections, RejectsInconsistentInput) {
  PartMesh m;
  sf::test::addEllipticTube(m, {0, 0, 0}, 100, 100, 0, 10, 2, 8, sf::Part::Torso);
  std::vector<uint8_t> shortParts(m.part.begin(), m.part.end() - 1);
  EXPECT_THROW(sf::MeshSections(m.vertices, m.faces, shortParts, sf::ArmTriangleRule::MajorityArm),
               sf::Error);
  m.faces.push_back({0, 1, 99});
  EXPECT_THROW(sf::MeshSections(m.vertices, m.faces, m.part, sf::ArmTriangleRule::MajorityArm),
               sf::Error);
}
