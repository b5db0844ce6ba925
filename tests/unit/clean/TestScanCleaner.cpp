// The clean module on a phantom scan with floor, turntable, flying pixels and
// objects added (phantom/ScanDegrader): what is removed, and why.
#include "clean/ScanCleaner.h"
#include "phantom/PhantomScan.h"
#include "phantom/ScanDegrader.h"
#include <gtest/gtest.h>
#include <chrono>
#include <cmath>

namespace {

using sf::PointCause;

const sf::PhantomScan& phantom() {
  static const sf::PhantomScan scan = [] {
    sf::ScanOptions o;
    o.yawDeg = 30;
    o.translation = sf::Vec3d(200, -100, 50);
    return sf::makePhantomScan(sf::PhantomSizes{}, o);
  }();
  return scan;
}

sf::DegradedScan degraded(const sf::DegradeOptions& o) {
  const sf::PhantomScan& p = phantom();
  const sf::Vec3d up = p.truth.bodyToScan.topLeftCorner<3, 3>().col(2);
  const sf::Vec3d floor = p.truth.bodyToScan.topRightCorner<3, 1>();
  return sf::degradeScan(p.cloud, up, floor, o);
}

struct Tally {
  size_t added = 0, addedRemoved = 0, body = 0, bodyRemoved = 0, rightCause = 0;
};

Tally tally(const sf::DegradedScan& d, const sf::ScanCleaning& c) {
  Tally t;
  for (size_t i = 0; i < d.truth.size(); ++i) {
    const bool removed = c.cause[i] != uint8_t(PointCause::Body);
    if (d.truth[i] == uint8_t(PointCause::Body)) {
      ++t.body;
      t.bodyRemoved += removed;
    } else {
      ++t.added;
      t.addedRemoved += removed;
      t.rightCause += c.cause[i] == d.truth[i];
    }
  }
  return t;
}

sf::ScanCleaning timedClean(const sf::DegradedScan& d, const char* what) {
  const auto start = std::chrono::steady_clock::now();
  sf::ScanCleaning c = sf::cleanScan(d.cloud.points);
  const std::chrono::duration<double, std::milli> ms = std::chrono::steady_clock::now() - start;
  const Tally t = tally(d, c);
  std::printf("%s: %zu points, %.0f ms | added %zu, removed %zu (%zu with the right cause) | body "
              "removed %zu of %zu | floor %d | noise %.2f mm, spacing %.2f mm\n",
              what, d.cloud.size(), ms.count(), t.added, t.addedRemoved, t.rightCause, t.bodyRemoved,
              t.body, c.floor.has_value(), c.noiseMm, c.spacingMm);
  return c;
}

}  // namespace

TEST(ScanCleaner, CleanScanLosesAlmostNothing) {
  const sf::DegradedScan d = degraded({});
  const sf::ScanCleaning c = timedClean(d, "clean");
  const Tally t = tally(d, c);
  EXPECT_LE(double(t.bodyRemoved), 0.005 * double(t.body));
  EXPECT_FALSE(c.floor.has_value());
  EXPECT_NEAR(c.noiseMm, 0.7, 0.15);
}

TEST(ScanCleaner, FloorIsFoundAndDefinesUp) {
  sf::DegradeOptions o;
  o.floor = true;
  const sf::DegradedScan d = degraded(o);
  const sf::ScanCleaning c = timedClean(d, "floor");
  ASSERT_TRUE(c.floor.has_value());
  const sf::Vec3d up = phantom().truth.bodyToScan.topLeftCorner<3, 3>().col(2);
  EXPECT_GT(c.floor->normal.dot(up), std::cos(0.2 * M_PI / 180));
  // The true floor (the phantom's z = 0) lies on the plane.
  const sf::Vec3 origin = phantom().truth.bodyToScan.topRightCorner<3, 1>().cast<float>();
  EXPECT_NEAR(c.floor->height(origin), 0.0, 1.0);
  const Tally t = tally(d, c);
  EXPECT_GE(double(t.addedRemoved), 0.99 * double(t.added));
  EXPECT_LE(double(t.bodyRemoved), 0.005 * double(t.body));
}

