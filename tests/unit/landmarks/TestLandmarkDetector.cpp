#include "core/Error.h"
#include "landmarks/FrontalSilhouette.h"
#include "landmarks/LandmarkDetector.h"
#include "phantom/PhantomScan.h"
#include <gtest/gtest.h>

namespace {

sf::PhantomScan phantom(const sf::PhantomSizes& sizes, double armDeg = 24.0) {
  sf::ScanOptions o;
  o.seed = 11;
  o.shape.armAbductionDeg = armDeg;
  return sf::makePhantomScan(sizes, o);
}

double error(const sf::Landmark& found, const sf::Landmark& truth) {
  return double((found.position - truth.position).norm());
}

}  // namespace

TEST(LandmarkDetector, FindsGapApexesOfPhantomsOfDifferentSizes) {
  for (const sf::PhantomSizes& sizes :
       {sf::PhantomSizes{1540, 820, 700, 650, 900}, sf::PhantomSizes{},
        sf::PhantomSizes{1760, 1050, 880, 860, 1120}}) {
    const sf::PhantomScan s = phantom(sizes);
    const sf::Landmarks lm = sf::detectLandmarks(s.truth.bodyPoints, sizes.stature);
    const sf::Landmarks& t = s.truth.landmarksBody;
    EXPECT_LT(error(lm.crotch, t.crotch), 20.0) << sizes.stature;
    EXPECT_LT(error(lm.leftArmpit, t.leftArmpit), 20.0) << sizes.stature;
    EXPECT_LT(error(lm.rightArmpit, t.rightArmpit), 20.0) << sizes.stature;
    EXPECT_GT(lm.leftArmpit.position.x(), 0) << "left is the subject's left: +X";
    EXPECT_GT(lm.crotch.confidence, 0.5);
    EXPECT_GT(lm.neck.position.z(), lm.leftArmpit.position.z());
    EXPECT_LT(lm.neck.position.z(), sizes.stature);
  }
}

// Feet together close the legs' gap at the bottom: the silhouette shows a hole,
// not a concavity, and the crotch is the hole's top.
TEST(LandmarkDetector, FeetTogetherCrotchIsTheTopOfTheHoleBetweenTheLegs) {
  sf::ScanOptions o;
  o.seed = 11;
  o.shape.stanceWidthMm = 0.0;
  const sf::PhantomScan s = sf::makePhantomScan(sf::PhantomSizes{}, o);
  const sf::FrontalSilhouette sil(s.truth.bodyPoints, 2.0, 5);
  const sf::Vec3 feet(0.f, 0.f, 35.f);  // between the touching feet, at their widest: closed
  EXPECT_EQ(sil.mask().at<uint8_t>(sil.toPixel(feet.x(), feet.z())), 255);
  const sf::Landmarks lm = sf::detectLandmarks(s.truth.bodyPoints, 1650);
  EXPECT_LT(error(lm.crotch, s.truth.landmarksBody.crotch), 10.0);
}

TEST(LandmarkDetector, SilhouetteKeepsTheGapsOpen) {
  const sf::PhantomScan s = phantom(sf::PhantomSizes{});
  const sf::FrontalSilhouette sil(s.truth.bodyPoints, 2.0, 5);
  const sf::Landmark& crotch = s.truth.landmarksBody.crotch;
  // 30 mm below the crotch, between the legs, the silhouette is empty; above it, full.
  const cv::Point below = sil.toPixel(crotch.position.x(), crotch.position.z() - 30);
  const cv::Point above = sil.toPixel(crotch.position.x(), crotch.position.z() + 30);
  EXPECT_EQ(sil.mask().at<uint8_t>(below), 0);
  EXPECT_EQ(sil.mask().at<uint8_t>(above), 255);
}

TEST(LandmarkDetector, ACloudWithoutGapsIsRefusedWithAReason) {
  // A column of points: no legs, no arms.
  std::vector<sf::Vec3> column;
  for (int i = 0; i < 20000; ++i) {
    const float a = float(i) * 0.61f, z = float(i % 1600);
    column.emplace_back(150.f * std::cos(a), 80.f * std::sin(a), z);
  }
  try {
    sf::detectLandmarks(column, 1600);
    FAIL() << "landmarks found on a column";
  } catch (const sf::Error& e) {
    EXPECT_EQ(e.kind(), sf::ErrorKind::BadInput);
    EXPECT_NE(e.message().find("gap"), std::string::npos) << e.message();
  }
}
