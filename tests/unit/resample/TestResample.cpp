#include "resample/Resample.h"

#include "core/Error.h"
#include "slice/Slice.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

using namespace sf;

namespace {

constexpr float kPi = 3.14159265f;

// A vertical tube whose cross-section at height z has radius radiusAt(theta, z)
// in the direction theta measured from -Y towards +X (the resample convention),
// sampled as sparsely as a real scan (~200 points per 2 mm slab).
struct Tube {
  Vec3 centre = Vec3(30.f, -20.f, 0.f);
  float height = 100.f;
  std::function<float(float, float)> radiusAt;
  std::function<bool(float)> keep = [](float) { return true; };  // by theta

  std::vector<Vec3> points(int n = 10000, float noise = 0.f) const {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> angle(0.f, 2.f * kPi), zs(0.f, height);
    std::normal_distribution<float> jitter(0.f, noise > 0.f ? noise : 1.f);
    std::vector<Vec3> pts;
    while (int(pts.size()) < n) {
      const float th = angle(rng), z = zs(rng);
      if (!keep(th)) continue;
      const float r = radiusAt(th, z) + (noise > 0.f ? jitter(rng) : 0.f);
      pts.push_back(centre + Vec3(r * std::sin(th), -r * std::cos(th), z));
    }
    return pts;
  }
};

float ellipse(float th, float a, float b) {
  const float dx = std::sin(th), dy = std::cos(th);
  return 1.f / std::sqrt(dx * dx / (a * a) + dy * dy / (b * b));
}

RingStack ringsOf(const std::vector<Vec3>& pts, const ResampleOptions& o = {}) {
  const PartLabels labels{std::vector<uint8_t>(pts.size(), uint8_t(Part::Torso))};
  return resample(slice(pts, labels, Landmarks{}), pts, o);
}

const PartRings& torso(const RingStack& r) { return r.parts[int(Part::Torso)]; }

float rayRadius(const Ring& ring, int k) { return (ring.samples[k] - ring.centre).norm(); }

}  // namespace

TEST(Resample, EllipticCylinderRingsHave72RaysStartingAtTheFront) {
  Tube t;
  t.radiusAt = [](float th, float) { return ellipse(th, 150.f, 100.f); };
  const RingStack r = ringsOf(t.points());
  ASSERT_EQ(r.rays, 72);
  ASSERT_GE(torso(r).rings.size(), 45u);
  for (const Ring& ring : torso(r).rings) {
    ASSERT_EQ(ring.samples.size(), 72u);
    EXPECT_NEAR(ring.centre.x(), 30.f, 1.5f);
    EXPECT_NEAR(ring.centre.y(), -20.f, 1.5f);
    // Ray 0 points to the subject's front (-Y), ray 18 to the subject's left (+X).
    EXPECT_GT((ring.samples[0] - ring.centre).normalized().dot(-Vec3::UnitY()), 0.999f);
    EXPECT_GT((ring.samples[18] - ring.centre).normalized().dot(Vec3::UnitX()), 0.999f);
    for (int k = 0; k < 72; ++k) EXPECT_NEAR(rayRadius(ring, k), ellipse(k * kPi / 36.f, 150.f, 100.f), 1.5f);
    EXPECT_TRUE(ring.quality.starShaped());
  }
}

// A convex peak (the ends of a narrow ellipse, like a breast apex seen from the
// slab centre) must keep its radius: a window averaged with a line, or rays
// smoothed across angle, would flatten it and shorten the girth.
TEST(Resample, SharpConvexEndsOfANarrowEllipseKeepTheirRadius) {
  Tube t;
  t.radiusAt = [](float th, float) { return ellipse(th, 150.f, 60.f); };
  const std::vector<Vec3> pts = t.points(20000);
  const RingStack r = ringsOf(pts);
  ASSERT_GE(torso(r).rings.size(), 45u);
  for (const Ring& ring : torso(r).rings) {
    EXPECT_NEAR(rayRadius(ring, 18), 150.f, 0.6f);
    EXPECT_NEAR(rayRadius(ring, 54), 150.f, 0.6f);
  }
  ResampleOptions linearAndSmoothed;
  linearAndSmoothed.fitDegree = 1;
  linearAndSmoothed.smoothAcrossAngle = true;
  const RingStack smoothed = ringsOf(pts, linearAndSmoothed);  // a reference into a temporary dangled (ASan)
  const Ring& flattened = torso(smoothed).rings[20];
  EXPECT_LT(rayRadius(flattened, 18), 148.5f);  // what the old estimator did
}

