#include "core/Error.h"
#include "phantom/ConvexHullGirth.h"
#include "phantom/PhantomBody.h"
#include <gtest/gtest.h>
#include <cmath>

namespace {
struct Case {
  const char* name;
  sf::PhantomSizes sizes;
};
const Case kCases[] = {
    {"small", {1520, 790, 690, 610, 860}},
    {"average", {1650, 900, 760, 720, 980}},
    {"large", {1780, 1130, 960, 920, 1200}},
};

double level(const sf::PhantomBody& b, const char* name) { return b.measurements().levels.at(name); }

// Highest vertex of a part, and whether any vertex of the given parts falls in
// the frontal-projection box |x - x0| < halfWidth, z in [zLo, zHi].
float topOf(const sf::PhantomMesh& m, sf::Part p) {
  float top = -1e9f;
  for (size_t i = 0; i < m.vertices.size(); ++i)
    if (m.part[i] == uint8_t(p)) top = std::max(top, m.vertices[i].z());
  return top;
}
int verticesInFrontalBox(const sf::PhantomMesh& m, float x0, float halfWidth, float zLo, float zHi) {
  int n = 0;
  for (size_t i = 0; i < m.vertices.size(); ++i) {
    const sf::Vec3& v = m.vertices[i];
    if (m.part[i] != uint8_t(sf::Part::Head) && std::fabs(v.x() - x0) < halfWidth &&
        v.z() >= zLo && v.z() <= zHi)
      ++n;
  }
  return n;
}
// Width of the frontal gap between the -X part and the +X part at height z.
double gapWidth(const sf::MeshSlicer& slicer, sf::Part lower, sf::Part upper, double z) {
  double lowerMax = -1e9, upperMin = 1e9;
  for (const sf::SectionPoint& p : slicer.section(z)) {
    if (p.part == uint8_t(lower)) lowerMax = std::max(lowerMax, p.x);
    if (p.part == uint8_t(upper)) upperMin = std::min(upperMin, p.x);
  }
  return upperMin - lowerMax;
}
}  // namespace

TEST(PhantomBody, RequestedSizesAreMetWithAdultFemaleProportions) {
  for (const Case& c : kCases) {
    SCOPED_TRACE(c.name);
    const sf::PhantomBody body(c.sizes);
    const sf::PhantomMesh& m = body.mesh();
    // Re-measure here with the general section code at the reported levels.
    EXPECT_NEAR(sf::convexHullGirth(m, level(body, "bust"), true), c.sizes.bust, 0.01 * c.sizes.bust);
    EXPECT_NEAR(sf::convexHullGirth(m, level(body, "underbust"), true), c.sizes.underbust,
                0.01 * c.sizes.underbust);
    EXPECT_NEAR(sf::convexHullGirth(m, level(body, "waist"), true), c.sizes.waist, 0.01 * c.sizes.waist);
    EXPECT_NEAR(sf::convexHullGirth(m, level(body, "hip"), true), c.sizes.hip, 0.01 * c.sizes.hip);
    EXPECT_NEAR(body.measuredSizes().stature, c.sizes.stature, 1.0);
    // The waist is the smallest girth between hip and bust.
    for (double z = level(body, "hip"); z <= level(body, "bust"); z += 5)
      EXPECT_GT(sf::convexHullGirth(m, z, true), body.measuredSizes().waist - 0.5) << "z " << z;
    // The bust level holds the most anterior torso point below the armpit.
    const double bustZ = level(body, "bust"), armpitZ = level(body, "armpit_left_height");
    float minY = 1e9f, minYz = 0;
    for (size_t i = 0; i < m.vertices.size(); ++i)
      if (m.part[i] == uint8_t(sf::Part::Torso) && m.vertices[i].z() > level(body, "underbust") &&
          m.vertices[i].z() < armpitZ && m.vertices[i].y() < minY)
        minY = m.vertices[i].y(), minYz = m.vertices[i].z();
    EXPECT_NEAR(minYz, bustZ, 0.5);
    // Proportions of an adult woman (fractions of stature).
    const double S = c.sizes.stature;
    EXPECT_GT(level(body, "crotch_height") / S, 0.45);
    EXPECT_LT(level(body, "crotch_height") / S, 0.48);
    EXPECT_GT(level(body, "armpit_left_height") / S, 0.74);
    EXPECT_LT(level(body, "armpit_left_height") / S, 0.76);
    EXPECT_NEAR(level(body, "bust") / S, 0.72, 0.02);
    EXPECT_NEAR(level(body, "waist") / S, 0.63, 0.03);
    EXPECT_NEAR(level(body, "hip") / S, 0.52, 0.02);
    EXPECT_LT(level(body, "underbust"), level(body, "bust"));
  }
}