TEST(ScanCleaner, TurntableUnderTheFeetIsTheFloor) {
  sf::DegradeOptions o;
  o.floor = o.turntable = true;
  const sf::DegradedScan d = degraded(o);
  const sf::ScanCleaning c = timedClean(d, "turntable");
  ASSERT_TRUE(c.floor.has_value());
  const sf::Vec3 origin = phantom().truth.bodyToScan.topRightCorner<3, 1>().cast<float>();
  EXPECT_NEAR(c.floor->height(origin), 0.0, 1.0) << "the plane the feet stand on, not the floor";
  const Tally t = tally(d, c);
  EXPECT_GE(double(t.rightCause), 0.98 * double(t.added));
  EXPECT_LE(double(t.bodyRemoved), 0.005 * double(t.body));
}

TEST(ScanCleaner, FlyingPixelsAndObjectsAreRemoved) {
  sf::DegradeOptions o;
  o.outlierShare = 0.02;
  o.column = o.secondCluster = true;
  const sf::DegradedScan d = degraded(o);
  const sf::ScanCleaning c = timedClean(d, "outliers+objects");
  const Tally t = tally(d, c);
  EXPECT_GE(double(t.addedRemoved), 0.95 * double(t.added));
  EXPECT_LE(double(t.bodyRemoved), 0.005 * double(t.body));
  EXPECT_GE(double(c.count(PointCause::Object)), 0.98 * double(d.added(PointCause::Object)));
}

TEST(ScanCleaner, NoiseEstimateFollowsTheScannerNoise) {
  for (double extra : {0.0, 0.8, 1.5, 1.9}) {
    sf::DegradeOptions o;
    o.extraNoiseMm = extra;
    const sf::DegradedScan d = degraded(o);
    const double truth = std::sqrt(0.49 + extra * extra);
    const sf::ScanCleaning c = timedClean(d, "noise");
    EXPECT_NEAR(c.noiseMm, truth, 0.15 * truth) << "sigma " << truth;
  }
}

TEST(ScanCleaner, APlaneAloneIsNotTakenForAFloor) {
  std::vector<sf::Vec3> plane;
  for (int x = 0; x < 200; ++x)
    for (int y = 0; y < 200; ++y) plane.emplace_back(float(5 * x), float(5 * y), 0.f);
  const sf::ScanCleaning c = sf::cleanScan(plane);
  EXPECT_FALSE(c.floor.has_value());
  EXPECT_EQ(c.count(PointCause::Body), plane.size());
}

TEST(ScanCleaner, AColumnTheHandTouchesIsAnObject) {
  // A column where the phantom's hand reaches (public f009's right hand
  // touches the degrader's column): connectivity puts it in the body's
  // component; it must go all the same, and the hand stay.
  const sf::PhantomScan& p = phantom();
  const sf::Mat4d toScan = p.truth.bodyToScan;
  const sf::Mat4d toBody = toScan.inverse();
  sf::Vec3d hand = sf::Vec3d::Zero();
  for (size_t i = 0; i < p.cloud.size(); ++i)
    if (p.truth.labels.labels[i] == uint8_t(sf::Part::LeftArm)) {
      const sf::Vec3d b = (toBody * p.cloud.points[i].cast<double>().homogeneous()).head<3>();
      if (b.x() > hand.x()) hand = b;
    }
  ASSERT_GT(hand.x(), 250.0);
  constexpr double kRadius = 40.0;
  const sf::Vec3d axis(hand.x() + kRadius + 2.0, hand.y(), 0.0);  // the wall 2 mm from the fingertips
  std::vector<sf::Vec3> points = p.cloud.points;
  const size_t bodyCount = points.size();
  for (double z = 0; z <= 2100; z += 4)
    for (int k = 0; k < 62; ++k) {
      const double a = 2 * M_PI * k / 62;
      const sf::Vec3d b = axis + sf::Vec3d(kRadius * std::cos(a), kRadius * std::sin(a), z);
      points.push_back((toScan * b.homogeneous()).head<3>().cast<float>());
    }
  const sf::ScanCleaning c = sf::cleanScan(points);
  size_t columnRemoved = 0, bodyRemoved = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    const bool removed = c.cause[i] != uint8_t(PointCause::Body);
    (i < bodyCount ? bodyRemoved : columnRemoved) += removed;
  }
  std::printf("column touching the hand: %zu of %zu column points removed, %zu of %zu body points\n",
              columnRemoved, points.size() - bodyCount, bodyRemoved, bodyCount);
  EXPECT_GE(double(columnRemoved), 0.95 * double(points.size() - bodyCount));
  EXPECT_LE(double(bodyRemoved), 0.005 * double(bodyCount)) << "the hand stays";
  // Without the column the search finds nothing in the body.
  EXPECT_EQ(sf::cleanScan(p.cloud.points).count(PointCause::Object), 0u);
}