TEST(Resample, ConeRadiiFollowTheLevelWithNoise) {
  Tube t;
  t.radiusAt = [](float, float z) { return 100.f - 0.3f * z; };
  const RingStack r = ringsOf(t.points(12000, 0.7f));
  ASSERT_FALSE(torso(r).rings.empty());
  double err = 0;
  int n = 0;
  for (const Ring& ring : torso(r).rings) {
    for (int k = 0; k < 72; ++k, ++n) err += std::fabs(rayRadius(ring, k) - (100.f - 0.3f * ring.level));
  }
  EXPECT_LT(err / n, 0.6);  // below the 0.7 mm noise: the window averages it down
}

TEST(Resample, RaysOfARemovedSectorAreFilledAndFlagged) {
  Tube t;
  t.radiusAt = [](float, float) { return 110.f; };
  // Remove 40..62 degrees: rays 8..12 (40, 45, 50, 55, 60) have no data.
  t.keep = [](float th) { return th < 40.f * kPi / 180.f || th > 62.f * kPi / 180.f; };
  const RingStack r = ringsOf(t.points());
  ASSERT_FALSE(torso(r).rings.empty());
  for (const Ring& ring : torso(r).rings) {
    if (ring.level < 4.f || ring.level > 96.f) continue;  // end slabs have half the points
    for (int k = 9; k <= 11; ++k) EXPECT_EQ(ring.filled[k], 1) << "ray " << k;
    EXPECT_EQ(ring.filled[0], 0);
    EXPECT_EQ(ring.filled[36], 0);
    EXPECT_GE(ring.quality.emptyRays, 3);
    EXPECT_GE(ring.quality.filledRays, 3);
    for (int k = 8; k <= 12; ++k) EXPECT_NEAR(rayRadius(ring, k), 110.f, 1.5f);
  }
}

TEST(Resample, TwoLobedSlabIsFlaggedNotStarShaped) {
  // Two tubes side by side (like two legs in one slab), centre between them:
  // a ray along X meets the lobe's near and far sides, two radius clusters.
  std::vector<Vec3> pts;
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> angle(0.f, 2.f * kPi), zs(0.f, 40.f);
  for (int i = 0; i < 8000; ++i) {
    const float th = angle(rng), x = (i % 2 ? 100.f : -100.f);
    pts.emplace_back(x + 50.f * std::cos(th), 50.f * std::sin(th), zs(rng));
  }
  const RingStack r = ringsOf(pts);
  ASSERT_FALSE(torso(r).rings.empty());
  for (const Ring& ring : torso(r).rings) {
    EXPECT_GT(ring.quality.multiHitRays, 5);
    EXPECT_FALSE(ring.quality.starShaped());
  }
}

TEST(Resample, CentreIsNotPulledByAOneSidedHole) {
  Tube t;
  t.radiusAt = [](float, float) { return 100.f; };
  t.keep = [](float th) { return th < 100.f * kPi / 180.f || th > 170.f * kPi / 180.f; };
  const RingStack r = ringsOf(t.points());
  for (const Ring& ring : torso(r).rings) {
    EXPECT_NEAR(ring.centre.x(), 30.f, 3.f);
    EXPECT_NEAR(ring.centre.y(), -20.f, 3.f);
  }
}

TEST(Resample, RejectsBadOptionsAndIndices) {
  Tube t;
  t.radiusAt = [](float, float) { return 100.f; };
  const auto pts = t.points(500);
  ResampleOptions o;
  o.rays = 4;
  EXPECT_THROW(ringsOf(pts, o), Error);
  // 8 rays 45 degrees apart: a window of +-140 degrees reaches 4 rays either
  // side, round to the ray itself; +-130 degrees (3 rays) is the widest.
  o.rays = 8;
  o.windowDeg = 140.f;
  try {
    ringsOf(pts, o);
    FAIL() << "no error for a window round the ring";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadUsage);
    EXPECT_NE(std::string(e.what()).find("round the ring"), std::string::npos) << e.what();
  }
  o.windowDeg = 130.f;
  EXPECT_EQ(ringsOf(pts, o).parts[int(Part::Torso)].rings.front().samples.size(), 8u);
  ContourStack c;
  c.parts[int(Part::Torso)].slabs.push_back(Slab{0.f, {0, 1, 999999}});
  try {
    resample(c, pts);
    FAIL() << "no error for an index past the scan";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
  }
}

