#include "core/Error.h"
#include "phantom/PhantomBody.h"
#include "phantom/PhantomScan.h"
#include <gtest/gtest.h>
#include <cmath>

namespace {
sf::ScanOptions transformed() {
  sf::ScanOptions o;
  o.points = 40000;
  o.yawDeg = 37;
  o.yUp = true;
  o.metres = true;
  o.translation = sf::Vec3d(250, -1200, 400);
  return o;
}

int countNear(const std::vector<sf::Vec3>& pts, const sf::Vec3& c, float radius) {
  int n = 0;
  for (const sf::Vec3& p : pts) n += (p - c).norm() < radius;
  return n;
}
}  // namespace

TEST(PhantomScan, LabelsCoverEveryPointWithAllSixPartsOnTheRightSides) {
  sf::ScanOptions o;
  o.points = 30000;
  const sf::PhantomScan scan = sf::makePhantomScan(sf::PhantomSizes{}, o);
  ASSERT_EQ(scan.cloud.size(), 30000u);
  ASSERT_EQ(scan.truth.labels.labels.size(), scan.cloud.size());
  ASSERT_EQ(scan.truth.bodyPoints.size(), scan.cloud.size());
  const auto counts = scan.truth.labels.counts();
  size_t total = 0;
  for (size_t c : counts) {
    EXPECT_GT(c, 600u);  // every part is present
    total += c;
  }
  EXPECT_EQ(total, scan.cloud.size());  // every label is a valid part
  double leftArmX = 0, rightArmX = 0;
  for (size_t i = 0; i < scan.cloud.size(); ++i) {
    const uint8_t l = scan.truth.labels.labels[i];
    if (l == uint8_t(sf::Part::LeftArm)) leftArmX += scan.truth.bodyPoints[i].x();
    if (l == uint8_t(sf::Part::RightArm)) rightArmX += scan.truth.bodyPoints[i].x();
  }
  EXPECT_GT(leftArmX / double(counts[2]), 200.0);   // the subject's own left is +X
  EXPECT_LT(rightArmX / double(counts[3]), -200.0);
}

TEST(PhantomScan, TransformAndMetresMapBackToTheBodyFrame) {
  const sf::PhantomScan scan = sf::makePhantomScan(sf::PhantomSizes{}, transformed());
  const sf::PhantomTruth& t = scan.truth;
  EXPECT_EQ(scan.cloud.sourceUnits, sf::Units::Metres);
  const Eigen::Matrix4d back = t.bodyToScan.inverse();
  double worst = 0, worstFrame = 0;
  for (size_t i = 0; i < scan.cloud.size(); i += 7) {
    const Eigen::Vector4d s(scan.cloud.points[i].x(), scan.cloud.points[i].y(),
                            scan.cloud.points[i].z(), 1.0);
    const Eigen::Vector3d body = (back * s).head<3>();
    worst = std::max(worst, (body - t.bodyPoints[i].cast<double>()).norm());
    const sf::Vec3 viaFrame = t.frame.toBody(scan.cloud.points[i] * float(t.frame.unitScale));
    worstFrame = std::max(worstFrame, double((viaFrame - t.bodyPoints[i]).norm()));
  }
  EXPECT_LT(worst, 0.1);       // mm (float metres carry ~0.05 mm)
  EXPECT_LT(worstFrame, 0.2);
  // Y is up in the scan: its Y range is the body's height range, in metres.
  float yMin = 1e9f, yMax = -1e9f, zMin = 1e9f, zMax = -1e9f;
  for (const sf::Vec3& p : scan.cloud.points) yMin = std::min(yMin, p.y()), yMax = std::max(yMax, p.y());
  for (const sf::Vec3& p : t.bodyPoints) zMin = std::min(zMin, p.z()), zMax = std::max(zMax, p.z());
  EXPECT_NEAR(yMax - yMin, (zMax - zMin) / 1000.0, 1e-4);
  EXPECT_NEAR(yMax - yMin, 1.65, 0.03);  // top of the head and soles are holes
  // Landmarks in the scan frame are the body-frame ones moved by the same matrix.
  const Eigen::Vector4d la(t.landmarksBody.leftArmpit.position.x(), t.landmarksBody.leftArmpit.position.y(),
                           t.landmarksBody.leftArmpit.position.z(), 1.0);
  EXPECT_LT(((t.bodyToScan * la).head<3>() - t.landmarksScan.leftArmpit.position.cast<double>()).norm(), 1e-4);
}

