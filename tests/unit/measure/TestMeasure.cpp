#include "SyntheticBodies.h"
#include "core/Error.h"
#include "measure/Measure.h"
#include <gtest/gtest.h>
#include <cmath>
#include <random>

using sf::test::PartMesh;

TEST(Measure, MeshWithoutTorsoIsBadInput) {
  PartMesh m;
  sf::test::addEllipticTube(m, {0, 0, 0}, 100, 100, 0, 1000, 11, 36, sf::Part::LeftLeg);
  try {
    sf::measureMesh(m.vertices, m.faces, m.part, nullptr);
    FAIL() << "no error";
  } catch (const sf::Error& e) {
    EXPECT_EQ(e.kind(), sf::ErrorKind::BadInput);
    EXPECT_NE(std::string(e.what()).find("torso"), std::string::npos);
  }
}

TEST(Measure, CloudThatIsNotABodyIsBadInput) {
  // A torso-labelled vertical slab: no breasts, no fold, no buttocks.
  std::vector<sf::Vec3> points;
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0, 1);
  for (int i = 0; i < 20000; ++i) points.emplace_back(0.f, 100 * u(rng), 1600 * u(rng));
  const std::vector<uint8_t> labels(points.size(), uint8_t(sf::Part::Torso));
  EXPECT_THROW(sf::measureCloud(points, labels, nullptr), sf::Error);
}

TEST(Measure, LabelCountMismatchIsBadInput) {
  const std::vector<sf::Vec3> points(10, sf::Vec3(0, 0, 0));
  const std::vector<uint8_t> labels(9, 1);
  EXPECT_THROW(sf::measureCloud(points, labels, nullptr), sf::Error);
}

TEST(Measure, ArmsDoNotChangeTheBust) {
  // A torso with a breast-like bump made of a forward tube, plus arms.
  PartMesh body;
  sf::test::addEllipticTube(body, {0, 0, 0}, 150, 100, 0, 1500, 301, 144, sf::Part::Torso);
  PartMesh withArms = body;
  sf::test::addEllipticTube(withArms, {200, 0, 700}, 35, 35, 700, 1300, 121, 36,
                            sf::Part::LeftArm);
  sf::test::addEllipticTube(withArms, {-200, 0, 700}, 35, 35, 700, 1300, 121, 36,
                            sf::Part::RightArm);
  const sf::MeshSections a(body.vertices, body.faces, body.part, sf::ArmTriangleRule::MajorityArm);
  const sf::MeshSections b(withArms.vertices, withArms.faces, withArms.part,
                           sf::ArmTriangleRule::MajorityArm);
  for (double h : {750.0, 1000.0, 1250.0}) EXPECT_NEAR(a.girth(h), b.girth(h), 1e-6) << h;
}