TEST(PhantomBody, ArmpitsAndCrotchAreApexesOfRealGaps) {
  const sf::PhantomBody body(kCases[1].sizes);
  const sf::PhantomMesh& m = body.mesh();
  const sf::Landmarks& lm = body.landmarks();
  ASSERT_TRUE(lm.valid);
  const sf::Vec3 la = lm.leftArmpit.position, ra = lm.rightArmpit.position, cr = lm.crotch.position;
  EXPECT_GT(la.x(), 100.f);
  EXPECT_LT(ra.x(), -100.f);
  EXPECT_NEAR(la.z(), ra.z(), 1.0);
  EXPECT_NEAR(cr.x(), 0.f, 2.f);
  // Armpits sit well below the shoulder (top of the arm).
  EXPECT_LT(la.z(), topOf(m, sf::Part::LeftArm) - 40);
  EXPECT_LT(ra.z(), topOf(m, sf::Part::RightArm) - 40);
  // Below each apex the frontal projection is empty and the gap widens (a real
  // gap, ~10 mm wide 10 mm below the apex); just above, it is covered.
  for (const sf::Vec3& apex : {la, ra}) {
    EXPECT_EQ(verticesInFrontalBox(m, apex.x(), 3.f, apex.z() - 60, apex.z() - 8), 0);
    EXPECT_GT(verticesInFrontalBox(m, apex.x(), 4.f, apex.z(), apex.z() + 15), 0);
  }
  EXPECT_EQ(verticesInFrontalBox(m, cr.x(), 8.f, cr.z() - 300, cr.z() - 1), 0);
  EXPECT_GT(verticesInFrontalBox(m, cr.x(), 4.f, cr.z(), cr.z() + 15), 0);
  // The gaps open like real ones (MakeHuman bodies: ~40 mm wide 40 mm below the
  // armpit, ~30 mm below the crotch).
  const sf::MeshSlicer slicer(m.vertices, m.faces, m.part);
  EXPECT_GT(gapWidth(slicer, sf::Part::Torso, sf::Part::LeftArm, la.z() - 10), 8.0);
  EXPECT_GT(gapWidth(slicer, sf::Part::Torso, sf::Part::LeftArm, la.z() - 40), 25.0);
  EXPECT_GT(gapWidth(slicer, sf::Part::RightArm, sf::Part::Torso, ra.z() - 40), 25.0);
  EXPECT_GT(gapWidth(slicer, sf::Part::RightLeg, sf::Part::LeftLeg, cr.z() - 10), 15.0);
  EXPECT_GT(gapWidth(slicer, sf::Part::RightLeg, sf::Part::LeftLeg, cr.z() - 40), 25.0);
}