TEST(Resample, RayFrameOfAnObliqueArmStartsAtTheFrontAndIsRightHanded) {
  const Vec3 axis = Vec3(0.4f, 0.f, -0.9f).normalized();
  const RayFrame f = rayFrame(axis, -Vec3::UnitY());
  EXPECT_GT(f.u.dot(-Vec3::UnitY()), 0.999f);
  EXPECT_NEAR(f.u.dot(axis), 0.f, 1e-6f);
  EXPECT_TRUE(f.u.cross(f.v).isApprox(f.axis, 1e-5f));
  // A reference along the axis has no projection: a fixed fallback still gives a frame.
  const RayFrame g = rayFrame(Vec3::UnitY(), Vec3::UnitY());
  EXPECT_NEAR(g.u.norm(), 1.f, 1e-5f);
  EXPECT_NEAR(g.u.dot(g.axis), 0.f, 1e-5f);
}

TEST(Resample, PolarAngleIsAtan2WithinAMicroradian) {
  double worst = 0;
  for (int i = 0; i < 200000; ++i) {
    const double phi = 2.0 * M_PI * i / 200000.0;
    for (float r : {0.01f, 1.f, 350.f}) {
      const float x = r * float(std::cos(phi)), y = r * float(std::sin(phi));
      double expected = std::atan2(double(y), double(x));
      if (expected < 0) expected += 2.0 * M_PI;
      double d = std::fabs(double(sf::polarAngle(y, x)) - expected);
      worst = std::max(worst, std::min(d, 2.0 * M_PI - d));  // 0 and 2 pi are the same ray
    }
  }
  EXPECT_LT(worst, 1e-6);  // 0.35 um at 350 mm
  EXPECT_EQ(sf::polarAngle(0.f, 0.f), 0.f);
  const float justBelowTheFront = sf::polarAngle(-1e-30f, 1.f);  // 2 pi: the same ray as 0, as atan2 + 2 pi gives
  EXPECT_NEAR(std::min(double(justBelowTheFront), 2.0 * M_PI - justBelowTheFront), 0.0, 1e-6);
  EXPECT_FLOAT_EQ(sf::polarAngle(1.f, -1.f), float(0.75 * M_PI));
}

TEST(Resample, APartMadeFromTheSameInputKeepsItsPreviousRings) {
  Tube tube;
  tube.radiusAt = [](float th, float) { return ellipse(th, 70.f, 50.f); };
  const std::vector<Vec3> pts = tube.points(20000);
  // Two parts, as a dragged crotch leaves the head as it was: the lower half torso, the upper head.
  PartLabels labels{std::vector<uint8_t>(pts.size())};
  for (size_t i = 0; i < pts.size(); ++i)
    labels.labels[i] = uint8_t(pts[i].z() < 50.f ? Part::Torso : Part::Head);
  const ContourStack contours = slice(pts, labels, Landmarks{});
  RingStack previous = resample(contours, pts);
  const int head = int(Part::Head), body = int(Part::Torso);
  ASSERT_FALSE(previous.parts[head].rings.empty());
  ASSERT_FALSE(previous.parts[body].rings.empty());
  // Marked: a part that is handed back keeps the mark.
  constexpr float kMark = -999.f;
  previous.parts[head].rings.front().level = kMark;
  previous.parts[body].rings.front().level = kMark;

  // As after a drag of the crotch: the torso loses points to another part,
  // the head keeps its own.
  PartLabels relabelled = labels;
  for (size_t i = 0; i < pts.size(); ++i)
    if (pts[i].z() < 10.f) relabelled.labels[i] = uint8_t(Part::LeftLeg);
  const ContourStack changed = slice(pts, relabelled, Landmarks{});
  const RingStack again = resample(changed, pts, {}, &previous);
  EXPECT_EQ(again.parts[head].rings.front().level, kMark) << "the unchanged head is not resampled";
  EXPECT_NE(again.parts[body].rings.front().level, kMark) << "the changed torso is";
  const RingStack fresh = resample(changed, pts);
  for (int p = 0; p < kPartCount; ++p) {
    ASSERT_EQ(again.parts[p].rings.size(), fresh.parts[p].rings.size());
    for (size_t r = p == head ? 1 : 0; r < fresh.parts[p].rings.size(); ++r)
      EXPECT_EQ(again.parts[p].rings[r].samples, fresh.parts[p].rings[r].samples) << p << " ring " << r;
  }
  std::vector<Vec3> moved = pts;  // a rerun from align: the same indices, other positions
  moved.back().x() += 1.f;
  EXPECT_NE(resample(changed, moved, {}, &previous).parts[head].rings.front().level, kMark);
  ResampleOptions other;
  other.rays = 36;  // other options: every part again
  EXPECT_NE(resample(contours, pts, other, &previous).parts[head].rings.front().level, kMark);
}
