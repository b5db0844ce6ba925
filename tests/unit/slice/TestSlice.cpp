#include "slice/Slice.h"

#include "core/Error.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace sf;

namespace {

// Points on a cylinder of radius r around `axis` through `base`, lengths 0..len.
std::vector<Vec3> cylinder(const Vec3& base, const Vec3& axis, float r, float len, int n, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> angle(0.f, 6.2831853f), t(0.f, len);
  const Vec3 a = axis.normalized();
  const Vec3 e1 = a.unitOrthogonal(), e2 = a.cross(e1);
  std::vector<Vec3> pts;
  for (int i = 0; i < n; ++i) {
    const float th = angle(rng);
    pts.push_back(base + t(rng) * a + r * (std::cos(th) * e1 + std::sin(th) * e2));
  }
  return pts;
}

PartLabels allAs(Part p, size_t n) { return PartLabels{std::vector<uint8_t>(n, uint8_t(p))}; }

}  // namespace

TEST(Slice, TorsoSlabsEveryStepHoldEachPointOnceWithinHalfAStep) {
  const auto pts = cylinder(Vec3(0, 0, 800), Vec3::UnitZ(), 120.f, 100.f, 20000);
  SliceOptions o;
  o.gatherHalfWidth = 0.f;  // half a step
  const ContourStack c = slice(pts, allAs(Part::Torso, pts.size()), Landmarks{}, o);
  const PartContours& torso = c.parts[int(Part::Torso)];
  EXPECT_TRUE(torso.axis.isApprox(Vec3::UnitZ()));
  ASSERT_GE(torso.slabs.size(), 50u);
  EXPECT_LE(torso.slabs.size(), 52u);
  size_t total = 0;
  for (size_t s = 0; s < torso.slabs.size(); ++s) {
    if (s > 0) {
      EXPECT_FLOAT_EQ(torso.slabs[s].level - torso.slabs[s - 1].level, 2.f);
    }
    for (int32_t i : torso.slabs[s].points) EXPECT_LE(std::fabs(pts[i].z() - torso.slabs[s].level), 1.0001f);
    total += torso.slabs[s].points.size();
  }
  EXPECT_EQ(total, pts.size());
  EXPECT_TRUE(c.parts[int(Part::Head)].slabs.empty());
}

TEST(Slice, WiderGatherWindowPutsPointsInSeveralSlabs) {
  const auto pts = cylinder(Vec3(0, 0, 0), Vec3::UnitZ(), 60.f, 50.f, 5000);
  SliceOptions o;
  o.gatherHalfWidth = 2.f;  // a 4 mm window for 2 mm steps: about twice the points
  const ContourStack c = slice(pts, allAs(Part::LeftLeg, pts.size()), Landmarks{}, o);
  size_t total = 0;
  for (const Slab& s : c.parts[int(Part::LeftLeg)].slabs) {
    for (int32_t i : s.points) EXPECT_LE(std::fabs(pts[i].z() - s.level), 2.0001f);
    EXPECT_GT(s.points.size(), 0u);
    total += s.points.size();
  }
  EXPECT_GT(total, size_t(1.8 * double(pts.size())));
}

TEST(Slice, LimbAxisFollowsAnObliqueArmFromShoulderToHand) {
  // Left arm hanging 30 degrees out from vertical, shoulder at the top.
  const Vec3 dir = Vec3(std::sin(0.5236f), 0.f, -std::cos(0.5236f));
  const Vec3 shoulder(180.f, 0.f, 1300.f);
  const auto pts = cylinder(shoulder, dir, 40.f, 600.f, 20000);
  Landmarks lm;
  lm.leftArmpit.position = shoulder;
  lm.valid = true;
  const ContourStack limb = slice(pts, allAs(Part::LeftArm, pts.size()), lm);
  EXPECT_GT(limb.parts[int(Part::LeftArm)].axis.dot(dir), 0.999f);
  // Every slab of the limb axis is a thin ring: all its points ~40 mm from the axis.
  const PartContours& arm = limb.parts[int(Part::LeftArm)];
  const Slab& mid = arm.slabs[arm.slabs.size() / 2];
  for (int32_t i : mid.points) {
    const Vec3 d = pts[i] - shoulder;
    EXPECT_NEAR((d - d.dot(dir) * dir).norm(), 40.f, 0.01f);
    EXPECT_NEAR(d.dot(arm.axis), mid.level, SliceOptions{}.gatherHalfWidth + 1e-4f);
  }
  SliceOptions vertical;
  vertical.armSlicing = ArmSlicing::Vertical;
  const ContourStack v = slice(pts, allAs(Part::LeftArm, pts.size()), lm, vertical);
  EXPECT_TRUE(v.parts[int(Part::LeftArm)].axis.isApprox(-Vec3::UnitZ()));
  EXPECT_LT(v.parts[int(Part::LeftArm)].slabs.front().level, v.parts[int(Part::LeftArm)].slabs.back().level);
}