TEST(PhantomScan, ScannerHolesAtSolesArmpitsAndCrotch) {
  sf::ScanOptions seen, all;
  seen.points = all.points = 60000;
  seen.noiseSigma = all.noiseSigma = 0;
  all.occlusion = false;
  const sf::PhantomBody body(sf::PhantomSizes{});
  const sf::PhantomScan a = sf::makePhantomScan(body, seen);
  const sf::PhantomScan b = sf::makePhantomScan(body, all);
  auto soles = [](const sf::PhantomScan& s) {
    int n = 0;
    for (const sf::Vec3& p : s.truth.bodyPoints) n += p.z() < 1.0f;
    return n;
  };
  EXPECT_LT(soles(a), soles(b) / 10);
  EXPECT_GT(soles(b), 50);
  for (const sf::Landmark* l : {&a.truth.landmarksBody.leftArmpit, &a.truth.landmarksBody.crotch}) {
    const int holed = countNear(a.truth.bodyPoints, l->position, 25.f);
    const int full = countNear(b.truth.bodyPoints, l->position, 25.f);
    EXPECT_LT(holed, full / 2);
    EXPECT_GT(full, 20);
  }
  EXPECT_EQ(a.truth.measured.bust, b.truth.measured.bust);  // holes change the scan, not the body
}

TEST(PhantomScan, SameSeedSameScanOtherSeedOtherScan) {
  sf::ScanOptions o;
  o.points = 5000;
  const sf::PhantomScan a = sf::makePhantomScan(sf::PhantomSizes{}, o);
  const sf::PhantomScan b = sf::makePhantomScan(sf::PhantomSizes{}, o);  // built anew
  o.seed = 2;
  const sf::PhantomScan c = sf::makePhantomScan(sf::PhantomBody(sf::PhantomSizes{}), o);
  EXPECT_EQ(a.cloud.points, b.cloud.points);
  EXPECT_EQ(a.truth.labels.labels, b.truth.labels.labels);
  EXPECT_NE(a.cloud.points, c.cloud.points);
}

TEST(PhantomScan, NoiseHasTheRequestedSpread) {
  // The noise-free and noisy clouds of one seed differ only by the added noise.
  sf::ScanOptions clean, noisy;
  clean.points = noisy.points = 5000;
  clean.noiseSigma = 0;
  noisy.noiseSigma = 2.0;
  const sf::PhantomBody body(sf::PhantomSizes{});
  const sf::PhantomScan a = sf::makePhantomScan(body, clean);
  const sf::PhantomScan b = sf::makePhantomScan(body, noisy);
  ASSERT_EQ(a.cloud.size(), b.cloud.size());
  double sum2 = 0;
  for (size_t i = 0; i < a.cloud.size(); ++i) sum2 += (b.cloud.points[i] - a.cloud.points[i]).squaredNorm();
  EXPECT_NEAR(std::sqrt(sum2 / (3.0 * a.cloud.size())), 2.0, 0.1);
}

TEST(PhantomScan, BadOptionsAreRefused) {
  sf::ScanOptions o;
  o.points = 10;
  EXPECT_THROW(sf::makePhantomScan(sf::PhantomSizes{}, o), sf::Error);
  o = sf::ScanOptions{};
  o.shape.armAbductionDeg = 80;
  EXPECT_THROW(sf::makePhantomScan(sf::PhantomSizes{}, o), sf::Error);
}