TEST(PhantomBody, PartsAreOnTheSubjectsOwnSidesAndFeetPointForward) {
  const sf::PhantomBody body(kCases[1].sizes);
  const sf::PhantomMesh& m = body.mesh();
  std::array<int, sf::kPartCount> count{};
  double footY = 0, calfY = 0;
  int feet = 0, calves = 0;
  for (size_t i = 0; i < m.vertices.size(); ++i) {
    const sf::Vec3& v = m.vertices[i];
    const auto p = sf::Part(m.part[i]);
    ++count[size_t(p)];
    if (p == sf::Part::LeftArm || p == sf::Part::LeftLeg) {
      EXPECT_GT(v.x(), 0.f);
    }
    if (p == sf::Part::RightArm || p == sf::Part::RightLeg) {
      EXPECT_LT(v.x(), 0.f);
    }
    if (p == sf::Part::Head) {
      EXPECT_GT(v.z(), 0.8f * 1650);
    }
    if (p == sf::Part::LeftLeg && v.z() < 30) footY += v.y(), ++feet;
    if (p == sf::Part::LeftLeg && v.z() > 300 && v.z() < 400) calfY += v.y(), ++calves;
  }
  for (int c : count) EXPECT_GT(c, 1000);
  ASSERT_GT(feet, 0);
  ASSERT_GT(calves, 0);
  EXPECT_LT(footY / feet, calfY / calves - 30);  // the feet reach forward (-Y)
}

TEST(PhantomBody, ShapeOptionsChangeThePoseButNotTheSizes) {
  sf::PhantomShape wide;
  wide.armAbductionDeg = 30;
  wide.legSpreadDeg = 6;
  wide.seed = 42;
  const sf::PhantomBody a(kCases[1].sizes), b(kCases[1].sizes, wide);
  EXPECT_NEAR(b.measuredSizes().bust, 900, 9);
  EXPECT_NEAR(b.measuredSizes().hip, 980, 9.8);
  EXPECT_NE(a.mesh().vertices.size(), 0u);
  float maxXa = 0, maxXb = 0;
  for (const sf::Vec3& v : a.mesh().vertices) maxXa = std::max(maxXa, v.x());
  for (const sf::Vec3& v : b.mesh().vertices) maxXb = std::max(maxXb, v.x());
  EXPECT_GT(maxXb, maxXa + 40);  // the hands swing out further
}

// The stance is the gap between the feet on the floor: the phantom puts its
// feet that far apart (0 = touching) with the soles on the floor, whatever the arms do.
TEST(PhantomBody, StanceWidthIsTheGapBetweenTheFeet) {
  for (const double feet : {0.0, 150.0, 350.0}) {
    sf::PhantomShape shape;
    shape.stanceWidthMm = feet;
    shape.armAbductionDeg = feet > 100 ? 50 : 10;
    const sf::PhantomBody b(kCases[1].sizes, shape);
    float leftInner = 1e9f, rightInner = -1e9f, lowest = 1e9f;
    const sf::PhantomMesh& m = b.mesh();
    for (size_t i = 0; i < m.vertices.size(); ++i) {
      const sf::Vec3& v = m.vertices[i];
      lowest = std::min(lowest, v.z());
      if (v.z() > 60) continue;  // the feet (the ankles lie within them)
      if (m.part[i] == uint8_t(sf::Part::LeftLeg)) leftInner = std::min(leftInner, v.x());
      if (m.part[i] == uint8_t(sf::Part::RightLeg)) rightInner = std::max(rightInner, v.x());
    }
    EXPECT_NEAR(leftInner - rightInner, feet, 3.0) << feet;
    EXPECT_NEAR(lowest, 0.f, 0.5f) << feet;
    EXPECT_NEAR(b.measuredSizes().hip, 980, 9.8) << feet;  // the stance changes no size
    EXPECT_GT(b.landmarks().crotch.position.z(), 0.4 * 1650) << feet;
  }
  sf::PhantomShape bad;
  bad.stanceWidthMm = 900;
  EXPECT_THROW(sf::PhantomBody(kCases[1].sizes, bad), sf::Error);
}

TEST(PhantomBody, InconsistentSizesAreRefused) {
  sf::PhantomSizes s;
  s.waist = 800;  // larger than the underbust: no waist can be the minimum
  EXPECT_THROW(sf::PhantomBody{s}, sf::Error);
  s = sf::PhantomSizes{};
  s.stature = 16.5;  // metres or cm by mistake
  try {
    sf::PhantomBody body(s);
    FAIL() << "no error";
  } catch (const sf::Error& e) {
    EXPECT_EQ(e.kind(), sf::ErrorKind::BadUsage);
    EXPECT_NE(std::string(e.what()).find("stature"), std::string::npos);
  }
}