TEST(Slice, RejectsMismatchedLabelsAndBadSteps) {
  const auto pts = cylinder(Vec3::Zero(), Vec3::UnitZ(), 50.f, 20.f, 100);
  try {
    slice(pts, allAs(Part::Torso, pts.size() - 1), Landmarks{});
    FAIL() << "no error for a label count mismatch";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
  }
  PartLabels bad = allAs(Part::Torso, pts.size());
  bad.labels[3] = 9;
  EXPECT_THROW(slice(pts, bad, Landmarks{}), Error);
  std::vector<Vec3> far = pts;
  far.push_back(Vec3(0, 0, 5e6f));  // 5 km: a units or outlier problem, not a body
  EXPECT_THROW(slice(far, allAs(Part::Torso, far.size()), Landmarks{}), Error);
  std::vector<Vec3> withNan = pts;
  withNan.push_back(Vec3(NAN, 0, 10));
  size_t sliced = 0;
  const ContourStack nanStack = slice(withNan, allAs(Part::Torso, withNan.size()), Landmarks{});
  for (const Slab& s : nanStack.parts[int(Part::Torso)].slabs)
    for (int32_t i : s.points) sliced += (i == int32_t(withNan.size() - 1));
  EXPECT_EQ(sliced, 0u);
  SliceOptions o;
  o.step = 0.f;
  try {
    slice(pts, allAs(Part::Torso, pts.size()), Landmarks{}, o);
    FAIL() << "no error for a zero step";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadUsage);
  }
}

namespace {

bool inSlabs(const PartContours& pc, int32_t index) {
  for (const Slab& s : pc.slabs)
    if (std::find(s.points.begin(), s.points.end(), index) != s.points.end()) return true;
  return false;
}

}  // namespace

TEST(Slice, PointsPastAJunctionAreSlicedWithThePartBeyondIt) {
  Landmarks lm;
  lm.crotch.position = Vec3(0, 0, 750);
  lm.leftArmpit.position = Vec3(150, 0, 1200);
  lm.rightArmpit.position = Vec3(-150, 0, 1200);
  lm.valid = true;
  // A hanging left arm (so its axis is well defined) plus single probe points.
  std::vector<Vec3> pts = cylinder(Vec3(170, 0, 1200), Vec3(0.4f, 0, -0.9f), 35.f, 550.f, 3000);
  PartLabels labels{std::vector<uint8_t>(pts.size(), uint8_t(Part::LeftArm))};
  auto probe = [&](const Vec3& p, Part label) {
    pts.push_back(p);
    labels.labels.push_back(uint8_t(label));
    return int32_t(pts.size() - 1);
  };
  const int32_t hip = probe({160, 0, 800}, Part::LeftLeg);          // leg label above the crotch
  const int32_t buttock = probe({-60, 80, 730}, Part::Torso);       // torso label below it, right side
  const int32_t shoulder = probe({150, 0, 1260}, Part::LeftArm);    // over the shoulder, proximal
  const int32_t hipSide = probe({190, 0, 900}, Part::Torso);        // wide hip, lateral of the armpit
  const ContourStack c = slice(pts, labels, lm);
  EXPECT_TRUE(inSlabs(c.parts[int(Part::Torso)], hip));
  EXPECT_TRUE(inSlabs(c.parts[int(Part::RightLeg)], buttock));
  EXPECT_TRUE(inSlabs(c.parts[int(Part::Torso)], shoulder));
  EXPECT_TRUE(inSlabs(c.parts[int(Part::Torso)], hipSide));
  SliceOptions keep;
  keep.reassignAtJunctions = false;
  const ContourStack k = slice(pts, labels, lm, keep);
  EXPECT_TRUE(inSlabs(k.parts[int(Part::LeftLeg)], hip));
  EXPECT_TRUE(inSlabs(k.parts[int(Part::Torso)], buttock));
  EXPECT_TRUE(inSlabs(k.parts[int(Part::LeftArm)], shoulder));
}
